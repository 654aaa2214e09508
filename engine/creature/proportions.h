// Length and thickness per part (issue 13 item 2; docs/formats.md, "Length and thickness"): a
// placed part made longer or thicker through the bone rules, not by squashing its bones, before
// any connection runs. What "length" means depends on the part:
//   neck, chest, abdomen, tail   the vertebral curve `length` times as long about its fixed end,
//                                filled with vertebrae of their own size (engine/rules/spine_length.h);
//                                ribs go with their vertebrae, the sternum stretches along the
//                                curve, the sacrum, pelvis and scapulae ride on it
//   upper arm, forearm, thigh,   every long bone stretched by rule A and thickened by the
//   lower leg, manus, pes        allometric rule (a manus and a pes: their metapodials and
//                                digits), each digit chain as one (engine/rules/limb_length.h)
// The skin follows the bones (skin follow, thesis 4.5.1) and the locators their owner bones.
//   head                         none: the skull never deforms (thesis 3.2.3.4)
// The fixed end is the border towards the part's proximal slot (the chest's: its abdomen border).
// Thickness then widens the skin, bones and locators by `thickness` across the part's axis (the
// vertebral curve of a spine part; a limb part's line from its fixed border's centre to its far
// border's, or to its farthest skin vertex). Factors of 1 leave the part untouched, bit for bit.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"
#include "engine/rules/connect_bones.h"

namespace bm {

struct ProportionResult {
  // How far the centre of each of the part's borders moved (by neighbour slot): a part hanging on
  // it that does not snap rides along by that much (engine/creature/placement.h).
  std::vector<std::pair<Slot, glm::vec3>> borderMoves;
  std::vector<BoneChange> changes;
  std::vector<std::string> notes;  // what could not be done, and why
  int vertebraeAdded = 0, vertebraeRemoved = 0;
};

// The border that stays fixed when the part's length changes (nullptr: none, e.g. a head).
const Border* fixedBorder(const PartState& part);

// The part's length axis as the editor's length handle shows it: from its fixed border's centre
// to its far border's centre (or its farthest skin vertex from there); a part without a fixed
// border starts at its pivot.
struct PartAxis {
  glm::vec3 start{0}, end{0};
};
PartAxis partAxisEnds(const PartState& part);

// Whether `length` changes this part: a spine part needs a series of two or more vertebrae (a
// bird's abdomen has one synsacrum), a limb part a bone the rule stretches; never the head.
bool lengthChangesPart(const PartState& part);

// Applies both factors to a placed part (creature space). No-op when both are 1.
ProportionResult applyProportions(PartState& part, float length, float thickness, const ConnectOptions& options = {});

}  // namespace bm
