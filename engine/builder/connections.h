// Bone connection lists, bone targets and locators of the built-in parts (docs/formats.md:
// "connections", "targets", locators; thesis 3.2.3, 4.4.1.1, Table A-2).
//
// For every pair of neighbouring slots, in both directions, the out part lists the bones that
// meet the in part's bones at the joint between them; each out bone gets a target entry with
// the connection type and joint chain; and the in bone carries connect / align1 / align2
// locators at the out bone's meeting joint and alignment joints, at rest. Bones that follow
// other bones of their own part (ribs -> vertebra and scapula, the pelvis -> sacrum, digit
// chains) get targets too. Series entries ("Cervical*") stand for whole vertebral series.
#pragma once

#include <array>

#include "engine/builder/specimen.h"
#include "engine/part.h"

namespace bm::builder {

// Fills bones[].targets, connections and the bone locators of every part present (parts[i] is
// the part for Slot i; a part with no bones is absent). Bones and their meshes must be final.
void addConnections(const Specimen& s, std::array<PartAsset, kSlotCount>& parts,
                    const std::array<bool, kSlotCount>& present);

}  // namespace bm::builder
