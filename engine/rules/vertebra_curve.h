// Type B deformation (thesis 3.2.3.3, 4.4.1.2), for connection types 3 and 4: the vertebrae of the
// connecting part slide along one spine curve through both parts' vertebrae (the head gives two
// points: the skull base and the snout tip), keep their size and follow the curve. Extra
// vertebrae, copied from the template vertebra, fill a gap that grew; going beyond the thesis,
// vertebrae are removed when the gap shrank (never below `minKept`, and never vertebrae that
// carry ribs). The in part's vertebrae and the skull stay where they are.
//
// Going beyond the thesis too, the chain keeps its own rest: the gaps between its vertebrae along
// the curve, its junction to the neighbour and each vertebra's tilt to the curve are those of the
// rest curve (through the chain as its animal built it and that animal's own neighbour part as it
// sat), scaled by one factor so the chain fills the curve to the in part. So an animal's spine
// connected where it sits does not move, and a chain stretched or turned moves as a whole.
// Inserted vertebrae, and gaps across a removed one, take the nominal gap (the chain's spacing
// times the mean of the two lengths; mid-to-mid distance over the mean length); a lone out
// vertebra (a bird's synsacrum) takes the in series' spacing. A thoracic template's ribs (same
// index) are copied onto every inserted vertebra, and ribs are renumbered with their vertebrae.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

struct VertebraCurveOptions {
  int minKept = 1;              // out vertebrae that always remain
  int maxInserted = 200;        // safety bound for absurd gaps
  int samplesPerSegment = 24;   // arc-length table resolution of the spine curve
  // A vertebra is added (or removed) once the gap grew (or shrank) by this fraction of a
  // vertebra; below it the spacing absorbs the difference. Above one half, so that connecting an
  // animal's own parts where they sit (whose junction is a little wider than their spacing) keeps
  // the count, and a drag does not flicker between two counts.
  float changeThreshold = 0.8f;
};

struct VertebraCurveInput {
  // The out part's vertebrae in spine order, the one meeting the in part LAST.
  std::vector<std::string> outChain;
  // The in side's points in order from the junction outwards: vertebrae (their `mid` joints),
  // or the skull's `base` then `tip`. At least one.
  std::vector<glm::vec3> inPoints;
  float inFirstLength = 0;     // length of the first in vertebra (0 for the skull)
  std::string templateBone;    // a vertebra of outChain copied when vertebrae are inserted
  std::vector<std::string> protectedBones;  // may not be removed (e.g. vertebrae with ribs)
  // The out part's placement (asset -> creature space), which puts its vertebrae's rest places,
  // and the points of its own animal's neighbour part in the in slot (as inPoints) by the same
  // placement. Empty: unknown; a neighbour at the nominal junction, straight on, stands in.
  glm::mat4 restPlacement{1.0f};
  std::vector<glm::vec3> restInPoints;
};

struct VertebraCurveResult {
  bool ok = false;
  std::string error;
  int added = 0;
  int removed = 0;
  float spacing = 1;          // multiplier on the rest spacing used to fill the curve exactly (1: as at rest)
  float gap = 0;              // metres: spacing error at the junction after placement
  std::vector<std::string> moved;  // out vertebrae placed on the curve (including inserted)
  std::vector<glm::vec3> insertedPath;  // see ConnectionResult::extrusionPath
};

// Deforms `out` in place: moves and turns its vertebrae, inserts or erases BoneStates. Other
// bones of the part are left for the caller (ribs follow their vertebra, etc.), except the rib
// copies of inserted vertebrae, which are placed with them (marked `inserted`, not in `moved`).
// Cost: O(vertebrae x their vertices) plus the curve table.
VertebraCurveResult connectVertebrae(PartState& out, const VertebraCurveInput& in,
                                     const VertebraCurveOptions& options = {});

// Length of a vertebra (front to back joints) and its curve point (mid joint).
float vertebraLength(const BoneState& b);
glm::vec3 vertebraPoint(const BoneState& b);

}  // namespace bm
