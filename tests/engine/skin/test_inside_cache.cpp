// The enclosure's inside answers kept across small moves (engine/skin/inside_cache.h): after any
// move of a few vertices (a cap's centre with them when a border vertex moves), every kept
// answer is the one a fresh MeshQuery::inside gives on the moved mesh.
#include <catch2/catch.hpp>

#include <random>

#include "engine/mesh_checks.h"
#include "engine/query/mesh_query.h"
#include "engine/skin/inside_cache.h"
#include "skin_fixtures.h"

using namespace bm;

namespace {

// Points in and round a tube of radius 0.1 m from z = 0 to 1 m.
std::vector<glm::vec3> pointsRound(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> xy(-0.2f, 0.2f), z(-0.2f, 1.2f);
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) p.push_back({xy(rng), xy(rng), z(rng)});
  return p;
}

}  // namespace

TEST_CASE("kept inside answers equal fresh ones after small moves of a closed tube", "[skin][inside_cache]") {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    test::TubeSkin t = test::tube(0.0f, 1.0f, 12, 16, 0.1f);
    const BorderLoops loops{t.start, t.end};
    const std::vector<glm::vec3> points = pointsRound(rng, 600);
    InsideCache cache;
    std::uniform_int_distribution<std::size_t> vertex(0, t.mesh.positions.size() - 1);
    std::uniform_real_distribution<float> push(-0.06f, 0.06f);
    for (int round = 0; round < 6; ++round) {
      const TriMesh closed = capBorders(t.mesh, loops);
      const auto query = MeshQuery::build(closed);
      REQUIRE(query);
      cache.update(closed, points);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const bool fresh = query->inside(points[i]);
        INFO("trial " << trial << " round " << round << " point " << i);
        REQUIRE(cache.inside(i, points[i], *query) == fresh);
      }
      // The next round's move: a few vertices (border ones too), the way a round pushes quads.
      for (int k = 0; k < 4; ++k) t.mesh.positions[vertex(rng)] += glm::vec3(push(rng), push(rng), push(rng));
    }
  }
}

TEST_CASE("only points whose rays pass near a moved triangle are reached", "[skin][inside_cache]") {
  test::TubeSkin t = test::tube(0.0f, 1.0f, 12, 16, 0.1f);
  const BorderLoops loops{t.start, t.end};
  const TriMesh before = capBorders(t.mesh, loops);
  t.mesh.positions[t.rings[6][0]] += glm::vec3(0.01f, 0, 0);  // one vertex mid-tube
  const TriMesh after = capBorders(t.mesh, loops);
  const MovedTriangles moved(before, after);
  CHECK(moved.reachedFrom(after.positions[t.rings[6][0]]));  // on the moved triangles
  CHECK_FALSE(moved.reachedFrom({0.0f, 0.0f, -5.0f}));        // far below: its rays go nowhere near
  CHECK_FALSE(MovedTriangles(before, before).reachedFrom(after.positions[t.rings[6][0]]));
  TriMesh other = after;
  other.triangles.pop_back();
  CHECK(MovedTriangles(before, other).reachedFrom({0.0f, 0.0f, -5.0f}));  // other triangles: every point
}
