// The skin of every part of a built-in animal, from the quad kit (engine/quad/quad_kit.h):
// trunk tubes with grid caps and round sockets cut where the neck, limbs and tail attach; limb,
// neck and tail tubes between the joint rings; head and autopod tubes closed by domed caps with
// ears, horns, claws and hooves as small extrusions. Rings at a joint are built once and shared,
// so two neighbouring parts' borders coincide vertex for vertex at rest, and every border has
// the vertex count of its kind (docs/formats.md). Left parts are built and mirrored for the right.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/builder/skeleton.h"
#include "engine/builder/specimen.h"
#include "engine/part.h"

namespace bm::builder {

struct PartSkin {
  QuadMesh mesh;
  std::vector<Border> borders;  // one per neighbour slot, in anatomy neighbours() order
};

struct SkinStats {
  int bonePointsPushed = 0;   // bone vertices the skin had to be pushed out for
  int bonePointsClamped = 0;  // bone vertices moved back from a border cut
  // "<slot>/<bone>" of every bone with a vertex moved back from a cut or towards a ring's axis:
  // a bone there lies across a cut, which the layout should not allow (a check, not a repair).
  std::vector<std::string> clampedBones;
};

// Builds the skins of the present slots, then makes each enclose its part's bones: bone
// vertices beyond a border cut are moved back onto the part's side, and skin vertices (never
// border vertices) are pushed out wherever a bone vertex would be outside. `bones` is updated.
std::array<PartSkin, kSlotCount> buildSkins(const Specimen& s, const Layout& layout, SlotBones& bones,
                                            SkinStats* stats = nullptr);

}  // namespace bm::builder
