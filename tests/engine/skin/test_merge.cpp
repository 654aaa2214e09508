#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/mesh_checks.h"
#include "engine/skin/merge.h"
#include "engine/skin/seam.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

TEST_CASE("merging welds seam pairs and keeps every other vertex and quad", "[skin][merge]") {
  test::TubeSkin a = test::tube(0, 1, 5, 12, 0.2f), b = test::tube(1, 2, 4, 12, 0.2f);
  SeamPairing p = pairBorders(a.mesh, a.end, b.mesh, b.start);
  REQUIRE(p.ok());
  std::vector<Weld> welds;
  appendWelds(welds, 0, 1, p.pairs);
  const MergedSurface m = mergeParts({{"Neck", &a.mesh}, {"Chest", &b.mesh}}, welds);
  REQUIRE(m.ok());
  CHECK(m.mesh.positions.size() == a.mesh.positions.size() + b.mesh.positions.size() - 12);
  CHECK(m.mesh.quads.size() == a.mesh.quads.size() + b.mesh.quads.size());
  CHECK(m.weldedVertices == 12);
  CHECK(m.droppedQuads == 0);
  REQUIRE(m.groups.size() == 2);
  CHECK(m.groups[0].name == "Neck");
  CHECK(m.groups[0].firstQuad == 0);
  CHECK(m.groups[1].firstQuad == a.mesh.quads.size());
  CHECK(m.groups[1].quadCount == b.mesh.quads.size());
  CHECK(checkQuadTopology(m.mesh).ok());
  // Only the two far ends stay open.
  BorderLoops ends = {std::vector<std::uint32_t>(), std::vector<std::uint32_t>()};
  for (std::uint32_t v : a.start) ends[0].push_back(m.vertexOf[0][v]);
  for (std::uint32_t v : b.end) ends[1].push_back(m.vertexOf[1][v]);
  CHECK(checkClosedExceptBorders(m.mesh, ends).ok());
  for (const SeamPair& pr : p.pairs) CHECK(m.vertexOf[0][pr.out] == m.vertexOf[1][pr.in]);
}

TEST_CASE("caps close open borders with quads where the loop allows", "[skin][merge]") {
  const int K = GENERATE(8, 12, 10, 6);  // 4n: grid caps; other even counts: strips
  QuadMesh m;
  const int rings = 5;
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < K; ++k) {
      const float a = 6.2831853f * static_cast<float>(k) / static_cast<float>(K);
      m.positions.push_back({0.2f * std::sin(a), 0.2f * std::cos(a), static_cast<float>(r) * 0.25f});
    }
  const auto v = [&](int rr, int kk) { return static_cast<std::uint32_t>(rr * K + (kk % K)); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < K; ++k) m.quads.push_back({v(r, k), v(r + 1, k), v(r + 1, k + 1), v(r, k + 1)});
  REQUIRE(enclosedVolume(m, boundaryLoops(m)) > 0);  // faces point out
  const std::size_t quadsBefore = m.quads.size();
  const CapStats s = capWithQuads(m);
  CHECK(s.loops == 2);
  CHECK(s.leftOpen == 0);
  CHECK(s.quadCaps + s.stripCaps == 2);
  CHECK(m.quads.size() > quadsBefore);
  CHECK(checkQuadTopology(m).ok());
  CHECK(boundaryLoops(m).empty());
  CHECK(degenerateQuads(m).empty());
  const double vol = enclosedVolume(triangulate(m));
  const double prism = 0.5 * K * 0.04 * std::sin(6.2831853 / K) * 1.0;  // K-gon area x length
  CHECK(vol == Approx(prism).epsilon(0.01));
}

TEST_CASE("closed triangles fan whatever is still open", "[skin][merge]") {
  test::TubeSkin t = test::tube(0, 1, 4, 12, 0.2f);
  CapStats s;
  const TriMesh closed = closedTriangles(t.mesh, &s);
  CHECK(s.fanCaps == 2);
  CHECK(closed.triangles.size() == t.mesh.quads.size() * 2 + 24);
  CHECK(enclosedVolume(closed) > 0);
}

TEST_CASE("merging rejects bad welds", "[skin][merge]") {
  test::TubeSkin a = test::tube(0, 1, 3, 8, 0.2f);
  CHECK_FALSE(mergeParts({{"A", &a.mesh}}, {{0, 0, 1, 0}}).ok());
  CHECK_FALSE(mergeParts({{"A", nullptr}}, {}).ok());
}
