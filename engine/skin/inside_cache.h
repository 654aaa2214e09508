// Inside answers kept across small moves of a closed surface (beyond the thesis; for the rounds
// of the enclosure, engine/skin/enclose_bones.h, which test the same bone vertices against skins
// that move a few quads between rounds).
//
// MeshQuery::inside(p) counts the crossings of the rays from p along MeshQuery::insideDirections().
// Between two versions of one closed mesh with the same triangles, its answer for p can change
// only if one of those rays meets a triangle that moved (where it was or where it is): every
// other hit is the same triangle at the same place. So only the points whose rays come near a
// moved triangle are tested again, and every answer is the one a fresh test would give.
//
// Cost per update O(T + P * M) for the mesh's T triangles, P points and the M moved triangles a
// point's rays pass near (most points' rays miss the box round all of them: one box test).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/mesh.h"
#include "engine/query/mesh_query.h"

namespace bm {

// `b` grown by the margin within which a ray may still meet a triangle inside it (float rounding).
Aabb grownForRays(Aabb b);
// Whether a ray of MeshQuery::inside from p meets `grown` (a box from grownForRays). When none
// does, no ray meets a triangle inside it: p is outside that mesh by parity, no rays needed.
bool insideRaysMeet(const glm::vec3& p, const Aabb& grown);

// The triangles of `after` that moved from `before` (the same triangles, vertex for vertex).
class MovedTriangles {
 public:
  MovedTriangles(const TriMesh& before, const TriMesh& after);
  // Whether a ray of MeshQuery::inside from p could meet a moved triangle, where it was or is
  // (always true when the two meshes do not have the same triangles).
  bool reachedFrom(const glm::vec3& p) const;

 private:
  bool all_ = false;
  Aabb around_;              // of every box below
  std::vector<Aabb> boxes_;  // each moved triangle's old and new corners, grown by a margin
  std::vector<Aabb> groups_;  // round each run of kTrianglesPerGroup boxes
};

// The inside answers of a fixed list of points against one closed mesh as it changes.
class InsideCache {
 public:
  // Forgets the answers that `mesh` (the closed mesh the next answers are for) may have changed.
  // `points` are the cache's points, the same list at every call.
  void update(const TriMesh& mesh, const std::vector<glm::vec3>& points);
  // Whether points[i] lies inside: the kept answer, else `query`'s (built from the mesh of the
  // last update). Safe to call from several threads for different i.
  bool inside(std::size_t i, const glm::vec3& p, const MeshQuery& query);

 private:
  TriMesh last_;
  std::vector<std::uint8_t> answer_;  // per point: unknown, outside or inside
};

}  // namespace bm
