#include <catch2/catch.hpp>

#include <random>

#include <glm/geometric.hpp>

#include "engine/rules/frames.h"

using namespace bm;

TEST_CASE("a rigid fit recovers a known rotation and move from the points before and after", "[rules][frames]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1), ang(-3.1f, 3.1f);
  for (int k = 0; k < 50; ++k) {
    const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
    const glm::quat q = glm::angleAxis(ang(rng), axis);
    const glm::vec3 move(u(rng), u(rng), u(rng));
    std::vector<glm::vec3> before, after;
    for (int i = 0; i < 30; ++i) {
      // A vertebra-sized cloud 1 m from the origin.
      before.push_back(glm::vec3(0.3f, 1.0f, -0.4f) + 0.02f * glm::vec3(u(rng), u(rng), u(rng)));
      after.push_back(move + q * before.back());
    }
    const RigidMotion m = fitRigidMotion(before, after);
    INFO("case " << k);
    CHECK(std::fabs(glm::dot(m.rotation, q)) > 1 - 1e-5f);  // the same rotation (q or -q)
    for (size_t i = 0; i < before.size(); ++i) CHECK(glm::length(m.apply(before[i]) - after[i]) < 1e-5f);
  }
}

TEST_CASE("a rigid fit of unmoved points is the identity, of one or two points a pure move", "[rules][frames]") {
  const std::vector<glm::vec3> pts{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  const RigidMotion still = fitRigidMotion(pts, pts);
  CHECK(std::fabs(still.rotation.w) > 1 - 1e-6f);
  for (const glm::vec3& p : pts) CHECK(glm::length(still.apply(p) - p) < 1e-6f);
  const RigidMotion two = fitRigidMotion({{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 0}});
  CHECK(two.rotation.w == 1.0f);
  CHECK(glm::length(two.apply({0, 0, 0}) - glm::vec3(0, 1, 0)) < 1e-6f);
  const RigidMotion none = fitRigidMotion({}, {});
  CHECK(glm::length(none.apply({1, 2, 3}) - glm::vec3(1, 2, 3)) < 1e-6f);
}
