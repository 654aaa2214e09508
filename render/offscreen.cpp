#include "render/offscreen.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>

namespace bm::render {

namespace {

// Builds colour + depth renderbuffers (multisampled when samples > 1) on a new framebuffer.
// Returns false and deletes what it made when the framebuffer is incomplete.
bool buildFramebuffer(int w, int h, int samples, bool withDepth, GLuint& fbo, GLuint& colour,
                      GLuint& depth) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  else glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (withDepth) {
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    if (samples > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  }
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!ok) {
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &colour);
    if (depth) glDeleteRenderbuffers(1, &depth);
    fbo = colour = depth = 0;
  }
  return ok;
}

}  // namespace

OffscreenResult createOffscreen(const OffscreenOptions& o) {
  OffscreenResult r;
  GLint maxSize = 0, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (o.width < 1 || o.height < 1 || o.width > maxSize || o.height > maxSize) {
    r.error = "image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
              " is out of range: each side must be 1.." + std::to_string(maxSize) + " pixels";
    return r;
  }
  std::unique_ptr<OffscreenTarget> t(new OffscreenTarget());
  t->width_ = o.width;
  t->height_ = o.height;
  int samples = std::min(std::max(o.samples, 1), std::max(maxSamples, 1));
  GLuint fbo = 0, colour = 0, depth = 0;
  // Some drivers refuse some sample counts: fall back to a plain target rather than fail.
  if (samples > 1 && !buildFramebuffer(o.width, o.height, samples, true, fbo, colour, depth))
    samples = 1;
  if (samples == 1 && !buildFramebuffer(o.width, o.height, 1, true, fbo, colour, depth)) {
    r.error = "the OpenGL driver cannot make an RGBA8 + depth framebuffer of " +
              std::to_string(o.width) + "x" + std::to_string(o.height);
    return r;
  }
  t->samples_ = samples;
  t->drawFbo_ = fbo;
  t->drawColour_ = colour;
  t->drawDepth_ = depth;
  if (samples > 1) {
    GLuint rfbo = 0, rcolour = 0, unused = 0;
    if (!buildFramebuffer(o.width, o.height, 1, false, rfbo, rcolour, unused)) {
      r.error = "the OpenGL driver cannot make an RGBA8 resolve framebuffer";
      return r;  // t's destructor frees the multisampled target
    }
    t->resolveFbo_ = rfbo;
    t->resolveColour_ = rcolour;
  }
  r.target = std::move(t);
  return r;
}

OffscreenTarget::~OffscreenTarget() {
  GLuint fbos[2] = {drawFbo_, resolveFbo_};
  GLuint rbs[3] = {drawColour_, drawDepth_, resolveColour_};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(3, rbs);
}

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> OffscreenTarget::readRgba(bool unpremultiply) {
  GLuint readFbo = drawFbo_;
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    readFbo = resolveFbo_;
  }
  const size_t rowBytes = static_cast<size_t>(width_) * 4;
  std::vector<std::uint8_t> glRows(rowBytes * static_cast<size_t>(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, readFbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, glRows.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  // GL's first row is the bottom one.
  std::vector<std::uint8_t> out(glRows.size());
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out[static_cast<size_t>(y) * rowBytes],
                &glRows[static_cast<size_t>(height_ - 1 - y) * rowBytes], rowBytes);
  if (unpremultiply) {
    for (size_t i = 0; i < out.size(); i += 4) {
      unsigned a = out[i + 3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c)
        out[i + c] = static_cast<std::uint8_t>(std::min(255u, (out[i + c] * 255u + a / 2) / a));
    }
  }
  return out;
}

std::vector<float> OffscreenTarget::readDepth() {
  if (samples_ > 1) return {};
  const size_t w = static_cast<size_t>(width_), h = static_cast<size_t>(height_);
  std::vector<float> rows(w * h), out(w * h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, rows.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (size_t y = 0; y < h; ++y) std::memcpy(&out[y * w], &rows[(h - 1 - y) * w], w * sizeof(float));
  return out;
}

}  // namespace bm::render
