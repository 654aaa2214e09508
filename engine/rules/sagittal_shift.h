// Type D (thesis 3.2.3.5, 4.4.1.4; connection types 7 and 9): after a scapula or the pelvis moved
// to meet its limb, every other bone of the part translates by one vector, the moved bones' mean
// displacement without its lateral part, so the trunk comes along without turning or widening.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

// `deltas`: the moved bones' displacements (centroid after minus before); `moved`: their ids,
// which stay where their rules put them. `lateral`: the part's unit lateral axis. O(vertices).
void shiftSagittally(PartState& part, const std::vector<glm::vec3>& deltas, const glm::vec3& lateral,
                     const std::vector<std::uint32_t>& moved);

}  // namespace bm
