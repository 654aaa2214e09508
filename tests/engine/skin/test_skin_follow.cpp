#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "engine/skin/skin_follow.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

TEST_CASE("skin follows a translated bone exactly", "[skin][follow]") {
  test::TubeSkin t = test::tube(0, 1, 6, 12, 0.2f);
  const TriMesh ref = test::rod(-0.1f, 1.1f, 0.05f);
  TriMesh cur = ref;
  const glm::vec3 shift(0.03f, -0.02f, 0.4f);
  for (auto& p : cur.positions) p += shift;
  const QuadMesh before = t.mesh;
  SkinFollowStats s = followBones(t.mesh, {&ref}, {&cur});
  REQUIRE(s.error.empty());
  CHECK(s.verticesMoved == static_cast<int>(before.positions.size()));
  CHECK(s.maxDisplacement == Approx(glm::length(shift)).epsilon(1e-4));
  for (std::size_t v = 0; v < before.positions.size(); ++v)
    CHECK(glm::length(t.mesh.positions[v] - before.positions[v] - shift) < 1e-5f);
  CHECK(t.mesh.version == before.version + 1);
}

TEST_CASE("each vertex follows the bone it is closest to", "[skin][follow]") {
  // Two bones side by side; only the second one moves.
  test::TubeSkin a = test::tube(0, 1, 5, 8, 0.1f, -0.5f);
  test::TubeSkin b = test::tube(0, 1, 5, 8, 0.1f, 0.5f);
  QuadMesh skin = a.mesh;
  const std::uint32_t offset = static_cast<std::uint32_t>(skin.positions.size());
  for (const auto& p : b.mesh.positions) skin.positions.push_back(p);
  TriMesh boneA = test::rod(0, 1, 0.02f), boneB = boneA;
  for (auto& p : boneA.positions) p.x -= 0.5f;
  for (auto& p : boneB.positions) p.x += 0.5f;
  TriMesh movedB = boneB;
  for (auto& p : movedB.positions) p.y += 0.25f;
  const QuadMesh before = skin;
  SkinFollowStats s = followBones(skin, {&boneA, &boneB}, {&boneA, &movedB});
  REQUIRE(s.error.empty());
  CHECK(s.verticesMoved == static_cast<int>(b.mesh.positions.size()));
  for (std::uint32_t v = 0; v < offset; ++v) CHECK(skin.positions[v] == before.positions[v]);
  for (std::uint32_t v = offset; v < skin.positions.size(); ++v)
    CHECK(skin.positions[v].y == Approx(before.positions[v].y + 0.25f).margin(1e-5));
}

TEST_CASE("a stretched bone drags its skin by position only", "[skin][follow]") {
  test::TubeSkin t = test::tube(0, 1, 11, 8, 0.15f);
  const TriMesh ref = test::rod(0, 1, 0.04f, 4);
  TriMesh cur = ref;
  for (auto& p : cur.positions) p.z *= 1.5f;  // stretch along the shaft
  const QuadMesh before = t.mesh;
  SkinFollowStats s = followBones(t.mesh, {&ref}, {&cur});
  REQUIRE(s.error.empty());
  for (std::size_t v = 0; v < before.positions.size(); ++v) {
    CHECK(t.mesh.positions[v].z == Approx(before.positions[v].z * 1.5f).margin(1e-4));
    // No radial change: the stretch only moved anchors along the shaft.
    CHECK(t.mesh.positions[v].x == Approx(before.positions[v].x).margin(1e-5));
  }
}

TEST_CASE("static vertices stay and rigid borders keep their shape", "[skin][follow]") {
  test::TubeSkin t = test::tube(0, 1, 6, 12, 0.2f);
  const TriMesh ref = test::rod(0, 1, 0.05f, 5);
  TriMesh cur = ref;
  // Bend: the far end's bone vertices move sideways in proportion to z.
  for (auto& p : cur.positions) p.x += 0.3f * p.z * p.z;
  const QuadMesh before = t.mesh;
  SkinFollowOptions o;
  o.staticVertices = t.start;
  o.rigidBorders = {t.end};
  SkinFollowStats s = followBones(t.mesh, {&ref}, {&cur}, o);
  REQUIRE(s.error.empty());
  for (std::uint32_t v : t.start) CHECK(t.mesh.positions[v] == before.positions[v]);
  const glm::vec3 d0 = t.mesh.positions[t.end[0]] - before.positions[t.end[0]];
  CHECK(glm::length(d0) > 0.1f);
  for (std::uint32_t v : t.end) CHECK(glm::length(t.mesh.positions[v] - before.positions[v] - d0) < 1e-6f);
  CHECK(glm::length(d0) == Approx(s.maxDisplacement));
}

TEST_CASE("skin follow refuses bone lists that do not match, moving nothing", "[skin][follow]") {
  test::TubeSkin t = test::tube(0, 1, 4, 8, 0.2f);
  const TriMesh ref = test::rod(0, 1, 0.05f, 2);
  const TriMesh other = test::rod(0, 1, 0.05f, 3);
  const QuadMesh before = t.mesh;
  CHECK_FALSE(followBones(t.mesh, {&ref}, {&other}).error.empty());
  CHECK_FALSE(followBones(t.mesh, {&ref}, {}).error.empty());
  SkinFollowOptions o;
  o.staticVertices = {9999};
  CHECK_FALSE(followBones(t.mesh, {&ref}, {&ref}, o).error.empty());
  CHECK(t.mesh.positions == before.positions);
}

TEST_CASE("skin follow binding respects the bind distance and is deterministic", "[skin][follow]") {
  test::TubeSkin t = test::tube(0, 1, 8, 16, 0.2f);
  const TriMesh ref = test::rod(0.4f, 0.6f, 0.05f);
  const SkinBinding near = bindSkin(t.mesh.positions, {&ref}, 0.25f);
  REQUIRE(near.ok());
  int bound = 0;
  for (const auto& a : near.anchors) bound += a.bound ? 1 : 0;
  CHECK(bound > 0);
  CHECK(bound < static_cast<int>(t.mesh.positions.size()));
  const SkinBinding again = bindSkin(t.mesh.positions, {&ref}, 0.25f);
  for (std::size_t v = 0; v < near.anchors.size(); ++v) {
    CHECK(near.anchors[v].triangle == again.anchors[v].triangle);
    CHECK(near.anchors[v].barycentric == again.anchors[v].barycentric);
  }
}
