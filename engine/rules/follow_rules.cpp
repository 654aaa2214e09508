#include "engine/rules/follow_rules.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"

namespace bm {
namespace {

glm::vec3 centroid(const TriMesh& m) {
  glm::vec3 c(0);
  if (m.positions.empty()) return c;
  for (const glm::vec3& p : m.positions) c += p;
  return c / float(m.positions.size());
}

const BoneState* byId(const std::vector<BoneState>& v, std::uint32_t id) {
  for (const BoneState& b : v)
    if (b.id == id) return &b;
  return nullptr;
}

glm::vec3 anchor(const BoneState& b) { return b.hasJoint("head") ? b.joint("head") : centroid(b.mesh); }

// The current name of the vertebra a rib rides with: its type 5 target's series with the rib's
// own index (type B renumbers ribs with their vertebrae, and an inserted rib's target names its
// template's vertebra); empty for other bones.
std::string ribVertebra(const BoneState& b) {
  auto rib = parseBoneName(b.name);
  if (!b.asset || !rib || rib->base != BoneBase::Rib) return {};
  for (const BoneTarget& t : b.asset->targets)
    if (t.type == ConnectionType::RibsToChestVertebra) {
      auto v = parseBoneName(t.bone);
      if (!v) return {};
      return formatBoneName({Side::Center, v->base, rib->index, -1});
    }
  return {};
}

void translate(BoneState& b, const glm::vec3& d) {
  for (glm::vec3& p : b.mesh.positions) p += d;
  ++b.mesh.version;
}

}  // namespace

void followMovedBones(PartState& part, const std::vector<BoneState>& before,
                      const std::vector<std::string>& moved, FollowMode mode, const glm::vec3& lateral,
                      ConnectionStats& stats) {
  if (moved.empty()) return;
  struct Mover {
    glm::vec3 from, delta;
    RigidMotion motion;  // the bone's own rigid motion, fitted to its vertices
    std::string name;
    Side side = Side::Center;
    bool scapula = false;
  };
  std::vector<Mover> movers;
  std::vector<std::uint32_t> movedIds;
  for (const std::string& n : moved) {
    const BoneState* now = part.findBone(n);
    if (!now) continue;
    movedIds.push_back(now->id);
    const BoneState* was = byId(before, now->id);
    if (!was) continue;  // inserted by this connection: placed by its rule
    Mover m{centroid(was->mesh), centroid(now->mesh) - centroid(was->mesh), {}, now->name};
    if (mode == FollowMode::Nearest && was->mesh.positions.size() == now->mesh.positions.size())
      m.motion = fitRigidMotion(was->mesh.positions, now->mesh.positions);
    else
      m.motion.from = m.from, m.motion.to = m.from + m.delta;
    if (auto bn = parseBoneName(now->name)) {
      m.side = bn->side;
      m.scapula = bn->base == BoneBase::Scapula;
    }
    movers.push_back(m);
  }
  if (movers.empty()) return;
  auto isMoved = [&](const BoneState& b) {
    return std::find(movedIds.begin(), movedIds.end(), b.id) != movedIds.end();
  };

  if (mode == FollowMode::Nearest) {
    for (BoneState& b : part.bones) {
      if (isMoved(b) || !byId(before, b.id)) continue;  // new bones are placed by their rule
      // A rib follows its own vertebra (its type 5 target) rigidly, turning with it (thesis
      // type 5). Other followers translate with the nearest moved bone: a sternum or pelvis
      // that turned with one vertebra would tear away from the rest.
      const std::string ownVertebra = ribVertebra(b);
      const Mover* best = nullptr;
      for (const Mover& m : movers)
        if (!ownVertebra.empty() && m.name == ownVertebra) best = &m;
      if (best) {
        for (glm::vec3& p : b.mesh.positions) p = best->motion.apply(p);
        ++b.mesh.version;
        continue;
      }
      const BoneState* was = byId(before, b.id);
      glm::vec3 a = was ? anchor(*was) : anchor(b);
      float bestD = 1e30f;
      for (const Mover& m : movers) {
        float d = glm::length(m.from - a);
        if (d < bestD) bestD = d, best = &m;
      }
      if (best && glm::length(best->delta) > 0) translate(b, best->delta);
    }
    return;
  }

  // Type D: one sagittal vector for the whole part.
  if (mode == FollowMode::SagittalShift) {
    glm::vec3 mean(0);
    for (const Mover& m : movers) mean += m.delta;
    mean /= float(movers.size());
    glm::vec3 sagittal = mean - lateral * glm::dot(mean, lateral);
    for (BoneState& b : part.bones)
      if (!isMoved(b)) translate(b, sagittal);
  }

  // Type C: ribs on a moved scapula's side stretch sideways by the scapula's lateral move.
  for (const Mover& m : movers) {
    if (!m.scapula) continue;
    float lat = glm::dot(m.delta, lateral);
    if (std::fabs(lat) < 1e-7f) continue;
    int ribs = 0;
    for (BoneState& b : part.bones) {
      auto bn = parseBoneName(b.name);
      if (!bn || bn->base != BoneBase::Rib || bn->side != m.side) continue;
      glm::vec3 head = b.hasJoint("head") ? b.joint("head") : centroid(b.mesh);
      glm::vec3 tip = b.hasJoint("tip") ? b.joint("tip") : head;
      glm::vec3 chord = tip - head;
      float cl2 = glm::dot(chord, chord);
      // Smooth binding falloff towards both ends of the rib (thesis 4.4.1.3).
      for (glm::vec3& p : b.mesh.positions) {
        float t = cl2 > 0 ? std::clamp(glm::dot(p - head, chord) / cl2, 0.0f, 1.0f) : 0.5f;
        float w = std::sin(3.14159265f * t);
        p += lateral * (lat * w);
      }
      ++b.mesh.version;
      ++ribs;
    }
    if (ribs > 0)
      stats.bones.push_back({std::string(sideName(m.side)) + "Rib*", "C (transverse stretch)", 1.0f, 1.0f});
  }
}

void moveLocatorsWithBones(PartState& part, const std::vector<BoneState>& before) {
  glm::vec3 meanDelta(0);
  int n = 0;
  for (const BoneState& b : part.bones)
    if (const BoneState* was = byId(before, b.id); was && !b.inserted) {
      meanDelta += centroid(b.mesh) - centroid(was->mesh);
      ++n;
    }
  if (n > 0) meanDelta /= float(n);
  for (Locator& l : part.locators) {
    size_t slash = l.name.find('/');
    std::string owner = l.name.substr(0, slash);
    if (owner == "frame") {
      l.position += meanDelta;
      continue;
    }
    // Owners are named as in the asset; find the current bone through its asset.
    const BoneState* now = nullptr;
    for (const BoneState& b : part.bones)
      if (b.asset && b.asset->name == owner && !b.inserted) now = &b;
    if (!now) continue;
    const BoneState* was = byId(before, now->id);
    if (!was || was->mesh.positions.size() != now->mesh.positions.size()) continue;
    size_t best = 0;
    float bestD = 1e30f;
    for (size_t i = 0; i < was->mesh.positions.size(); ++i) {
      float d = glm::length(was->mesh.positions[i] - l.position);
      if (d < bestD) bestD = d, best = i;
    }
    if (!was->mesh.positions.empty()) l.position += now->mesh.positions[best] - was->mesh.positions[best];
  }
  ++part.version;
}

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
  glm::vec3 centre = pelvis->hasJoint("centre") ? pelvis->joint("centre") : centroid(pelvis->mesh);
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
