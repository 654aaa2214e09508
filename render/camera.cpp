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
constexpr std::array<ViewName, 4> kViewNames = {{
    {NamedView::Side, "side"},
    {NamedView::Front, "front"},
    {NamedView::Top, "top"},
    {NamedView::ThreeQuarter, "three-quarter"},
}};
}  // namespace

std::optional<NamedView> namedViewFromName(std::string_view name) {
  for (const ViewName& v : kViewNames)
    if (v.name == name) return v.view;
  return std::nullopt;
}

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
    case NamedView::Top: c.yawDegrees = -90; c.pitchDegrees = 90; break;
    case NamedView::ThreeQuarter:
      c.yawDegrees = -40;
      c.pitchDegrees = 20;
      c.projection = Projection::Perspective;
      break;
  }
  return c;
}

void framePoints(OrbitCamera& cam, const std::vector<glm::vec3>& points, float aspect, float fill) {
  if (points.empty()) return;
  const Aabb box = bounds(points);
  const glm::vec3 c = box.centre();
  const glm::vec3 r = cam.right(), u = cam.up(), back = -cam.forward();
  float radius = 1e-4f;
  for (const glm::vec3& p : points) radius = std::max(radius, glm::length(p - c));
  cam.target = c;
  float needed = 0;  // perspective: eye distance; orthographic: half height
  const float tanY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f) * fill;
  const float tanX = tanY * aspect;
  for (const glm::vec3& p : points) {
    glm::vec3 d = p - c;
    float x = std::abs(glm::dot(d, r)), y = std::abs(glm::dot(d, u)), z = glm::dot(d, back);
    if (cam.projection == Projection::Orthographic)
      needed = std::max({needed, y / fill, x / (fill * aspect)});
    else  // the point at depth z towards the eye must project inside the filled frustum
      needed = std::max({needed, z + x / tanX, z + y / tanY});
  }
  if (cam.projection == Projection::Orthographic) {
    cam.orthoHeight = std::max(needed * 2.0f, 1e-4f);
    cam.distance = radius * 3.0f;
  } else {
    cam.distance = std::max(needed, radius * 1.01f);
  }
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
