#include <catch2/catch.hpp>

#include <epoxy/gl.h>

#include <cmath>

#include "tests/render/fixtures.h"
#include "tests/render/gl_session.h"

using namespace bm;
using namespace bm::render;
using bm::test::GlSession;
using bm::test::Image;
using bm::test::Rgba;

namespace {

bool sameRgb(const Rgba& a, const Rgba& b, int tolerance = 0) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
  return true;
}

Rgba backgroundRgba(const RenderOptions& o) {
  auto q = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
  return {q(o.background.r), q(o.background.g), q(o.background.b), q(o.background.a)};
}

float luminance(const Rgba& p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// Pixels that differ from the background colour.
std::vector<bool> objectMask(const Image& img, const Rgba& bg) {
  std::vector<bool> m(static_cast<size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) m[static_cast<size_t>(y) * img.width + x] = !sameRgb(img.at(x, y), bg, 1);
  return m;
}

struct Extent {
  int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1, count = 0;
};
Extent extentOf(const std::vector<bool>& mask, int w) {
  Extent e;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    e.minX = std::min(e.minX, x);
    e.maxX = std::max(e.maxX, x);
    e.minY = std::min(e.minY, y);
    e.maxY = std::max(e.maxY, y);
    ++e.count;
  }
  return e;
}

// The fixture: a 0.5 m ball of quads (skin) around a bone box.
struct BallWithBone {
  QuadMesh skin = test::quadSphere(0.5f, 12);
  TriMesh bone = test::box({-0.12f, -0.12f, -0.3f}, {0.12f, 0.12f, 0.3f});
  DrawList list() const {
    DrawList l;
    l.skins.push_back({&skin});
    l.bones.push_back({&bone});
    return l;
  }
};

}  // namespace

TEST_CASE("the quad sphere fixture is closed and faces out", "[render][fixture]") {
  QuadMesh s = test::quadSphere(1.0f, 4);
  CHECK(s.quads.size() == 6u * 16u);
  CHECK(s.positions.size() == 6u * 16u + 2u);  // V - E + F = 2 for a closed quad mesh
  for (const auto& q : s.quads) {
    glm::vec3 n = glm::cross(s.positions[q[2]] - s.positions[q[0]], s.positions[q[3]] - s.positions[q[1]]);
    glm::vec3 c = (s.positions[q[0]] + s.positions[q[1]] + s.positions[q[2]] + s.positions[q[3]]) * 0.25f;
    CHECK(glm::dot(n, c) > 0);
  }
}

TEST_CASE("headless context is OpenGL 3.3 core or better", "[render][gl]") {
  GlSession gl;
  INFO(gl.context().description());
  CHECK(epoxy_gl_version() >= 33);
  CHECK(gl.target().samples() >= 1);
}

TEST_CASE("clay render: object in the centre, background at the corners, shaded in 3D", "[render][gl]") {
  GlSession gl(320, 240);
  BallWithBone f;
  RenderOptions o;
  for (NamedView v : {NamedView::ThreeQuarter, NamedView::Side, NamedView::Front, NamedView::Top}) {
    Image img = gl.render(f.list(), v, o);
    test::maybeSavePng(std::string("clay-") + std::string(namedViewName(v)), img.width, img.height, img.rgba);
    INFO(namedViewName(v));
    const Rgba bg = backgroundRgba(o);
    for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}, {5, 120}, {314, 120}})
      CHECK(sameRgb(img.at(x, y), bg));
    CHECK_FALSE(sameRgb(img.at(160, 120), bg, 8));
    CHECK(img.at(160, 120)[3] == 255);

    // The ball fills about 80% of the image's height (framed on its vertices).
    std::vector<bool> mask = objectMask(img, bg);
    Extent e = extentOf(mask, img.width);
    CHECK(e.maxY - e.minY + 1 >= 0.74 * 240);
    CHECK(e.maxY - e.minY + 1 <= 0.82 * 240);
    CHECK((e.minX + e.maxX) / 2 == Approx(160).margin(4));
    CHECK((e.minY + e.maxY) / 2 == Approx(120).margin(4));

    // Reads as a lit solid: lit from the upper left, nowhere black, a real range of tones.
    float minL = 255, maxL = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (mask[static_cast<size_t>(y) * img.width + x]) {
          float l = luminance(img.at(x, y));
          minL = std::min(minL, l);
          maxL = std::max(maxL, l);
        }
    CHECK(minL > 40);
    CHECK(maxL - minL > 60);
    const int r = (e.maxX - e.minX) / 4;
    CHECK(luminance(img.at(160 - r, 120 - r)) > luminance(img.at(160 + r, 120 + r)) + 20);
  }
}

TEST_CASE("side view shows the creature facing right", "[render][gl]") {
  GlSession gl(320, 240);
  QuadMesh head = test::quadSphere(0.3f, 6, {0, 0, 0.6f});
  QuadMesh tail = test::quadSphere(0.1f, 6, {0, 0, -0.6f});
  DrawList l;
  l.skins = {{&head}, {&tail}};
  RenderOptions o;
  o.silhouette = true;
  Image img = gl.render(l, NamedView::Side, o);
  std::vector<bool> mask = objectMask(img, backgroundRgba(o));
  int left = 0, right = 0;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) (static_cast<int>(i % img.width) < img.width / 2 ? left : right)++;
  CHECK(right > 4 * left);
}

TEST_CASE("silhouette mode: one flat colour, blended with the background only along the outline", "[render][gl]") {
  GlSession gl(320, 240);
  BallWithBone f;
  RenderOptions o;
  o.silhouette = true;
  o.wireframe = true;  // ignored in silhouette
  Image img = gl.render(f.list(), NamedView::ThreeQuarter, o);
  test::maybeSavePng("silhouette", img.width, img.height, img.rgba);
  const Rgba bg = backgroundRgba(o), shape = img.at(160, 120);
  CHECK(sameRgb(img.at(0, 0), bg));
  CHECK(luminance(shape) < 40);
  // Every other colour is a blend of the two (the multisampled outline), and lies on the edge:
  // a pure background and a pure shape pixel within two pixels of it.
  int blends = 0;
  for (int y = 2; y + 2 < img.height; ++y)
    for (int x = 2; x + 2 < img.width; ++x) {
      const Rgba p = img.at(x, y);
      if (sameRgb(p, bg) || sameRgb(p, shape)) continue;
      ++blends;
      const float t = (luminance(bg) - luminance(p)) / (luminance(bg) - luminance(shape));
      for (int c = 0; c < 3; ++c) CHECK(std::abs(p[c] - (bg[c] + t * (shape[c] - bg[c]))) < 3.0f);
      bool nearBg = false, nearShape = false;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          nearBg = nearBg || sameRgb(img.at(x + dx, y + dy), bg);
          nearShape = nearShape || sameRgb(img.at(x + dx, y + dy), shape);
        }
      CHECK((nearBg && nearShape));
    }
  // About one blended pixel per pixel of outline (the ball is about 190 pixels across).
  CHECK(blends > 300);
  CHECK(blends < 1500);
}

TEST_CASE("x-ray shows the bone inside the skin; without x-ray the skin hides it", "[render][gl]") {
  GlSession gl(320, 240);
  BallWithBone f;
  // The depth cue spans what is drawn, so it would tone the bone differently alone.
  RenderOptions plain;
  plain.depthCue = false;
  RenderOptions xray = plain;
  xray.xray = true;
  // Same camera for all: framed on the skin.
  OrbitCamera cam = namedViewCamera(NamedView::ThreeQuarter);
  framePoints(cam, f.list().worldPoints(), 320.0f / 240.0f);

  Image normal = gl.render(f.list(), cam, plain);
  DrawList skinOnly;
  skinOnly.skins.push_back({&f.skin});
  Image skinAlone = gl.render(skinOnly, cam, plain);
  Image xr = gl.render(f.list(), cam, xray);
  test::maybeSavePng("xray", xr.width, xr.height, xr.rgba);
  DrawList boneOnly;
  boneOnly.bones.push_back({&f.bone});
  Image boneAlone = gl.render(boneOnly, cam, plain);
  RenderOptions sil;
  sil.silhouette = true;
  Image boneMask = gl.render(boneOnly, cam, sil);
  Image skinMask = gl.render(skinOnly, cam, sil);

  const Rgba bg = backgroundRgba(plain);
  int bonePixels = 0, boneMatches = 0, skinOnlyPixels = 0, skinSeeThrough = 0;
  for (int y = 1; y + 1 < xr.height; ++y) {
    for (int x = 1; x + 1 < xr.width; ++x) {
      // Interior pixels only: edges blend under multisampling.
      bool allBone = true, allSkin = true, noBone = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          bool b = !sameRgb(boneMask.at(x + dx, y + dy), bg, 1);
          bool s = !sameRgb(skinMask.at(x + dx, y + dy), bg, 1);
          allBone = allBone && b;
          noBone = noBone && !b;
          allSkin = allSkin && s;
        }
      if (allBone) {
        ++bonePixels;
        boneMatches += sameRgb(xr.at(x, y), boneAlone.at(x, y), 2) ? 1 : 0;
        // Without x-ray the skin covers the bone completely.
        CHECK(sameRgb(normal.at(x, y), skinAlone.at(x, y), 2));
      } else if (allSkin && noBone) {
        ++skinOnlyPixels;
        // See-through skin: lighter than opaque clay, towards the background.
        skinSeeThrough += luminance(xr.at(x, y)) > luminance(skinAlone.at(x, y)) ? 1 : 0;
      }
    }
  }
  CHECK(bonePixels > 500);
  CHECK(boneMatches > 0.98 * bonePixels);
  CHECK(skinOnlyPixels > 5000);
  CHECK(skinSeeThrough > 0.9 * skinOnlyPixels);
  // The bone's ivory differs from the skin's clay where the bone is.
  CHECK_FALSE(sameRgb(xr.at(160, 120), normal.at(160, 120), 6));
}

TEST_CASE("transparent background: alpha 0 at the corners, opaque object", "[render][gl]") {
  GlSession gl(320, 240);
  BallWithBone f;
  for (bool xray : {false, true}) {
    RenderOptions o;
    o.background.a = 0.0f;
    o.xray = xray;
    Image img = gl.render(f.list(), NamedView::ThreeQuarter, o);
    test::maybeSavePng(xray ? "transparent-xray" : "transparent", img.width, img.height, img.rgba);
    for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}}) CHECK(img.at(x, y)[3] == 0);
    CHECK(img.at(160, 120)[3] == 255);  // x-ray: the bone is opaque
    if (xray) {
      // The see-through skin beside the bone is partly transparent, with its clay colour
      // restored (not darkened by premultiplication).
      Rgba side = img.at(160, 50);
      CHECK(side[3] > 40);
      CHECK(side[3] < 200);
      CHECK(luminance(side) > 100);
    }
  }
}

TEST_CASE("wireframe draws quad edges, not the triangle diagonals", "[render][gl]") {
  GlSession gl(200, 200);
  QuadMesh quad = test::flatQuad(0.5f);
  DrawList l;
  l.skins.push_back({&quad});
  RenderOptions o;
  o.wireframe = true;
  Image img = gl.render(l, NamedView::Front, o);
  test::maybeSavePng("wireframe-quad", img.width, img.height, img.rgba);
  RenderOptions noWire;
  Image plain = gl.render(l, NamedView::Front, noWire);
  auto isWire = [&](const Rgba& p) { return luminance(p) < 0.7f * luminance(plain.at(100, 100)); };
  // The quad spans 80% of the image: pixels 20..179. Its centre (on the diagonal) is clay.
  CHECK_FALSE(isWire(img.at(100, 100)));
  CHECK_FALSE(isWire(img.at(70, 70)));
  CHECK_FALSE(isWire(img.at(130, 70)));
  CHECK(sameRgb(img.at(100, 100), plain.at(100, 100)));
  // Each of the four edges is drawn near where it should be.
  auto wireNear = [&](int x0, int y0, bool vertical) {
    for (int d = -2; d <= 2; ++d)
      if (isWire(vertical ? img.at(x0 + d, y0) : img.at(x0, y0 + d))) return true;
    return false;
  };
  CHECK(wireNear(20, 100, true));
  CHECK(wireNear(179, 100, true));
  CHECK(wireNear(100, 20, false));
  CHECK(wireNear(100, 179, false));

  // On the ball, wireframe adds dark lines but leaves most of the surface clay.
  BallWithBone f;
  Image ball = gl.render(f.list(), NamedView::ThreeQuarter, o);
  Image ballPlain = gl.render(f.list(), NamedView::ThreeQuarter, noWire);
  test::maybeSavePng("wireframe", ball.width, ball.height, ball.rgba);
  const Rgba bg = backgroundRgba(o);
  int object = 0, darkened = 0;
  for (int y = 0; y < ball.height; ++y)
    for (int x = 0; x < ball.width; ++x) {
      if (sameRgb(ballPlain.at(x, y), bg, 1)) continue;
      ++object;
      darkened += luminance(ball.at(x, y)) < luminance(ballPlain.at(x, y)) - 20 ? 1 : 0;
    }
  CHECK(darkened > object / 10);
  CHECK(darkened < object * 6 / 10);
}

TEST_CASE("meshes upload once and again only when they change", "[render][gl][cache]") {
  GlSession gl(64, 48);
  BallWithBone f;
  RenderOptions o;
  o.xray = true;
  RenderStats s;
  gl.render(f.list(), NamedView::Front, o, &s);
  CHECK(s.meshUploads == 2);
  CHECK(s.skinsDrawn == 1);
  CHECK(s.bonesDrawn == 1);
  gl.render(f.list(), NamedView::Front, o, &s);
  CHECK(s.meshUploads == 0);
  f.skin.positions[0] *= 1.1f;
  ++f.skin.version;
  gl.render(f.list(), NamedView::Front, o, &s);
  CHECK(s.meshUploads == 1);
  // A change without a version bump is still caught when it touches a sampled vertex.
  f.bone.positions[0] *= 1.1f;
  gl.render(f.list(), NamedView::Front, o, &s);
  CHECK(s.meshUploads == 1);
  CHECK(gl.renderer().meshCache().stats().entries == 2);
  gl.renderer().meshCache().forget(&f.skin);
  CHECK(gl.renderer().meshCache().stats().entries == 1);
}

TEST_CASE("creases stay crisp: a box face seen square-on is one flat tone", "[render][gl]") {
  GlSession gl(200, 200);
  TriMesh cube = test::box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f});
  DrawList l;
  l.bones.push_back({&cube});
  RenderOptions o;
  Image img = gl.render(l, NamedView::Front, o);
  test::maybeSavePng("cube-front", img.width, img.height, img.rgba);
  // The front face spans pixels 20..179; smooth normals across its 90-degree edges would shade
  // it as a gradient from the centre to the rim.
  const Rgba centre = img.at(100, 100);
  for (auto [x, y] : {std::pair{30, 30}, {170, 30}, {30, 170}, {170, 170}, {100, 25}})
    CHECK(sameRgb(img.at(x, y), centre, 1));
}

TEST_CASE("the depth cue tones the far one of two parts that face the camera alike", "[render][gl]") {
  GlSession gl(320, 240);
  QuadMesh nearPart = test::flatQuad(0.3f), farPart = test::flatQuad(0.3f);
  for (glm::vec3& p : nearPart.positions) p += glm::vec3(-0.35f, 0, 0.5f);
  for (glm::vec3& p : farPart.positions) p += glm::vec3(0.35f, 0, -0.5f);
  DrawList l;
  l.skins = {{&nearPart}, {&farPart}};
  RenderOptions o;
  o.depthCue = true;
  Image cued = gl.render(l, NamedView::Front, o);
  test::maybeSavePng("depth-cue", cued.width, cued.height, cued.rgba);
  CHECK(luminance(cued.at(90, 120)) > luminance(cued.at(230, 120)) + 25);
  o.depthCue = false;
  Image flat = gl.render(l, NamedView::Front, o);
  CHECK(sameRgb(flat.at(90, 120), flat.at(230, 120), 1));
}

TEST_CASE("per-item tint colours the clay", "[render][gl]") {
  GlSession gl(160, 120);
  BallWithBone f;
  DrawList l;
  l.skins.push_back({&f.skin, glm::mat4(1.0f), glm::vec3(1.0f, 0.5f, 0.3f)});
  RenderOptions o;
  Image img = gl.render(l, NamedView::Front, o);
  Rgba c = img.at(80, 60);
  CHECK(c[0] > c[1] + 30);
  CHECK(c[1] > c[2]);
}

TEST_CASE("offscreen targets refuse sizes out of range", "[render][gl]") {
  GlSession gl(16, 16);
  OffscreenResult r = createOffscreen({0, 10, 4});
  CHECK_FALSE(r.target);
  CHECK_THAT(r.error, Catch::Contains("0x10") && Catch::Contains("out of range"));
  r = createOffscreen({100000, 10, 4});
  CHECK_FALSE(r.target);
  r = createOffscreen({33, 17, 1});
  REQUIRE(r.target);
  CHECK(r.target->samples() == 1);
  r.target->bind();
  CHECK(r.target->readRgba().size() == 33u * 17u * 4u);
}

TEST_CASE("two headless contexts live side by side; closing one leaves the other working", "[render][gl]") {
  auto first = std::make_unique<GlSession>(32, 32);
  GlSession second(48, 48);
  first.reset();  // must not terminate the display under the second context
  REQUIRE(second.context().makeCurrent());
  QuadMesh ball = test::quadSphere(0.5f, 4);
  DrawList l;
  l.skins.push_back({&ball});
  RenderOptions o;
  Image img = second.render(l, NamedView::Front, o);
  CHECK(sameRgb(img.at(0, 0), backgroundRgba(o)));
  CHECK_FALSE(sameRgb(img.at(24, 24), backgroundRgba(o), 8));
}

TEST_CASE("the ground grid draws lines on the floor and only when asked", "[render][gl]") {
  GlSession gl(320, 240);
  BallWithBone f;
  OrbitCamera cam = namedViewCamera(NamedView::ThreeQuarter);
  framePoints(cam, f.list().worldPoints(), 320.0f / 240.0f);
  RenderOptions o;
  Image without = gl.render(f.list(), cam, o);
  o.grid.show = true;
  o.grid.height = -0.5f;
  o.grid.halfExtent = 3.0f;
  o.grid.spacing = 0.25f;
  Image with = gl.render(f.list(), cam, o);
  test::maybeSavePng("grid", with.width, with.height, with.rgba);
  const Rgba bg = backgroundRgba(o);
  int lines = 0, above = 0;
  for (int y = 0; y < with.height; ++y)
    for (int x = 0; x < with.width; ++x)
      if (sameRgb(without.at(x, y), bg) && !sameRgb(with.at(x, y), bg, 2)) {
        ++lines;
        above += y < 20 ? 1 : 0;
      }
  CHECK(lines > 500);
  CHECK(above == 0);  // the floor is below the horizon of a view from above
  // The ball still covers its centre: the grid is depth-tested, not painted over.
  CHECK(sameRgb(with.at(160, 120), without.at(160, 120), 1));
}

TEST_CASE("quad ranges of one mesh draw with their own tints, the rest of it not at all", "[render][gl]") {
  // Two flat quads side by side in one mesh, as a welded skin holds two parts' groups.
  GlSession gl(320, 240);
  QuadMesh left = test::flatQuad(0.3f), right = test::flatQuad(0.3f);
  for (glm::vec3& p : left.positions) p += glm::vec3(-0.35f, 0, 0);
  for (glm::vec3& p : right.positions) p += glm::vec3(0.35f, 0, 0);
  QuadMesh both = left;
  const auto base = static_cast<std::uint32_t>(both.positions.size());
  both.positions.insert(both.positions.end(), right.positions.begin(), right.positions.end());
  for (auto q : right.quads) {
    for (auto& v : q) v += base;
    both.quads.push_back(q);
  }
  const auto leftQuads = static_cast<std::uint32_t>(left.quads.size());
  DrawList l;
  l.skins.push_back({&both, glm::mat4(1.0f), glm::vec3(1.0f, 0.3f, 0.3f), 0, leftQuads});
  l.skins.push_back({&both, glm::mat4(1.0f), glm::vec3(0.3f, 0.3f, 1.0f), leftQuads,
                     static_cast<std::uint32_t>(right.quads.size())});
  RenderOptions o;
  o.depthCue = false;
  Image img = gl.render(l, NamedView::Front, o);
  test::maybeSavePng("quad-ranges", img.width, img.height, img.rgba);
  const Rgba a = img.at(90, 120), b = img.at(230, 120);
  CHECK(a[0] > a[2] + 30);  // the left group reddish
  CHECK(b[2] > b[0] + 30);  // the right one bluish
  // Only the first range: the right quad is not drawn (a speck of bone at its far corner keeps
  // the framing as it was).
  l.skins.pop_back();
  const TriMesh speck = test::box({0.63f, 0.28f, -0.01f}, {0.65f, 0.3f, 0.01f});
  l.bones.push_back({&speck});
  Image one = gl.render(l, NamedView::Front, o);
  CHECK(sameRgb(one.at(230, 120), backgroundRgba(o), 1));
  CHECK(!sameRgb(one.at(90, 120), backgroundRgba(o), 1));
}
