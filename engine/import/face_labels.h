#pragma once

// Which slot each face of an imported skin belongs to (issue 16 item 3): from the joints'
// weights, then cleaned so each slot is one region, slots that are not neighbours do not touch,
// and no cut has a one-quad notch. engine/import/cut_parts.cpp draws the cuts between them.

#include <array>
#include <vector>

#include "engine/import/edge_faces.h"
#include "engine/import/joint_map.h"
#include "engine/import/skinned_model.h"
#include "engine/anatomy.h"

namespace bm::import {

// A vertex's weight per slot (the joints mapped to each slot summed).
using SlotWeights = std::array<float, kSlotCount>;
std::vector<SlotWeights> slotWeights(const SkinnedModel& m, const JointMapping& map);

// Whether `s` is `top` or lies beyond it (distal of it, away from the chest).
bool inSubtree(Slot s, Slot top);
// The share of a vertex's weight beyond the joint into `b` (b and every slot past it).
float beyond(const SlotWeights& w, Slot b);

// Each face's slot: from the chest, step to the neighbour beyond whose joint more than half of
// the face's weight lies, until none does.
std::vector<Slot> faceLabels(const SkinnedModel& m, const std::vector<SlotWeights>& w);
// Faces of a slot cut off from its main region go to the slot around them.
void keepOneRegionPerSlot(const SkinnedModel& m, const EdgeFaces& e, std::vector<Slot>& label);
// Faces of two slots that are not neighbours but touch go to the slot both hang from.
void partNonNeighbours(const EdgeFaces& e, std::vector<Slot>& label);
// A quad with every corner on a cut goes to the neighbour it pokes into.
void fillNotches(const SkinnedModel& m, const EdgeFaces& e, std::vector<Slot>& label);

}  // namespace bm::import
