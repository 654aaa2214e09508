// evaluate(library, document): the one function everything the user sees comes from
// (architecture.md). Deterministic: the same library and document give the same state, bit for
// bit. The Evaluator caches the state after placement and after each connection, so an edit
// re-runs only from the first connection it touches; placement changes of parts that no
// connection before that point involves reuse the cached prefix.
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

// The skin stage of one connection (issue 5), run after its bones; given the out part as it was
// before the connection (its bones are the reference bones of thesis 4.5.1). May be null: then
// the skin is left as placed.
using SkinStage = void (*)(CreatureState& state, const PartConnection& c, const PartState& outBefore,
                           const PartState& inBefore, ConnectionStats& stats);

struct Evaluation {
  std::shared_ptr<const CreatureState> state;  // null when the document has errors
  std::vector<DocumentProblem> problems;       // the document's errors, naming entries
  int connectionsRun = 0;                      // connections evaluated (not reused) this call
  double milliseconds = 0;
};

class Evaluator {
 public:
  explicit Evaluator(SkinStage skin = nullptr) : skin_(skin) {}
  // `lib` must outlive the returned state (parts point at its assets).
  Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& options = {});
  void clear();

 private:
  SkinStage skin_;
  const Library* lib_ = nullptr;
  Document doc_;
  std::vector<std::shared_ptr<const CreatureState>> after_;  // [0] placed, [k + 1] after connection k
};

// One-shot evaluation without a cache.
Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& options = {},
                    SkinStage skin = nullptr);

}  // namespace bm
