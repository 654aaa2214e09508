// Allometric thickening of a stretched limb bone (thesis 3.3 and 4.4.3).
//
// Across mammals and birds l ~ d^0.89 (Biewener 2005). With the same constant before and after,
// d = d0 * (l / l0)^(1 / 0.89): a bone twice as long becomes 2.18 times as thick, one half as long
// 0.46 times. (The thesis prints d = ((l d0) / l0)^(1/0.89), which depends on the units and does
// not return d0 when l = l0; see shared/design/anatomy.md.)
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"
#include "engine/rules/cross_section.h"

namespace bm {

struct AllometryOptions {
  float exponent = 0.89f;  // l ~ d^exponent; 1 would be isometric scaling
  CrossSectionOptions slicing;
};

// d / d0 for a length ratio l / l0 > 0.
float allometricDiameterRatio(float lengthRatio, float exponent = 0.89f);

// A bone stretched beyond this factor (or shrunk below its inverse) is far outside the data the
// fit comes from ("cannot be used for extrapolations beyond the data", thesis 3.3): its thickness
// is a guess, and the connection notes it.
inline constexpr float kAllometricFitLengthRatio = 3.0f;
bool outsideAllometricFit(float lengthRatio);

struct AllometryStats {
  float lengthRatio = 1;
  float diameterRatio = 1;
  int verticesScaled = 0;
  int slices = 0;
};

// Moves each selected vertex radially about the centroid of its cross-section (the planar slice
// through it, normal to the shaft axis) so that the local diameter becomes d0 * ratio. All
// centres are found on the unmodified mesh first, so the result does not depend on vertex
// order. Unselected vertices (joint ends kept at the in bone's size) do not move.
// Cost: O(n log n) (engine/rules/cross_section.h).
AllometryStats applyAllometry(TriMesh& mesh, const glm::vec3& axisOrigin, const glm::vec3& axisDir,
                              const std::vector<bool>& selected, float lengthRatio,
                              const AllometryOptions& options = {});

}  // namespace bm
