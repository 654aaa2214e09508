#include "engine/creature/creature_state.h"

#include <glm/geometric.hpp>

namespace bm {

glm::vec3 BoneState::joint(std::string_view jointName) const {
  if (!asset) return glm::vec3(0);
  const Joint* j = asset->findJoint(jointName);
  if (!j || j->vertices.empty()) return glm::vec3(0);
  glm::vec3 sum(0);
  for (std::uint32_t v : j->vertices) sum += mesh.positions[v];
  return sum / float(j->vertices.size());
}

bool BoneState::hasJoint(std::string_view jointName) const {
  return asset && asset->findJoint(jointName) != nullptr;
}

BoneState* PartState::findBone(std::string_view n) {
  for (BoneState& b : bones)
    if (b.name == n) return &b;
  return nullptr;
}

const BoneState* PartState::findBone(std::string_view n) const {
  for (const BoneState& b : bones)
    if (b.name == n) return &b;
  return nullptr;
}

const Locator* PartState::findLocator(std::string_view n) const {
  for (const Locator& l : locators)
    if (l.name == n) return &l;
  return nullptr;
}

const Border* PartState::findBorder(Slot neighbour) const {
  for (const Border& b : borders)
    if (b.neighbour == neighbour) return &b;
  return nullptr;
}

std::vector<std::string> PartState::boneNames() const {
  std::vector<std::string> out;
  out.reserve(bones.size());
  for (const BoneState& b : bones) out.push_back(b.name);
  return out;
}

Midplane midplaneOf(const CreatureState& state) {
  Midplane m;
  if (const PartState* chest = state.part(Slot::Chest)) {
    const glm::vec3 across(chest->placement[0]);
    if (glm::length(across) > 0) m.normal = glm::normalize(across);
    m.point = chest->pivot;
  }
  return m;
}

PartState* CreatureState::edit(Slot s) {
  std::shared_ptr<PartState>& p = parts[static_cast<int>(s)];
  if (!p) return nullptr;
  if (p.use_count() > 1) p = std::make_shared<PartState>(*p);
  return p.get();
}

void PartState::transform(const glm::mat4& m) {
  auto apply = [&](glm::vec3& p) { p = glm::vec3(m * glm::vec4(p, 1.0f)); };
  for (glm::vec3& p : skin.positions) apply(p);
  ++skin.version;
  for (BoneState& b : bones) {
    for (glm::vec3& p : b.mesh.positions) apply(p);
    ++b.mesh.version;
  }
  for (Locator& l : locators) apply(l.position);
  apply(pivot);
  placement = m * placement;
  ++version;
}

}  // namespace bm
