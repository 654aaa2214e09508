// One connection's bone stage (thesis 4.3, 4.4): the out part's bone connection list for the in
// part is expanded (generalized series at run time, Appendix B) into a bone plan, and each entry
// is deformed by its connection type's rule:
//   A  types 1, 2  engine/rules/limb_stretch.h (manus and pes first reposition every bone
//                  relative to the start and end points, thesis 4.4.2)
//   B  types 3, 4  engine/rules/vertebra_curve.h
//   C  types 6, 8  ribs stretch sideways to the moved scapula; the pelvis moves in the sagittal
//                  axes only (keeping its centre on the sagittal plane), then widens to the femur
//   D  types 7, 9  every other bone of the part shifts rigidly in the sagittal axes only, one
//                  vector per connection
// Ribs follow their vertebra (type 5); bones with no rule of their own follow the nearest bone
// that moved, rigidly. Only the out part changes, except for type 4 (head -> neck), where the
// skull never moves and the neck's vertebrae run to it instead (thesis 3.2.3.4).
#pragma once

#include <string>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/rules/allometry.h"
#include "engine/rules/vertebra_curve.h"

namespace bm {

struct BonePlanEntry {
  ConnectionType type = ConnectionType::LimbBone;
  std::vector<std::string> out;  // bones of the out part (a series expanded, in index order)
  std::vector<std::string> in;   // bones of the in part
  BoneTarget target;             // the first out bone's target entry for this in side
};

struct BonePlan {
  std::vector<BonePlanEntry> entries;
  std::vector<std::string> notes;  // entries that resolved to nothing, with why
};

// Expands out's connection list for in.slot. An in bone named in the list that the in part (of
// another animal) lacks is found through the in part's locators for the out bone instead.
BonePlan planBones(const PartState& out, const PartState& in);

struct ConnectOptions {
  AllometryOptions allometry;
  VertebraCurveOptions vertebrae;
};

// What the evaluator knows of a connection's place in the document.
struct ConnectContext {
  // A linked connection before this one has the same out part, so that part already holds a
  // joint with another part: the rules may not move it as a whole (no type D shift of the whole
  // chest, no sagittal move of the whole pelvis); only the connecting side deforms.
  bool outHoldsJoints = false;
  // The out part's own animal's part for the in slot, and the in part's own animal's part for the
  // out slot (null: that animal has none): where the moving part's neighbour sat at rest, so that
  // a spine keeps its own junction (engine/rules/vertebra_curve.h).
  const PartAsset* outOwnIn = nullptr;
  const PartAsset* inOwnOut = nullptr;
};

// Runs the bone stage of connection out -> in on `state`. Fills the bone parts of `stats`
// (rules, bone changes, vertebrae added/removed, largest joint gap, notes).
void connectBones(CreatureState& state, const PartConnection& c, const ConnectOptions& options,
                  ConnectionStats& stats, const ConnectContext& context = {});

// One type 1 or 2 entry: each out bone stretched so its end meets the in bone (its connect and
// align locators on `in`, or the in bone's nearest joint). `out` and `in` may be the same part.
void runLimbEntry(PartState& out, const PartState& in, const BonePlanEntry& e, const ConnectOptions& options,
                  ConnectionStats& stats, std::vector<std::string>& moved);

// Head 0 ... Tail 4: which of two spine parts lies towards the head (limb slots rank as their
// chest); the second trunk ranks cranial of the first chest (Head#2 -2, Neck#2 -1, Chest#2 0).
int cranialRank(Slot s);

// A spine chain of `part` from series entry names, ordered so that the vertebra meeting the
// part in slot `toward` comes last.
std::vector<std::string> orderedChain(std::vector<std::string> names, Slot part, Slot toward);

// The part's lateral (left, +X at rest) axis in creature space, from its frame locators, or the
// placement's image of +X when they are missing.
glm::vec3 partLateralAxis(const PartState& part);

}  // namespace bm
