#include "render/ground.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "render/offscreen.h"

namespace bm::render {

namespace {

// How dark the contact and body terms make the ground where they are whole (they add, capped
// at 1): contact darkest, the body's a faint pool around it.
constexpr float kContactWeight = 0.9f;
constexpr float kBodyWeight = 0.5f;

float creatureSize(const Aabb& b) {
  const glm::vec3 e = b.max - b.min;
  return std::max(0.5f * (e.y + std::max(e.x, e.z)), 1e-4f);
}

// Separable Gaussian blur of a w x h field, sigma in texels; outside the field counts as 0.
std::vector<float> blurred(const std::vector<float>& in, int w, int h, float sigma) {
  if (sigma < 0.3f) return in;
  const int r = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> k(std::size_t(2 * r + 1));
  float sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[std::size_t(i + r)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
  for (float& v : k) v /= sum;
  std::vector<float> tmp(in.size(), 0.0f), out(in.size(), 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0;
      for (int i = std::max(-r, -x); i <= std::min(r, w - 1 - x); ++i) s += k[std::size_t(i + r)] * in[std::size_t(y * w + x + i)];
      tmp[std::size_t(y * w + x)] = s;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0;
      for (int i = std::max(-r, -y); i <= std::min(r, h - 1 - y); ++i) s += k[std::size_t(i + r)] * tmp[std::size_t((y + i) * w + x)];
      out[std::size_t(y * w + x)] = s;
    }
  return out;
}

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUv;
uniform mat4 uViewProjection;
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

// uMode 0: the shadow, uColour.rgb the shade and uColour.a the opacity where the map is 1;
// 1: uColour as it is (premultiplied).
const char* kFragmentShader = R"(#version 330 core
in vec2 vUv;
uniform int uMode;
uniform vec4 uColour;
uniform sampler2D uShadow;
out vec4 fragColour;
void main() {
  if (uMode == 1) {
    fragColour = uColour;
    return;
  }
  float a = texture(uShadow, vUv).r * uColour.a;
  fragColour = vec4(uColour.rgb * a, a);
}
)";

GLuint compileShader(GLenum kind, const char* source, std::string& error) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("ground shader does not compile: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

Aabb shadowFootprint(const Aabb& creature) {
  if (creature.empty()) return creature;
  const float grow = 3.0f * kBodyBlur * creatureSize(creature);
  Aabb f;
  f.extend({creature.min.x - grow, creature.min.y, creature.min.z - grow});
  f.extend({creature.max.x + grow, creature.min.y, creature.max.z + grow});
  return f;
}

Aabb visibleShadowPatch(const std::vector<glm::vec3>& points) {
  const Aabb all = bounds(points);
  if (all.empty()) return all;
  const float size = creatureSize(all), half = all.min.y + 0.5f * (all.max.y - all.min.y);
  Aabb low;
  for (const glm::vec3& p : points)
    if (p.y <= half) low.extend(p);
  // Two contact blurs and one body blur: past them the shadow is under a tenth of its darkness.
  const float grow = std::max(2.0f * kContactBlur, kBodyBlur) * size;
  Aabb f;
  f.extend({low.min.x - grow, all.min.y, low.min.z - grow});
  f.extend({low.max.x + grow, all.min.y, low.max.z + grow});
  return f;
}

std::vector<float> shadowFromHeights(const std::vector<float>& heights, int width, int height, float texel,
                                     float size) {
  std::vector<float> contact(heights.size(), 0.0f), body(heights.size(), 0.0f);
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const float h = heights[i];
    if (!std::isfinite(h)) continue;
    const float c = std::clamp(1.0f - h / (kContactReach * size), 0.0f, 1.0f);
    contact[i] = c * c;
    body[i] = std::clamp(1.0f - h / size, 0.0f, 1.0f);
  }
  contact = blurred(contact, width, height, kContactBlur * size / texel);
  body = blurred(body, width, height, kBodyBlur * size / texel);
  std::vector<float> out(heights.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::min(1.0f, kContactWeight * contact[i] + kBodyWeight * body[i]);
  return out;
}

std::string makeContactShadow(SceneRenderer& renderer, const DrawList& list, ContactShadow& out) {
  const Aabb creature = list.worldBounds();
  if (creature.empty()) return "nothing to shadow";
  const Aabb f = shadowFootprint(creature);
  const float size = creatureSize(creature), tall = creature.max.y - creature.min.y;
  const float texel = std::max(f.max.x - f.min.x, f.max.z - f.min.z) / float(kShadowTexels);
  out.width = std::max(1, int(std::ceil((f.max.x - f.min.x) / texel)));
  out.height = std::max(1, int(std::ceil((f.max.z - f.min.z) / texel)));
  out.minX = f.min.x;
  out.minZ = f.min.z;
  out.maxX = f.min.x + texel * float(out.width);
  out.maxZ = f.min.z + texel * float(out.height);
  out.groundY = creature.min.y;

  // From straight below (pitch -90): the image's x is world x, its up world z.
  OrbitCamera below;
  below.projection = Projection::Orthographic;
  below.yawDegrees = 0;
  below.pitchDegrees = -90;
  below.target = {0.5f * (out.minX + out.maxX), out.groundY, 0.5f * (out.minZ + out.maxZ)};
  below.orthoHeight = out.maxZ - out.minZ;
  below.distance = tall + 1.0f;
  below.nearClip = below.distance - 1e-3f;
  below.farClip = below.distance + tall + 1e-3f;
  OffscreenResult target = createOffscreen({out.width, out.height, 1});
  if (!target.target) return "shadow map: " + target.error;
  target.target->bind();
  RenderOptions o;
  o.silhouette = true;
  o.depthCue = false;
  RenderStats s = renderer.render(list, below, {0, 0, out.width, out.height}, o);
  if (!s.glError.empty()) return "shadow map: OpenGL reported " + s.glError;
  const std::vector<float> depth = target.target->readDepth();
  target.target.reset();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  // readDepth's first row is the image's top, the largest z: turn it so row 0 is minZ.
  std::vector<float> heights(depth.size(), std::numeric_limits<float>::infinity());
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const float d = depth[std::size_t((out.height - 1 - y) * out.width + x)];
      if (d >= 1.0f) continue;
      const float along = below.nearClip + d * (below.farClip - below.nearClip);
      heights[std::size_t(y * out.width + x)] = std::max(0.0f, along - below.distance);
    }
  out.darkness = shadowFromHeights(heights, out.width, out.height, texel, size);
  return {};
}

GroundPassResult GroundPass::create() {
  GroundPassResult r;
  GLuint vs = compileShader(GL_VERTEX_SHADER, kVertexShader, r.error);
  if (!vs) return r;
  GLuint fs = compileShader(GL_FRAGMENT_SHADER, kFragmentShader, r.error);
  if (!fs) {
    glDeleteShader(vs);
    return r;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    glDeleteProgram(prog);
    r.error = "ground shader program does not link";
    return r;
  }
  std::unique_ptr<GroundPass> p(new GroundPass());
  p->program_ = prog;
  p->uViewProjection_ = glGetUniformLocation(prog, "uViewProjection");
  p->uMode_ = glGetUniformLocation(prog, "uMode");
  p->uColour_ = glGetUniformLocation(prog, "uColour");
  p->uShadow_ = glGetUniformLocation(prog, "uShadow");
  glGenVertexArrays(1, &p->vao_);
  glGenBuffers(1, &p->buffer_);
  glGenTextures(1, &p->texture_);
  r.pass = std::move(p);
  return r;
}

GroundPass::~GroundPass() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (buffer_) glDeleteBuffers(1, &buffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (program_) glDeleteProgram(program_);
}

void GroundPass::draw(const std::vector<float>& vertices, const OrbitCamera& camera, const Viewport& vp, int mode,
                      const glm::vec4& colour) {
  const float aspect = float(vp.width) / float(std::max(vp.height, 1));
  const glm::mat4 vpm = camera.projectionMatrix(aspect) * camera.viewMatrix();
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glUseProgram(program_);
  glUniformMatrix4fv(uViewProjection_, 1, GL_FALSE, glm::value_ptr(vpm));
  glUniform1i(uMode_, mode);
  glUniform4fv(uColour_, 1, glm::value_ptr(colour));
  glUniform1i(uShadow_, 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glDrawArrays(GL_TRIANGLE_FAN, 0, GLsizei(vertices.size() / 5));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
}

void GroundPass::drawShadow(const ContactShadow& s, const OrbitCamera& camera, const Viewport& vp,
                            const glm::vec3& shade, float opacity) {
  if (s.darkness.empty()) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, s.width, s.height, 0, GL_RED, GL_FLOAT, s.darkness.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const float y = s.groundY;
  const std::vector<float> quad = {s.minX, y, s.minZ, 0, 0, s.maxX, y, s.minZ, 1, 0,
                                   s.maxX, y, s.maxZ, 1, 1, s.minX, y, s.maxZ, 0, 1};
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw(quad, camera, vp, 0, glm::vec4(shade, opacity));
  glDepthMask(GL_TRUE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GroundPass::drawLine(float groundY, const glm::vec3& centre, const OrbitCamera& camera, const Viewport& vp,
                          float pixels, const glm::vec4& colour) {
  if (std::abs(camera.pitchDegrees) > kGroundLineMaxPitch) return;
  const glm::vec3 c(centre.x, groundY, centre.z);
  // The size of a pixel where the line passes, then the band's height so that it shows `pixels`
  // high: a vertical band seen from pitch p shows cos(p) of its height.
  const float depth = std::max(glm::dot(c - camera.eye(), camera.forward()), camera.nearClip);
  const float viewHeight = camera.projection == Projection::Orthographic
                               ? camera.orthoHeight
                               : 2.0f * depth * std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  const float pixel = viewHeight / float(std::max(vp.height, 1));
  const float band = pixels * pixel / std::max(std::cos(glm::radians(camera.pitchDegrees)), 0.2f);
  // Long enough to leave any view: the view's width at this depth, many times over.
  const glm::vec3 along = camera.right() * (viewHeight * 50.0f);
  const glm::vec3 a = c - along, b = c + along, down(0, band, 0);
  const std::vector<float> quad = {a.x, a.y, a.z, 0, 0, b.x, b.y, b.z, 0, 0,
                                   b.x, b.y - down.y, b.z, 0, 0, a.x, a.y - down.y, a.z, 0, 0};
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  draw(quad, camera, vp, 1, colour);
  glDepthMask(GL_TRUE);
}

}  // namespace bm::render
