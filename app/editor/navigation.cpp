#include "app/editor/navigation.h"

#include <algorithm>
#include <cmath>

namespace bm::app {

DragKind dragKindFor(NavigationStyle style, const MouseButtons& b, const Modifiers& m) {
  if (style == NavigationStyle::Maya) {
    if (!m.alt) return DragKind::None;
    if (b.left) return DragKind::Orbit;
    if (b.middle) return DragKind::Pan;
    if (b.right) return DragKind::Dolly;
    return DragKind::None;
  }
  if (!b.middle) return DragKind::None;
  if (m.shift) return DragKind::Pan;
  if (m.ctrl) return DragKind::Dolly;
  return DragKind::Orbit;
}

void applyDrag(render::OrbitCamera& cam, DragKind kind, glm::vec2 d, int viewportHeight) {
  switch (kind) {
    case DragKind::None: return;
    case DragKind::Orbit:
      cam.yawDegrees -= d.x * 0.3f;
      cam.pitchDegrees = std::clamp(cam.pitchDegrees + d.y * 0.3f, -89.5f, 89.5f);
      cam.yawDegrees = std::fmod(cam.yawDegrees, 360.0f);
      return;
    case DragKind::Pan: {
      // World size of one pixel at the target's depth.
      float h = std::max(1, viewportHeight);
      float worldPerPixel =
          cam.projection == render::Projection::Orthographic
              ? cam.orthoHeight / h
              : 2.0f * cam.distance * std::tan(0.5f * cam.fovYDegrees * 3.14159265f / 180.0f) / h;
      cam.target += (-d.x * cam.right() + d.y * cam.up()) * worldPerPixel;
      return;
    }
    case DragKind::Dolly: {
      float f = std::exp((d.y - d.x) * 0.005f);
      cam.distance = std::max(0.001f, cam.distance * f);
      cam.orthoHeight = std::max(0.001f, cam.orthoHeight * f);
      return;
    }
  }
}

void applyWheel(render::OrbitCamera& cam, float steps) {
  float f = std::pow(0.9f, steps);
  cam.distance = std::max(0.001f, cam.distance * f);
  cam.orthoHeight = std::max(0.001f, cam.orthoHeight * f);
  cam.farClip = std::max(cam.farClip, cam.distance * 4.0f);
}

}  // namespace bm::app
