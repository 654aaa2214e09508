#include "engine/rules/sagittal_shift.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace bm {

void shiftSagittally(PartState& part, const std::vector<glm::vec3>& deltas, const glm::vec3& lateral,
                     const std::vector<std::uint32_t>& moved) {
  if (deltas.empty()) return;
  glm::vec3 mean(0);
  for (const glm::vec3& d : deltas) mean += d;
  mean /= float(deltas.size());
  const glm::vec3 sagittal = mean - lateral * glm::dot(mean, lateral);
  for (BoneState& b : part.bones) {
    if (std::find(moved.begin(), moved.end(), b.id) != moved.end()) continue;
    for (glm::vec3& p : b.mesh.positions) p += sagittal;
    ++b.mesh.version;
  }
}

}  // namespace bm
