#include "engine/builder/build_animal.h"

#include <memory>

#include <glm/geometric.hpp>

#include "engine/builder/connections.h"
#include "engine/builder/skeleton.h"
#include "engine/builder/skin.h"

namespace bm::builder {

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
  const glm::vec3 tailDir = glm::normalize(L.tail[1] - L.tail[0]);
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
    glm::vec3 cranial = L.cranial;
    if (sl == Slot::Head) cranial = L.skullAxis;
    if (sl == Slot::Neck) cranial = L.neckDir;
    if (sl == Slot::Tail) cranial = -tailDir;
    const float scale = 0.1f;
    p.locators.push_back({"frame/pivot", pivot});
    p.locators.push_back({"frame/lateral", pivot + glm::vec3(scale, 0, 0)});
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
