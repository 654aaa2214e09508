#include "render/view_target.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace bm::render {
namespace {

GLuint renderbuffer(GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return rb;
}

}  // namespace

ViewTarget::~ViewTarget() { release(); }

void ViewTarget::release() {
  for (GLuint* f : {&drawFbo_, &resolveFbo_})
    if (*f) glDeleteFramebuffers(1, f);
  for (GLuint* r : {&drawColour_, &drawDepth_})
    if (*r) glDeleteRenderbuffers(1, r);
  if (resolveColour_) glDeleteTextures(1, &resolveColour_);
  drawFbo_ = resolveFbo_ = drawColour_ = drawDepth_ = resolveColour_ = 0;
  width_ = height_ = samples_ = asked_ = 0;
}

bool ViewTarget::prepare(int width, int height, int samples, std::string& error) {
  if (drawFbo_ && width == width_ && height == height_ && samples == asked_) return true;
  release();
  GLint maxSize = 0, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    error = "the view is " + std::to_string(width) + "x" + std::to_string(height) + " pixels, out of the driver's range";
    return false;
  }
  const int s = std::clamp(samples, 1, std::max(maxSamples, 1));
  glGenFramebuffers(1, &drawFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  drawColour_ = renderbuffer(GL_RGBA8, s, width, height);
  drawDepth_ = renderbuffer(GL_DEPTH_COMPONENT24, s, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, drawDepth_);
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  // A multisampled picture resolves only into one of the same format; the window's may differ.
  glGenFramebuffers(1, &resolveFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  // A texture, so the picture can also be drawn as an image (resolveTexture).
  glGenTextures(1, &resolveColour_);
  glBindTexture(GL_TEXTURE_2D, resolveColour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolveColour_, 0);
  ok = ok && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!ok) {
    release();
    error = "the OpenGL driver cannot make a " + std::to_string(s) + "x multisampled view of " + std::to_string(width) +
            "x" + std::to_string(height);
    return false;
  }
  width_ = width;
  height_ = height;
  samples_ = s;
  asked_ = samples;
  return true;
}

void ViewTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  glViewport(0, 0, width_, height_);
}

unsigned ViewTarget::resolveTexture() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return resolveColour_;
}

void ViewTarget::present(int x, int y, unsigned framebuffer) {
  resolveTexture();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace bm::render
