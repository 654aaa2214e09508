// evaluate(library, document): the one function everything the user sees comes from
// (docs/architecture.md, "Evaluation contract"). A pure function: the same library and document
// give the same state, bit for bit, whatever was evaluated before. The Evaluator caches the state
// after each connection as an optimisation only: placement is redone every time (copies of the
// assets), and a cached connection result is reused only while the connections up to it are the
// same and none of the parts they touch was placed differently.
//
// After each connection, every earlier linked connection whose joint it opened (a part that hangs
// on the part that just moved) runs again, so that every joint holds in the final state; the
// final-state check of every joint is part of the Evaluation.
//
// A connection whose mirror image ran earlier (RtThigh -> Abdomen after LtThigh -> Abdomen: side
// parts onto one central part) runs beside it: against the state before its mirror, its changes
// then taken into the current state, the central part's as offsets added to its vertices. So a
// mirror-symmetric document evaluates mirror-symmetric whichever side comes first; where the two
// runs changed another part alike (none of the rules do), it runs after its mirror as any other.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/rules/connect_bones.h"

namespace bm {

struct EvaluateOptions {
  ConnectOptions connect;
};
bool operator==(const EvaluateOptions& a, const EvaluateOptions& b);

// The skin stage of one connection (thesis 4.5), run after its bones; given the out part as it was
// before the connection (its bones are the reference bones of thesis 4.5.1). May be null: then
// the skin is left as placed.
using SkinStage = void (*)(CreatureState& state, const PartConnection& c, const PartState& outBefore,
                           const PartState& inBefore, ConnectionStats& stats);

// A joint holds while its two ends stay within this distance of how far apart its connection left
// them: a tenth of a millimetre, far above float noise at creature scale (1e-7 m at a few metres)
// and far below a gap anyone sees (about a millimetre on a dog-sized creature).
inline constexpr float kJointHoldTolerance = 1e-4f;

// One joint of one connection, measured in the final state.
struct JointCheck {
  int connection = 0;  // index in Document::connections
  std::string name;    // JointProbe::name
  float made = 0;      // metres between its ends right after its connection ran
  float now = 0;       // metres in the final state (NaN when an end is gone)
  bool holds = true;   // |now - made| <= kJointHoldTolerance
};

struct Evaluation {
  std::shared_ptr<const CreatureState> state;  // null when the document has errors
  std::vector<DocumentProblem> problems;       // the document's errors, naming entries
  std::vector<JointCheck> joints;              // every linked connection's joints, final state
  int connectionsRun = 0;                      // connections evaluated (not reused) this call
  double milliseconds = 0;
};

// Every joint of every linked connection of `state` (unlinked ones are free by definition).
std::vector<JointCheck> checkJoints(const CreatureState& state);

class Evaluator {
 public:
  explicit Evaluator(SkinStage skin = nullptr) : skin_(skin) {}
  // `lib` must outlive the returned state (parts point at its assets).
  Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& options = {});
  void clear();

 private:
  size_t reusablePrefix(const Library& lib, const Document& doc, const EvaluateOptions& o,
                        const CreatureState& placed) const;
  // The state before connection k (k <= the connections run or reused so far).
  CreatureState stateBefore(const CreatureState& placed, const std::vector<PartConnection>& cs, size_t k) const;
  SkinStage skin_;
  const Library* lib_ = nullptr;
  EvaluateOptions options_;
  std::vector<PartConnection> connections_;           // as last evaluated
  std::shared_ptr<const CreatureState> placed_;       // the last placement
  std::vector<std::shared_ptr<const CreatureState>> after_;  // [k]: the state after connection k
};

// One-shot evaluation without a cache.
Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& options = {},
                    SkinStage skin = nullptr);

}  // namespace bm
