// Gizmo math: projection, handle hits, and that a drag along a handle gives the motion the
// artist sees (translate follows the mouse along the axis, rotate and scale about the centre).
#include <catch2/catch.hpp>

#include "app/editor/model/gizmo.h"

using namespace bm;
using namespace bm::app;

namespace {
GizmoView frontView() {
  GizmoView v;
  v.camera.yawDegrees = 0;  // looking at the creature's face: +X is image right
  v.camera.pitchDegrees = 0;
  v.camera.distance = 3;
  v.camera.projection = render::Projection::Orthographic;
  v.camera.orthoHeight = 2;
  v.width = 800;
  v.height = 800;
  return v;
}
}  // namespace

TEST_CASE("the gizmo centre projects to the middle and +X to the right", "[gizmo]") {
  GizmoView v = frontView();
  auto c = projectToPixel(v, glm::vec3(0));
  REQUIRE(c);
  CHECK(c->x == Approx(400));
  CHECK(c->y == Approx(400));
  auto r = projectToPixel(v, glm::vec3(0.5f, 0, 0));
  CHECK(r->x == Approx(600));
  CHECK(worldPerPixel(v, glm::vec3(0)) == Approx(2.0f / 800));
}

TEST_CASE("handles are hit within a few pixels, the centre first", "[gizmo]") {
  GizmoView v = frontView();
  Gizmo g;
  CHECK(hitGizmo(g, v, {400, 400}) == GizmoHandle::Centre);
  CHECK(hitGizmo(g, v, {400 + 70, 402}) == GizmoHandle::X);
  CHECK(hitGizmo(g, v, {399, 400 - 70}) == GizmoHandle::Y);
  CHECK_FALSE(hitGizmo(g, v, {600, 600}));
  g.mode = GizmoMode::Rotate;
  // The Z ring faces the viewer: a circle of 90 pixels.
  CHECK(hitGizmo(g, v, {400 + 90 * 0.7071f, 400 - 90 * 0.7071f}) == GizmoHandle::Z);
}

TEST_CASE("dragging the X arrow moves along X by the mouse distance; Ctrl snaps to 5 cm", "[gizmo]") {
  GizmoView v = frontView();
  GizmoDrag d{Gizmo{}, GizmoHandle::X, {470, 400}};
  glm::mat4 m = gizmoDelta(d, v, {470 + 100, 430}, false);  // 100 px = 0.25 m; vertical ignored
  CHECK(m[3].x == Approx(0.25f));
  CHECK(m[3].y == Approx(0).margin(1e-6));
  glm::mat4 s = gizmoDelta(d, v, {470 + 93, 400}, true);  // 0.2325 m -> 0.25
  CHECK(s[3].x == Approx(0.25f));
}

TEST_CASE("rotating about Z by a quarter turn; scaling doubles with twice the distance", "[gizmo]") {
  GizmoView v = frontView();
  Gizmo g;
  g.mode = GizmoMode::Rotate;
  g.centre = glm::vec3(0.1f, 0, 0);
  GizmoDrag d{g, GizmoHandle::Z, {440 + 90, 400}};
  glm::mat4 m = gizmoDelta(d, v, {440, 400 - 90}, false);  // right -> up: +90 about +Z
  glm::vec3 p = glm::vec3(m * glm::vec4(0.2f, 0, 0, 1));
  CHECK(p.x == Approx(0.1f));
  CHECK(p.y == Approx(0.1f));
  CHECK(glm::vec3(m * glm::vec4(g.centre, 1)).x == Approx(0.1f));
  g.mode = GizmoMode::Scale;
  GizmoDrag sd{g, GizmoHandle::Centre, {440 + 20, 400}};
  CHECK(gizmoAmount(sd, v, {440 + 40, 400}, false) == Approx(2));
  CHECK(gizmoAmount(sd, v, {440 + 32, 400}, true) == Approx(1.6f));
}

TEST_CASE("the length handle follows the pointer along the part's axis, clamped and snapped", "[gizmo][proportions]") {
  const glm::vec2 a(100, 100), b(200, 100);  // the axis on screen: 100 pixels at factor 1.5
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {222, 100}, false) == Approx(1.5f));
  // 50 pixels outwards: the part's end moves half its length, so its factor grows by half.
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {272, 100}, false) == Approx(2.25f));
  // Across the axis changes nothing; inwards shortens.
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {222, 160}, false) == Approx(1.5f));
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {172, 100}, false) == Approx(0.75f));
  // The document's range, Ctrl's steps, and an axis seen end on.
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {900, 100}, false) == kMaxProportion);
  CHECK(lengthDragFactor(1.5f, a, b, {222, 100}, {0, 100}, false) == kMinProportion);
  CHECK(lengthDragFactor(1.0f, a, b, {222, 100}, {235, 100}, true) == Approx(1.15f));
  CHECK(lengthDragFactor(1.2f, a, a + glm::vec2(1, 1), {0, 0}, {50, 50}, false) == 1.2f);
}
