#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace bm::render {

namespace {
struct ViewName {
  NamedView view;
  std::string_view name;
};
constexpr std::array<ViewName, 5> kViewNames = {{
    {NamedView::Side, "side"},
    {NamedView::Front, "front"},
    {NamedView::Back, "back"},
    {NamedView::Top, "top"},
    {NamedView::ThreeQuarter, "three-quarter"},
}};
}  // namespace

std::optional<NamedView> namedViewFromName(std::string_view name) {
  for (const ViewName& v : kViewNames)
    if (v.name == name) return v.view;
  return std::nullopt;
}

const char* namedViewList() { return "side, front, back, top or three-quarter"; }

std::string_view namedViewName(NamedView view) {
  for (const ViewName& v : kViewNames)
    if (v.view == view) return v.name;
  return "?";
}

glm::vec3 OrbitCamera::forward() const {
  float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  return -glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

glm::vec3 OrbitCamera::right() const {
  float yaw = glm::radians(yawDegrees);
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

glm::vec3 OrbitCamera::up() const { return glm::cross(right(), forward()); }

glm::vec3 OrbitCamera::eye() const { return target - forward() * distance; }

glm::mat4 OrbitCamera::viewMatrix() const { return glm::lookAt(eye(), target, up()); }

glm::mat4 OrbitCamera::projectionMatrix(float aspect) const {
  if (projection == Projection::Orthographic) {
    float h = orthoHeight * 0.5f, w = h * aspect;
    return glm::ortho(-w, w, -h, h, nearClip, farClip);
  }
  return glm::perspective(glm::radians(fovYDegrees), aspect, nearClip, farClip);
}

OrbitCamera namedViewCamera(NamedView v) {
  OrbitCamera c;
  c.projection = Projection::Orthographic;
  switch (v) {
    case NamedView::Side: c.yawDegrees = -90; c.pitchDegrees = 0; break;
    case NamedView::Front: c.yawDegrees = 0; c.pitchDegrees = 0; break;
    case NamedView::Back: c.yawDegrees = 180; c.pitchDegrees = 0; break;
    case NamedView::Top: c.yawDegrees = -90; c.pitchDegrees = 90; break;
    case NamedView::ThreeQuarter:
      c.yawDegrees = -40;
      c.pitchDegrees = 15;
      c.projection = Projection::Perspective;
      break;
  }
  return c;
}

void framePoints(OrbitCamera& cam, const std::vector<glm::vec3>& points, float aspect, float fill) {
  if (points.empty()) return;
  const glm::vec3 c = bounds(points).centre();
  const glm::vec3 r = cam.right(), u = cam.up(), f = cam.forward();
  glm::vec3 target = c;
  if (cam.projection == Projection::Orthographic) {
    // The points' extent across the view, centred.
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (const glm::vec3& p : points) {
      glm::vec3 d = p - c;
      x0 = std::min(x0, glm::dot(d, r));
      x1 = std::max(x1, glm::dot(d, r));
      y0 = std::min(y0, glm::dot(d, u));
      y1 = std::max(y1, glm::dot(d, u));
    }
    target = c + r * ((x0 + x1) * 0.5f) + u * ((y0 + y1) * 0.5f);
    cam.orthoHeight = std::max(std::max(y1 - y0, (x1 - x0) / aspect) / fill, 1e-4f);
    cam.target = target;
  } else {
    // Each frustum side plane constrains the eye linearly: a point at view offset (x, y) and
    // depth z beyond the target fits inside the right side when x - a <= t (z + D), where a
    // shifts the eye sideways and D is its distance. The tightest left/right pair gives
    // a = (R - L) / 2 and D = (R + L) / (2 t) with R = max(x - t z), L = max(-x - t z);
    // likewise up/down: an exact fit in O(points), not a bounding sphere.
    const float tanY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f) * fill;
    const float tanX = tanY * aspect;
    float R = -1e30f, L = -1e30f, U = -1e30f, B = -1e30f;
    for (const glm::vec3& p : points) {
      glm::vec3 d = p - c;
      float x = glm::dot(d, r), y = glm::dot(d, u), z = glm::dot(d, f);
      R = std::max(R, x - tanX * z);
      L = std::max(L, -x - tanX * z);
      U = std::max(U, y - tanY * z);
      B = std::max(B, -y - tanY * z);
    }
    const float dx = (R + L) / (2.0f * tanX), dy = (U + B) / (2.0f * tanY);
    float reach = 1e-4f;
    for (const glm::vec3& p : points) reach = std::max(reach, glm::length(p - c));
    const float D = std::max({dx, dy, reach * 1.01f});  // never inside the subject
    // In the dimension that is not tight, perspective makes the near side look bigger: slide the
    // eye sideways (at this distance) until the image extents are even. Each point's image
    // coordinate falls as the eye slides towards it, so bisection finds the balance.
    auto centreShift = [&](const glm::vec3& axis) {
      float lo = -reach, hi = reach;
      for (int it = 0; it < 40; ++it) {
        float a = (lo + hi) * 0.5f, mn = 1e30f, mx = -1e30f;
        for (const glm::vec3& p : points) {
          glm::vec3 d = p - c;
          float v = (glm::dot(d, axis) - a) / (glm::dot(d, f) + D);
          mn = std::min(mn, v);
          mx = std::max(mx, v);
        }
        (mn + mx > 0 ? lo : hi) = a;
      }
      return (lo + hi) * 0.5f;
    };
    target = c + r * centreShift(r) + u * centreShift(u);
    cam.target = target;
    cam.distance = D;
  }
  float radius = 1e-4f;
  for (const glm::vec3& p : points) radius = std::max(radius, glm::length(p - target));
  if (cam.projection == Projection::Orthographic) cam.distance = radius * 3.0f;
  cam.nearClip = std::max(cam.distance - radius * 1.5f, cam.distance * 1e-3f);
  cam.farClip = cam.distance + radius * 1.5f;
}

void frameBounds(OrbitCamera& cam, const Aabb& box, float aspect, float fill) {
  if (box.empty()) return;
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                         (i & 4) ? box.max.z : box.min.z);
  framePoints(cam, corners, aspect, fill);
}

Ray rayFromPixel(const OrbitCamera& cam, glm::vec2 pixel, int width, int height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  // Normalised device coordinates, y up.
  const float nx = pixel.x / static_cast<float>(width) * 2.0f - 1.0f;
  const float ny = 1.0f - pixel.y / static_cast<float>(std::max(height, 1)) * 2.0f;
  const glm::vec3 f = cam.forward(), r = cam.right(), u = cam.up();
  if (cam.projection == Projection::Orthographic) {
    const float h = cam.orthoHeight * 0.5f;
    glm::vec3 origin = cam.eye() + f * cam.nearClip + r * (nx * h * aspect) + u * (ny * h);
    return {origin, f};
  }
  const float t = std::tan(glm::radians(cam.fovYDegrees) * 0.5f);
  glm::vec3 dir = glm::normalize(f + r * (nx * t * aspect) + u * (ny * t));
  return {cam.eye(), dir};
}

}  // namespace bm::render
