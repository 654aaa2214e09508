// Picking parts by Embree ray (engine/query/mesh_query.h): one MeshQuery over every placed
// part's skin, rebuilt when the evaluated state changes (O(n log n) in the skin triangles; a
// full creature takes a few milliseconds). Each ray query is O(log n).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/query/mesh_query.h"
#include "render/camera.h"

namespace bm::app {

class PartPicker {
 public:
  // Replaces the BVH by one over `state`'s skins (bones too, so x-ray picks what is drawn).
  void rebuild(const CreatureState& state, bool includeBones);
  void clear();
  // The part whose surface the ray meets first, if any.
  std::optional<Slot> pick(const render::Ray& ray) const;
  // The hit point too (for pivots and snapping).
  std::optional<std::pair<Slot, glm::vec3>> pickPoint(const render::Ray& ray) const;

 private:
  std::unique_ptr<MeshQuery> query_;
  std::vector<Slot> slotOfGeometry_;
};

}  // namespace bm::app
