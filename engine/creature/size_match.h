// Size matching (issue 13): a part that arrives in a slot is scaled so that its border meets its
// socket at the socket's width, and the parts hanging from it keep their size relative to their
// own sockets, so a chain of one animal (an eagle's neck and head on a dog) keeps that animal's
// proportions. Widths come from the border rings (mean radius about the ring's centre), not from
// bounding boxes: a crocodile tail is as wide as its hips, and that is the width that must meet a
// dog's tail socket.
#pragma once

#include <optional>
#include <vector>

#include "engine/document.h"
#include "engine/part.h"

namespace bm {

// The mean radius of `asset`'s border towards `neighbour`, in asset space; 0 when it has none
// or the ring is degenerate.
float borderRadius(const PartAsset& asset, Slot neighbour);

// The placed parts that hang from `root` (whose chain towards the chest passes through it),
// nearest the chest first, so that each comes after the part it hangs from.
std::vector<Slot> partsHangingFrom(const Document& doc, Slot root);

// The part that `slot`'s part is sized against: its proximal part when that slot is filled,
// otherwise its first filled neighbour (a chest against its abdomen, a neck with no chest
// against its head); nullopt when no neighbour is placed.
std::optional<Slot> sizeReference(const Document& doc, Slot slot);

// The uniform scale at which `slot`'s border towards its size reference is as wide as the
// reference's border towards it, with the reference at its document scale. nullopt when either
// part or border is missing. Clamped to the document's scale limits.
std::optional<float> socketScale(const Library& lib, const Document& doc, Slot slot);

// After `arrived`'s part changed (a new part, or another animal's part in the slot): that part
// takes its socket scale, and every part hanging from it (further from the chest) keeps the ratio
// of its scale to its socket scale that it had in `before`, so it follows its socket's growth. A
// part with no size reference keeps its scale. Only scales change.
void matchSizes(const Library& lib, const Document& before, Document& doc, Slot arrived);

// A document's parts that named no scale (a hand-written file), sized as if each had just
// arrived: nearest the chest first, each takes the scale of the part it is sized against when
// both are the same animal's (an animal's own chain keeps its proportions, and a whole animal
// stays exactly as built), otherwise its socket scale. A part with no placed proximal part (the
// chest, a lone head) keeps its scale. Returns the parts whose scale changed.
std::vector<Slot> fitUnscaledParts(const Library& lib, Document& doc, const std::vector<Slot>& unscaled);

}  // namespace bm
