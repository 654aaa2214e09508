#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "render/camera.h"

using namespace bm;
using namespace bm::render;

namespace {
// Normalised device coordinates of a world point.
glm::vec3 ndc(const OrbitCamera& cam, const glm::vec3& p, float aspect) {
  glm::vec4 c = cam.projectionMatrix(aspect) * cam.viewMatrix() * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}
Aabb unitBox() {
  Aabb b;
  b.extend(glm::vec3(-1, -0.5f, -2));
  b.extend(glm::vec3(1, 0.5f, 2));
  return b;
}
}  // namespace

TEST_CASE("view names parse and print", "[render][camera]") {
  for (NamedView v : {NamedView::Side, NamedView::Front, NamedView::Back, NamedView::Top, NamedView::ThreeQuarter})
    CHECK(namedViewFromName(namedViewName(v)) == v);
  CHECK(namedViewFromName("three-quarter") == NamedView::ThreeQuarter);
  CHECK(namedViewFromName("back") == NamedView::Back);
  CHECK_FALSE(namedViewFromName("Side"));
  CHECK_FALSE(namedViewFromName("rear"));
}

TEST_CASE("camera basis is orthonormal in every named view, including straight down", "[render][camera]") {
  for (NamedView v : {NamedView::Side, NamedView::Front, NamedView::Back, NamedView::Top, NamedView::ThreeQuarter}) {
    OrbitCamera c = namedViewCamera(v);
    CHECK(glm::length(c.forward()) == Approx(1.0f));
    CHECK(glm::length(c.right()) == Approx(1.0f));
    CHECK(glm::length(c.up()) == Approx(1.0f));
    CHECK(std::abs(glm::dot(c.forward(), c.right())) < 1e-5f);
    CHECK(std::abs(glm::dot(c.forward(), c.up())) < 1e-5f);
  }
}

TEST_CASE("named views put the creature's axes where the conventions say", "[render][camera]") {
  const float aspect = 4.0f / 3.0f;
  SECTION("side: facing right (+Z to the right), up is up") {
    OrbitCamera c = namedViewCamera(NamedView::Side);
    frameBounds(c, unitBox(), aspect);
    CHECK(ndc(c, {0, 0, 1}, aspect).x > 0.1f);
    CHECK(ndc(c, {0, 1, 0}, aspect).y > 0.1f);
    CHECK(std::abs(ndc(c, {1, 0, 0}, aspect).x) < 1e-4f);  // looking along X
  }
  SECTION("front: the creature's left (+X) on the image's right") {
    OrbitCamera c = namedViewCamera(NamedView::Front);
    frameBounds(c, unitBox(), aspect);
    CHECK(ndc(c, {1, 0, 0}, aspect).x > 0.1f);
    CHECK(ndc(c, {0, 1, 0}, aspect).y > 0.1f);
    CHECK(glm::dot(c.forward(), glm::vec3(0, 0, -1)) == Approx(1.0f));
  }
  SECTION("back: from behind, the creature's right (-X) on the image's right") {
    OrbitCamera c = namedViewCamera(NamedView::Back);
    frameBounds(c, unitBox(), aspect);
    CHECK(ndc(c, {-1, 0, 0}, aspect).x > 0.1f);
    CHECK(ndc(c, {0, 1, 0}, aspect).y > 0.1f);
    CHECK(glm::dot(c.forward(), glm::vec3(0, 0, 1)) == Approx(1.0f));
  }
  SECTION("top: facing right, left side up in the image") {
    OrbitCamera c = namedViewCamera(NamedView::Top);
    frameBounds(c, unitBox(), aspect);
    CHECK(ndc(c, {0, 0, 1}, aspect).x > 0.1f);
    CHECK(ndc(c, {1, 0, 0}, aspect).y > 0.1f);
    CHECK(glm::dot(c.forward(), glm::vec3(0, -1, 0)) == Approx(1.0f));
  }
  SECTION("three-quarter: from front-right above, facing right, perspective") {
    OrbitCamera c = namedViewCamera(NamedView::ThreeQuarter);
    CHECK(c.projection == Projection::Perspective);
    CHECK(c.eye().x < 0);
    CHECK(c.eye().z > 0);
    CHECK(c.eye().y > 0);
    frameBounds(c, unitBox(), aspect);
    CHECK(ndc(c, {0, 0, 2}, aspect).x > 0.1f);
  }
}

TEST_CASE("framing fits the subject into 80% of the image, centred, touching that limit", "[render][camera]") {
  const float aspect = 1.5f;
  // An irregular point set: a long body, a raised head, a tail down low.
  std::vector<glm::vec3> pts = {{-0.2f, 0, -1}, {0.2f, 0.3f, 1}, {0, 0.9f, 1.4f}, {0.1f, -0.6f, -1.8f},
                                {-0.3f, -0.8f, 0.5f}, {0.3f, -0.8f, -0.7f}};
  Aabb box;
  for (const glm::vec3& p : pts) box.extend(p);
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                         (i & 4) ? box.max.z : box.min.z);
  for (NamedView v : {NamedView::Side, NamedView::Front, NamedView::Top, NamedView::ThreeQuarter}) {
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
      for (bool useBox : {false, true}) {
        OrbitCamera c = namedViewCamera(v);
        c.projection = p;
        if (useBox) frameBounds(c, box, aspect, 0.8f);
        else framePoints(c, pts, aspect, 0.8f);
        const std::vector<glm::vec3>& subject = useBox ? corners : pts;
        float x0 = 1, x1 = -1, y0 = 1, y1 = -1;
        for (const glm::vec3& q : subject) {
          glm::vec3 n = ndc(c, q, aspect);
          x0 = std::min(x0, n.x);
          x1 = std::max(x1, n.x);
          y0 = std::min(y0, n.y);
          y1 = std::max(y1, n.y);
          CHECK(n.z > -1.0f);  // inside the clip planes
          CHECK(n.z < 1.0f);
        }
        INFO(namedViewName(v) << (p == Projection::Perspective ? " perspective" : " orthographic")
                              << (useBox ? " box" : " points"));
        CHECK(x0 >= -0.8f - 1e-3f);
        CHECK(x1 <= 0.8f + 1e-3f);
        CHECK(y0 >= -0.8f - 1e-3f);
        CHECK(y1 <= 0.8f + 1e-3f);
        CHECK(std::max(x1 - x0, y1 - y0) == Approx(1.6f).margin(2e-3));
        const float centring = 2e-3f;
        CHECK(std::abs(x0 + x1) < centring);
        CHECK(std::abs(y0 + y1) < centring);
      }
    }
  }
}

TEST_CASE("frameBounds leaves the camera alone for an empty box", "[render][camera]") {
  OrbitCamera c = namedViewCamera(NamedView::Front);
  OrbitCamera before = c;
  frameBounds(c, Aabb{}, 1.0f);
  CHECK(c.distance == before.distance);
  CHECK(c.target == before.target);
}

TEST_CASE("rayFromPixel goes through the pixel it was made from", "[render][camera]") {
  const int w = 640, h = 480;
  const float aspect = static_cast<float>(w) / h;
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    OrbitCamera c = namedViewCamera(NamedView::ThreeQuarter);
    c.projection = p;
    frameBounds(c, unitBox(), aspect);
    Ray centre = rayFromPixel(c, {w / 2.0f, h / 2.0f}, w, h);
    glm::vec3 toTarget = c.target - centre.origin;
    // The centre ray passes through the target.
    CHECK(glm::length(glm::cross(toTarget, centre.direction)) < 1e-3f * glm::length(toTarget));
    CHECK(glm::length(centre.direction) == Approx(1.0f));
    // A point along an off-centre ray lands back on that pixel.
    glm::vec2 px(100.5f, 40.5f);
    Ray r = rayFromPixel(c, px, w, h);
    glm::vec3 n = ndc(c, r.origin + r.direction * c.distance, aspect);
    CHECK((n.x + 1.0f) * 0.5f * w == Approx(px.x).margin(1e-2));
    CHECK((1.0f - n.y) * 0.5f * h == Approx(px.y).margin(1e-2));
  }
}
