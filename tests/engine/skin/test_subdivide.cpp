// Catmull-Clark subdivision of part skins (engine/skin/subdivide.h): topology, kept indices,
// remapped borders, coincident seams, volume, determinism, mirrored parts.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"
#include "engine/mesh_checks.h"
#include "engine/skin/subdivide.h"
#include "tests/data/fixture_box.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

// A closed-at-one-end tube: a cap (with its extraordinary vertices) closes the start ring, a
// 3 x 3 patch cut from the side leaves a 12-vertex hole, and the end ring stays open.
struct CappedTube {
  QuadMesh mesh;
  BorderLoops borders;  // end ring, side hole
};
CappedTube cappedTube(int count = 16) {
  test::TubeSkin t = test::tube(0, 1, 9, count, 0.2f);
  CappedTube c;
  c.mesh = t.mesh;
  quad::Tube tb;
  tb.rings = t.rings;
  quad::CapOptions cap;
  cap.height = 0.2f;  // a rounded end: the shape is smooth enough to keep its volume
  quad::addCap(c.mesh, t.start, cap);
  quad::VertexLoop hole = quad::cutTubeHole(c.mesh, tb, 3, 3, 0, 3);
  quad::VertexLoop end = t.end;
  const std::vector<std::uint32_t> remap = quad::dropUnusedVertices(c.mesh);
  quad::remapLoop(remap, hole);
  quad::remapLoop(remap, end);
  c.borders = {end, hole};
  return c;
}

// Neighbours of v along skin edges, for an independent statement of the rules.
std::set<std::uint32_t> neighbours(const QuadMesh& m, std::uint32_t v) {
  std::set<std::uint32_t> n;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i)
      if (q[i] == v) {
        n.insert(q[(i + 1) % 4]);
        n.insert(q[(i + 3) % 4]);
      }
  return n;
}

std::set<std::uint32_t> asSet(const std::vector<std::uint32_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

TEST_CASE("subdivision: all quads, four per quad per level, valid topology, no degenerate quads", "[skin][subdivide]") {
  const CappedTube c = cappedTube();
  REQUIRE(checkQuadTopology(c.mesh).ok());
  for (int levels = 1; levels <= 3; ++levels) {
    INFO("levels " << levels);
    BorderLoops loops = c.borders;
    SubdivideStats st;
    const QuadMesh s = subdivideCatmullClark(c.mesh, levels, &loops, &st);
    CHECK(st.problem.empty());
    CHECK(st.levels == levels);
    CHECK(s.quads.size() == c.mesh.quads.size() * (std::size_t(1) << (2 * levels)));
    CHECK(st.quadsAfter == s.quads.size());
    CHECK(st.verticesAfter == s.positions.size());
    const QuadTopologyReport topo = checkQuadTopology(s);
    INFO(topo.firstProblem);
    CHECK(topo.ok());
    CHECK(topo.unusedVertices == 0);
    CHECK(degenerateQuads(s).empty());
    CHECK(test::finite(s));
  }
}

TEST_CASE("subdivision: original vertices keep their indices and move by the Catmull-Clark rules", "[skin][subdivide]") {
  const CappedTube c = cappedTube();
  const QuadMesh& m = c.mesh;
  const std::size_t V = m.positions.size();
  BorderLoops loops = c.borders;
  const QuadMesh s = subdivideCatmullClark(m, 1, &loops);
  REQUIRE(s.positions.size() > V);
  std::set<std::uint32_t> onBorder;
  for (const auto& l : c.borders) onBorder.insert(l.begin(), l.end());

  // Vertex i of the result is vertex i of the input, moved only a fraction of an edge.
  for (std::uint32_t v = 0; v < V; ++v) {
    const std::set<std::uint32_t> n = neighbours(m, v);
    float shortest = 1e30f;
    for (std::uint32_t w : n) shortest = std::min(shortest, glm::length(m.positions[w] - m.positions[v]));
    CHECK(glm::length(s.positions[v] - m.positions[v]) < 0.5f * shortest);
  }
  // Border vertices: (prev + 6 v + next) / 8 from their two border neighbours.
  for (const auto& loop : c.borders)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const glm::vec3 prev = m.positions[loop[(i + loop.size() - 1) % loop.size()]];
      const glm::vec3 next = m.positions[loop[(i + 1) % loop.size()]];
      const glm::vec3 want = (prev + 6.0f * m.positions[loop[i]] + next) / 8.0f;
      CHECK(glm::length(s.positions[loop[i]] - want) < 1e-6f);
    }
  // Interior vertices, the cap corners (valence 3) as the regular ones: (F + 2R + (n - 3) v) / n.
  std::set<std::size_t> valences;
  for (std::uint32_t v = 0; v < V; ++v) {
    if (onBorder.count(v)) continue;
    const std::set<std::uint32_t> n = neighbours(m, v);
    glm::vec3 faces(0), mids(0);
    int nf = 0;
    for (const auto& q : m.quads)
      if (q[0] == v || q[1] == v || q[2] == v || q[3] == v) {
        faces += (m.positions[q[0]] + m.positions[q[1]] + m.positions[q[2]] + m.positions[q[3]]) / 4.0f;
        ++nf;
      }
    for (std::uint32_t w : n) mids += (m.positions[v] + m.positions[w]) / 2.0f;
    const float k = float(n.size());
    REQUIRE(nf == int(n.size()));
    valences.insert(n.size());
    const glm::vec3 want = (faces / k + 2.0f * mids / k + (k - 3.0f) * m.positions[v]) / k;
    CHECK(glm::length(s.positions[v] - want) < 1e-6f);
  }
  CHECK(valences == std::set<std::size_t>{3, 4});
  // Quad k's first child starts at quad k's first vertex.
  for (std::size_t k = 0; k < m.quads.size(); ++k) CHECK(s.quads[4 * k][0] == m.quads[k][0]);
}

TEST_CASE("subdivision: borders are remapped to 2K vertices in order, on the open boundary", "[skin][subdivide]") {
  const CappedTube c = cappedTube();
  for (int levels = 1; levels <= 2; ++levels) {
    INFO("levels " << levels);
    BorderLoops loops = c.borders;
    const QuadMesh s = subdivideCatmullClark(c.mesh, levels, &loops);
    REQUIRE(loops.size() == c.borders.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
      REQUIRE(loops[l].size() == c.borders[l].size() << levels);
      // Every 2^levels-th entry is the original vertex, in the original order from loop[0].
      for (std::size_t i = 0; i < c.borders[l].size(); ++i) CHECK(loops[l][i << levels] == c.borders[l][i]);
    }
    const ClosednessReport closed = checkClosedExceptBorders(s, loops);
    INFO(closed.firstProblem);
    CHECK(closed.ok());
    // The open boundary is exactly the remapped loops (same vertices, same cyclic order).
    const BorderLoops open = boundaryLoops(s);
    REQUIRE(open.size() == loops.size());
    for (const auto& loop : loops) {
      bool found = false;
      for (const auto& o : open)
        if (asSet(o) == asSet(loop)) found = true;
      CHECK(found);
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::set<std::uint32_t> n = neighbours(s, loop[i]);
        CHECK(n.count(loop[(i + 1) % loop.size()]) == 1);
      }
    }
  }
  // One level: the entry after each original vertex is the midpoint of its edge to the next.
  BorderLoops loops = c.borders;
  const QuadMesh s = subdivideCatmullClark(c.mesh, 1, &loops);
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t i = 0; i < c.borders[l].size(); ++i) {
      const auto& b = c.borders[l];
      const glm::vec3 mid = (c.mesh.positions[b[i]] + c.mesh.positions[b[(i + 1) % b.size()]]) * 0.5f;
      CHECK(glm::length(s.positions[loops[l][2 * i + 1]] - mid) < 1e-6f);
    }
}

TEST_CASE("subdivision: two tubes sharing a border ring still coincide vertex for vertex", "[skin][subdivide][seam]") {
  // Different ring spacing on each side, so that only the shared ring itself is common.
  const test::TubeSkin out = test::tube(0, 1, 5, 16, 0.2f);
  const test::TubeSkin in = test::tube(1, 3, 12, 16, 0.2f);
  for (std::size_t i = 0; i < out.end.size(); ++i)
    REQUIRE(out.mesh.positions[out.end[i]] == in.mesh.positions[in.start[i]]);
  for (int levels = 1; levels <= 3; ++levels) {
    INFO("levels " << levels);
    BorderLoops a{out.start, out.end}, b{in.start, in.end};
    const QuadMesh sa = subdivideCatmullClark(out.mesh, levels, &a);
    const QuadMesh sb = subdivideCatmullClark(in.mesh, levels, &b);
    REQUIRE(a[1].size() == b[0].size());
    REQUIRE(a[1].size() == out.end.size() << levels);
    for (std::size_t i = 0; i < a[1].size(); ++i) CHECK(sa.positions[a[1][i]] == sb.positions[b[0][i]]);  // bit for bit
  }
  // A border shared in opposite directions (the in tube's ring reversed) coincides as well.
  test::TubeSkin flipped = in;
  for (auto& q : flipped.mesh.quads) q = {q[0], q[3], q[2], q[1]};
  for (auto& p : flipped.mesh.positions) p.z = 2.0f - p.z;  // mirror z about 1: start ring stays at z = 1
  for (std::size_t i = 0; i < out.end.size(); ++i)
    REQUIRE(out.mesh.positions[out.end[i]] == flipped.mesh.positions[flipped.start[i]]);
  BorderLoops a{out.start, out.end}, b{flipped.start, flipped.end};
  const QuadMesh sa = subdivideCatmullClark(out.mesh, 2, &a);
  const QuadMesh sb = subdivideCatmullClark(flipped.mesh, 2, &b);
  REQUIRE(checkQuadTopology(sb).ok());
  for (std::size_t i = 0; i < a[1].size(); ++i) CHECK(sa.positions[a[1][i]] == sb.positions[b[0][i]]);
}

TEST_CASE("subdivision: the enclosed volume of a smooth shape stays within a few percent", "[skin][subdivide]") {
  const test::TubeSkin t = test::tube(0, 1, 12, 24, 0.15f);
  const BorderLoops ends{t.start, t.end};
  const double before = enclosedVolume(t.mesh, ends);
  REQUIRE(before > 0);
  const CappedTube c = cappedTube(24);
  const double cappedBefore = enclosedVolume(c.mesh, c.borders);
  for (int levels = 1; levels <= 2; ++levels) {
    INFO("levels " << levels);
    BorderLoops loops = ends;
    const QuadMesh s = subdivideCatmullClark(t.mesh, levels, &loops);
    const double after = enclosedVolume(s, loops);
    CHECK(std::fabs(after - before) / before < 0.03);
    CHECK(after < before);  // Catmull-Clark stays inside a convex control net
    BorderLoops cl = c.borders;
    const QuadMesh cs = subdivideCatmullClark(c.mesh, levels, &cl);
    CHECK(std::fabs(enclosedVolume(cs, cl) - cappedBefore) / cappedBefore < 0.05);
  }
}

TEST_CASE("subdivision is deterministic and commutes with mirroring", "[skin][subdivide]") {
  const CappedTube c = cappedTube();
  BorderLoops l1 = c.borders, l2 = c.borders;
  const QuadMesh a = subdivideCatmullClark(c.mesh, 2, &l1);
  const QuadMesh b = subdivideCatmullClark(c.mesh, 2, &l2);
  CHECK(a.positions == b.positions);
  CHECK(a.quads == b.quads);
  CHECK(l1 == l2);

  // Subdividing the mirror gives the mirror of the subdivision (formats.md's Lt/Rt contract).
  BorderLoops lm = c.borders;
  const QuadMesh m = subdivideCatmullClark(mirrored(c.mesh), 2, &lm);
  const QuadMesh am = mirrored(a);
  CHECK(m.quads == am.quads);
  CHECK(lm == l1);
  REQUIRE(m.positions.size() == am.positions.size());
  float worst = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) worst = std::max(worst, glm::length(m.positions[i] - am.positions[i]));
  CHECK(worst < 1e-6f);
}

TEST_CASE("subdivision: zero levels, bad meshes, bad loops and too many levels", "[skin][subdivide]") {
  const CappedTube c = cappedTube();
  SECTION("zero levels is a copy") {
    BorderLoops loops = c.borders;
    const QuadMesh s = subdivideCatmullClark(c.mesh, 0, &loops);
    CHECK(s.positions == c.mesh.positions);
    CHECK(s.quads == c.mesh.quads);
    CHECK(loops == c.borders);
  }
  SECTION("a quad with a repeated vertex: unchanged, with the reason") {
    QuadMesh bad = c.mesh;
    bad.quads[5][2] = bad.quads[5][0];
    BorderLoops loops = c.borders;
    SubdivideStats st;
    const QuadMesh s = subdivideCatmullClark(bad, 1, &loops, &st);
    CHECK(s.quads == bad.quads);
    CHECK(loops == c.borders);
    CHECK(st.levels == 0);
    CHECK_THAT(st.problem, Catch::Contains("not subdivided"));
  }
  SECTION("a loop that does not run along edges: unchanged, naming the loop") {
    BorderLoops loops = c.borders;
    std::swap(loops[1][0], loops[1][5]);
    const BorderLoops given = loops;
    SubdivideStats st;
    const QuadMesh s = subdivideCatmullClark(c.mesh, 1, &loops, &st);
    CHECK(s.positions.size() == c.mesh.positions.size());
    CHECK(loops == given);
    CHECK_THAT(st.problem, Catch::Contains("border loop 1"));
  }
  SECTION("two open fans meeting at one vertex (a bow tie): that vertex stays put") {
    QuadMesh bow;
    bow.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}};
    bow.quads = {{0, 1, 2, 3}, {0, 4, 5, 6}};
    SubdivideStats st;
    const QuadMesh s = subdivideCatmullClark(bow, 1, nullptr, &st);
    CHECK(st.problem.empty());
    CHECK(s.quads.size() == 8);
    CHECK(s.positions[0] == bow.positions[0]);
    CHECK(s.positions[2] != bow.positions[2]);
  }
  SECTION("a closed fan with one more quad at its centre: unchanged, with the reason") {
    // A 2 x 2 grid around vertex 4 plus a quad standing on vertex 4 alone: every edge is in at
    // most two faces, but vertex 4 is interior to one fan and on the border of another.
    QuadMesh m;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) m.positions.push_back({float(i), float(j), 0});
    m.positions.push_back({1, 1, 1});
    m.positions.push_back({1.5f, 1, 1.5f});
    m.positions.push_back({1, 1.5f, 1.5f});
    m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}, {4, 10, 11, 9}};
    REQUIRE(checkQuadTopology(m).ok());
    SubdivideStats st;
    const QuadMesh s = subdivideCatmullClark(m, 1, nullptr, &st);
    CHECK(s.quads == m.quads);
    CHECK(st.levels == 0);
    CHECK_THAT(st.problem, Catch::Contains("cannot be linked"));
  }
  SECTION("more than the maximum is clamped and said") {
    SubdivideStats st;
    test::TubeSkin t = test::tube(0, 1, 2, 4, 0.1f);
    const QuadMesh s = subdivideCatmullClark(t.mesh, kMaxSubdivideLevels + 3, nullptr, &st);
    CHECK(st.levels == kMaxSubdivideLevels);
    CHECK(s.quads.size() == t.mesh.quads.size() << (2 * kMaxSubdivideLevels));
    CHECK_THAT(st.problem, Catch::Contains("applied"));
  }
}

TEST_CASE("subdividedPart: skin and borders subdivided, everything else as it was; mirrors stay mirrors", "[skin][subdivide]") {
  const Animal box = testdata::makeFixtureBox();
  const PartAsset* lt = box.part(Slot::LtForearm);
  REQUIRE(lt);
  SubdivideStats st;
  const PartAsset s = subdividedPart(*lt, 1, &st);
  CHECK(st.problem.empty());
  CHECK(s.skin.quads.size() == 4 * lt->skin.quads.size());
  REQUIRE(s.borders.size() == lt->borders.size());
  BorderLoops loops;
  for (std::size_t i = 0; i < s.borders.size(); ++i) {
    CHECK(s.borders[i].neighbour == lt->borders[i].neighbour);
    CHECK(s.borders[i].loop.size() == 2 * lt->borders[i].loop.size());
    CHECK(s.borders[i].loop[0] == lt->borders[i].loop[0]);
    loops.push_back(s.borders[i].loop);
  }
  CHECK(checkClosedExceptBorders(s.skin, loops).ok());
  REQUIRE(s.bones.size() == lt->bones.size());
  for (std::size_t i = 0; i < s.bones.size(); ++i) {
    CHECK(s.bones[i].name == lt->bones[i].name);
    CHECK(s.bones[i].mesh.positions == lt->bones[i].mesh.positions);
  }
  CHECK(s.locators.size() == lt->locators.size());
  CHECK(s.connections.size() == lt->connections.size());
  CHECK(s.animal == lt->animal);
  CHECK(s.slot == lt->slot);

  const PartAsset rt = subdividedPart(testdata::mirrorPart(*lt), 1);
  const PartAsset want = testdata::mirrorPart(s);
  CHECK(rt.skin.quads == want.skin.quads);
  for (std::size_t i = 0; i < rt.borders.size(); ++i) CHECK(rt.borders[i].loop == want.borders[i].loop);
  float worst = 0;
  for (std::size_t i = 0; i < rt.skin.positions.size(); ++i)
    worst = std::max(worst, glm::length(rt.skin.positions[i] - want.skin.positions[i]));
  CHECK(worst < 1e-5f);
}
