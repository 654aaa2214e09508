#include "engine/rig/bone_frame.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace bm {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The principal direction of the points about `centre` by power iteration on their covariance,
// started from the widest box axis so that the result does not depend on anything but the points.
glm::vec3 principalAxis(const std::vector<glm::vec3>& points, const glm::vec3& centre) {
  glm::mat3 cov(0.0f);
  Aabb box;
  for (const glm::vec3& p : points) {
    glm::vec3 d = p - centre;
    cov += glm::outerProduct(d, d);
    box.extend(p);
  }
  glm::vec3 size = box.size();
  glm::vec3 v = size.x >= size.y && size.x >= size.z ? glm::vec3(1, 0, 0)
                : size.y >= size.z                  ? glm::vec3(0, 1, 0)
                                                    : glm::vec3(0, 0, 1);
  for (int i = 0; i < 64; ++i) {
    glm::vec3 w = cov * v;
    float n = glm::length(w);
    if (!(n > 1e-20f)) break;
    v = w / n;
  }
  // Sign: the largest component positive, so mirrored bones get mirrored axes except along x.
  int big = std::fabs(v.x) >= std::fabs(v.y) && std::fabs(v.x) >= std::fabs(v.z) ? 0
            : std::fabs(v.y) >= std::fabs(v.z)                                  ? 1
                                                                                : 2;
  if (v[big] < 0) v = -v;
  return v;
}

struct JointPair {
  const char* from;
  const char* to;
  bool midpointBase;
};
constexpr JointPair kPairs[] = {
    {"proximal", "distal", false}, {"back", "front", true},      {"base", "tip", false},
    {"head", "tip", false},        {"dorsal", "glenoid", false},
};

}  // namespace

BoneFrame boneFrame(const BoneState& bone) {
  BoneFrame f;
  const std::vector<glm::vec3>& pts = bone.mesh.positions;
  if (pts.empty()) return f;
  for (const JointPair& jp : kPairs) {
    if (!bone.hasJoint(jp.from) || !bone.hasJoint(jp.to)) continue;
    glm::vec3 a = bone.joint(jp.from), b = bone.joint(jp.to);
    float len = glm::length(b - a);
    if (!(len > 1e-9f) || !finite(a) || !finite(b)) break;  // coincident joints: fall back below
    f.base = jp.midpointBase ? (a + b) * 0.5f : a;
    f.axis = (b - a) / len;
    f.length = len;
    return f;
  }
  glm::dvec3 sum(0);
  for (const glm::vec3& p : pts) sum += glm::dvec3(p);
  f.base = glm::vec3(sum / double(pts.size()));
  f.axis = principalAxis(pts, f.base);
  float lo = 1e30f, hi = -1e30f;
  for (const glm::vec3& p : pts) {
    float s = glm::dot(p - f.base, f.axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  f.length = hi - lo;
  return f;
}

}  // namespace bm
