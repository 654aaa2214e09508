// Spatial queries on triangle meshes, backed by Embree (architecture.md, "Spatial queries").
// Nothing else in the project includes Embree.
//
// A MeshQuery is an immutable BVH over a snapshot of one or more triangle meshes ("geometries",
// numbered in the order given). Build it once per mesh version; query it from any number of
// threads at once.
//
// Costs: build O(n log n) in the triangle count; each closest-point or ray query O(log n)
// expected. Batch functions run in parallel (TBB) and return results in input order, identical
// to a serial loop.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm {

// Embree asserts (ray.valid()) on a ray whose origin or direction is past about 1.8e18 or not a
// number; inputs past this limit are refused here instead: build() fails naming the vertex,
// closest() finds nothing and intersect() hits nothing. Far beyond any creature (metres).
inline constexpr float kMaxQueryCoordinate = 1e15f;

struct MeshQueryInput {
  const std::vector<glm::vec3>* positions = nullptr;
  const std::vector<std::array<std::uint32_t, 3>>* triangles = nullptr;
};

struct ClosestPoint {
  bool found = false;
  std::uint32_t geometry = 0;
  std::uint32_t triangle = 0;
  glm::vec3 barycentric{0};  // weights of the triangle's vertices 0, 1, 2; they sum to 1
  glm::vec3 point{0};
  float distance = std::numeric_limits<float>::infinity();
};

struct RayHit {
  bool hit = false;
  std::uint32_t geometry = 0;
  std::uint32_t triangle = 0;
  float t = 0;              // distance along the (unit) direction
  glm::vec3 point{0};
  glm::vec3 normal{0};      // geometric, unit, on the side of the triangle's CCW front
};

class MeshQuery {
 public:
  // Copies the positions and triangles it needs, so the inputs may change afterwards.
  // Returns null and sets `error` when Embree fails (out of memory), an index is out of range
  // or a vertex is not finite or beyond kMaxQueryCoordinate.
  static std::unique_ptr<MeshQuery> build(const std::vector<MeshQueryInput>& geometries,
                                          std::string* error = nullptr);
  static std::unique_ptr<MeshQuery> build(const TriMesh& mesh, std::string* error = nullptr);
  ~MeshQuery();
  MeshQuery(const MeshQuery&) = delete;
  MeshQuery& operator=(const MeshQuery&) = delete;

  // The closest point on any triangle within `maxDistance` of p (found = false if none, and for
  // a p or maxDistance that is not a number or beyond kMaxQueryCoordinate).
  ClosestPoint closest(const glm::vec3& p,
                       float maxDistance = std::numeric_limits<float>::infinity()) const;
  std::vector<ClosestPoint> closest(const std::vector<glm::vec3>& points,
                                    float maxDistance = std::numeric_limits<float>::infinity()) const;

  // The first hit along origin + t * direction for t in [tNear, tFar]; direction need not be unit.
  // No hit for an origin or direction not finite or beyond kMaxQueryCoordinate, or a t range
  // that is not a number.
  RayHit intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear = 0,
                   float tFar = std::numeric_limits<float>::infinity()) const;

  // Whether p lies inside the closed, consistently oriented surface: a nonzero winding along
  // three fixed ray directions, majority vote (robust to a ray grazing an edge). Where the
  // surface overlaps itself (a fold of skin) a point under both layers is inside, which the
  // parity of crossings would call outside.
  bool inside(const glm::vec3& p) const;
  // The three unit directions inside() casts its rays along from p (t >= 0): its answer for p
  // depends only on the triangles these rays meet.
  static const std::array<glm::vec3, 3>& insideDirections();

  // How many times the ray origin + t * direction, t >= 0, crosses the surface: every hit, in one
  // traversal, hits at one point (an edge, a vertex) counted once. The same count as restarting
  // a first-hit query just past each hit (crossingsByRestart), which it falls back to for a ray
  // through more than 64 layers.
  int crossings(const glm::vec3& origin, const glm::vec3& direction) const;
  int crossingsByRestart(const glm::vec3& origin, const glm::vec3& direction) const;
  // The same ray's crossings signed by the way each faces it (+1 one way, -1 the other, one sign
  // for the whole surface): 0 where the ray starts outside, +-1 (or more where the surface
  // overlaps itself) where it starts inside.
  int winding(const glm::vec3& origin, const glm::vec3& direction) const;

  std::size_t geometryCount() const { return geometries_.size(); }

 private:
  MeshQuery() = default;
  struct RayCount {
    int crossings = 0, winding = 0;
  };
  RayCount countAlong(const glm::vec3& origin, const glm::vec3& direction) const;
  RayCount countByRestart(const glm::vec3& origin, const glm::vec3& direction) const;
  struct Geometry {
    std::vector<glm::vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
  };
  std::vector<Geometry> geometries_;
  void* scene_ = nullptr;  // RTCScene
  friend struct MeshQueryAccess;
};

// The closest point on triangle (a, b, c) to p, with its barycentric weights (Ericson,
// "Real-Time Collision Detection", 5.1.5).
glm::vec3 closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                 const glm::vec3& c, glm::vec3* barycentric);

}  // namespace bm
