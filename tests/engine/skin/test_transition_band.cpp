// The transition band (engine/skin/transition_band.h) on synthetic tubes, over many random pairs
// of counts: the band is all quads, edge- and vertex-manifold, consistently oriented with the
// part, open only at the two rings, and faces outwards; a tube joined through it to a tube of
// another count by the seam code of the skin stage (pairing, snap carried by the band,
// smoothing, the band laid anew) welds into a closed surface with no fold. Every measure here is the test's own count of edges and faces, not the
// engine's report.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "engine/skin/merge.h"
#include "engine/skin/seam.h"
#include "engine/skin/smooth.h"
#include "engine/skin/transition_band.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

// An open circular tube along +Z of `rings` rings of any count (the quad kit's tubes take
// multiples of 4): ring vertex k at angle 2 pi k / count from +Y towards +X, so vertex 0 sits on
// the midplane x = 0 and each ring is its own mirror image, offset by (x, y).
test::TubeSkin anyTube(float z0, float z1, int rings, int count, float r, float x = 0, float y = 0) {
  test::TubeSkin t;
  for (int i = 0; i < rings; ++i) {
    std::vector<std::uint32_t> ring;
    const float z = z0 + (z1 - z0) * static_cast<float>(i) / static_cast<float>(rings - 1);
    for (int k = 0; k < count; ++k) {
      const double a = 2.0 * 3.14159265358979 * k / count;
      ring.push_back(static_cast<std::uint32_t>(t.mesh.positions.size()));
      t.mesh.positions.push_back({x + r * float(std::sin(a)), y + r * float(std::cos(a)), z});
    }
    t.rings.push_back(ring);
  }
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < count; ++k) {
      const int l = (k + 1) % count;
      t.mesh.quads.push_back({t.rings[i][k], t.rings[i + 1][k], t.rings[i + 1][l], t.rings[i][l]});
    }
  t.start = t.rings.front();
  t.end = t.rings.back();
  return t;
}

// What a surface's own edges say about it.
struct Topology {
  bool quadsWellFormed = true;   // four distinct corners in range
  bool orientedManifold = true;  // every directed edge run by one quad at most, every edge by two at most
  std::set<Edge> boundary;       // undirected edges run by one quad
  int components = 0;            // of the quads, joined through edges
  long long euler = 0;           // V - E + F over the vertices the quads use
};

Topology topologyOf(const QuadMesh& m) {
  Topology t;
  std::map<Edge, int> directed;
  std::map<Edge, std::vector<std::size_t>> faces;
  std::set<std::uint32_t> used;
  for (std::size_t f = 0; f < m.quads.size(); ++f) {
    const auto& q = m.quads[f];
    const std::set<std::uint32_t> corners(q.begin(), q.end());
    if (corners.size() != 4 || *corners.rbegin() >= m.positions.size()) t.quadsWellFormed = false;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = q[k], b = q[(k + 1) % 4];
      used.insert(a);
      if (++directed[{a, b}] > 1) t.orientedManifold = false;
      faces[std::minmax(a, b)].push_back(f);
    }
  }
  std::vector<std::size_t> parent(m.quads.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [e, fs] : faces) {
    if (fs.size() > 2) t.orientedManifold = false;
    if (fs.size() == 1) t.boundary.insert(e);
    for (std::size_t i = 1; i < fs.size(); ++i) parent[root(fs[i])] = root(fs[0]);
  }
  for (std::size_t i = 0; i < parent.size(); ++i) t.components += root(i) == i ? 1 : 0;
  t.euler = static_cast<long long>(used.size()) - static_cast<long long>(faces.size()) +
            static_cast<long long>(m.quads.size());
  return t;
}

std::set<Edge> loopEdges(const std::vector<std::uint32_t>& loop) {
  std::set<Edge> e;
  for (std::size_t i = 0; i < loop.size(); ++i) e.insert(std::minmax(loop[i], loop[(i + 1) % loop.size()]));
  return e;
}

glm::vec3 quadNormal(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  return glm::cross(m.positions[q[2]] - m.positions[q[0]], m.positions[q[3]] - m.positions[q[1]]);
}

// The cosine of the angle between a quad's normal and the tube's outward radial direction there.
float radialCosine(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  glm::vec3 c(0.0f);
  for (std::uint32_t v : q) c += m.positions[v];
  const glm::vec3 radial = glm::normalize(glm::vec3(c.x, c.y, 0.0f));
  return glm::dot(glm::normalize(quadNormal(m, q)), radial);
}

// Random pairs of counts of one parity, 3 to 120, within the band's 81:1.
std::vector<std::pair<int, int>> randomCountPairs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(kMinBandCount, 120);
  std::vector<std::pair<int, int>> out;
  while (static_cast<int>(out.size()) < n) {
    const int a = count(rng);
    int b = count(rng);
    if ((a + b) % 2) b += b < 120 ? 1 : -1;
    if (a != b && std::max(a, b) <= 81 * std::min(a, b)) out.push_back({a, b});
  }
  return out;
}

// The counts the two part formats give each border kind (format 1: 16, 16, 24, 8, 12; format 2:
// 24, 24, 40, 16, 16), both ways, and the two formats' most distant limb and trunk counts.
const std::vector<std::pair<int, int>>& formatPairs() {
  static const std::vector<std::pair<int, int>> p{{16, 24}, {24, 16}, {24, 40}, {40, 24}, {8, 16},
                                                  {16, 8},  {12, 16}, {16, 12}, {12, 40}, {40, 12}};
  return p;
}

// Tube radius and the quad-normal bound: a quad of the band faces outwards within 40 degrees of
// the radial direction at its centre (the 3-to-1 pattern's inner quads lean along the tube) when
// both rings have at least 8 vertices; towards a ring of 3 to 6, whose flat sides are far from
// round, it only faces outwards.
constexpr float kRadius = 0.1f;
constexpr float kOutwardCosine = 0.766f;
constexpr int kRoundRing = 8;
float outwardBound(int m, int n) { return std::min(m, n) >= kRoundRing ? kOutwardCosine : 0.0f; }

}  // namespace

TEST_CASE("band ring counts: two counts of one parity join within 3:1 a row, others are refused by name",
          "[skin][band]") {
  for (int a = kMinBandCount; a <= 120; ++a)
    for (int b = kMinBandCount; b <= 120; ++b) {
      std::string error;
      const std::vector<int> c = bandRingCounts(a, b, &error);
      INFO(a << " -> " << b << ": " << error);
      if ((a + b) % 2) {
        CHECK(c.empty());
        CHECK(error.find(std::to_string(a) + " and " + std::to_string(b)) != std::string::npos);
        continue;
      }
      REQUIRE(c.size() >= 1);
      CHECK(c.front() == a);
      CHECK(c.back() == b);
      CHECK(static_cast<int>(c.size()) - 1 <= kMaxBandRows);
      CHECK((a == b) == (c.size() == 1));
      for (std::size_t k = 0; k + 1 < c.size(); ++k) {
        CHECK(c[k] % 2 == a % 2);
        CHECK(std::max(c[k], c[k + 1]) <= 3 * std::min(c[k], c[k + 1]));
        CHECK(c[k] != c[k + 1]);
      }
    }
  std::string error;
  CHECK(bandRingCounts(2, 12, &error).empty());
  CHECK(error.find("at least 3") != std::string::npos);
  CHECK(bandRingCounts(4, 400, &error).empty());  // 100:1
  CHECK(error.find("4 and 400") != std::string::npos);
  CHECK(bandRingCounts(4, 324).size() == 5);  // 81:1, four rows
  CHECK(bandRingCounts(12, 40) == std::vector<int>{12, 20, 40});  // by fours: each row its own mirror
  CHECK(bandRingCounts(12, 38) == std::vector<int>{12, 22, 38});  // by twos
}

TEST_CASE("a transition band is all quads, manifold, oriented with its part and open only at its rings",
          "[skin][band][invariant]") {
  std::vector<std::pair<int, int>> pairs = randomCountPairs(300, 20261218u);
  pairs.insert(pairs.end(), formatPairs().begin(), formatPairs().end());
  for (const auto& [m, n] : pairs) {
    INFO(m << " -> " << n);
    test::TubeSkin t = anyTube(0.0f, 1.0f, 4, m, kRadius);
    const std::size_t oldVertices = t.mesh.positions.size(), oldQuads = t.mesh.quads.size();
    const float plainCosine = radialCosine(t.mesh, t.mesh.quads.front());  // the tube's own facing
    std::vector<std::uint32_t> loop = t.end;
    const TransitionBand st = addTransitionBand(t.mesh, loop, n);
    REQUIRE(st.ok());
    REQUIRE(loop.size() == static_cast<std::size_t>(n));
    CHECK(st.rows == static_cast<int>(bandRingCounts(m, n).size()) - 1);
    CHECK(st.quadsAdded == static_cast<int>(t.mesh.quads.size() - oldQuads));
    CHECK(st.verticesAdded == static_cast<int>(t.mesh.positions.size() - oldVertices));
    CHECK(std::set<std::uint32_t>(loop.begin(), loop.end()).size() == loop.size());
    CHECK(*std::min_element(loop.begin(), loop.end()) >= oldVertices);  // nothing renumbered

    const Topology top = topologyOf(t.mesh);
    CHECK(top.quadsWellFormed);
    CHECK(top.orientedManifold);
    CHECK(top.components == 1);
    CHECK(top.euler == 0);  // with two boundary loops and one piece: an annulus, every vertex a disc
    std::set<Edge> rings = loopEdges(t.start);
    const std::set<Edge> added = loopEdges(loop);
    rings.insert(added.begin(), added.end());
    CHECK(top.boundary == rings);  // the old end ring is closed; only the start and the new ring are open
    CHECK(test::finite(t.mesh));

    // Every new quad faces out as the tube's own do, and has area.
    float worst = 1.0f;
    for (std::size_t f = oldQuads; f < t.mesh.quads.size(); ++f) {
      const float c = radialCosine(t.mesh, t.mesh.quads[f]) * (plainCosine > 0 ? 1.0f : -1.0f);
      worst = std::min(worst, c);
      CHECK(glm::length(quadNormal(t.mesh, t.mesh.quads[f])) > 1e-8f);
    }
    INFO("worst cosine to the radial direction " << worst);
    CHECK(worst > outwardBound(m, n));
    // The new ring lies where the border was: in its plane, on its circle (to the chords' sag).
    for (std::uint32_t v : loop) {
      CHECK(t.mesh.positions[v].z == Approx(1.0f).margin(1e-6));
      const float r = std::hypot(t.mesh.positions[v].x, t.mesh.positions[v].y);
      CHECK(r <= kRadius * 1.05f);
      CHECK(r >= kRadius * std::cos(3.14159265f / float(std::min(m, n))) * 0.95f);
    }
  }
}

TEST_CASE("a mirrored part gets the mirror image of the band, and a centre part's band is its own mirror",
          "[skin][band][mirror]") {
  for (const auto& [m, n] : formatPairs()) {
    INFO(m << " -> " << n);
    // Left and right: the right tube is the mirror of the left, with the same loop indices.
    test::TubeSkin left = anyTube(0.0f, 1.0f, 4, m, kRadius, 0.3f, 0.05f);
    QuadMesh right = mirrored(left.mesh);
    std::vector<std::uint32_t> ll = left.end, rl = left.end;
    REQUIRE(addTransitionBand(left.mesh, ll, n).ok());
    REQUIRE(addTransitionBand(right, rl, n).ok());
    CHECK(ll == rl);
    REQUIRE(right.positions.size() == left.mesh.positions.size());
    REQUIRE(right.quads.size() == left.mesh.quads.size());
    float gap = 0;
    for (std::size_t i = 0; i < right.positions.size(); ++i) {
      const glm::vec3 p = left.mesh.positions[i];
      gap = std::max(gap, glm::distance(right.positions[i], glm::vec3(-p.x, p.y, p.z)));
    }
    CHECK(gap <= 1e-6f);
    for (std::size_t f = 0; f < right.quads.size(); ++f) {
      const auto& q = left.mesh.quads[f];
      CHECK(right.quads[f] == std::array<std::uint32_t, 4>{q[0], q[3], q[2], q[1]});
    }

    // A centre tube (its loop starts on the midplane x = 0): every vertex's mirror image is a vertex.
    test::TubeSkin centre = anyTube(0.0f, 1.0f, 4, m, kRadius);
    std::vector<std::uint32_t> cl = centre.end;
    REQUIRE(addTransitionBand(centre.mesh, cl, n).ok());
    float worst = 0;
    for (const glm::vec3& p : centre.mesh.positions) {
      float best = 1e9f;
      for (const glm::vec3& q : centre.mesh.positions) best = std::min(best, glm::distance(q, glm::vec3(-p.x, p.y, p.z)));
      worst = std::max(worst, best);
    }
    CHECK(worst <= 1e-6f);
  }
}

TEST_CASE("a transition band refuses what it cannot join and changes nothing", "[skin][band][errors]") {
  test::TubeSkin t = anyTube(0.0f, 1.0f, 4, 12, kRadius);
  const QuadMesh before = t.mesh;
  std::vector<std::uint32_t> loop = t.end;
  TransitionBand st = addTransitionBand(t.mesh, loop, 13);
  CHECK_FALSE(st.ok());
  CHECK(st.error.find("12 and 13") != std::string::npos);
  CHECK(loop == t.end);
  CHECK(t.mesh.positions == before.positions);
  CHECK(t.mesh.quads == before.quads);

  // A ring inside the tube is not an open boundary.
  loop = t.rings[1];
  st = addTransitionBand(t.mesh, loop, 16);
  CHECK_FALSE(st.ok());
  CHECK(st.error.find("open boundary") != std::string::npos);
  CHECK(t.mesh.positions == before.positions);

  // Equal counts: nothing to do.
  loop = t.end;
  st = addTransitionBand(t.mesh, loop, 12);
  CHECK(st.ok());
  CHECK(st.rows == 0);
  CHECK(loop == t.end);
  CHECK(t.mesh.positions == before.positions);
}

namespace {

// A tube of m vertices round joined to one of n by the skin stage's seam steps: a band (when the
// counts differ), the snap, the band carrying it, one step of smoothing as the skin stage runs it
// after a large snap, the band laid anew, then welding. The out tube ends short of the in tube
// and is narrower; `far`: by a fifth of the radius and 30% of it, more than a band's row.
struct JoinedTubes {
  MergedSurface merged;
  int rows = 0;
};

JoinedTubes joinTubes(int m, int n, bool far) {
  test::TubeSkin out = anyTube(0.0f, far ? 0.8f : 0.98f, 5, m, (far ? 0.7f : 0.95f) * kRadius);
  test::TubeSkin in = anyTube(1.0f, 2.0f, 5, n, kRadius);
  std::vector<std::uint32_t> border = out.end;
  const TransitionBand band = addTransitionBand(out.mesh, border, n);
  REQUIRE(band.ok());
  const std::vector<glm::vec3> beforeSnap = out.mesh.positions;
  SeamPairing pairing;
  REQUIRE(alignSeam(out.mesh, border, in.mesh, in.start, &pairing).error.empty());
  carrySnap(out.mesh, band, border, beforeSnap);
  SmoothOptions so;
  so.outFalloff = true;
  so.iterations = 1;
  so.maxStepFraction = 0.35f;
  so.keepReference = 0.0f;
  REQUIRE(smoothSeam(out.mesh, in.mesh, pairing, out.start, in.end, so, &beforeSnap).error.empty());
  relayBand(out.mesh, band, border);
  std::vector<Weld> welds;
  appendWelds(welds, 0, 1, pairing.pairs);
  return {mergeParts({{"out", &out.mesh}, {"in", &in.mesh}}, welds), band.rows};
}

float worstRadialCosine(const QuadMesh& m) {
  const float sign = radialCosine(m, m.quads.front()) > 0 ? 1.0f : -1.0f;
  float worst = 1.0f;
  for (const auto& q : m.quads) worst = std::min(worst, sign * radialCosine(m, q));
  return worst;
}

}  // namespace

TEST_CASE("tubes of different counts joined through a band by the seam code weld into one closed surface",
          "[skin][band][seam][invariant]") {
  std::vector<std::pair<int, int>> pairs = randomCountPairs(60, 16u);
  pairs.insert(pairs.end(), formatPairs().begin(), formatPairs().end());
  for (const auto& [m, n] : pairs) {
    const bool far = (m + n) % 4 == 0;
    INFO(m << " -> " << n << (far ? ", far" : ", near"));
    const JoinedTubes j = joinTubes(m, n, far);
    const MergedSurface& merged = j.merged;
    REQUIRE(merged.ok());
    CHECK(j.rows >= 1);
    CHECK(merged.weldedVertices == n);
    CHECK(merged.droppedQuads == 0);
    CHECK(merged.largestWeldGap <= 1e-6f);
    const Topology top = topologyOf(merged.mesh);
    CHECK(top.quadsWellFormed);
    CHECK(top.orientedManifold);
    CHECK(top.components == 1);
    CHECK(top.euler == 0);
    CHECK(top.boundary.size() == static_cast<std::size_t>(m + n));  // the two far ends only
    CHECK(test::finite(merged.mesh));
    // No fold: every quad faces out; near the radial direction when the snap was short (a long
    // one tapers the joint, and the tube's quads, up to 50 times longer than wide, have normals
    // too ill-conditioned there to bound more tightly).
    const float worst = worstRadialCosine(merged.mesh);
    INFO("worst cosine to the radial direction " << worst);
    CHECK(worst > 0.0f);
    if (!far) CHECK(worst > outwardBound(m, n));
  }
}

TEST_CASE("a band carries its border's snap by share and is laid again on the surface between its rings",
          "[skin][band]") {
  for (const auto& [m, n] : formatPairs()) {
    INFO(m << " -> " << n);
    test::TubeSkin t = anyTube(0.0f, 1.0f, 5, m, kRadius);  // rings 0.25 apart
    std::vector<std::uint32_t> border = t.end;
    const TransitionBand band = addTransitionBand(t.mesh, border, n);
    REQUIRE(band.ok());
    REQUIRE_FALSE(band.places.empty());
    // The border pushed 0.1 along the tube: each band vertex follows by its share.
    const std::vector<glm::vec3> before = t.mesh.positions;
    const glm::vec3 push(0.0f, 0.0f, 0.1f);
    for (std::uint32_t v : border) t.mesh.positions[v] += push;
    carrySnap(t.mesh, band, border, before);
    for (const TransitionBand::Place& p : band.places) {
      CHECK(p.share > 0.0f);
      CHECK(p.share < 1.0f);
      CHECK(glm::distance(t.mesh.positions[p.vertex] - before[p.vertex], p.share * push) < 1e-6f);
    }
    // Laid again between the ring before the old border (z = 0.75) and the border (now 1.1): on
    // the cylinder, at its share of the way.
    relayBand(t.mesh, band, border);
    for (const TransitionBand::Place& p : band.places) {
      const glm::vec3 q = t.mesh.positions[p.vertex];
      CHECK(q.z == Approx(0.75f + p.share * 0.35f).margin(1e-5));
      CHECK(std::hypot(q.x, q.y) <= kRadius * 1.01f);
      CHECK(std::hypot(q.x, q.y) >= kRadius * std::cos(3.14159265f / float(std::min(m, n))) * 0.99f);
    }
    const Topology top = topologyOf(t.mesh);
    CHECK(top.orientedManifold);
    CHECK(top.euler == 0);
  }
}
