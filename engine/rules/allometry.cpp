#include "engine/rules/allometry.h"

#include <cmath>

namespace bm {

float allometricDiameterRatio(float lengthRatio, float exponent) {
  if (!(lengthRatio > 0) || !(exponent > 0)) return 1.0f;
  return std::pow(lengthRatio, 1.0f / exponent);
}

bool outsideAllometricFit(float lengthRatio) {
  return lengthRatio > kAllometricFitLengthRatio || lengthRatio < 1.0f / kAllometricFitLengthRatio;
}

AllometryStats applyAllometry(TriMesh& mesh, const glm::vec3& axisOrigin, const glm::vec3& axisDir,
                              const std::vector<bool>& selected, float lengthRatio,
                              const AllometryOptions& options) {
  AllometryStats st;
  st.lengthRatio = lengthRatio;
  st.diameterRatio = allometricDiameterRatio(lengthRatio, options.exponent);
  if (st.diameterRatio == 1.0f) return st;
  CrossSectionResult cs = crossSectionCentres(mesh, axisOrigin, axisDir, selected, options.slicing);
  st.slices = cs.slices;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!selected.empty() && !selected[i]) continue;
    mesh.positions[i] = cs.centres[i] + (mesh.positions[i] - cs.centres[i]) * st.diameterRatio;
    ++st.verticesScaled;
  }
  ++mesh.version;
  return st;
}

}  // namespace bm
