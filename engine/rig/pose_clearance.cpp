// The trunk's volume for the poses (contract in pose_clearance.h).
#include "engine/rig/pose_clearance.h"

#include <algorithm>
#include <cmath>

#include "engine/mesh_checks.h"

namespace bm {
namespace {

// The grid has about this many triangles' worth of cells per side: a cell holds a few dozen of
// a trunk's few thousand triangles, so a query tests that many, not all.
constexpr int kCellsPerSide = 48;
// The ray leans off the vertical by this much per metre up, in x and z: a vertical ray through a
// point on the midline runs along the skin's midline edges (every built animal has a ring vertex
// there) and counts them twice or not at all; a skew lean meets no edge but by chance.
constexpr float kLeanX = 0.0137f, kLeanZ = 0.0091f;

// Space sheared so the leaning ray is vertical: x and z slide with the height, y stays.
glm::vec3 sheared(const glm::vec3& p) { return {p.x - kLeanX * p.y, p.y, p.z - kLeanZ * p.y}; }

}  // namespace

TrunkVolume::TrunkVolume(const CreatureState& state, const std::vector<Slot>& slots) {
  for (Slot s : slots) {
    const PartState* ps = state.part(s);
    if (!ps || ps->skin.quads.empty()) continue;
    TriMesh closed = capBorders(ps->skin, boundaryLoops(ps->skin));
    for (glm::vec3& v : closed.positions) v = sheared(v);
    Part part;
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : closed.positions) lo = glm::min(lo, glm::vec2(v.x, v.z)), hi = glm::max(hi, glm::vec2(v.x, v.z));
    if (closed.triangles.empty() || !(hi.x > lo.x && hi.y > lo.y)) continue;
    part.lo = lo;
    part.nx = part.nz = kCellsPerSide;
    part.cell = (hi - lo) / float(kCellsPerSide);
    part.bins.resize(std::size_t(part.nx * part.nz));
    auto cellOf = [&](float v, float origin, float size, int n) { return std::clamp(int((v - origin) / size), 0, n - 1); };
    for (const auto& t : closed.triangles) {
      const glm::vec3 &a = closed.positions[t[0]], &b = closed.positions[t[1]], &c = closed.positions[t[2]];
      const auto k = std::uint32_t(part.a.size());
      part.a.push_back(a), part.b.push_back(b), part.c.push_back(c);
      const int x0 = cellOf(std::min({a.x, b.x, c.x}), lo.x, part.cell.x, part.nx), x1 = cellOf(std::max({a.x, b.x, c.x}), lo.x, part.cell.x, part.nx);
      const int z0 = cellOf(std::min({a.z, b.z, c.z}), lo.y, part.cell.y, part.nz), z1 = cellOf(std::max({a.z, b.z, c.z}), lo.y, part.cell.y, part.nz);
      for (int z = z0; z <= z1; ++z)
        for (int x = x0; x <= x1; ++x) part.bins[std::size_t(z * part.nx + x)].push_back(k);
    }
    parts_.push_back(std::move(part));
  }
}

bool TrunkVolume::insidePart(const Part& part, const glm::vec3& q) {
  const glm::vec3 p = sheared(q);
  const int x = int(std::floor((p.x - part.lo.x) / part.cell.x)), z = int(std::floor((p.z - part.lo.y) / part.cell.y));
  if (x < 0 || z < 0 || x >= part.nx || z >= part.nz) return false;
  int crossings = 0;
  for (std::uint32_t k : part.bins[std::size_t(z * part.nx + x)]) {
    const glm::vec3 &a = part.a[k], &b = part.b[k], &c = part.c[k];
    // Where the (sheared: vertical) ray's line through p meets the triangle (barycentric in the ground plane),
    // counted when that is above p (a line exactly through an edge or a vertex is left to chance).
    const float d = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
    if (std::fabs(d) < 1e-20f) continue;
    const float u = ((p.x - a.x) * (c.z - a.z) - (c.x - a.x) * (p.z - a.z)) / d;
    const float v = ((b.x - a.x) * (p.z - a.z) - (p.x - a.x) * (b.z - a.z)) / d;
    if (u < 0 || v < 0 || u + v >= 1) continue;
    if (a.y + u * (b.y - a.y) + v * (c.y - a.y) > p.y) ++crossings;
  }
  return crossings % 2 == 1;
}

bool TrunkVolume::inside(const glm::vec3& p) const {
  return std::any_of(parts_.begin(), parts_.end(), [&](const Part& part) { return insidePart(part, p); });
}

}  // namespace bm
