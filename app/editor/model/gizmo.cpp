#include "app/editor/model/gizmo.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace bm::app {
namespace {

constexpr float kHitPixels = 7;
constexpr float kSnapMetres = 0.05f, kSnapDegrees = 15, kSnapScale = 0.1f;

float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  glm::vec2 ab = b - a;
  float len2 = glm::dot(ab, ab);
  float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

float polylineDistance(glm::vec2 p, const std::vector<glm::vec2>& line) {
  if (line.size() == 1) return glm::length(p - line[0]);
  float best = 1e30f;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segmentDistance(p, line[i], line[i + 1]));
  return best;
}

render::Ray rayAt(const GizmoView& v, glm::vec2 mouse) {
  return render::rayFromPixel(v.camera, mouse, v.width, v.height);
}

// Parameter along the axis line (c + t a) closest to the ray; nullopt when nearly parallel.
std::optional<float> axisParameter(const render::Ray& r, glm::vec3 c, glm::vec3 a) {
  glm::vec3 w = c - r.origin;
  float b = glm::dot(a, r.direction);
  float denom = 1 - b * b;
  if (denom < 1e-4f) return std::nullopt;
  return (b * glm::dot(w, r.direction) - glm::dot(w, a)) / denom;
}

std::optional<glm::vec3> planeHit(const render::Ray& r, glm::vec3 c, glm::vec3 n) {
  float d = glm::dot(n, r.direction);
  if (std::abs(d) < 1e-5f) return std::nullopt;
  float t = glm::dot(c - r.origin, n) / d;
  return r.origin + t * r.direction;
}

float snapTo(float x, float step) { return std::round(x / step) * step; }

glm::mat4 about(const glm::vec3& c, const glm::mat4& m) {
  return glm::translate(glm::mat4(1.0f), c) * m * glm::translate(glm::mat4(1.0f), -c);
}

}  // namespace

std::optional<glm::vec2> projectToPixel(const GizmoView& v, const glm::vec3& p) {
  glm::vec4 clip = v.camera.projectionMatrix(float(v.width) / float(v.height)) * v.camera.viewMatrix() *
                   glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f) return std::nullopt;
  glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
  return glm::vec2((ndc.x * 0.5f + 0.5f) * v.width, (0.5f - ndc.y * 0.5f) * v.height);
}

float worldPerPixel(const GizmoView& v, const glm::vec3& p) {
  if (v.camera.projection == render::Projection::Orthographic) return v.camera.orthoHeight / float(v.height);
  float depth = std::max(glm::dot(p - v.camera.eye(), v.camera.forward()), v.camera.nearClip);
  return 2 * depth * std::tan(glm::radians(v.camera.fovYDegrees) * 0.5f) / float(v.height);
}

GizmoShape gizmoShape(const Gizmo& g, const GizmoView& v) {
  GizmoShape s;
  float len = g.sizePixels * worldPerPixel(v, g.centre);
  auto proj = [&](const glm::vec3& p, std::vector<glm::vec2>& out) {
    if (auto q = projectToPixel(v, p)) out.push_back(*q);
  };
  for (int i = 0; i < 3; ++i) {
    glm::vec3 a = g.axes[i];
    auto& h = s.handles[i];
    if (g.mode == GizmoMode::Rotate) {
      glm::vec3 u = g.axes[(i + 1) % 3], w = g.axes[(i + 2) % 3];
      for (int k = 0; k <= 48; ++k) {
        float t = float(k) / 48 * 6.2831853f;
        proj(g.centre + len * (std::cos(t) * u + std::sin(t) * w), h);
      }
    } else {
      proj(g.centre + a * (0.18f * len), h);
      proj(g.centre + a * len, h);
    }
  }
  proj(g.centre, s.handles[3]);
  return s;
}

std::optional<GizmoHandle> hitGizmo(const Gizmo& g, const GizmoView& v, glm::vec2 mouse) {
  GizmoShape s = gizmoShape(g, v);
  if (g.mode != GizmoMode::Rotate && !s.handles[3].empty() && glm::length(mouse - s.handles[3][0]) <= 2 * kHitPixels)
    return GizmoHandle::Centre;
  std::optional<GizmoHandle> best;
  float bestD = kHitPixels;
  for (int i = 0; i < 3; ++i) {
    if (s.handles[i].empty()) continue;
    float d = polylineDistance(mouse, s.handles[i]);
    if (d <= bestD) {
      bestD = d;
      best = static_cast<GizmoHandle>(i);
    }
  }
  return best;
}

float gizmoAmount(const GizmoDrag& d, const GizmoView& v, glm::vec2 mouse, bool snap) {
  const Gizmo& g = d.gizmo;
  render::Ray r0 = rayAt(v, d.startMouse), r1 = rayAt(v, mouse);
  if (g.mode == GizmoMode::Scale) {
    auto c = projectToPixel(v, g.centre);
    if (!c) return 1;
    float d0 = std::max(glm::length(d.startMouse - *c), 4.0f);
    float f = std::max(glm::length(mouse - *c), 1.0f) / d0;
    return snap ? std::max(kSnapScale, snapTo(f, kSnapScale)) : f;
  }
  if (d.handle == GizmoHandle::Centre) return 0;
  glm::vec3 a = g.axes[static_cast<int>(d.handle)];
  if (g.mode == GizmoMode::Translate) {
    auto t0 = axisParameter(r0, g.centre, a), t1 = axisParameter(r1, g.centre, a);
    if (!t0 || !t1) return 0;
    float t = *t1 - *t0;
    return snap ? snapTo(t, kSnapMetres) : t;
  }
  auto p0 = planeHit(r0, g.centre, a), p1 = planeHit(r1, g.centre, a);
  if (!p0 || !p1) return 0;
  glm::vec3 u = *p0 - g.centre, w = *p1 - g.centre;
  float ang = glm::degrees(std::atan2(glm::dot(glm::cross(u, w), a), glm::dot(u, w)));
  return snap ? snapTo(ang, kSnapDegrees) : ang;
}

glm::mat4 gizmoDelta(const GizmoDrag& d, const GizmoView& v, glm::vec2 mouse, bool snap) {
  const Gizmo& g = d.gizmo;
  if (g.mode == GizmoMode::Scale)
    return about(g.centre, glm::scale(glm::mat4(1.0f), glm::vec3(gizmoAmount(d, v, mouse, snap))));
  if (g.mode == GizmoMode::Translate && d.handle == GizmoHandle::Centre) {
    glm::vec3 n = -v.camera.forward();
    auto p0 = planeHit(rayAt(v, d.startMouse), g.centre, n), p1 = planeHit(rayAt(v, mouse), g.centre, n);
    if (!p0 || !p1) return glm::mat4(1.0f);
    glm::vec3 t = *p1 - *p0;
    if (snap) t = glm::vec3(snapTo(t.x, kSnapMetres), snapTo(t.y, kSnapMetres), snapTo(t.z, kSnapMetres));
    return glm::translate(glm::mat4(1.0f), t);
  }
  if (d.handle == GizmoHandle::Centre) return glm::mat4(1.0f);
  glm::vec3 a = g.axes[static_cast<int>(d.handle)];
  float amount = gizmoAmount(d, v, mouse, snap);
  if (g.mode == GizmoMode::Translate) return glm::translate(glm::mat4(1.0f), a * amount);
  return about(g.centre, glm::rotate(glm::mat4(1.0f), glm::radians(amount), a));
}

float lengthDragFactor(float from, glm::vec2 axisStart, glm::vec2 axisEnd, glm::vec2 startMouse, glm::vec2 mouse,
                       bool snap) {
  const glm::vec2 axis = axisEnd - axisStart;
  const float pixels = glm::length(axis);
  // An axis seen end on (under a few pixels) has no direction to drag along: nothing changes.
  constexpr float kMinAxisPixels = 4.0f;
  if (!(pixels > kMinAxisPixels)) return from;
  const float along = glm::dot(mouse - startMouse, axis / pixels);
  float f = from * (pixels + along) / pixels;
  // Hundredths without Ctrl, as the slider shows them: a document keeps a value the artist read.
  const float step = snap ? kSnapLength : 0.01f;
  f = std::round(f / step) * step;
  return std::clamp(f, kMinProportion, kMaxProportion);
}

}  // namespace bm::app
