#include "engine/mesh.h"

#include <glm/common.hpp>

namespace bm {

void Aabb::extend(const glm::vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Aabb::extend(const Aabb& b) {
  if (b.empty()) return;
  extend(b.min);
  extend(b.max);
}

Aabb bounds(const std::vector<glm::vec3>& points) {
  Aabb b;
  for (const glm::vec3& p : points) b.extend(p);
  return b;
}

TriMesh triangulate(const QuadMesh& m) {
  TriMesh t;
  t.positions = m.positions;
  t.triangles.reserve(m.quads.size() * 2);
  for (const auto& q : m.quads) {
    t.triangles.push_back({q[0], q[1], q[2]});
    t.triangles.push_back({q[0], q[2], q[3]});
  }
  t.version = m.version;
  return t;
}

QuadMesh mirrored(const QuadMesh& m) {
  QuadMesh r;
  r.positions.reserve(m.positions.size());
  for (const glm::vec3& p : m.positions) r.positions.push_back({-p.x, p.y, p.z});
  r.quads.reserve(m.quads.size());
  // Reverse the winding but keep the first vertex first, so the triangulation convention holds.
  for (const auto& q : m.quads) r.quads.push_back({q[0], q[3], q[2], q[1]});
  return r;
}

TriMesh mirrored(const TriMesh& m) {
  TriMesh r;
  r.positions.reserve(m.positions.size());
  for (const glm::vec3& p : m.positions) r.positions.push_back({-p.x, p.y, p.z});
  r.triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles) r.triangles.push_back({t[0], t[2], t[1]});
  return r;
}

}  // namespace bm
