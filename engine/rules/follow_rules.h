// The bones of a part that no connection list entry moves follow those that moved (thesis
// 3.2.3.2, 3.2.3.5, 4.4.1.3, 4.4.1.4):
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

// Type 8: the pelvis moves in the sagittal axes only so that its acetabulum lines up with the
// femur, keeping its centre on the sagittal plane, then widens sideways on that side only, with
// the sacroiliac region kept (weight 0 at the midline rising smoothly to 1 at the acetabulum).
// `held` (the abdomen already holds another joint, ConnectContext): no move of the whole
// pelvis; this side carries the whole displacement with the same weight, so the midline and the
// other acetabulum stay.
bool moveAndWidenPelvis(PartState& out, const PartState& in, const BonePlanEntry& e,
                        const glm::vec3& lateral, bool held, ConnectionStats& stats);

}  // namespace bm
