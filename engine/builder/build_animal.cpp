#include "engine/builder/build_animal.h"

#include <array>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>

#include "engine/builder/connections.h"
#include "engine/builder/skeleton.h"
#include "engine/builder/skin.h"
#include "engine/creature/stand.h"

namespace bm::builder {
namespace {

// How far from its origin an animal reaches, for isStill: more than the largest specimen.
constexpr float kAnimalReach = 10.0f;

void move(PartAsset& p, const glm::mat4& m) {
  auto apply = [&](glm::vec3& v) { v = glm::vec3(m * glm::vec4(v, 1.0f)); };
  for (glm::vec3& v : p.skin.positions) apply(v);
  for (Bone& b : p.bones)
    for (glm::vec3& v : b.mesh.positions) apply(v);
  for (Locator& l : p.locators) apply(l.position);
}

// The skeleton's layout puts the digit tips on y = 0; the skin around them reaches lower, by
// different amounts front and back (a bear's heel pad 8 cm, its forepaw 4). The animal is stood
// on its skin (engine/creature/stand.h), so a whole animal at rest needs no Stand. Returns the
// turn, for the directions the part frames are made from.
glm::mat3 standParts(std::array<PartAsset, kSlotCount>& parts, const std::array<bool, kSlotCount>& present) {
  std::vector<const PartAsset*> all;
  for (Slot sl : allSlots())
    if (present[static_cast<int>(sl)]) all.push_back(&parts[static_cast<int>(sl)]);
  std::vector<const QuadMesh*> feet;
  for (Slot f : feetOf(all)) feet.push_back(&parts[static_cast<int>(f)].skin);
  const StandResult st = standOn(feet);
  if (!st.motion || isStill(*st.motion, kAnimalReach)) return glm::mat3(1.0f);
  for (Slot sl : allSlots())
    if (present[static_cast<int>(sl)]) move(parts[static_cast<int>(sl)], *st.motion);
  return glm::mat3(*st.motion);
}

}  // namespace

Animal buildAnimal(const Specimen& s, BuildStats* statsOut) {
  BuildStats stats;
  const Layout L = layoutSkeleton(s);
  SlotBones bones = buildBones(s, L);
  SkinStats ss;
  std::array<PartSkin, kSlotCount> skins = buildSkins(s, L, bones, &ss);
  std::array<PartAsset, kSlotCount> parts;
  std::array<bool, kSlotCount> present{};
  for (Slot sl : allSlots()) {
    const int i = static_cast<int>(sl);
    present[i] = !(sl == Slot::Tail && !s.hasTailPart);
    PartAsset& p = parts[i];
    p.animal = s.id;
    p.slot = sl;
    p.skin = std::move(skins[i].mesh);
    p.borders = std::move(skins[i].borders);
    p.bones = std::move(bones[i]);
  }
  addConnections(s, parts, present);
  const glm::mat3 turn = standParts(parts, present);
  const glm::vec3 tailDir = glm::normalize(turn * (L.tail[1] - L.tail[0]));
  Animal a;
  a.info.id = s.id;
  a.info.name = s.name;
  a.info.taxon = s.taxon;
  a.info.stance = s.stance;
  for (Slot sl : allSlots()) {
    const int i = static_cast<int>(sl);
    if (!present[i]) continue;
    PartAsset& p = parts[i];
    glm::vec3 pivot(0);
    if (auto prox = proximalSlot(sl); prox && p.findBorder(*prox)) {
      const Border* b = p.findBorder(*prox);
      for (std::uint32_t v : b->loop) pivot += p.skin.positions[v];
      pivot /= static_cast<float>(b->loop.size());
    } else {
      for (const glm::vec3& v : p.skin.positions) pivot += v;
      pivot /= static_cast<float>(p.skin.positions.size());
    }
    glm::vec3 cranial = turn * L.cranial;
    if (sl == Slot::Head) cranial = turn * L.skullAxis;
    if (sl == Slot::Neck) cranial = turn * L.neckDir;
    if (sl == Slot::Tail) cranial = -tailDir;
    const float scale = 0.1f;
    p.locators.push_back({"frame/pivot", pivot});
    p.locators.push_back({"frame/lateral", pivot + turn * glm::vec3(scale, 0, 0)});
    p.locators.push_back({"frame/cranial", pivot + glm::normalize(cranial) * scale});
    stats.parts++;
    stats.skinQuads += static_cast<int>(p.skin.quads.size());
    for (const Bone& b : p.bones) stats.boneTriangles += static_cast<int>(b.mesh.triangles.size());
    a.parts.push_back(std::make_shared<const PartAsset>(std::move(p)));
  }
  stats.bonePointsPushed = ss.bonePointsPushed;
  stats.bonePointsClamped = ss.bonePointsClamped;
  stats.clampedBones = ss.clampedBones;
  if (statsOut) *statsOut = stats;
  return a;
}

}  // namespace bm::builder
