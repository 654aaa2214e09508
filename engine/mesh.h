// Plain mesh containers shared by every layer. Topology and positions only; derived data
// (normals, BVHs, GPU buffers) lives in caches keyed on `version` (style.md habit 4).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace bm {

// Skin: all quads, counter-clockwise seen from outside. Vertex indices are stable: sidecars
// name border vertices by index, so nothing here ever renumbers vertices.
struct QuadMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::uint64_t version = 0;  // bump on every change to positions or quads
};

// Bones: triangles, counter-clockwise seen from outside.
struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::uint64_t version = 0;
};

struct Aabb {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  void extend(const glm::vec3& p);
  void extend(const Aabb& b);
  bool empty() const { return min.x > max.x; }
  glm::vec3 centre() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
};

Aabb bounds(const std::vector<glm::vec3>& points);
// The mean of the points (their centroid); the origin when there are none.
glm::vec3 meanPoint(const std::vector<glm::vec3>& points);

// Splits each quad (a,b,c,d) into (a,b,c) and (a,c,d): the convention every exporter and the
// glTF part files use, so that quads can be rebuilt from consecutive triangle pairs.
TriMesh triangulate(const QuadMesh& m);

// Unit area-weighted vertex normals (each quad's normal from its two triangles); zero for an
// unused vertex. O(V + F).
std::vector<glm::vec3> vertexNormals(const QuadMesh& m);

// Mirrors across the sagittal plane (x -> -x) and reverses each face so it still faces out.
// Vertex i of the result is the mirror of vertex i of the input.
QuadMesh mirrored(const QuadMesh& m);
TriMesh mirrored(const TriMesh& m);

}  // namespace bm
