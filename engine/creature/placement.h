// Placing parts in creature space: the pristine asset copied, snapped onto its socket when the
// document asks, then moved by the artist's transform about its pivot (docs/formats.md).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

// A border loop's centre, outward normal (away from the part's skin centroid, Newell's method)
// and dorsal direction (towards loop[0], the dorsal-most vertex by the quad kit's convention,
// made orthogonal to the normal). `valid` is false for a degenerate loop.
struct BorderFrame {
  bool valid = false;
  glm::vec3 centre{0};
  glm::vec3 normal{0, 0, 1};
  glm::vec3 dorsal{0, 1, 0};
  float radius = 0;  // mean distance of the loop's vertices from the centre
};
BorderFrame borderFrame(const QuadMesh& skin, const std::vector<std::uint32_t>& loop);

// A copy of the asset in creature space with the placement's user transform but no snap.
PartState instantiatePart(const PartAsset& asset, const PartPlacement& placement);

// The rigid transform that brings `mover`'s border towards `target.slot` onto `target`'s border
// towards `mover.slot`: centres together, and with SnapAlign::Socket normals opposed and dorsal
// directions aligned, with SnapAlign::Posture the mover turned as the target is turned from its
// own asset (`mover` at its asset's orientation keeps its animal's posture). Identity when
// either border is missing or degenerate.
glm::mat4 snapTransform(const PartState& mover, const PartState& target, SnapAlign align = SnapAlign::Socket);

// The part `s` snaps onto when it snaps: the connected neighbour on its trunk side (its proximal
// slot) when that part is placed, else the partner of its first connection whose part is
// placed; nullopt when none is.
std::optional<Slot> snapTarget(const Library& lib, const Document& doc, Slot s);

// Places every part of the document: instantiate, then for parts with snap, snap onto the connected
// neighbour on the trunk side (proximalSlot), or else the part of their first connection, placing
// that one first (so chains of snapping parts land on the trunk in any connection order), then
// apply the user transform about the snapped pivot.
void placeParts(const Library& lib, const Document& doc, CreatureState& out);

// The same place without snap: the translate, rotation and scale that put the part where
// `placement` (its PartState::placement after placeParts, a rotation times a uniform scale plus
// a shift) puts it. Exact up to float rounding (about 1e-7 of the part's distance from the origin).
PartPlacement withoutSnap(const PartPlacement& p, const PartAsset& asset, const glm::mat4& placement);

// Disconnect mode 1 (UnlinkHold): every unlinked connection without a hold is held where its
// parts are placed now; their snap is first replaced by the place it gave (withoutSnap), so that
// moving one part no longer moves the other.
void holdUnlinked(const Library& lib, Document& doc);

}  // namespace bm
