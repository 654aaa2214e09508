#include "engine/part.h"

#include <algorithm>

namespace bm {

const Joint* Bone::findJoint(std::string_view n) const {
  for (const Joint& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

const BoneTarget* Bone::findTarget(std::string_view b) const {
  for (const BoneTarget& t : targets)
    if (t.bone == b) return &t;
  return nullptr;
}

glm::vec3 Bone::jointPosition(const Joint& j) const {
  glm::vec3 sum(0);
  if (j.vertices.empty()) return sum;
  for (std::uint32_t v : j.vertices) sum += mesh.positions[v];
  return sum / static_cast<float>(j.vertices.size());
}

const Bone* PartAsset::findBone(std::string_view n) const {
  for (const Bone& b : bones)
    if (b.name == n) return &b;
  return nullptr;
}

const Locator* PartAsset::findLocator(std::string_view n) const {
  for (const Locator& l : locators)
    if (l.name == n) return &l;
  return nullptr;
}

const Border* PartAsset::findBorder(Slot neighbour) const {
  for (const Border& b : borders)
    if (b.neighbour == neighbour) return &b;
  return nullptr;
}

const ConnectionList* PartAsset::findConnections(Slot in) const {
  for (const ConnectionList& c : connections)
    if (c.in == in) return &c;
  return nullptr;
}

std::vector<std::string> PartAsset::boneNames() const {
  std::vector<std::string> out;
  out.reserve(bones.size());
  for (const Bone& b : bones) out.push_back(b.name);
  return out;
}

std::string_view stanceName(Stance s) {
  switch (s) {
    case Stance::Plantigrade: return "plantigrade";
    case Stance::Digitigrade: return "digitigrade";
    case Stance::Unguligrade: return "unguligrade";
    case Stance::Sprawling: return "sprawling";
    case Stance::Avian: return "avian";
  }
  return "";
}

const PartAsset* Animal::part(Slot s) const {
  s = baseSlot(s);  // an extra pair's part is the animal's own forelimb part
  for (const auto& p : parts)
    if (p && p->slot == s) return p.get();
  return nullptr;
}

const Animal* Library::find(std::string_view id) const {
  for (const Animal& a : animals)
    if (a.info.id == id) return &a;
  return nullptr;
}

const PartAsset* Library::part(std::string_view animal, Slot s) const {
  const Animal* a = find(animal);
  return a ? a->part(s) : nullptr;
}

std::vector<std::string> Library::animalsWith(Slot s) const {
  std::vector<std::string> ids;
  for (const Animal& a : animals)
    if (a.part(s)) ids.push_back(a.info.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace bm
