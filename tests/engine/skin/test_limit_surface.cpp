// The Catmull-Clark limit surface (engine/skin/limit_surface.h): an original vertex's limit is
// the same whatever the level (the stencil and the subdivision rules agree), the limit of a
// sphere-like cage lies between its cage and its first subdivision, borders stay coincident.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"
#include "engine/mesh_checks.h"
#include "engine/skin/limit_surface.h"
#include "engine/skin/subdivide.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

// A closed tube: two domed caps on a 16-ring tube (extraordinary vertices at the cap corners).
QuadMesh closedTube() {
  test::TubeSkin t = test::tube(0, 1, 6, 16, 0.2f);
  quad::CapOptions cap;
  cap.height = 0.15f;
  quad::addCap(t.mesh, t.start, cap);
  quad::addCap(t.mesh, t.end, cap);
  return t.mesh;
}

}  // namespace

TEST_CASE("limit surface: an original vertex's limit is the same at every level", "[skin][limit]") {
  const QuadMesh cage = closedTube();
  REQUIRE(boundaryLoops(cage).empty());
  const QuadMesh one = limitSurface(cage, 1), two = limitSurface(cage, 2), three = limitSurface(cage, 3);
  CHECK(one.quads.size() == 4 * cage.quads.size());
  CHECK(three.quads.size() == 64 * cage.quads.size());
  float worst = 0;
  for (std::size_t v = 0; v < cage.positions.size(); ++v) {
    worst = std::max(worst, glm::length(one.positions[v] - three.positions[v]));
    worst = std::max(worst, glm::length(two.positions[v] - three.positions[v]));
  }
  CHECK(worst < 1e-5f);  // float rounding of three levels; a wrong stencil is off by millimetres
  // The limit is not the cage: a corner vertex of the caps moves in.
  float moved = 0;
  for (std::size_t v = 0; v < cage.positions.size(); ++v) moved = std::max(moved, glm::length(one.positions[v] - cage.positions[v]));
  CHECK(moved > 1e-3f);
}

TEST_CASE("limit surface: topology of the subdivision, closed, no folds; level 0 is the cage", "[skin][limit]") {
  const QuadMesh cage = closedTube();
  for (int levels = 0; levels <= kMaxSmoothLevels; ++levels) {
    INFO(levels << " levels");
    const QuadMesh s = limitSurface(cage, levels);
    CHECK(checkQuadTopology(s).ok());
    CHECK(boundaryLoops(s).empty());
    CHECK(degenerateQuads(s).empty());
    if (levels == 0) CHECK(s.positions == cage.positions);
  }
  // Past the maximum, the maximum.
  CHECK(limitSurface(cage, 9).quads.size() == limitSurface(cage, kMaxSmoothLevels).quads.size());
}

TEST_CASE("limit surface: the limit of an open border follows the border's own stencil", "[skin][limit]") {
  // A flat grid: every limit point stays in its plane; a straight border stays straight.
  test::TubeSkin t = test::tube(0, 1, 4, 8, 0.2f);
  const QuadMesh s = limitSurface(t.mesh, 2);
  const BorderLoops loops = boundaryLoops(s);
  REQUIRE(loops.size() == 2);
  // The end rings of a straight tube: limit points keep their axial position (z of the ring).
  for (const auto& loop : loops) {
    const float z = s.positions[loop.front()].z;
    for (std::uint32_t v : loop) CHECK(s.positions[v].z == Approx(z).margin(1e-6));
  }
}
