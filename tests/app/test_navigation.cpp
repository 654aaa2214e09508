#include <catch2/catch.hpp>

#include "app/editor/navigation.h"

using namespace bm;
using namespace bm::app;

TEST_CASE("Maya navigation needs Alt; Blender uses the middle button", "[navigation]") {
  MouseButtons left{true, false, false}, middle{false, true, false}, right{false, false, true};
  Modifiers none, alt{true, false, false}, shift{false, true, false}, ctrl{false, false, true};
  CHECK(dragKindFor(NavigationStyle::Maya, left, none) == DragKind::None);
  CHECK(dragKindFor(NavigationStyle::Maya, left, alt) == DragKind::Orbit);
  CHECK(dragKindFor(NavigationStyle::Maya, middle, alt) == DragKind::Pan);
  CHECK(dragKindFor(NavigationStyle::Maya, right, alt) == DragKind::Dolly);
  CHECK(dragKindFor(NavigationStyle::Blender, left, none) == DragKind::None);
  CHECK(dragKindFor(NavigationStyle::Blender, middle, none) == DragKind::Orbit);
  CHECK(dragKindFor(NavigationStyle::Blender, middle, shift) == DragKind::Pan);
  CHECK(dragKindFor(NavigationStyle::Blender, middle, ctrl) == DragKind::Dolly);
}

TEST_CASE("orbit turns the camera and clamps the pitch", "[navigation]") {
  render::OrbitCamera cam;
  applyDrag(cam, DragKind::Orbit, {100, 0}, 600);
  CHECK(cam.yawDegrees == Approx(-30));
  applyDrag(cam, DragKind::Orbit, {0, 10000}, 600);
  CHECK(cam.pitchDegrees == Approx(89.5));
  CHECK(cam.distance == Approx(3));
}

TEST_CASE("pan keeps the distance and moves the target in the image plane", "[navigation]") {
  render::OrbitCamera cam;
  glm::vec3 before = cam.target;
  applyDrag(cam, DragKind::Pan, {50, 0}, 600);
  glm::vec3 moved = cam.target - before;
  CHECK(glm::dot(moved, cam.forward()) == Approx(0).margin(1e-6));
  CHECK(glm::dot(moved, cam.right()) < 0);  // dragging right moves the scene right
  CHECK(cam.distance == Approx(3));
}

TEST_CASE("wheel and dolly zoom without going through the target", "[navigation]") {
  render::OrbitCamera cam;
  applyWheel(cam, 1);
  CHECK(cam.distance == Approx(2.7));
  for (int i = 0; i < 1000; ++i) applyWheel(cam, 5);
  CHECK(cam.distance >= 0.001f);
  float d = cam.distance;
  applyDrag(cam, DragKind::Dolly, {0, 100}, 600);
  CHECK(cam.distance > d);
}
