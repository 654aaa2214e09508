#include "engine/rules/rib_stretch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"

namespace bm {
namespace {
// A sideways move below this (metres) is float noise, not a stretch.
constexpr float kNegligibleMove = 1e-7f;
constexpr float kPi = 3.14159265f;
}  // namespace

int stretchRibsSideways(PartState& part, Side side, float lateralMove, const glm::vec3& lateral) {
  if (std::fabs(lateralMove) < kNegligibleMove) return 0;
  int ribs = 0;
  for (BoneState& b : part.bones) {
    auto bn = parseBoneName(b.name);
    if (!bn || bn->base != BoneBase::Rib || bn->side != side) continue;
    const glm::vec3 head = b.hasJoint("head") ? b.joint("head") : meanPoint(b.mesh.positions);
    const glm::vec3 tip = b.hasJoint("tip") ? b.joint("tip") : head;
    const glm::vec3 chord = tip - head;
    const float cl2 = glm::dot(chord, chord);
    for (glm::vec3& p : b.mesh.positions) {
      const float t = cl2 > 0 ? std::clamp(glm::dot(p - head, chord) / cl2, 0.0f, 1.0f) : 0.5f;
      p += lateral * (lateralMove * std::sin(kPi * t));
    }
    ++b.mesh.version;
    ++ribs;
  }
  return ribs;
}

}  // namespace bm
