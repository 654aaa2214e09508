// Our transform gizmo (no ImGuizmo in Debian): handle layout, hit testing in screen space and
// the drag math, all pure functions of the camera, so they are tested without a window. The
// window draws the handles this returns with ImGui draw lists.
//
//   Translate (W): three axis arrows, plus the centre square that moves in the view plane.
//   Rotate (E):    three rings about the axes.
//   Scale (R):     the centre box and three axis handles, all uniform (documents scale uniformly).
// World or local axes; Ctrl snaps: 5 cm, 15 degrees, 0.1x.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/document.h"
#include "render/camera.h"

namespace bm::app {

enum class GizmoMode { Translate, Rotate, Scale };
enum class GizmoSpace { World, Local };
// Axis handles 0..2 (X, Y, Z), 3 = the centre.
enum class GizmoHandle { X = 0, Y = 1, Z = 2, Centre = 3 };

struct GizmoView {
  render::OrbitCamera camera;
  int width = 1, height = 1;  // viewport pixels
};

struct Gizmo {
  GizmoMode mode = GizmoMode::Translate;
  GizmoSpace space = GizmoSpace::World;
  glm::vec3 centre{0};
  glm::mat3 axes{1.0f};           // columns: the X, Y, Z handle directions (unit)
  float sizePixels = 90;          // screen length of an axis handle
};

// Pixel position (x right, y down) of a creature-space point; nullopt behind the eye.
std::optional<glm::vec2> projectToPixel(const GizmoView& v, const glm::vec3& p);
// World length of one pixel at point p.
float worldPerPixel(const GizmoView& v, const glm::vec3& p);

// The screen polylines of each handle, for drawing and hit testing (rings: 48 segments).
struct GizmoShape {
  std::array<std::vector<glm::vec2>, 4> handles;  // index = GizmoHandle
};
GizmoShape gizmoShape(const Gizmo& g, const GizmoView& v);

// The handle under the mouse (within 7 pixels), nearest first; the centre wins ties.
std::optional<GizmoHandle> hitGizmo(const Gizmo& g, const GizmoView& v, glm::vec2 mouse);

struct GizmoDrag {
  Gizmo gizmo;        // as it was when the drag began
  GizmoHandle handle = GizmoHandle::X;
  glm::vec2 startMouse{0};
};
// The creature-space similarity from the drag's start to `mouse` (identity when the ray is
// parallel to what it must meet). `snap`: Ctrl held.
glm::mat4 gizmoDelta(const GizmoDrag& d, const GizmoView& v, glm::vec2 mouse, bool snap);
// The amount shown while dragging: metres, degrees or the scale factor.
float gizmoAmount(const GizmoDrag& d, const GizmoView& v, glm::vec2 mouse, bool snap);

// The length handle (Scale mode, one part selected; issue 13 item 2): a diamond beyond the part's
// far end, dragged along the part's axis on screen (`axisStart` -> `axisEnd`, pixels, the axis
// at factor `from`). The part's new length factor: its end follows the pointer's motion along the
// axis, in hundredths, clamped to the document's range; Ctrl snaps to kSnapLength.
inline constexpr float kSnapLength = 0.05f;  // a twentieth: steps an artist can tell apart on a neck
float lengthDragFactor(float from, glm::vec2 axisStart, glm::vec2 axisEnd, glm::vec2 startMouse, glm::vec2 mouse,
                       bool snap);

}  // namespace bm::app
