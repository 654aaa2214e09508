#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/rules/allometry.h"

using namespace bm;

namespace {
// A closed lathe "bone" along +Y centred on (cx, *, cz): rings of `sides` vertices, radius r(y),
// with poles. When `lopsided`, half of each ring's vertices crowd into one quarter of the circle,
// so a plain vertex mean would sit off the axis.
TriMesh latheBone(float cx, float cz, int rings, int sides, bool lopsided) {
  TriMesh m;
  m.positions.push_back({cx, 0, cz});  // bottom pole
  for (int r = 1; r <= rings; ++r) {
    float y = float(r) / float(rings + 1);
    float rad = 0.05f + 0.03f * std::cos(6.2831853f * y);
    for (int s = 0; s < sides; ++s) {
      float t = float(s) / float(sides);
      if (lopsided) t = s < sides / 2 ? 0.25f * t * 2 : 0.25f + (t - 0.5f) * 1.5f;
      float a = 6.2831853f * t;
      m.positions.push_back({cx + rad * std::cos(a), y, cz + rad * std::sin(a)});
    }
  }
  m.positions.push_back({cx, 1, cz});  // top pole
  auto ring = [&](int r, int s) { return std::uint32_t(1 + (r - 1) * sides + (s % sides)); };
  std::uint32_t top = std::uint32_t(m.positions.size() - 1);
  for (int s = 0; s < sides; ++s) m.triangles.push_back({0, ring(1, s + 1), ring(1, s)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < sides; ++s) {
      m.triangles.push_back({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
    }
  for (int s = 0; s < sides; ++s) m.triangles.push_back({ring(rings, s), ring(rings, s + 1), top});
  return m;
}
}  // namespace

TEST_CASE("the consistent allometric formula returns d0 at l0 and follows l ~ d^0.89", "[allometry]") {
  CHECK(allometricDiameterRatio(1.0f) == Approx(1.0f));
  CHECK(allometricDiameterRatio(2.0f) == Approx(std::pow(2.0f, 1.0f / 0.89f)));
  CHECK(allometricDiameterRatio(2.0f) == Approx(2.178).epsilon(0.001));
  CHECK(allometricDiameterRatio(0.5f) < 0.5f);
  // l / d^0.89 is the same before and after
  float d = allometricDiameterRatio(1.7f);
  CHECK(1.7f / std::pow(d, 0.89f) == Approx(1.0f));
  CHECK(allometricDiameterRatio(1.5f, 1.0f) == Approx(1.5f));  // isometric
}

TEST_CASE("slice centroids find the true axis even with uneven vertex spacing", "[allometry]") {
  TriMesh m = latheBone(0.3f, -0.2f, 9, 12, true);
  // The given axis is off by 5 cm: the centres must come from the slices, not from it.
  CrossSectionResult cs = crossSectionCentres(m, {0.35f, 0, -0.2f}, {0, 1, 0});
  CHECK(cs.slices == 11);
  for (size_t i = 1; i + 1 < m.positions.size(); ++i) {
    REQUIRE(cs.fromSlice[i]);
    CHECK(cs.centres[i].x == Approx(0.3f).margin(2e-3));
    CHECK(cs.centres[i].z == Approx(-0.2f).margin(2e-3));
    CHECK(cs.centres[i].y == Approx(m.positions[i].y).margin(1e-5));
  }
  // A plain mean of a lopsided ring is well off the axis: the centroid is what makes this pass.
  glm::vec3 mean(0);
  for (int s = 0; s < 12; ++s) mean += m.positions[1 + s];
  mean /= 12.0f;
  CHECK(std::fabs(mean.x - 0.3f) + std::fabs(mean.z + 0.2f) > 0.01f);
}

TEST_CASE("allometry scales the selected shaft radially by the diameter ratio", "[allometry]") {
  TriMesh m = latheBone(0, 0, 9, 10, false);
  TriMesh before = m;
  std::vector<bool> shaft(m.positions.size(), false);
  for (size_t i = 0; i < m.positions.size(); ++i) shaft[i] = m.positions[i].y > 0.25f && m.positions[i].y < 0.75f;
  AllometryStats st = applyAllometry(m, {0, 0, 0}, {0, 1, 0}, shaft, 2.0f);
  CHECK(st.diameterRatio == Approx(2.178).epsilon(0.001));
  CHECK(st.verticesScaled > 0);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    float r0 = std::hypot(before.positions[i].x, before.positions[i].z);
    float r1 = std::hypot(m.positions[i].x, m.positions[i].z);
    CHECK(m.positions[i].y == Approx(before.positions[i].y));
    if (shaft[i]) CHECK(r1 == Approx(r0 * st.diameterRatio).epsilon(1e-3));
    else CHECK(r1 == Approx(r0));
  }
  // shortening thins
  TriMesh s = latheBone(0, 0, 9, 10, false);
  applyAllometry(s, {0, 0, 0}, {0, 1, 0}, {}, 0.5f);
  CHECK(std::hypot(s.positions[5].x, s.positions[5].z) < std::hypot(before.positions[5].x, before.positions[5].z) * 0.5f);
}
