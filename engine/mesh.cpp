#include "engine/mesh.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

glm::vec3 meanPoint(const std::vector<glm::vec3>& points) {
  glm::vec3 c(0);
  if (points.empty()) return c;
  for (const glm::vec3& p : points) c += p;
  return c / float(points.size());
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

std::vector<glm::vec3> vertexNormals(const QuadMesh& mesh) {
  std::vector<glm::vec3> n(mesh.positions.size(), glm::vec3(0.0f));
  for (const auto& q : mesh.quads) {
    const glm::vec3& a = mesh.positions[q[0]];
    const glm::vec3 fn = glm::cross(mesh.positions[q[1]] - a, mesh.positions[q[2]] - a) +
                         glm::cross(mesh.positions[q[2]] - a, mesh.positions[q[3]] - a);
    for (std::uint32_t v : q) n[v] += fn;
  }
  for (auto& v : n) {
    const float l = glm::length(v);
    if (l > 0.0f) v /= l;
  }
  return n;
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
