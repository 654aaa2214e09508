#include "engine/rules/pelvis_stretch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm {

bool moveAndWidenPelvis(PartState& out, const PartState& in, const BonePlanEntry& e,
                        const glm::vec3& lateral, bool held, ConnectionStats& stats) {
  BoneState* pelvis = out.findBone(e.out.front());
  if (!pelvis) return false;
  const std::string jointName = e.target.joint.empty() ? std::string(sideName(slotSide(in.slot))) + "Acetabulum"
                                                       : e.target.joint;
  if (!pelvis->hasJoint(jointName)) {
    stats.notes.push_back(pelvis->name + " has no joint " + jointName);
    return false;
  }
  glm::vec3 acetabulum = pelvis->joint(jointName);
  glm::vec3 target;
  const std::string inBone = e.in.front();
  if (const Locator* l = in.findLocator(inBone + "/" + pelvis->name + "/connect")) {
    target = l->position;
  } else if (const BoneState* femur = in.findBone(inBone); femur && femur->hasJoint("proximal")) {
    target = femur->joint("proximal");
  } else {
    stats.notes.push_back("no hip joint on " + inBone + " for the pelvis to meet");
    return false;
  }
  glm::vec3 v = target - acetabulum;
  float latMove = glm::dot(v, lateral);
  glm::vec3 sagittal = v - lateral * latMove;
  // Held: the side carries the whole move; else the pelvis moves sagittally, the side widens.
  const glm::vec3 sideMove = held ? v : lateral * latMove;
  if (!held) {
    for (glm::vec3& p : pelvis->mesh.positions) p += sagittal;
    acetabulum += sagittal;
  }
  glm::vec3 centre = pelvis->hasJoint("centre") ? pelvis->joint("centre") : meanPoint(pelvis->mesh.positions);
  float xa = glm::dot(acetabulum - centre, lateral);
  if (std::fabs(xa) > 1e-6f) {
    for (glm::vec3& p : pelvis->mesh.positions) {
      float x = glm::dot(p - centre, lateral) / xa;  // 0 at the midline, 1 at this acetabulum
      float t = std::clamp(x, 0.0f, 1.0f);
      float w = t * t * (3 - 2 * t);
      p += sideMove * w;
    }
  }
  ++pelvis->mesh.version;
  float gap = glm::length(pelvis->joint(jointName) - target);
  stats.largestJointGap = std::max(stats.largestJointGap, gap);
  float width0 = std::fabs(xa) * 2, width1 = std::fabs(xa + latMove) * 2;
  stats.bones.push_back({pelvis->name, "C (pelvis to thigh)", width0 > 0 ? width1 / width0 : 1.0f, 1.0f});
  return true;
}

}  // namespace bm
