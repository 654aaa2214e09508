#include "engine/rules/follow_rules.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"
#include "engine/rules/rib_stretch.h"
#include "engine/rules/sagittal_shift.h"

namespace bm {
namespace {

glm::vec3 centroid(const TriMesh& m) { return meanPoint(m.positions); }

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

  if (mode == FollowMode::SagittalShift) {
    std::vector<glm::vec3> deltas;
    for (const Mover& m : movers) deltas.push_back(m.delta);
    shiftSagittally(part, deltas, lateral, movedIds);
  }

  // Type C: the ribs on a moved scapula's side stretch sideways with it.
  for (const Mover& m : movers)
    if (m.scapula && stretchRibsSideways(part, m.side, glm::dot(m.delta, lateral), lateral) > 0)
      stats.bones.push_back({std::string(sideName(m.side)) + "Rib*", "C (transverse stretch)", 1.0f, 1.0f});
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

}  // namespace bm
