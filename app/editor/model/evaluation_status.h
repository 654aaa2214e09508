// What the status line adds after an evaluation, beyond what the last command said: joints
// left open in the final state (engine checkJoints) and the rules' warnings (notes that start
// with "warning:", e.g. a stretch far outside the allometric fit). Empty when all is well.
#pragma once

#include <string>

#include "engine/creature/evaluate.h"

namespace bm::app {

std::string evaluationWarning(const Evaluation& ev);

}  // namespace bm::app
