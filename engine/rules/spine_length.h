// A spine part made longer or shorter (issue 13 item 2) by rule B (thesis 3.2.3.3, 4.4.1.2): the
// part's own vertebral series (Cervical in a neck, Thoracic in a chest, Lumbar in an abdomen,
// Caudal in a tail) runs along its curve made `factor` times as long, the same shape scaled about
// its vertebra at the fixed end. The vertebrae keep their size, as in a connection: copies of the
// series' middle vertebra (a thoracic with its ribs) fill a longer curve, and vertebrae are taken
// away from a shorter one (never below one, never one that carries ribs); engine/rules/
// vertebra_curve.h does the filling. The rest of the part (the sacrum and pelvis beyond the
// lumbars, the ribs) is the caller's: it rides on the axis this returns.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"
#include "engine/rules/vertebra_curve.h"

namespace bm {

struct SpineLengthResult {
  bool ok = false;
  std::string error;
  int added = 0, removed = 0;
  // The series' curve before: its vertebrae's mid points from the fixed end, then the point the
  // series meets beyond its far end (the next vertebra, or one gap straight on).
  std::vector<glm::vec3> axis;
  std::vector<std::string> moved;  // the series' vertebrae, as named now
};

// The vertebrae of the part's longest series, ordered from the one nearest `fixedEnd`.
std::vector<std::string> mainSeries(const PartState& part, const glm::vec3& fixedEnd);

// Deforms the series of `part` in place; `fixedEnd` is the centre of the border that stays.
SpineLengthResult lengthenSpine(PartState& part, float factor, const glm::vec3& fixedEnd,
                                const VertebraCurveOptions& options = {});

}  // namespace bm
