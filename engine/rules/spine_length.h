// A spine part made longer or shorter (issue 13 item 2) by rule B (thesis 3.2.3.3, 4.4.1.2): the
// part's own vertebral series (Cervical in a neck, Thoracic in a chest, Lumbar in an abdomen,
// Caudal in a tail) runs along its curve made `factor` times as long, the same shape scaled about
// its vertebra at the fixed end. The vertebrae keep their size and their spacing, as in a
// connection: a longer curve is filled with copies (each a copy of the vertebra before it, a
// thoracic with its ribs), a shorter one loses vertebrae (never one that carries ribs, never the
// fixed one). Beyond the thesis, which adds copies at the junction, the copies are spread among
// the originals, so that every original vertebra (with its ribs) keeps its place along the
// stretched skin: a chest's widest ribs stay where the chest is widest. The series is renumbered
// in spine order, ribs with their vertebrae. The rest of the part (the sacrum and pelvis beyond the
// lumbars, the sternum) is the caller's: it rides on the axis this returns. The junction beyond the
// far vertebra keeps its length, so the far vertebra stays where the part's far end is.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

struct SpineLengthResult {
  bool ok = false;
  std::string error;
  int added = 0, removed = 0;
  // The series' curve before: its vertebrae's mid points from the fixed end. Stretched by the
  // factor about its first point, it is where the vertebrae now lie; what lies past its far end
  // rides with the far vertebra.
  std::vector<glm::vec3> axis;
  std::vector<std::string> moved;  // the series' vertebrae and their ribs, as named now
};

// The vertebrae of the part's longest series, ordered from the one nearest `fixedEnd`.
std::vector<std::string> mainSeries(const PartState& part, const glm::vec3& fixedEnd);

// Deforms the series of `part` in place; `fixedEnd` is the centre of the border that stays.
SpineLengthResult lengthenSpine(PartState& part, float factor, const glm::vec3& fixedEnd);

}  // namespace bm
