#include "app/editor/model/picking.h"

namespace bm::app {

void PartPicker::rebuild(const CreatureState& state, bool includeBones) {
  std::vector<TriMesh> meshes;
  std::vector<Slot> slots;
  for (Slot s : allPartSlots()) {
    const PartState* p = state.part(s);
    if (!p) continue;
    meshes.push_back(triangulate(p->skin));
    slots.push_back(s);
    if (includeBones)
      for (const BoneState& b : p->bones) {
        meshes.push_back(b.mesh);
        slots.push_back(s);
      }
  }
  std::vector<MeshQueryInput> in;
  for (const TriMesh& t : meshes)
    if (!t.triangles.empty()) in.push_back({&t.positions, &t.triangles});
  slotOfGeometry_.clear();
  for (std::size_t i = 0; i < meshes.size(); ++i)
    if (!meshes[i].triangles.empty()) slotOfGeometry_.push_back(slots[i]);
  query_ = in.empty() ? nullptr : MeshQuery::build(in);
}

void PartPicker::clear() {
  query_.reset();
  slotOfGeometry_.clear();
}

std::optional<std::pair<Slot, glm::vec3>> PartPicker::pickPoint(const render::Ray& ray) const {
  if (!query_) return std::nullopt;
  RayHit h = query_->intersect(ray.origin, ray.direction);
  if (!h.hit || h.geometry >= slotOfGeometry_.size()) return std::nullopt;
  return std::make_pair(slotOfGeometry_[h.geometry], h.point);
}

std::optional<Slot> PartPicker::pick(const render::Ray& ray) const {
  auto p = pickPoint(ray);
  if (!p) return std::nullopt;
  return p->first;
}

}  // namespace bm::app
