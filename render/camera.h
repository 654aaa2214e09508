// The orbit camera every view uses (editor viewport, command-line pictures, picking).
//
// The eye sits at `distance` from `target` in the direction given by yaw and pitch:
//   dir = (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw))
// so yaw 0, pitch 0 looks at the creature's face (it faces +Z), positive pitch looks down from
// above, and the image's right is the camera's right = (cos yaw, 0, -sin yaw). The basis is built
// from yaw and pitch directly, so straight up and down (pitch +-90) are well defined.
// Pure math: no GL, usable on any thread.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::render {

enum class Projection { Perspective, Orthographic };

// The standard views (conventions: +Y up, facing +Z, left = +X):
//   Side: from the creature's right (-X), the creature faces right in the image (+Z to the right).
//   Front: from in front (+Z), its left (+X) on the image's right.
//   Back: from behind (-Z), its right (-X) on the image's right.
//   Top: from above, the creature faces right, its left (+X) up in the image (a plan view under
//        the side view).
//   ThreeQuarter: front-right and a little above (yaw -40, pitch 15), facing right and towards the
//        viewer: the head in view over the shoulder, not hidden behind the body or a raised wing.
enum class NamedView { Side, Front, Back, Top, ThreeQuarter };
std::optional<NamedView> namedViewFromName(std::string_view name);  // "side", "back", "three-quarter"...
const char* namedViewList();  // "side, front, back, top or three-quarter", for messages
std::string_view namedViewName(NamedView v);

struct OrbitCamera {
  glm::vec3 target{0};
  float yawDegrees = 0;
  float pitchDegrees = 0;
  float distance = 3;  // metres; orthographic views keep it for placing the clip planes
  Projection projection = Projection::Perspective;
  float fovYDegrees = 30;   // perspective: vertical field of view
  float orthoHeight = 2;    // orthographic: visible height in metres
  float nearClip = 0.01f;   // metres from the eye
  float farClip = 100;

  glm::vec3 forward() const;  // unit, from the eye towards the target
  glm::vec3 right() const;    // unit, the image's +x
  glm::vec3 up() const;       // unit, the image's +y
  glm::vec3 eye() const;
  glm::mat4 viewMatrix() const;
  // OpenGL clip space; aspect = width / height.
  glm::mat4 projectionMatrix(float aspect) const;
};

// A camera looking at the origin from the named view; perspective only for ThreeQuarter (the
// anatomical views read better without foreshortening). Call frameBounds next.
OrbitCamera namedViewCamera(NamedView v);

// Moves target and distance (and orthoHeight) so that the points seen from the camera's current
// direction fit inside `fill` of the image in both dimensions, touch that limit in one, and
// sit centred in both, and sets the clip planes around them. The target moves within the view plane through the points' box
// centre. Leaves yaw, pitch and the projection kind alone; no points leave the camera as is.
// O(points) (perspective: 80 passes to centre): pass mesh vertices for a tight fit (a box's corners frame a round body loosely).
void framePoints(OrbitCamera& cam, const std::vector<glm::vec3>& points, float aspect, float fill = 0.8f);
// framePoints on the box's eight corners. O(1).
void frameBounds(OrbitCamera& cam, const Aabb& box, float aspect, float fill = 0.8f);

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
};

// The ray through pixel `pixel` (x right, y down, (0,0) the top-left corner of the top-left
// pixel, so pixel centres are at +0.5) of a `width` x `height` viewport. Orthographic rays start
// on the near plane and are parallel; perspective rays start at the eye.
Ray rayFromPixel(const OrbitCamera& cam, glm::vec2 pixel, int width, int height);

}  // namespace bm::render
