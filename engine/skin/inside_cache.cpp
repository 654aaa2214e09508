// Inside answers kept across small moves (contract in inside_cache.h).
#include "engine/skin/inside_cache.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace bm {
namespace {

// A box round triangles grows by this (metres) plus kMovedMarginOfSize of its largest
// coordinate: Embree's robust test meets a triangle only within float rounding of it (1e-7 of
// a coordinate, a micrometre at creature scale); a ray passing farther off keeps its hits.
constexpr float kMovedMargin = 1e-4f;
constexpr float kMovedMarginOfSize = 1e-5f;

// Points per task of the parallel forgetting loop: a few box tests each, so many per task.
constexpr std::size_t kPointsPerTask = 256;

// Moved triangles per group with a box round them, tested before its members: consecutive
// triangles are neighbours on the skin (a quad's two, a cap's fan), so a ray that misses the
// group's box skips this many tests.
constexpr std::size_t kTrianglesPerGroup = 8;

enum : std::uint8_t { kUnknown, kOutside, kInside };

bool sameTriangles(const TriMesh& a, const TriMesh& b) {
  return a.triangles == b.triangles && a.positions.size() == b.positions.size();
}


// Whether p + t d, t >= 0, meets box b (a p inside b does).
bool rayMeets(const glm::vec3& p, const glm::vec3& d, const Aabb& b) {
  float t0 = 0, t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (p[a] < b.min[a] || p[a] > b.max[a]) return false;
      continue;
    }
    float ta = (b.min[a] - p[a]) / d[a], tb = (b.max[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

Aabb grownForRays(Aabb b) {
  const float size = std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                               std::fabs(b.max.y), std::fabs(b.max.z)});
  const glm::vec3 m(kMovedMargin + kMovedMarginOfSize * size);
  b.min -= m;
  b.max += m;
  return b;
}

bool insideRaysMeet(const glm::vec3& p, const Aabb& grown) {
  for (const glm::vec3& d : MeshQuery::insideDirections())
    if (rayMeets(p, d, grown)) return true;
  return false;
}

MovedTriangles::MovedTriangles(const TriMesh& before, const TriMesh& after) {
  if (!sameTriangles(before, after)) {
    all_ = true;
    return;
  }
  std::vector<bool> moved(after.positions.size());
  for (std::size_t v = 0; v < moved.size(); ++v) moved[v] = before.positions[v] != after.positions[v];
  for (const auto& t : after.triangles) {
    if (!moved[t[0]] && !moved[t[1]] && !moved[t[2]]) continue;
    Aabb b;
    for (std::uint32_t v : t) {
      b.extend(before.positions[v]);
      b.extend(after.positions[v]);
    }
    b = grownForRays(b);
    if (boxes_.size() % kTrianglesPerGroup == 0) groups_.emplace_back();
    groups_.back().extend(b);
    boxes_.push_back(b);
    around_.extend(b);
  }
}

bool MovedTriangles::reachedFrom(const glm::vec3& p) const {
  if (all_) return true;
  if (boxes_.empty()) return false;
  for (const glm::vec3& d : MeshQuery::insideDirections()) {
    if (!rayMeets(p, d, around_)) continue;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      if (!rayMeets(p, d, groups_[g])) continue;
      const std::size_t end = std::min(boxes_.size(), (g + 1) * kTrianglesPerGroup);
      for (std::size_t i = g * kTrianglesPerGroup; i < end; ++i)
        if (rayMeets(p, d, boxes_[i])) return true;
    }
  }
  return false;
}

void InsideCache::update(const TriMesh& mesh, const std::vector<glm::vec3>& points) {
  if (answer_.size() != points.size() || last_.triangles.empty()) {
    answer_.assign(points.size(), kUnknown);
  } else {
    const MovedTriangles moved(last_, mesh);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), kPointsPerTask),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          if (answer_[i] != kUnknown && moved.reachedFrom(points[i])) answer_[i] = kUnknown;
                      });
  }
  last_ = mesh;
}

bool InsideCache::inside(std::size_t i, const glm::vec3& p, const MeshQuery& query) {
  if (answer_[i] == kUnknown) answer_[i] = query.inside(p) ? kInside : kOutside;
  return answer_[i] == kInside;
}

}  // namespace bm
