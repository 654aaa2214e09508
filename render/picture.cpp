#include "render/picture.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "render/ground.h"
#include "render/line_art.h"
#include "render/offscreen.h"

namespace bm::render {

namespace {

// Each picture pixel is drawn as ss x ss pixels and averaged: with the target's 4x multisampling
// a clay or silhouette edge gets 16 samples, and the line art (drawn without multisampling, its
// normals must not blend) 9. Past kMaxDrawnPixels drawn pixels the factor drops (a 4096 x 4096
// multisampled target is half a gigabyte).
constexpr int kClaySupersample = 2;
constexpr int kLineArtSupersample = 3;
constexpr long kMaxDrawnPixels = 4096L * 4096L;

constexpr float kShadowOpacity = 0.55f;  // the ground under a paw: half way to the shade
constexpr float kGroundLinePixels = 1.5f;   // a fine pencil line in the picture's pixels
constexpr float kGroundLineTone = 0.55f;    // of the paper's colour: clearly there, not a border
constexpr float kGroundLineMarker = 0.5f;   // alpha that marks ground-line pixels in the normals render
const glm::vec3 kShadowShade{0.22f, 0.21f, 0.20f};

int supersampleFor(const PictureSpec& s) {
  int ss = s.look == PictureLook::LineArt ? kLineArtSupersample : kClaySupersample;
  while (ss > 1 && long(s.width) * s.height * ss * ss > kMaxDrawnPixels) --ss;
  return ss;
}

// GL state renderPicture changes outside SceneRenderer::render (which restores its own).
struct StateGuard {
  GLboolean blend = glIsEnabled(GL_BLEND), depth = glIsEnabled(GL_DEPTH_TEST), ms = glIsEnabled(GL_MULTISAMPLE);
  GLint viewport[4] = {};
  StateGuard() { glGetIntegerv(GL_VIEWPORT, viewport); }
  ~StateGuard() {
    blend ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
    depth ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    ms ? glEnable(GL_MULTISAMPLE) : glDisable(GL_MULTISAMPLE);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
};

// The mean of each ss x ss block of premultiplied RGBA, then straight alpha.
std::vector<std::uint8_t> downsample(const std::vector<std::uint8_t>& big, int w, int h, int ss) {
  std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * 4);
  const std::size_t bigW = std::size_t(w) * std::size_t(ss);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < ss; ++dy)
        for (int dx = 0; dx < ss; ++dx) {
          const std::uint8_t* p = &big[((std::size_t(y) * ss + dy) * bigW + std::size_t(x) * ss + dx) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      const unsigned n = unsigned(ss * ss);
      std::uint8_t* o = &out[(std::size_t(y) * w + x) * 4];
      const unsigned a = (sum[3] + n / 2) / n;
      o[3] = std::uint8_t(a);
      for (int c = 0; c < 3; ++c) {
        const unsigned premul = (sum[c] + n / 2) / n;
        o[c] = a == 0 ? 0 : std::uint8_t(std::min(255u, (premul * 255u + a / 2) / a));
      }
    }
  return out;
}

glm::vec3 footprintCentre(const Aabb& b) { return {0.5f * (b.min.x + b.max.x), b.min.y, 0.5f * (b.min.z + b.max.z)}; }

std::string drawClay(SceneRenderer& renderer, GroundPass* ground, const DrawList& list, const PictureSpec& s,
                     int ss, std::vector<std::uint8_t>& rgba) {
  ContactShadow shadow;
  const bool clay = s.look == PictureLook::Clay;
  // The shadow lies on the ground: seen from above it, not from level or below.
  const bool shadowed = ground && clay && s.camera.eye().y > list.worldBounds().min.y + 1e-4f;
  if (shadowed)
    if (std::string e = makeContactShadow(renderer, list, shadow); !e.empty()) return e;
  const int W = s.width * ss, H = s.height * ss;
  OffscreenResult target = createOffscreen({W, H, 4});
  if (!target.target) return target.error;
  target.target->bind();
  const float alpha = s.transparent ? 0.0f : 1.0f;
  glClearColor(s.paper.r * alpha, s.paper.g * alpha, s.paper.b * alpha, alpha);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Viewport vp{0, 0, W, H};
  if (shadowed) ground->drawShadow(shadow, s.camera, vp, kShadowShade, kShadowOpacity);
  RenderOptions o;
  o.clear = false;
  o.xray = clay && s.xray;
  o.wireframe = clay && s.wireframe;
  o.silhouette = !clay;
  o.clayColour = s.clay;
  o.tone = s.clayTone;
  o.toneContrast = s.clayToneContrast;
  o.silhouetteColour = s.ink;
  o.background = glm::vec4(s.paper, alpha);
  RenderStats st = renderer.render(list, s.camera, vp, o);
  if (!st.glError.empty()) return "OpenGL reported " + st.glError + " while drawing";
  if (ground && clay) {
    const Aabb b = list.worldBounds();
    ground->drawLine(b.min.y, footprintCentre(b), s.camera, vp, kGroundLinePixels * float(ss),
                     glm::vec4(s.paper * kGroundLineTone, 1.0f));
  }
  rgba = downsample(target.target->readRgba(false), s.width, s.height, ss);
  return {};
}

// The normals render and depth buffer of `list` as a SurfaceBuffer of W x H pixels.
std::string drawSurfaces(SceneRenderer& renderer, GroundPass* ground, const DrawList& list, const OrbitCamera& cam,
                         int W, int H, float groundLinePixels, SurfaceBuffer& b) {
  OffscreenResult target = createOffscreen({W, H, 1});
  if (!target.target) return target.error;
  target.target->bind();
  RenderOptions o;
  o.normals = true;
  o.background = glm::vec4(0.0f);
  const Viewport vp{0, 0, W, H};
  RenderStats st = renderer.render(list, cam, vp, o);
  if (!st.glError.empty()) return "OpenGL reported " + st.glError + " while drawing";
  if (ground) {
    const Aabb box = list.worldBounds();
    ground->drawLine(box.min.y, footprintCentre(box), cam, vp, groundLinePixels, glm::vec4(0, 0, 0, kGroundLineMarker));
  }
  const std::vector<std::uint8_t> px = target.target->readRgba(false);
  const std::vector<float> depth = target.target->readDepth();
  b.width = W;
  b.height = H;
  const std::size_t n = std::size_t(W) * std::size_t(H);
  b.kind.assign(n, 0);
  b.normal.assign(n, glm::vec3(0));
  b.depth.assign(n, 0.0f);
  const float near = cam.nearClip, far = cam.farClip;
  const bool ortho = cam.projection == Projection::Orthographic;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t a = px[i * 4 + 3];
    if (a < 64) continue;
    if (a < 200) {
      b.kind[i] = 2;
      continue;
    }
    b.kind[i] = 1;
    glm::vec3 nrm(px[i * 4], px[i * 4 + 1], px[i * 4 + 2]);
    b.normal[i] = glm::normalize(nrm / 255.0f * 2.0f - 1.0f);
    const float d = depth[i];
    b.depth[i] = ortho ? near + d * (far - near) : near * far / (far - d * (far - near));
  }
  if (ortho) b.orthoPixel = cam.orthoHeight / float(H);
  else b.pixelAtOneMetre = 2.0f * std::tan(glm::radians(cam.fovYDegrees) * 0.5f) / float(H);
  return {};
}

std::string drawLineArt(SceneRenderer& renderer, GroundPass* ground, const DrawList& list, const PictureSpec& s,
                        int ss, std::vector<std::uint8_t>& rgba) {
  SurfaceBuffer b;
  const int W = s.width * ss, H = s.height * ss;
  if (std::string e = drawSurfaces(renderer, ground, list, s.camera, W, H, kGroundLinePixels * float(ss), b);
      !e.empty())
    return e;
  LineArtStyle style;
  style.outline *= float(ss);
  style.contour *= float(ss);
  style.crease *= float(ss);
  const std::vector<float> ink = lineArtInk(b, style);
  // Black on white as premultiplied RGBA at the drawn size, then filtered down like the clay.
  std::vector<std::uint8_t> big(ink.size() * 4);
  const glm::vec3 paper = s.transparent ? glm::vec3(0) : pictureBackground(s);
  const float paperAlpha = s.transparent ? 0.0f : 1.0f;
  for (std::size_t i = 0; i < ink.size(); ++i) {
    const float k = ink[i];
    const glm::vec3 c = paper * (1.0f - k) + s.ink * k;
    const float a = paperAlpha * (1.0f - k) + k;
    for (int ch = 0; ch < 3; ++ch) big[i * 4 + std::size_t(ch)] = std::uint8_t(std::lround(255.0f * c[ch]));
    big[i * 4 + 3] = std::uint8_t(std::lround(255.0f * a));
  }
  rgba = downsample(big, s.width, s.height, ss);
  return {};
}

}  // namespace

glm::vec3 pictureBackground(const PictureSpec& s) { return s.look == PictureLook::LineArt ? glm::vec3(1.0f) : s.paper; }

std::vector<glm::vec3> pictureFramePoints(std::vector<glm::vec3> points, bool shadow) {
  if (!shadow || points.empty()) return points;
  const Aabb f = visibleShadowPatch(points);
  for (int i = 0; i < 4; ++i) points.emplace_back((i & 1) ? f.max.x : f.min.x, f.min.y, (i & 2) ? f.max.z : f.min.z);
  return points;
}

void framePicture(OrbitCamera& cam, const std::vector<glm::vec3>& points, int width, int height, float margin) {
  framePoints(cam, points, float(width) / float(std::max(height, 1)), 1.0f - 2.0f * margin);
}

std::pair<int, int> fittedPictureSize(const OrbitCamera& given, const std::vector<glm::vec3>& points, int longSide,
                                      float margin) {
  // Frame at an aspect, see how wide and tall the points come out in the image, take that
  // aspect; orthographic views settle at once, perspective ones in a few rounds.
  float aspect = 1.0f;
  for (int round = 0; round < 4 && !points.empty(); ++round) {
    OrbitCamera cam = given;
    framePoints(cam, points, aspect, 1.0f - 2.0f * margin);
    const glm::mat4 m = cam.projectionMatrix(aspect) * cam.viewMatrix();
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (const glm::vec3& p : points) {
      glm::vec4 c = m * glm::vec4(p, 1.0f);
      if (c.w <= 1e-6f) continue;
      x0 = std::min(x0, c.x / c.w);
      x1 = std::max(x1, c.x / c.w);
      y0 = std::min(y0, c.y / c.w);
      y1 = std::max(y1, c.y / c.w);
    }
    if (x1 <= x0 || y1 <= y0) break;
    aspect = std::clamp(aspect * (x1 - x0) / (y1 - y0), 0.25f, 4.0f);
  }
  if (aspect >= 1.0f) return {longSide, std::max(1, int(std::lround(float(longSide) / aspect)))};
  return {std::max(1, int(std::lround(float(longSide) * aspect))), longSide};
}

std::string renderPicture(SceneRenderer& renderer, const DrawList& list, const PictureSpec& spec,
                          std::vector<std::uint8_t>& rgba) {
  if (spec.width < 1 || spec.height < 1) return "picture size " + std::to_string(spec.width) + "x" +
                                                 std::to_string(spec.height) + " is empty";
  StateGuard guard;
  std::unique_ptr<GroundPass> ground;
  if (spec.ground && spec.look != PictureLook::Silhouette && !list.worldBounds().empty()) {
    GroundPassResult g = GroundPass::create();
    if (!g.pass) return g.error;
    ground = std::move(g.pass);
  }
  const int ss = supersampleFor(spec);
  std::string error = spec.look == PictureLook::LineArt ? drawLineArt(renderer, ground.get(), list, spec, ss, rgba)
                                                         : drawClay(renderer, ground.get(), list, spec, ss, rgba);
  if (GLenum e = glGetError(); error.empty() && e != GL_NO_ERROR) error = "OpenGL error " + std::to_string(e);
  return error;
}

}  // namespace bm::render
