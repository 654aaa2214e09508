#include <catch2/catch.hpp>

#include <cmath>

#include "engine/mesh_checks.h"

using bm::QuadMesh;

namespace {

// Unit cube [0,1]^3 with CCW-from-outside quads.
QuadMesh cube() {
  QuadMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
  m.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

}  // namespace

TEST_CASE("a closed cube passes every topology check", "[mesh_checks]") {
  const QuadMesh m = cube();
  const auto topo = bm::checkQuadTopology(m);
  CHECK(topo.ok());
  CHECK(topo.boundaryEdges == 0);
  CHECK(topo.firstProblem.empty());
  CHECK(bm::boundaryLoops(m).empty());
  CHECK(bm::checkClosedExceptBorders(m, {}).ok());
  CHECK(bm::degenerateQuads(m).empty());
  CHECK(bm::enclosedVolume(m, {}) == Approx(1.0));
}

TEST_CASE("topology check finds bad faces, non-manifold and flipped edges", "[mesh_checks]") {
  SECTION("repeated and out-of-range vertices") {
    QuadMesh m = cube();
    m.quads.push_back({0, 0, 1, 2});
    m.quads.push_back({0, 1, 2, 99});
    const auto r = bm::checkQuadTopology(m);
    CHECK(r.badFaces == 2);
    CHECK_FALSE(r.ok());
    CHECK(r.firstProblem.find("quad 6") != std::string::npos);
  }
  SECTION("a flipped face") {
    QuadMesh m = cube();
    m.quads[0] = {0, 1, 3, 2};
    const auto r = bm::checkQuadTopology(m);
    CHECK(r.misorientedEdges == 4);
    CHECK_FALSE(r.ok());
  }
  SECTION("an edge in three faces") {
    QuadMesh m = cube();
    m.positions.push_back({0.5f, -1, 0});
    m.positions.push_back({0.5f, -1, 1});
    m.quads.push_back({0, 4, 9, 8});
    const auto r = bm::checkQuadTopology(m);
    CHECK(r.nonManifoldEdges == 1);
  }
  SECTION("unused vertices are counted but allowed") {
    QuadMesh m = cube();
    m.positions.push_back({5, 5, 5});
    const auto r = bm::checkQuadTopology(m);
    CHECK(r.unusedVertices == 1);
    CHECK(r.ok());
  }
}

TEST_CASE("an open box has one boundary loop, the given border closes it", "[mesh_checks]") {
  QuadMesh m = cube();
  m.quads.erase(m.quads.begin() + 1);  // remove the z = 1 face {4,5,7,6}
  const auto loops = bm::boundaryLoops(m);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].size() == 4);
  CHECK(loops[0].front() == 4);
  // The remaining faces run the hole opposite to the removed face: 4 -> 6 -> 7 -> 5.
  CHECK(loops[0] == std::vector<std::uint32_t>{4, 6, 7, 5});
  CHECK_FALSE(bm::checkClosedExceptBorders(m, {}).ok());
  CHECK(bm::checkClosedExceptBorders(m, {}).strayBoundaryEdges == 4);
  CHECK(bm::checkClosedExceptBorders(m, loops).ok());
  // Direction of the given border does not matter.
  CHECK(bm::checkClosedExceptBorders(m, {{5, 7, 6, 4}}).ok());
  // A border that is not on the boundary is reported.
  const auto bad = bm::checkClosedExceptBorders(m, {{0, 1, 3, 2}});
  CHECK(bad.borderEdgesNotOpen == 4);
  CHECK(bad.strayBoundaryEdges == 4);
  CHECK(bm::checkClosedExceptBorders(m, {{4, 6, 4}}).badBorders == 1);
  // Capped by a fan, the box is closed again with the full volume.
  const bm::TriMesh capped = bm::capBorders(m, loops);
  CHECK(capped.triangles.size() == 5 * 2 + 4);
  CHECK(bm::enclosedVolume(capped) == Approx(1.0));
  CHECK(bm::enclosedVolume(m, {{5, 7, 6, 4}}) == Approx(1.0));
}

TEST_CASE("degenerate and folded quads are found", "[mesh_checks]") {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0},
                 {5, 0, 0}};
  m.quads = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  CHECK(bm::degenerateQuads(m) == std::vector<std::uint32_t>{1});
  // Folded: the second triangle faces the other way (a bow-tie).
  m.quads = {{0, 1, 3, 2}};
  CHECK(bm::degenerateQuads(m) == std::vector<std::uint32_t>{0});
}

TEST_CASE("winding number tells inside from outside", "[mesh_checks]") {
  QuadMesh m = cube();
  const bm::TriMesh s = bm::capBorders(m, {});
  CHECK(bm::windingNumber(s, {0.5f, 0.5f, 0.5f}) == Approx(1.0).margin(1e-9));
  CHECK(bm::windingNumber(s, {1.5f, 0.5f, 0.5f}) == Approx(0.0).margin(1e-9));
  CHECK(bm::pointInside(s, {0.01f, 0.99f, 0.5f}));
  CHECK_FALSE(bm::pointInside(s, {-0.01f, 0.5f, 0.5f}));
  const auto out = bm::pointsOutside(s, {{0.5f, 0.5f, 0.5f}, {2, 2, 2}, {0.2f, 0.3f, 0.9f}});
  CHECK(out == std::vector<std::uint32_t>{1});
  // An open box with its hole capped by the fan behaves like the closed one.
  m.quads.erase(m.quads.begin() + 1);
  const bm::TriMesh open = bm::capBorders(m, bm::boundaryLoops(m));
  CHECK(bm::pointInside(open, {0.5f, 0.5f, 0.95f}));
  CHECK_FALSE(bm::pointInside(open, {0.5f, 0.5f, 1.05f}));
  // Without the cap the hole lets the winding number drop towards one half near it.
  const bm::TriMesh leaky = bm::capBorders(m, {});
  CHECK(bm::windingNumber(leaky, {0.5f, 0.5f, 0.95f}) < 0.9);
}

TEST_CASE("inverted orientation gives negative volume and winding", "[mesh_checks]") {
  QuadMesh m = cube();
  for (auto& q : m.quads) q = {q[0], q[3], q[2], q[1]};
  CHECK(bm::checkQuadTopology(m).ok());
  CHECK(bm::enclosedVolume(m, {}) == Approx(-1.0));
  const bm::TriMesh s = bm::capBorders(m, {});
  CHECK(bm::windingNumber(s, {0.5f, 0.5f, 0.5f}) == Approx(-1.0).margin(1e-9));
}
