// The manus / pes special case (thesis 4.4.2): before the type A connections, every bone of the
// part is moved rigidly to its relative place between the start point (the mean root joint of
// the non-thumb phalanges, which stays) and the end point (the joint that meets the in part:
// before, where it is; after, the in part's connection point). Then each root bone connects to the
// in part and every other bone to the bone proximal to it, by type A, so digits lengthen or
// shorten to the new spacing. A digit bone's end goes to its neighbour's joint plus the joint
// space it had there before the connection (turned and scaled with the hand), never onto the
// joint itself: at rest nothing moves.
//
// The thesis maps each axis separately (a per-axis ratio), which divides by near-zero spans for a
// foot that is upright or flat; here the map is the similarity that takes start -> start and
// old end -> new end (smallest rotation and uniform scale), which keeps the hand's proportions.
// When the new end comes within half the old distance of the start (a forearm above that grew
// pushes the wrist down onto the knuckles), the hand moves rigidly with the wrist instead of
// being crushed or turned over.
#pragma once

#include <string>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/rules/allometry.h"
#include "engine/rules/connect_bones.h"

namespace bm {

struct ManusPesResult {
  std::vector<BoneChange> changes;
  std::vector<std::string> moved;
  std::vector<std::string> notes;
  float gap = 0;
};

ManusPesResult connectManusPes(PartState& out, const PartState& in, const BonePlan& plan,
                               const AllometryOptions& allometry);

}  // namespace bm
