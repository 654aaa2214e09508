#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/mesh_checks.h"
#include "engine/rules/spine_curve.h"
#include "engine/skin/extrude.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {
glm::vec3 centroid(const QuadMesh& m, const std::vector<std::uint32_t>& loop) {
  glm::vec3 c(0);
  for (std::uint32_t v : loop) c += m.positions[v];
  return c / static_cast<float>(loop.size());
}
glm::vec3 newell(const QuadMesh& m, const std::vector<std::uint32_t>& loop) {
  glm::vec3 n(0);
  for (std::size_t k = 0; k < loop.size(); ++k) n += glm::cross(m.positions[loop[k]], m.positions[loop[(k + 1) % loop.size()]]);
  return glm::normalize(n);
}
}  // namespace

TEST_CASE("extrusion along a straight curve adds rings at the existing spacing", "[skin][extrude]") {
  test::TubeSkin t = test::tube(0, 1, 5, 12, 0.2f);  // ring spacing 0.25
  const std::vector<std::uint32_t> border = t.end;
  const std::size_t nv = t.mesh.positions.size();
  const glm::vec3 n0 = newell(t.mesh, border);
  ExtrudeOptions o;
  o.inCentre = {0, 0, 2.0f};
  o.inNormal = {0, 0, -1};  // the in part faces back at us
  std::vector<std::vector<std::uint32_t>> rings;
  const ExtrudeStats s = extrudeBorder(t.mesh, border, std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 3}}, o, &rings);
  REQUIRE(s.error.empty());
  CHECK(s.ringsAdded == 4);
  CHECK(s.segmentLength == Approx(0.25f));
  CHECK(s.turnAngle == Approx(0).margin(1e-5));
  REQUIRE(rings.size() == 4);
  // New vertices at the end; the border keeps its indices and now sits at the far end.
  CHECK(t.mesh.positions.size() == nv + 4 * 12);
  CHECK(rings[0][0] == nv);
  CHECK(glm::length(centroid(t.mesh, border) - o.inCentre) < 1e-5f);
  CHECK(glm::dot(newell(t.mesh, border), n0) > 0.9999f);
  CHECK(checkQuadTopology(t.mesh).ok());
  CHECK(checkClosedExceptBorders(t.mesh, {t.start, border}).ok());
  CHECK(degenerateQuads(t.mesh).empty());
  for (int i = 0; i < 4; ++i) CHECK(centroid(t.mesh, rings[i]).z == Approx(1.0f + 0.25f * i));
  // Still the same surface orientation: the closed volume is positive and grew to a 2 m tube.
  const double v = enclosedVolume(t.mesh, {t.start, border});
  CHECK(v > 0);
  CHECK(v == Approx(2.0 * 0.5 * 12 * 0.04 * std::sin(6.2831853 / 12)).epsilon(0.01));
}

TEST_CASE("extrusion turns the border from the out normal to the in normal", "[skin][extrude]") {
  test::TubeSkin t = test::tube(0, 1, 5, 16, 0.15f);
  // A quarter bend: from (0,0,1) heading +Z to (0.8,0,1.8) heading +X.
  std::vector<glm::vec3> pts;
  for (int i = 0; i <= 32; ++i) {
    const float a = 1.5707963f * i / 32;
    pts.push_back({0.8f - 0.8f * std::cos(a), 0, 1 + 0.8f * std::sin(a)});
  }
  ExtrudeOptions o;
  o.inCentre = {0.8f, 0.02f, 1.8f};  // a little off the curve: spread over the rings
  o.inNormal = {-1, 0, 0};
  std::vector<std::vector<std::uint32_t>> rings;
  const float along = glm::dot(newell(t.mesh, t.end), glm::vec3(0, 0, 1));  // +-1 by the loop's direction
  const ExtrudeStats s = extrudeBorder(t.mesh, t.end, pts, o, &rings);
  REQUIRE(s.error.empty());
  CHECK(s.ringsAdded == static_cast<int>(std::lround(0.8 * 1.5707963 / 0.25)));
  CHECK(std::abs(s.turnAngle) == Approx(1.5707963f).epsilon(1e-3));
  CHECK(s.endOffset == Approx(0.02f).margin(1e-3));
  CHECK(glm::length(centroid(t.mesh, t.end) - o.inCentre) < 1e-4f);
  CHECK(glm::dot(newell(t.mesh, t.end), glm::vec3(1, 0, 0)) == Approx(along).margin(1e-3));
  CHECK(checkQuadTopology(t.mesh).ok());
  CHECK(checkClosedExceptBorders(t.mesh, {t.start, t.end}).ok());
  CHECK(degenerateQuads(t.mesh).empty());
  CHECK(test::finite(t.mesh));
  // The border's dorsal vertex stays dorsal: loop[0] is still the top of the ring.
  const glm::vec3 c = centroid(t.mesh, t.end);
  CHECK(t.mesh.positions[t.end[0]].y - c.y == Approx(0.15f).margin(1e-3));
}

TEST_CASE("extrusion along a spine curve and a too-short extrusion", "[skin][extrude]") {
  test::TubeSkin t = test::tube(0, 1, 5, 12, 0.2f);
  const SpineCurve curve({{0, 0.1f, 0.2f}, {0, 0.1f, 1.0f}, {0, 0.12f, 1.6f}, {0, 0.1f, 2.2f}});
  ExtrudeOptions o;
  o.inCentre = {0, 0, 1.5f};
  o.inNormal = {0, 0, -1};
  const ExtrudeStats s = extrudeBorder(t.mesh, t.end, curve, curve.lengthAtPoint(1), o);
  REQUIRE(s.error.empty());
  CHECK(s.ringsAdded == 2);
  CHECK(glm::length(centroid(t.mesh, t.end) - o.inCentre) < 1e-3f);

  test::TubeSkin u = test::tube(0, 1, 5, 12, 0.2f);
  const QuadMesh before = u.mesh;
  o.inCentre = {0, 0, 1.05f};
  const ExtrudeStats none = extrudeBorder(u.mesh, u.end, std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 2}}, o);
  CHECK(none.error.empty());
  CHECK(none.ringsAdded == 0);
  CHECK(u.mesh.positions == before.positions);
  CHECK_FALSE(extrudeBorder(u.mesh, {0, 1}, std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 2}}, o).error.empty());
}

TEST_CASE("shortening pulls the border back without folding", "[skin][extrude]") {
  test::TubeSkin t = test::tube(0, 1, 11, 12, 0.2f);  // spacing 0.1
  const std::size_t nv = t.mesh.positions.size();
  const std::size_t nq = t.mesh.quads.size();
  ShortenOptions o;
  o.inCentre = {0, 0.01f, 0.75f};  // 0.25 back: deeper than two rings
  o.inNormal = {0, 0, -1};
  const ShortenStats s = shortenBorder(t.mesh, t.end, o);
  REQUIRE(s.error.empty());
  CHECK(s.distance == Approx(0.2502f).epsilon(1e-3));
  CHECK(s.region >= 3 * s.distance);
  CHECK(t.mesh.positions.size() == nv);
  CHECK(t.mesh.quads.size() == nq);
  CHECK(glm::length(centroid(t.mesh, t.end) - o.inCentre) < 1e-5f);
  // Rings stay in order along the axis with a gap of at least half the old spacing.
  for (std::size_t r = 0; r + 1 < t.rings.size(); ++r)
    CHECK(centroid(t.mesh, t.rings[r + 1]).z - centroid(t.mesh, t.rings[r]).z > 0.05f - 1e-4f);
  CHECK(degenerateQuads(t.mesh).empty());
  CHECK(centroid(t.mesh, t.start).z == Approx(0).margin(1e-6));  // far end untouched
}
