// The bones of a part that no connection list entry moves follow those that moved (thesis
// 3.2.3.2, 3.2.3.5, 4.4.1.3, 4.4.1.4). Type 5 lives here; D in sagittal_shift.h, C in
// rib_stretch.h (type 8's pelvis in pelvis_stretch.h):
//   Nearest        a rib moves rigidly with its vertebra (type 5: the vertebra's rotation and
//                  move, fitted to its vertices by least squares); every other follower
//                  translates with the moved bone nearest to it (the scapula, sternum and pelvis
//                  with the spine)
//   SagittalShift  type D: every follower translates by one vector, the moved bones' mean
//                  displacement without its lateral part (types 7, 9); then type C: the ribs on the
//                  side of a moved scapula stretch sideways to it, smoothly along the rib (type 6)
//   SideOnly       type C alone, for a part that already holds other joints (ConnectContext):
//                  moving it as a whole would open them
// Locators ride with their owner bone.
#pragma once

#include <string>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/rules/connect_bones.h"

namespace bm {

enum class FollowMode { Nearest, SagittalShift, SideOnly };

// `before`: the part's bones before this connection (matched to the current ones by id);
// `moved`: current names of the bones the rules moved.
void followMovedBones(PartState& part, const std::vector<BoneState>& before,
                      const std::vector<std::string>& moved, FollowMode mode, const glm::vec3& lateral,
                      ConnectionStats& stats);

// Moves each locator "<Owner>/..." by the displacement of its owner bone's nearest vertex
// (frame locators by the mean displacement of all bones).
void moveLocatorsWithBones(PartState& part, const std::vector<BoneState>& before);



}  // namespace bm
