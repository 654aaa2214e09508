// Cutting an imported skin into the 17 parts (issue 16 item 3, docs/formats.md "Importing a
// rigged model"). The surface is made all quads (one Catmull-Clark step when it has triangles);
// each face goes to the slot whose joints carry it: from the chest outwards, a face passes to a
// neighbouring slot when that slot's side of the joint (the slot and every slot beyond it) holds
// more than half of its corners' weight. The faces between two slots' regions then meet along
// one closed edge loop near the joint, which becomes the border of both parts.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/import/joint_map.h"
#include "engine/import/skinned_model.h"
#include "engine/part.h"

namespace bm::import {

struct CutPart {
  QuadMesh skin;
  std::vector<Border> borders;
};

struct CutResult {
  std::array<std::optional<CutPart>, kSlotCount> parts;
  std::vector<std::string> problems;  // nothing is usable when any
  std::vector<std::string> notes;     // what was done that the user should know
  bool ok() const { return problems.empty(); }
};

// A closed, manifold, consistently oriented surface in one piece is required; every border is
// the loop the weights give, and it must have its kind's vertex count (engine/anatomy.h
// borderVertexCount). Without Tail joints the abdomen gets its tail border as a hole of an
// n x n quad patch at its rear (4n the AbdomenTail count: 4 x 4).
CutResult cutParts(const SkinnedModel& model, const JointMapping& mapping);

// The surface as quads: unchanged when it is all quads, else one Catmull-Clark step (every
// n-gon becomes n quads), the influences of a new vertex the mean of the vertices it comes from.
SkinnedModel quadrangulated(const SkinnedModel& model, bool* subdivided = nullptr);

}  // namespace bm::import
