// Extra limb pairs in placement (issue 13 item 4; docs/formats.md, "Extra limb pairs"). An extra
// slot (LtUpperArm2 ...) holds an animal's forelimb part; placing it makes that part's state
// belong to the extra slot (its borders towards the extra instance's neighbours), the extra upper
// arm brings its own animal's scapula (the chest holds the scapula in the thesis's slots, and the
// host chest's belongs to its primary limb), and the chest gets a socket cut for each extra upper
// arm (engine/skin/limb_socket.h).
#pragma once

#include <optional>

#include "engine/creature/creature_state.h"

namespace bm {

// A PartState just instantiated from its base slot's asset (no transform yet) becomes the part
// of `slot`: borders renamed to the instance's neighbours (a second trunk's to its own trunk's; the
// second chest brings its animal's lumbars from `ownAbdomen` (may be null) and its abdomen ring is
// drawn out over them into a waist closed around its border towards the first chest, that border
// turned against `socketFacing`, the outward normal of the socket it stands on in that chest's
// own space: a posture snap keeps the two parts' own spaces aligned); an extra upper arm gains its
// animal's scapula of that side (from `ownChest`, may be null) with its locators.
void adoptExtraSlot(PartState& part, Slot slot, const PartAsset* ownChest, const PartAsset* ownAbdomen = nullptr,
                    const std::optional<glm::vec3>& socketFacing = std::nullopt);

// The outward normal of the first chest's neck border in its own space, as `doc` places it (the
// socket a second chest stands on); nullopt without that chest or border.
std::optional<glm::vec3> secondTrunkSocketFacing(const Library& lib, const Document& doc);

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
