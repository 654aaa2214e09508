// The UV unwrap (engine/skin/uv_unwrap.h) on shapes whose best layout is known: an open tube
// unrolls to a rectangle with one seam, a closed capsule still lays out flat without overlap, and
// two parts never share UV space.
#include <catch2/catch.hpp>

#include <set>

#include "engine/skin/merge.h"
#include "engine/skin/uv_unwrap.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

std::vector<std::array<std::uint32_t, 3>> uvTriangles(const UvLayout& l) {
  std::vector<std::array<std::uint32_t, 3>> t;
  for (const auto& q : l.quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

void checkInvariants(const QuadMesh& mesh, const UvLayout& l) {
  REQUIRE(l.quads.size() == mesh.quads.size());
  for (const glm::vec2& u : l.uvs) CHECK((u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1));
  CHECK(overlappingUvTriangles(l.uvs, uvTriangles(l)).empty());
  CHECK(measureUvDistortion(mesh, l).flipped == 0);
}

}  // namespace

TEST_CASE("an open tube unrolls to one island cut once along its length, nearly without distortion", "[uv]") {
  const test::TubeSkin t = test::tube(0.0f, 1.0f, 9, 16, 0.15f);
  const std::vector<MergedGroup> groups{{"Tube", 0, std::uint32_t(t.mesh.quads.size())}};
  const UvLayout l = unwrapGroups(t.mesh, groups);
  checkInvariants(t.mesh, l);
  REQUIRE(l.islands.size() == 1);
  CHECK(l.islands[0].cuts == 0);
  CHECK(l.splits == 0);
  CHECK(l.uvs.size() == t.mesh.positions.size() + 9);  // one seam: each ring's vertex on it twice
  const UvDistortion d = measureUvDistortion(t.mesh, l);
  CHECK(d.angleP95 < 1.05);
  CHECK(d.areaP5 > 0.95);
  CHECK(d.areaP95 < 1.05);
}

TEST_CASE("a closed capsule is cut open and laid flat without overlap", "[uv]") {
  test::TubeSkin t = test::tube(0.0f, 0.6f, 7, 16, 0.15f);
  capWithQuads(t.mesh);  // both ends closed with 4 x 4 grids: a closed surface, no border
  const std::vector<MergedGroup> groups{{"Capsule", 0, std::uint32_t(t.mesh.quads.size())}};
  const UvLayout l = unwrapGroups(t.mesh, groups);
  checkInvariants(t.mesh, l);
  CHECK_FALSE(l.islands.empty());
  const UvDistortion d = measureUvDistortion(t.mesh, l);
  // One island with three seams added, its flat caps' corners the hardest to lay flat (measured:
  // angle p95 1.59, area p5 0.74, p95 1.23).
  CHECK(l.islands.size() == 1);
  CHECK(d.angleP95 < 1.7);
  CHECK(d.areaP5 > 0.65);
  CHECK(d.areaP95 < 1.35);
}

TEST_CASE("two parts get islands of their own, at one texel density, the same layout every time", "[uv]") {
  test::TubeSkin a = test::tube(0.0f, 1.0f, 9, 16, 0.15f), b = test::tube(1.0f, 1.5f, 5, 16, 0.05f);
  QuadMesh both = a.mesh;
  const std::uint32_t offset = std::uint32_t(both.positions.size());
  both.positions.insert(both.positions.end(), b.mesh.positions.begin(), b.mesh.positions.end());
  for (auto q : b.mesh.quads) {
    for (auto& v : q) v += offset;
    both.quads.push_back(q);
  }
  const std::vector<MergedGroup> groups{{"A", 0, std::uint32_t(a.mesh.quads.size())},
                                        {"B", std::uint32_t(a.mesh.quads.size()), std::uint32_t(b.mesh.quads.size())}};
  const UvLayout l = unwrapGroups(both, groups);
  checkInvariants(both, l);
  REQUIRE(l.islands.size() == 2);
  std::set<std::uint32_t> uvsOf[2];
  for (std::size_t q = 0; q < both.quads.size(); ++q)
    for (std::uint32_t t : l.quads[q]) uvsOf[q < a.mesh.quads.size() ? 0 : 1].insert(t);
  for (std::uint32_t t : uvsOf[0]) CHECK(uvsOf[1].count(t) == 0);
  // One density: sizes kept across both parts, not only within each.
  const UvDistortion d = measureUvDistortion(both, l);
  CHECK(d.areaP5 > 0.9);
  CHECK(d.areaP95 < 1.1);
  const UvLayout again = unwrapGroups(both, groups);
  CHECK(again.uvs == l.uvs);
  CHECK(again.quads == l.quads);
}
