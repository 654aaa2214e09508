// Extra limb pairs in placement (issue 13 item 4; docs/formats.md, "Extra limb pairs"). An extra
// slot (LtUpperArm2 ...) holds an animal's forelimb part; placing it makes that part's state
// belong to the extra slot (its borders towards the extra instance's neighbours), the extra upper
// arm brings its own animal's scapula (the chest holds the scapula in the thesis's slots, and the
// host chest's belongs to its primary limb), and the chest gets a socket cut for each extra upper
// arm (engine/skin/limb_socket.h).
#pragma once

#include "engine/creature/creature_state.h"

namespace bm {

// A PartState just instantiated from its base slot's asset (no transform yet) becomes the part
// of `slot`: borders renamed to the instance's neighbours (a second trunk's to its own trunk's; the
// second chest's abdomen ring closed around its border towards the first chest); an extra upper
// arm gains its animal's scapula of that side (from `ownChest`, may be null) with its locators.
void adoptExtraSlot(PartState& part, Slot slot, const PartAsset* ownChest);

// The scapula an extra upper arm brought: "LtScapula" or "RtScapula", or null.
const BoneState* extraScapula(const PartState& arm);
BoneState* extraScapula(PartState& arm);

// Cuts into the chest's skin (as instantiated, in its asset space) a socket for every extra upper
// arm of `doc` that hangs from it: over the shoulder blade of its side, on quads facing the chest's
// dorsal side (its frame locators: up for a quadruped, the back for a human), for AttachSite::Back;
// for a second chest (AttachSite::Front) its neck border becomes its border towards that chest
// (whose abdomen ring is closed around a border of that count, engine/skin/trunk_socket.h).
// Problems (no place for a socket) are returned, one per socket not cut.
std::vector<std::string> cutExtraSockets(PartState& chest, const Document& doc);

}  // namespace bm
