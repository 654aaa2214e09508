#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "engine/mesh_checks.h"
#include "engine/skin/smooth.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

// Two tubes meeting at z = 1 after a rough connection: the out part's rings near the seam are
// jittered (closest-point bindings that went different ways), and the seam is snapped.
struct Joint {
  test::TubeSkin out, in;
  SeamPairing pairing;
};
Joint roughJoint(int K = 16, int rings = 9) {
  Joint j;
  j.out = test::tube(0, 1, rings, K, 0.2f);
  j.in = test::tube(1, 2, rings, K, 0.2f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> n(-0.015f, 0.015f);
  for (std::size_t r = rings / 2; r < j.out.rings.size(); ++r)
    for (std::uint32_t v : j.out.rings[r]) j.out.mesh.positions[v] += glm::vec3(n(rng), n(rng), n(rng));
  alignSeam(j.out.mesh, j.out.end, j.in.mesh, j.in.start, &j.pairing);
  return j;
}

// Spread of the vertices within each ring of the out tube: radius and axial position about
// the ring's means (a uniform shrink or shift of a ring does not count).
double roughness(const test::TubeSkin& t) {
  double s = 0;
  int n = 0;
  for (const auto& ring : t.rings) {
    double r0 = 0, z0 = 0;
    for (std::uint32_t v : ring) {
      r0 += std::hypot(t.mesh.positions[v].x, t.mesh.positions[v].y);
      z0 += t.mesh.positions[v].z;
    }
    r0 /= ring.size();
    z0 /= ring.size();
    for (std::uint32_t v : ring) {
      s += std::abs(std::hypot(t.mesh.positions[v].x, t.mesh.positions[v].y) - r0) + std::abs(t.mesh.positions[v].z - z0);
      ++n;
    }
  }
  return s / n;
}

}  // namespace

TEST_CASE("seam smoothing removes roughness, keeps the seam closed and the far in part still", "[skin][smooth]") {
  Joint j = roughJoint();
  REQUIRE(j.pairing.ok());
  const QuadMesh inBefore = j.in.mesh, outBefore = j.out.mesh;
  const double rough = roughness(j.out);
  SmoothOptions o;
  const SmoothStats s = smoothSeam(j.out.mesh, j.in.mesh, j.pairing, j.out.start, j.in.end, o);
  REQUIRE(s.error.empty());
  CHECK(test::finite(j.out.mesh));
  CHECK(test::finite(j.in.mesh));
  CHECK(roughness(j.out) < 0.5 * rough);
  for (const SeamPair& pr : j.pairing.pairs) CHECK(j.out.mesh.positions[pr.out] == j.in.mesh.positions[pr.in]);
  // Locked borders never move.
  for (std::uint32_t v : j.out.start) CHECK(j.out.mesh.positions[v] == outBefore.positions[v]);
  for (std::uint32_t v : j.in.end) CHECK(j.in.mesh.positions[v] == inBefore.positions[v]);
  // The in part beyond twice the envelope from the border centre is untouched.
  CHECK(s.envelope == Approx(0.2f).epsilon(0.01));
  int far = 0;
  for (std::size_t v = 0; v < inBefore.positions.size(); ++v) {
    if (glm::length(inBefore.positions[v] - glm::vec3(0, 0, 1)) >= 2 * s.envelope) {
      CHECK(j.in.mesh.positions[v] == inBefore.positions[v]);
      ++far;
    }
  }
  CHECK(far > 0);
  CHECK(s.inSmoothed > 0);
  CHECK(s.maxMove > 0);
  CHECK(s.meanMove <= s.maxMove);
  REQUIRE(s.volumeMeasured);
  CHECK(s.volumeBefore > 0);
}

TEST_CASE("volume restore keeps the smoothed volume close to the original", "[skin][smooth]") {
  Joint a = roughJoint(), b = roughJoint();
  SmoothOptions with;
  with.iterations = 8;
  SmoothOptions without = with;
  without.volumeRestore = false;
  const SmoothStats sa = smoothSeam(a.out.mesh, a.in.mesh, a.pairing, a.out.start, a.in.end, with);
  const SmoothStats sb = smoothSeam(b.out.mesh, b.in.mesh, b.pairing, b.out.start, b.in.end, without);
  REQUIRE(sa.error.empty());
  REQUIRE(sb.error.empty());
  const double lossWith = std::abs(sa.volumeAfter - sa.volumeBefore) / sa.volumeBefore;
  const double lossWithout = std::abs(sb.volumeAfter - sb.volumeBefore) / sb.volumeBefore;
  CHECK(lossWith < 0.02);
  CHECK(lossWith < 0.5 * lossWithout);
  CHECK(sa.restoreMisses < sa.outSmoothed / 10);
}

TEST_CASE("seam smoothing gives the same bits on one thread as on many", "[skin][smooth]") {
  Joint a = roughJoint(24, 13), b = roughJoint(24, 13);
  smoothSeam(a.out.mesh, a.in.mesh, a.pairing, a.out.start, a.in.end);
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    smoothSeam(b.out.mesh, b.in.mesh, b.pairing, b.out.start, b.in.end);
  }
  CHECK(a.out.mesh.positions == b.out.mesh.positions);
  CHECK(a.in.mesh.positions == b.in.mesh.positions);
}

TEST_CASE("seam smoothing refuses a bad pairing and moves nothing", "[skin][smooth]") {
  Joint j = roughJoint();
  const QuadMesh before = j.out.mesh;
  SeamPairing none;
  CHECK_FALSE(smoothSeam(j.out.mesh, j.in.mesh, none, {}, {}).error.empty());
  CHECK_FALSE(smoothSeam(j.out.mesh, j.in.mesh, j.pairing, {123456}, {}).error.empty());
  CHECK(j.out.mesh.positions == before.positions);
}

TEST_CASE("blending the snap: an unsnapped seam moves nothing, a snap is spread without losing volume",
          "[skin][smooth][blend]") {
  SECTION("no snap: the reference is the skin, and every bit stays") {
    Joint j = roughJoint();
    const std::vector<glm::vec3> out = j.out.mesh.positions, in = j.in.mesh.positions;
    smoothSeam(j.out.mesh, j.in.mesh, j.pairing, j.out.start, j.in.end, {}, &out);
    CHECK(j.out.mesh.positions == out);
    CHECK(j.in.mesh.positions == in);
  }
  SECTION("a snapped ring: the jump spreads into the rings behind it, the volume stays") {
    test::TubeSkin out = test::tube(0, 1, 9, 16, 0.2f), in = test::tube(1, 2, 9, 16, 0.2f);
    for (glm::vec3& p : out.mesh.positions) p.x *= 1.0f + 0.3f * std::max(0.0f, p.z - 0.6f) / 0.4f;  // flares to the seam
    const std::vector<glm::vec3> reference = out.mesh.positions;
    SeamPairing pairing;
    alignSeam(out.mesh, out.end, in.mesh, in.start, &pairing);
    REQUIRE(pairing.ok());
    const std::vector<std::uint32_t>& ringBehind = out.rings[out.rings.size() - 2];
    auto width = [&] {
      float w = 0;
      for (std::uint32_t v : ringBehind) w = std::max(w, std::abs(out.mesh.positions[v].x));
      return w;
    };
    const float behind = width();
    SmoothOptions o;
    o.iterations = 3;
    const SmoothStats s = smoothSeam(out.mesh, in.mesh, pairing, out.start, in.end, o, &reference);
    CHECK(s.error.empty());
    CHECK(s.maxMove > 0);
    // The ring behind the seam moved towards the snapped one (it was 30% wider, now less so).
    CHECK(width() < behind - 1e-3f);
    for (const SeamPair& p : pairing.pairs) CHECK(glm::distance(out.mesh.positions[p.out], in.mesh.positions[p.in]) < 1e-6f);
    CHECK(s.restoreMisses == 0);
    CHECK(s.volumeAfter == Approx(s.volumeBefore).epsilon(0.02));
  }
}
