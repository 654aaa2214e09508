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

// Where each cut lies (docs/formats.md "Moving a cut"), by the cut's distal slot (the cut between
// the upper arm and the forearm is LtForearm's): how many edge loops from the loop the weights
// give, + towards the slot's own end (away from the chest), - towards the chest. 0: as found.
using CutShifts = std::array<int, kSlotCount>;
// A cut moves at most this many loops either way: further is no longer near its joint.
constexpr int kMaxCutShift = 12;

// One cut as made, for a preview: its loop (empty when there is none), how far it was moved and
// how far it could be ([fewest, most] loops, 0 within), and what is wrong with it ("" when fine).
struct CutLoop {
  Slot slot = Slot::Neck;  // the distal slot; the cut is between it and proximalSlot(slot)
  std::vector<glm::vec3> loop;
  int shift = 0, fewest = 0, most = 0;
  std::string problem;
};

// The surface as it was cut (all quads), each quad's slot, and every cut: what an import window
// draws, also when the import fails after the cut.
struct CutPreview {
  QuadMesh surface;
  std::vector<Slot> quadSlot;  // per quad of `surface`; empty when the surface was refused
  std::vector<CutLoop> cuts;
};

struct CutResult {
  std::array<std::optional<CutPart>, kSlotCount> parts;
  CutPreview preview;
  std::vector<std::string> problems;  // nothing is usable when any
  std::vector<std::string> notes;     // what was done that the user should know
  bool ok() const { return problems.empty(); }
};

// A closed, manifold, consistently oriented surface in one piece is required; every border is
// the loop the weights give (one of its kind's vertex count, engine/anatomy.h borderVertexCount,
// within a few rings when there is one). A loop of another count is kept, and each of its two
// parts gets a transition band (engine/skin/transition_band.h) from it to a border of the kind's
// count, said in the notes; a count no band joins (an odd one) is a problem. Without Tail joints the abdomen gets its tail border as a hole of an
// n x n quad patch at its rear (4n the AbdomenTail count: 4 x 4).
// `shifts` moves cuts by whole edge loops (a face ring at a time) after they are found; a cut moved
// onto a loop of another vertex count is a problem like any other.
CutResult cutParts(const SkinnedModel& model, const JointMapping& mapping, const CutShifts& shifts = {});

}  // namespace bm::import
