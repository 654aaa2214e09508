#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include <glm/geometric.hpp>

#include "engine/skin/seam.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {
std::vector<std::uint32_t> rotated(std::vector<std::uint32_t> loop, int by, bool reverse) {
  if (reverse) std::reverse(loop.begin(), loop.end());
  std::rotate(loop.begin(), loop.begin() + by, loop.end());
  return loop;
}
}  // namespace

TEST_CASE("seam pairing finds the matching vertex for every loop position", "[skin][seam]") {
  const int K = GENERATE(8, 12, 24);
  const int shift = GENERATE(0, 1, 5);
  const bool reverse = GENERATE(false, true);
  test::TubeSkin out = test::tube(0, 1, 4, K, 0.2f);
  test::TubeSkin in = test::tube(1, 2, 4, K, 0.2f);
  // Close but not coincident: a small rigid offset and a little noise.
  std::mt19937 rng(static_cast<unsigned>(K * 31 + shift));
  std::uniform_real_distribution<float> noise(-0.004f, 0.004f);
  for (std::uint32_t v : out.end) out.mesh.positions[v] += glm::vec3(0.01f + noise(rng), noise(rng), -0.02f);
  const std::vector<std::uint32_t> inLoop = rotated(in.start, shift, reverse);
  const SeamPairing p = pairBorders(out.mesh, out.end, in.mesh, inLoop);
  REQUIRE(p.ok());
  REQUIRE(p.pairs.size() == static_cast<std::size_t>(K));
  CHECK(p.reversed == reverse);
  for (int k = 0; k < K; ++k) {
    // Ring position k of the out end ring must meet ring position k of the in start ring.
    CHECK(p.pairs[k].out == out.end[k]);
    CHECK(p.pairs[k].in == in.start[k]);
    CHECK(inLoop[p.inPosition[k]] == p.pairs[k].in);
  }
}

TEST_CASE("seam alignment snaps the out border onto the in border", "[skin][seam]") {
  test::TubeSkin out = test::tube(0, 1, 4, 12, 0.2f);
  test::TubeSkin in = test::tube(1, 2, 4, 12, 0.21f);
  for (std::uint32_t v : out.end) out.mesh.positions[v] += glm::vec3(0, 0.015f, -0.03f);
  const QuadMesh before = out.mesh;
  SeamPairing p;
  const SeamStats s = alignSeam(out.mesh, out.end, in.mesh, in.start, &p);
  REQUIRE(s.error.empty());
  REQUIRE(p.ok());
  CHECK(s.largestGap > 0.03f);
  CHECK(s.largestGap < 0.05f);
  CHECK(s.meanGap <= s.largestGap);
  for (const SeamPair& pr : p.pairs) CHECK(out.mesh.positions[pr.out] == in.mesh.positions[pr.in]);
  // Nothing but the border moved.
  std::vector<bool> onBorder(before.positions.size(), false);
  for (std::uint32_t v : out.end) onBorder[v] = true;
  for (std::size_t v = 0; v < before.positions.size(); ++v)
    if (!onBorder[v]) CHECK(out.mesh.positions[v] == before.positions[v]);
}

TEST_CASE("seam pairing refuses loops that cannot pair one to one", "[skin][seam]") {
  test::TubeSkin out = test::tube(0, 1, 3, 12, 0.2f);
  test::TubeSkin in = test::tube(1, 2, 3, 8, 0.2f);
  CHECK_FALSE(pairBorders(out.mesh, out.end, in.mesh, in.start).ok());
  std::vector<std::uint32_t> bad = out.end;
  bad[1] = bad[0];
  CHECK_FALSE(pairBorders(out.mesh, bad, out.mesh, out.end).ok());
  bad = out.end;
  bad[2] = 100000;
  CHECK_FALSE(pairBorders(out.mesh, bad, out.mesh, out.end).ok());
  const QuadMesh before = out.mesh;
  SeamPairing p;
  const SeamStats s = alignSeam(out.mesh, out.end, in.mesh, in.start, &p);
  CHECK_FALSE(s.error.empty());
  CHECK_FALSE(p.ok());
  CHECK(out.mesh.positions == before.positions);
}
