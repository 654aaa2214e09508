// Balance: the centre of mass against the support polygon (contract in plausibility.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "engine/advice/plausibility.h"
#include "engine/convex_hull.h"
#include "engine/mesh_checks.h"

namespace bm {
namespace {

// The footprint of a foot is its skin below this fraction of its own height, seen from above:
// the sole with its heel and toes (the built soles are not flat: a human's toes reach a
// centimetre or two lower than its heel), without a digitigrade foot's upper shank.
constexpr float kFootprintOfFootHeight = 0.5f;

double distanceToSegment(const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(q - (a + t * ab));
}

// Distance from q to the polygon's boundary, positive inside (a point or a segment has no inside).
double signedMargin(const std::vector<glm::dvec2>& hull, const glm::dvec2& q) {
  double d = std::numeric_limits<double>::max();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2& a = hull[i];
    const glm::dvec2& b = hull[(i + 1) % hull.size()];
    d = std::min(d, distanceToSegment(q, a, b));
    if (hull.size() >= 3 && cross2(a, b, q) < 0) inside = false;
  }
  return inside ? d : -d;
}

}  // namespace

Balance balanceOf(const CreatureState& state, const std::vector<Slot>& feet) {
  Balance b;
  double volume = 0;
  glm::dvec3 moment(0.0);
  for (Slot s : allPartSlots()) {
    const PartState* p = state.part(s);
    if (!p || p->skin.quads.empty()) continue;
    BorderLoops loops;
    for (const Border& br : p->borders) loops.push_back(br.loop);
    const VolumeMoments m = volumeMoments(capBorders(p->skin, loops));
    if (!(m.volume > 0)) continue;  // an inside-out or empty skin weighs nothing
    volume += m.volume;
    moment += m.volume * m.centroid;
  }
  if (volume <= 0) return b;
  b.massKg = float(volume * kBodyDensity);
  b.centreOfMass = glm::vec3(moment / volume);
  float ground = std::numeric_limits<float>::max();
  std::vector<glm::dvec2> contacts;
  for (Slot f : feet) {
    const PartState* p = state.part(f);
    if (!p || p->skin.positions.empty()) continue;
    const Aabb box = bounds(p->skin.positions);
    ground = std::min(ground, box.min.y);
    for (const glm::vec3& v : p->skin.positions)
      if (v.y <= box.min.y + kFootprintOfFootHeight * (box.max.y - box.min.y)) contacts.emplace_back(v.x, v.z);
  }
  if (contacts.empty()) return b;
  const std::vector<glm::dvec2> hull = convexHull(std::move(contacts));
  for (const glm::dvec2& h : hull) b.support.emplace_back(float(h.x), ground, float(h.y));
  b.margin = float(signedMargin(hull, {b.centreOfMass.x, b.centreOfMass.z}));
  return b;
}

}  // namespace bm
