// Cutting edge loops behind a border (engine/skin/cut_rings.h), on an open tube whose rings and
// vertex order are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "engine/skin/cut_rings.h"

using namespace bm;

namespace {

constexpr int kAround = 8;
constexpr int kRings = 6;       // ring 0 at z = 0 (the border cut behind), ring 5 at z = -0.5
constexpr float kSpacing = 0.1f;

// An open tube along -z, ring r at z = -r * spacing; the vertices of ring r are r*8 .. r*8+7,
// except that `shuffle` numbers the rings in reverse (so the cut border is numbered last).
QuadMesh tube(bool shuffle) {
  QuadMesh m;
  auto id = [&](int r, int k) { return std::uint32_t((shuffle ? kRings - 1 - r : r) * kAround + k % kAround); };
  m.positions.resize(kRings * kAround);
  for (int r = 0; r < kRings; ++r)
    for (int k = 0; k < kAround; ++k) {
      const float a = 2.0f * 3.14159265f * float(k) / kAround;
      m.positions[id(r, k)] = {std::cos(a), std::sin(a), -kSpacing * float(r)};
    }
  for (int r = 0; r + 1 < kRings; ++r)
    for (int k = 0; k < kAround; ++k) m.quads.push_back({id(r, k), id(r + 1, k), id(r + 1, k + 1), id(r, k + 1)});
  return m;
}

std::vector<std::uint32_t> ringLoop(int r, bool shuffle) {
  std::vector<std::uint32_t> l;
  for (int k = 0; k < kAround; ++k) l.push_back(std::uint32_t((shuffle ? kRings - 1 - r : r) * kAround + k));
  return l;
}

}  // namespace

TEST_CASE("cutting rings behind a border removes whole edge loops and renumbers every border", "[skin][cut]") {
  for (bool shuffle : {false, true}) {
    INFO("reversed numbering: " << shuffle);
    QuadMesh m = tube(shuffle);
    std::vector<std::uint32_t> near = ringLoop(0, shuffle), far = ringLoop(kRings - 1, shuffle);
    const QuadMesh before = m;
    const std::vector<std::uint32_t> farBefore = far;
    std::vector<std::uint32_t> renumber;
    // Pushed in 0.22: rings 1 and 2 (0.1, 0.2) go, the border takes ring 2's place.
    RingCutStats st = cutRings(m, {&near, &far}, 0, 0.22f, &renumber);
    REQUIRE(st.error.empty());
    CHECK(st.ringsCut == 2);
    CHECK(st.depth == Approx(0.2f));
    CHECK(m.positions.size() == before.positions.size() - 2 * kAround);
    CHECK(m.quads.size() == before.quads.size() - 2 * kAround);
    for (const auto& q : m.quads)
      for (std::uint32_t v : q) REQUIRE(v < m.positions.size());
    for (int k = 0; k < kAround; ++k) {
      CHECK(m.positions[near[size_t(k)]].z == Approx(-0.2f));
      CHECK(m.positions[far[size_t(k)]] == before.positions[farBefore[size_t(k)]]);
      CHECK(renumber[farBefore[size_t(k)]] == far[size_t(k)]);
    }
    // Still one open tube: every edge used twice except the two borders' edges.
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& q : m.quads)
      for (int i = 0; i < 4; ++i) edges.insert(std::minmax(q[i], q[(i + 1) % 4]));
    int open = 0;
    for (const auto& e : edges) open += edges.count(e) == 1 ? 1 : 0;
    CHECK(open == 2 * kAround);
    // The border's neighbours are ring 3's vertices now (at z = -0.3).
    for (const auto& q : m.quads)
      for (int i = 0; i < 4; ++i)
        if (std::find(near.begin(), near.end(), q[i]) != near.end() &&
            std::find(near.begin(), near.end(), q[(i + 1) % 4]) == near.end())
          CHECK(m.positions[q[(i + 1) % 4]].z == Approx(-0.3f));
  }
}

TEST_CASE("cutting rings rounds to the nearest ring and always keeps one", "[skin][cut]") {
  QuadMesh m = tube(false);
  std::vector<std::uint32_t> near = ringLoop(0, false), far = ringLoop(kRings - 1, false);
  CHECK(cutRings(m, {&near, &far}, 0, 0.04f).ringsCut == 0);   // under half a ring
  m = tube(false);
  CHECK(cutRings(m, {&near, &far}, 0, 0.06f).ringsCut == 1);   // over half a ring
  m = tube(false);
  near = ringLoop(0, false);
  far = ringLoop(kRings - 1, false);
  CHECK(cutRings(m, {&near, &far}, 0, 5.0f).ringsCut == kRings - 3);  // rings 1..3: ring 4 stays before the far border
}
