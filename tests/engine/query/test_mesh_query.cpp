#include <catch2/catch.hpp>

#include <random>

#include <glm/geometric.hpp>

#include "engine/query/mesh_query.h"

using namespace bm;

namespace {
// Unit cube [0,1]^3, outward CCW triangles.
TriMesh cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}
}  // namespace

TEST_CASE("closest point on a triangle covers vertex, edge and face regions", "[query]") {
  glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), w;
  CHECK(glm::length(closestPointOnTriangle({-1, -1, 0}, a, b, c, &w) - a) < 1e-6f);
  CHECK(w.x == Approx(1));
  CHECK(glm::length(closestPointOnTriangle({0.5f, -1, 0}, a, b, c, &w) - glm::vec3(0.5f, 0, 0)) < 1e-6f);
  glm::vec3 p = closestPointOnTriangle({0.2f, 0.2f, 3}, a, b, c, &w);
  CHECK(glm::length(p - glm::vec3(0.2f, 0.2f, 0)) < 1e-6f);
  CHECK(w.x + w.y + w.z == Approx(1));
  CHECK(glm::length(a * w.x + b * w.y + c * w.z - p) < 1e-6f);
}

TEST_CASE("mesh query finds closest points with barycentrics", "[query]") {
  TriMesh m = cube();
  std::string err;
  auto q = MeshQuery::build(m, &err);
  REQUIRE(q);
  ClosestPoint cp = q->closest({0.5f, 0.5f, 3.0f});
  REQUIRE(cp.found);
  CHECK(cp.distance == Approx(2.0f));
  CHECK(cp.point.z == Approx(1.0f));
  const auto& t = m.triangles[cp.triangle];
  glm::vec3 rebuilt = m.positions[t[0]] * cp.barycentric.x + m.positions[t[1]] * cp.barycentric.y +
                      m.positions[t[2]] * cp.barycentric.z;
  CHECK(glm::length(rebuilt - cp.point) < 1e-5f);
  CHECK_FALSE(q->closest({0.5f, 0.5f, 3.0f}, 1.0f).found);
}

TEST_CASE("batched closest points equal the serial results", "[query]") {
  auto q = MeshQuery::build(cube());
  REQUIRE(q);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-2, 3);
  std::vector<glm::vec3> pts(2000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  auto batch = q->closest(pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    ClosestPoint s = q->closest(pts[i]);
    REQUIRE(batch[i].found);
    CHECK(batch[i].triangle == s.triangle);
    CHECK(batch[i].distance == s.distance);
  }
}

TEST_CASE("rays hit the first surface and inside() tells inside from outside", "[query]") {
  auto q = MeshQuery::build(cube());
  REQUIRE(q);
  RayHit h = q->intersect({0.5f, 0.5f, -1}, {0, 0, 2});
  REQUIRE(h.hit);
  CHECK(h.t == Approx(1.0f));
  CHECK(h.normal.z == Approx(-1.0f));
  CHECK_FALSE(q->intersect({0.5f, 0.5f, -1}, {0, 0, -1}).hit);
  CHECK(q->inside({0.5f, 0.5f, 0.5f}));
  CHECK(q->inside({0.01f, 0.99f, 0.5f}));
  CHECK_FALSE(q->inside({1.5f, 0.5f, 0.5f}));
  CHECK_FALSE(q->inside({-0.01f, 0.5f, 0.5f}));
}

TEST_CASE("several geometries keep their ids; bad indices are refused", "[query]") {
  TriMesh a = cube(), b = cube();
  for (auto& p : b.positions) p.x += 5;
  auto q = MeshQuery::build({{&a.positions, &a.triangles}, {&b.positions, &b.triangles}});
  REQUIRE(q);
  CHECK(q->closest({6, 0.5f, 0.5f}).geometry == 1);
  CHECK(q->closest({-1, 0.5f, 0.5f}).geometry == 0);
  TriMesh bad = cube();
  bad.triangles[0][1] = 99;
  std::string err;
  CHECK_FALSE(MeshQuery::build(bad, &err));
  CHECK(err.find("out of range") != std::string::npos);
}

// Issue 11: Embree asserted (ray.valid()) on rays from 1e20 or NaN; the query refuses them.
TEST_CASE("queries from huge or non-finite points find nothing instead of aborting", "[query]") {
  auto q = MeshQuery::build(cube());
  REQUIRE(q);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (glm::vec3 p : {glm::vec3(1e20f, 0, 0), glm::vec3(0, -3e38f, 0), glm::vec3(nan, 0, 0), glm::vec3(0, 0, inf),
                      glm::vec3(0, kMaxQueryCoordinate * 2, 0)}) {
    CHECK_FALSE(q->intersect(p, {0, 0, 1}).hit);
    CHECK_FALSE(q->closest(p).found);
    CHECK_FALSE(q->inside(p));
  }
  CHECK_FALSE(q->intersect({0.5f, 0.5f, -1}, {0, 0, 1e20f}).hit);
  CHECK_FALSE(q->intersect({0.5f, 0.5f, -1}, {0, 0, nan}).hit);
  CHECK_FALSE(q->intersect({0.5f, 0.5f, -1}, {0, 0, 1}, nan).hit);
  // At the limit the query still runs (the cube is far away, so nothing is hit or inside).
  CHECK_FALSE(q->intersect({0, kMaxQueryCoordinate, 0}, {0, 0, 1}).hit);
  CHECK(q->closest({0, kMaxQueryCoordinate, 0}).found);
  CHECK(q->intersect({0.5f, 0.5f, -1}, {0, 0, 1}).hit);
}

TEST_CASE("a mesh with a huge or non-finite vertex is refused at build, naming the vertex", "[query]") {
  for (float v : {1e20f, std::numeric_limits<float>::quiet_NaN()}) {
    TriMesh m = cube();
    m.positions[5].y = v;
    std::string err;
    CHECK_FALSE(MeshQuery::build(m, &err));
    CHECK(err.find("vertex 5 is not finite or beyond") != std::string::npos);
  }
}

namespace {

// A UV sphere of `rings` x `segments` (two poles), radius r about c.
TriMesh sphere(int rings, int segments, float r, const glm::vec3& c) {
  TriMesh m;
  m.positions.push_back(c + glm::vec3(0, r, 0));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const float th = 3.14159265f * float(i) / float(rings), ph = 6.2831853f * float(j) / float(segments);
      m.positions.push_back(c + r * glm::vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)));
    }
  m.positions.push_back(c - glm::vec3(0, r, 0));
  const auto at = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * segments + (j % segments)); };
  const std::uint32_t south = std::uint32_t(m.positions.size() - 1);
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({0, at(1, j + 1), at(1, j)});
    m.triangles.push_back({south, at(rings - 1, j), at(rings - 1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return m;
}

}  // namespace

TEST_CASE("crossings in one traversal count what restarting after each hit counts", "[query]") {
  // Nested and overlapping shells (several layers along a ray), plus the cube's edges and corners.
  const TriMesh a = sphere(9, 12, 1.0f, glm::vec3(0)), b = sphere(7, 10, 0.6f, glm::vec3(0.2f, 0, 0)),
                c = sphere(11, 16, 0.8f, glm::vec3(0.7f, 0.1f, 0)), box = cube();
  auto q = MeshQuery::build({{&a.positions, &a.triangles}, {&b.positions, &b.triangles},
                             {&c.positions, &c.triangles}, {&box.positions, &box.triangles}});
  REQUIRE(q);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  int layers = 0;
  for (int i = 0; i < 4000; ++i) {
    // Rays along an axis or diagonally over the cube's faces and edges: one crossing meets two
    // triangles. (Through a vertex exactly, the triangles' t differ by float rounding and either
    // count may be off by one; inside() takes the majority of three rays for that.)
    glm::vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    if (i % 4 == 1) o = glm::vec3(u(rng), u(rng), -2), d = glm::vec3(0, 0, 1);
    if (i % 4 == 2) d = glm::vec3(0, 0, 1);
    if (i % 4 == 3) o = glm::vec3(u(rng), 0, 0), d = glm::vec3(1, 1, 0);
    if (glm::length(d) < 1e-3f) continue;
    const int n = q->crossings(o, d);
    INFO("ray " << i);
    CHECK(n == q->crossingsByRestart(o, d));
    layers = std::max(layers, n);
  }
  CHECK(layers >= 5);  // the case that matters: many layers along one ray
}

TEST_CASE("a sliver of skin thinner than the same-crossing tolerance is two crossings", "[query]") {
  // A closed box 8 micrometres thick at t ~ 1 along the ray: its entry and exit face opposite
  // ways, so they are two crossings however close (a shared edge's two hits face alike). Points
  // just below it are outside; a ray from inside a body that leaves through it still counts 3.
  for (const float thickness : {8e-6f, 2e-6f}) {
    TriMesh slab = cube();
    for (glm::vec3& p : slab.positions) p.z = 1.0f + p.z * thickness;
    auto q = MeshQuery::build(slab);
    REQUIRE(q);
    for (int i = 0; i < 50; ++i) {
      const glm::vec3 o(0.1f + 0.016f * float(i), 0.37f, 0.0f), d = glm::normalize(glm::vec3(0.01f, 0.02f, 1.0f));
      INFO("thickness " << thickness << ", ray " << i);
      CHECK(q->crossings(o, d) == 2);
      CHECK_FALSE(q->inside(o));
    }
  }
}

TEST_CASE("a point under two overlapping layers of one surface is inside (winding, not parity)", "[query]") {
  // Two cubes overlapping in one mesh, both outward (a fold of skin through itself): a
  // point in the overlap has two crossings along every ray, even parity, and winding 2.
  TriMesh folded = cube(), b = cube();
  for (glm::vec3& p : b.positions) p += glm::vec3(0.5f, 0.3f, 0.2f);  // no face shares a plane
  const auto base = static_cast<std::uint32_t>(folded.positions.size());
  folded.positions.insert(folded.positions.end(), b.positions.begin(), b.positions.end());
  for (const auto& t : b.triangles) folded.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  auto q = MeshQuery::build(folded);
  REQUIRE(q);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.02f, 0.98f);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 both(0.52f + 0.46f * u(rng), 0.32f + 0.66f * u(rng), 0.22f + 0.76f * u(rng));
    const glm::vec3 one(0.02f + 0.46f * u(rng), u(rng), u(rng));
    INFO("point " << i);
    CHECK(q->crossings(both, MeshQuery::insideDirections()[0]) % 2 == 0);
    CHECK(std::abs(q->winding(both, MeshQuery::insideDirections()[0])) == 2);
    CHECK(q->inside(both));
    CHECK(q->inside(one));
    CHECK_FALSE(q->inside(both + glm::vec3(1.2f, 0, 0)));
  }
}
