// The skin builder's limb form (contract in skin_detail.h): a limb segment's rings follow its
// muscles, swelling into a belly below the proximal joint and narrowing over the tendons above
// the distal one, rather than a tube blended straight from joint to joint.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm::builder::skin_detail {
namespace {

constexpr float kPi = 3.14159265f;

// A raised cosine: 1 at `centre`, falling smoothly to 0 at `halfWidth` either side of it.
float bump(float u, float centre, float halfWidth) {
  const float x = (u - centre) / halfWidth;
  return std::fabs(x) >= 1 ? 0.0f : 0.5f * (1 + std::cos(kPi * x));
}

}  // namespace

void shapeSegment(QuadMesh& m, const Tube& t, const glm::vec3& a, const glm::vec3& b, const SegmentForm& f,
                  const glm::vec3& back) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  if (len2 <= 0 || t.rings.size() < 3) return;
  const glm::vec3 axis = ab / std::sqrt(len2);
  glm::vec3 behind = back - axis * glm::dot(back, axis);
  if (glm::length(behind) > 1e-6f) behind = glm::normalize(behind);
  // Only the rings between the two borders: the borders are shared with the neighbours.
  for (std::size_t r = 1; r + 1 < t.rings.size(); ++r) {
    const VertexLoop& loop = t.rings[r];
    const glm::vec3 c = loopCentroid(m, loop);
    const float u = std::clamp(glm::dot(c - a, ab) / len2, 0.0f, 1.0f);
    const float belly = f.belly * bump(u, f.bellyAt, f.bellyHalfWidth);
    const float slim = f.slim * bump(u, f.slimAt, f.slimHalfWidth);
    if (belly == 0 && slim == 0) continue;
    for (std::uint32_t v : loop) {
      glm::vec3 radial = m.positions[v] - c;
      radial -= axis * glm::dot(radial, axis);
      const float rl = glm::length(radial);
      if (rl < 1e-7f) continue;
      // The belly swells most on the side its muscle lies (a calf's behind the shin), the
      // tendons narrow the ring all round.
      const float side = std::max(0.0f, 1 + f.behindBias * glm::dot(radial / rl, behind));
      m.positions[v] += radial * (belly * side - slim);
    }
  }
}

}  // namespace bm::builder::skin_detail
