// Pictures to draw over (render/picture.h, render/ground.h, render/line_art.h,
// render/turnaround.h): framing, contrast, the three-quarter view, the anti-aliased silhouette,
// the line art, the ground and the turnaround sheet, measured on the example creatures and on
// test meshes at small sizes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "io/font_file.h"
#include "render/ground.h"
#include "render/line_art.h"
#include "render/picture.h"
#include "render/text.h"
#include "render/turnaround.h"
#include "tests/render/creature_fixture.h"
#include "tests/render/fixtures.h"
#include "tests/render/gl_session.h"

using namespace bm;
using namespace bm::render;
using bm::test::GlSession;

namespace {

using Pixels = std::vector<std::uint8_t>;

Pixels picture(GlSession& gl, const DrawList& list, PictureSpec spec, bool frame = true,
               const char* save = nullptr) {
  if (frame)
    framePicture(spec.camera, pictureFramePoints(list.worldPoints(), spec.ground && spec.look == PictureLook::Clay),
                 spec.width, spec.height);
  Pixels rgba;
  std::string e = renderPicture(gl.renderer(), list, spec, rgba);
  INFO(e);
  REQUIRE(e.empty());
  REQUIRE(rgba.size() == std::size_t(spec.width) * std::size_t(spec.height) * 4);
  if (save) test::maybeSavePng(save, spec.width, spec.height, rgba);
  return rgba;
}

// WCAG relative luminance of an sRGB pixel, and the contrast ratio of two luminances.
float luminance(const std::uint8_t* p) {
  auto lin = [](std::uint8_t v) {
    const float c = v / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  return 0.2126f * lin(p[0]) + 0.7152f * lin(p[1]) + 0.0722f * lin(p[2]);
}
float contrast(float a, float b) { return (std::max(a, b) + 0.05f) / (std::min(a, b) + 0.05f); }

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
};
// Pixels whose colour differs from pixel (0, 0) by more than `tolerance` in some channel.
Box extentOf(const Pixels& rgba, int w, int tolerance = 8) {
  Box b;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(rgba[i + std::size_t(c)]) - int(rgba[std::size_t(c)])));
    if (d <= tolerance) continue;
    const int x = int(i / 4) % w, y = int(i / 4) / w;
    b.x0 = std::min(b.x0, x);
    b.x1 = std::max(b.x1, x);
    b.y0 = std::min(b.y0, y);
    b.y1 = std::max(b.y1, y);
    ++b.count;
  }
  return b;
}

PictureSpec specFor(NamedView v, int w, int h, PictureLook look = PictureLook::Clay, bool ground = true) {
  PictureSpec s;
  s.width = w;
  s.height = h;
  s.camera = namedViewCamera(v);
  s.look = look;
  s.ground = ground;
  return s;
}

// A box standing on y = 0: 2 m long (z), 1 m tall, 0.5 m wide; as a skin of quads.
QuadMesh standingBox() {
  QuadMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? 0.25f : -0.25f, (i & 2) ? 1.0f : 0.0f, (i & 4) ? 1.0f : -1.0f});
  m.quads = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return m;
}

}  // namespace

TEST_CASE("a picture fills its frame: the creature touches the margin on all four sides", "[render][picture]") {
  GlSession gl(16, 16);
  test::EvaluatedCreature griffin = test::loadExample("griffin");
  const DrawList list = griffin.drawList();
  for (NamedView v : {NamedView::ThreeQuarter, NamedView::Side, NamedView::Front}) {
    INFO(namedViewName(v));
    PictureSpec s = specFor(v, 0, 0, PictureLook::Silhouette, false);
    const auto [w, h] = fittedPictureSize(s.camera, list.worldPoints(), 240);
    CHECK(std::max(w, h) == 240);
    s.width = w;
    s.height = h;
    Pixels img = picture(gl, list, s);
    const Box b = extentOf(img, w);
    // Inside the margin, and reaching it (within two pixels) on every side.
    const float mx = kPictureMargin * float(w), my = kPictureMargin * float(h);
    CHECK(b.x0 >= mx - 2);
    CHECK(b.x0 <= mx + 2);
    CHECK(b.x1 <= w - 1 - mx + 2);
    CHECK(b.x1 >= w - 1 - mx - 2);
    CHECK(b.y0 >= my - 2);
    CHECK(b.y0 <= my + 2);
    CHECK(b.y1 <= h - 1 - my + 2);
    CHECK(b.y1 >= h - 1 - my - 2);
  }
  // A given size: the tight side reaches the margin, the creature centred in the other.
  PictureSpec s = specFor(NamedView::Side, 300, 300, PictureLook::Silhouette, false);
  Pixels img = picture(gl, list, s);
  const Box b = extentOf(img, 300);
  CHECK(std::max(b.x1 - b.x0, b.y1 - b.y0) + 1 >= int((1 - 2 * kPictureMargin) * 300) - 3);
  CHECK((b.x0 + b.x1) / 2 == Approx(150).margin(3));
  CHECK((b.y0 + b.y1) / 2 == Approx(150).margin(3));
}

TEST_CASE("the clay stands at least 3:1 against the paper and still shows its form", "[render][picture]") {
  GlSession gl(16, 16);
  for (const char* name : {"griffin", "long_necked_dog", "horse_on_cat_legs"}) {
    INFO(name);
    test::EvaluatedCreature c = test::loadExample(name);
    const DrawList list = c.drawList();
    PictureSpec clay = specFor(NamedView::ThreeQuarter, 200, 150, PictureLook::Clay, false);
    framePicture(clay.camera, list.worldPoints(), 200, 150);
    PictureSpec mask = clay;
    mask.look = PictureLook::Silhouette;
    const Pixels shade = picture(gl, list, clay, false, (std::string("contrast-") + name).c_str());
    const Pixels shape = picture(gl, list, mask, false);
    const float paper = luminance(&shade[0]);
    // Creature pixels away from the outline (the outline blends with the paper).
    std::vector<float> tones;
    for (int y = 1; y + 1 < 150; ++y)
      for (int x = 1; x + 1 < 200; ++x) {
        bool inside = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) inside = inside && shape[std::size_t(((y + dy) * 200 + x + dx) * 4)] < 40;
        if (inside) tones.push_back(luminance(&shade[std::size_t((y * 200 + x) * 4)]));
      }
    REQUIRE(tones.size() > 1000);
    std::sort(tones.begin(), tones.end());
    const float brightest = tones[tones.size() * 99 / 100], darkest = tones[tones.size() / 100];
    CHECK(contrast(brightest, paper) >= 3.0f);
    // A tonal range: the light side at least half again as bright as the shadow side.
    CHECK(contrast(brightest, darkest) >= 1.5f);
    // The shadows stay light enough for a black pencil line to show on them.
    CHECK(contrast(darkest, 0.0f) >= 2.0f);
  }
}

TEST_CASE("the three-quarter view shows the head: not hidden behind a wing or the body", "[render][picture]") {
  GlSession gl(16, 16);
  for (const char* name : {"griffin", "long_necked_dog", "horse_on_cat_legs"}) {
    INFO(name);
    test::EvaluatedCreature c = test::loadExample(name);
    const MergedGroup* head = c.group(Slot::Head);
    REQUIRE(head);
    // The head's quads red, everything else blue; the head alone for its full shape.
    const std::uint32_t after = head->firstQuad + head->quadCount;
    const std::uint32_t all = std::uint32_t(c.welded.mesh.quads.size());
    DrawList whole, alone;
    whole.skins.push_back({&c.welded.mesh, glm::mat4(1), glm::vec3(0, 0, 1), 0, head->firstQuad});
    whole.skins.push_back({&c.welded.mesh, glm::mat4(1), glm::vec3(1, 0, 0), head->firstQuad, head->quadCount});
    if (after < all) whole.skins.push_back({&c.welded.mesh, glm::mat4(1), glm::vec3(0, 0, 1), after, all - after});
    alone.skins.push_back(whole.skins[1]);
    // Large enough that a head under five-metre wings (the griffin) still covers 100 pixels.
    PictureSpec s = specFor(NamedView::ThreeQuarter, 320, 240, PictureLook::Silhouette, false);
    framePicture(s.camera, whole.worldPoints(), 320, 240);
    const Pixels mask = picture(gl, alone, s, false);
    s.look = PictureLook::Clay;
    s.clayTone = {0.0f, 1.0f};
    const Pixels full = picture(gl, whole, s, false, (std::string("head-") + name).c_str());
    int headPixels = 0, seen = 0;
    for (std::size_t i = 0; i < mask.size(); i += 4)
      if (mask[i] < 60) {
        ++headPixels;
        seen += full[i] > full[i + 2] + 30 ? 1 : 0;
      }
    CHECK(headPixels > 100);
    CHECK(seen >= 0.9 * headPixels);
  }
}

TEST_CASE("the silhouette is anti-aliased: blends only along the outline, the area exact", "[render][picture]") {
  GlSession gl(16, 16);
  const float radius = 0.5f;
  QuadMesh ball = test::quadSphere(radius, 24);
  DrawList l;
  l.skins.push_back({&ball});
  PictureSpec s = specFor(NamedView::Front, 200, 200, PictureLook::Silhouette, false);
  s.camera.projection = Projection::Orthographic;
  framePicture(s.camera, l.worldPoints(), 200, 200);
  const Pixels img = picture(gl, l, s, false, "silhouette-aa");
  const float ppm = 200.0f / s.camera.orthoHeight;  // pixels per metre
  const float paper = luminance(&img[0]), ink = luminance(&img[std::size_t((100 * 200 + 100) * 4)]);
  double area = 0;
  int blends = 0, strayBlends = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const std::uint8_t* p = &img[std::size_t((y * 200 + x) * 4)];
      const float t = (paper - luminance(p)) / (paper - ink);  // 0 paper .. 1 ink
      area += std::clamp(t, 0.0f, 1.0f);
      if (t < 0.03f || t > 0.97f) continue;
      ++blends;
      // A blend lies on the outline: within a pixel and a half of the circle.
      const float d = std::hypot(x + 0.5f - 100.0f, y + 0.5f - 100.0f) - radius * ppm;
      strayBlends += std::abs(d) > 1.5f ? 1 : 0;
    }
  const double perimeter = 2 * M_PI * radius * ppm, disc = M_PI * radius * ppm * radius * ppm;
  CHECK(blends > 0.6 * perimeter);  // aliased edges would give none
  CHECK(blends < 2.5 * perimeter);  // a blur would give many
  CHECK(strayBlends == 0);
  // The quad sphere's outline is a polygon just inside the circle: its area within 1.5%.
  CHECK(area == Approx(disc).epsilon(0.015));
}

TEST_CASE("line art: outline, contour and crease lines where depth and normals jump", "[render][lineart]") {
  // A synthetic surface buffer, orthographic, 1 cm pixels: a square plate 1 m from the eye, and
  // on its left half a second plate 0.5 m nearer whose right half is folded at 90 degrees.
  SurfaceBuffer b;
  b.width = b.height = 60;
  b.orthoPixel = 0.01f;
  const std::size_t n = 3600;
  b.kind.assign(n, 0);
  b.normal.assign(n, glm::vec3(0, 0, 1));
  b.depth.assign(n, 0);
  auto at = [&](int x, int y) { return std::size_t(y * 60 + x); };
  for (int y = 10; y < 50; ++y)
    for (int x = 10; x < 50; ++x) {
      b.kind[at(x, y)] = 1;
      b.depth[at(x, y)] = 1.0f + 0.001f * float(x);  // gently inclined: no line
    }
  for (int y = 20; y < 40; ++y)
    for (int x = 15; x < 30; ++x) {
      b.depth[at(x, y)] = 0.5f;
      if (x >= 23) b.normal[at(x, y)] = glm::vec3(1, 0, 0);
    }
  const std::vector<float> ink = lineArtInk(b, LineArtStyle{});
  auto inkAt = [&](int x, int y) { return ink[at(x, y)]; };
  CHECK(inkAt(5, 5) == 0.0f);    // paper
  CHECK(inkAt(10, 30) == 1.0f);  // outline, on the plate's side of its edge
  CHECK(inkAt(9, 30) > 0.0f);    // a 3 px line centred there reaches a pixel beyond
  CHECK(inkAt(7, 30) == 0.0f);
  CHECK(inkAt(40, 30) == 0.0f);  // the plate's inclined middle: no line
  CHECK(inkAt(29, 30) == 1.0f);  // contour: the nearer plate's right edge over the far one
  CHECK(inkAt(31, 30) == 0.0f);  // drawn on the nearer side only
  CHECK(inkAt(22, 30) == 1.0f);  // crease: the fold
  CHECK(inkAt(19, 30) == 0.0f);  // the flat part of the near plate
  CHECK(inkAt(26, 30) == 0.0f);
  // Line widths: the outline (3 px) heavier than the contour (2 px) heavier than the crease.
  auto across = [&](int x0, int x1, int y) {
    float s = 0;
    for (int x = x0; x <= x1; ++x) s += inkAt(x, y);
    return s;
  };
  CHECK(across(5, 13, 45) > across(26, 33, 30));
  CHECK(across(26, 33, 30) > across(19, 25, 30));
  // A steep but continuous surface is no contour: depth rising 5 pixel-widths per pixel.
  SurfaceBuffer slope = b;
  for (int y = 10; y < 50; ++y)
    for (int x = 10; x < 50; ++x) {
      slope.depth[at(x, y)] = 1.0f + 0.05f * float(x);
      slope.normal[at(x, y)] = glm::vec3(0, 0, 1);
    }
  const std::vector<float> none = lineArtInk(slope, LineArtStyle{});
  for (int x = 14; x < 46; ++x) CHECK(none[at(x, 30)] == 0.0f);
}

TEST_CASE("line art of a real creature: black lines on white, the outline closed", "[render][lineart]") {
  GlSession gl(16, 16);
  test::EvaluatedCreature c = test::loadExample("horse_on_cat_legs");
  const DrawList list = c.drawList();
  PictureSpec s = specFor(NamedView::Side, 240, 180, PictureLook::LineArt, false);
  const Pixels art = picture(gl, list, s, true, "lineart-side");
  PictureSpec m = s;
  m.look = PictureLook::Silhouette;
  const Pixels shape = picture(gl, list, m);
  int white = 0, inked = 0, grey = 0, outlineMissed = 0, outline = 0;
  for (int y = 1; y + 1 < 180; ++y)
    for (int x = 1; x + 1 < 240; ++x) {
      const std::uint8_t* p = &art[std::size_t((y * 240 + x) * 4)];
      CHECK(std::max({std::abs(p[0] - p[1]), std::abs(p[1] - p[2])}) <= 3);  // no colour: grey levels
      (p[0] > 250 ? white : p[0] < 60 ? inked : grey)++;
      // Every pixel where the shape meets the paper is on a line.
      const bool in = shape[std::size_t((y * 240 + x) * 4)] < 128;
      const bool edge = in && (shape[std::size_t((y * 240 + x + 1) * 4)] >= 128 || shape[std::size_t((y * 240 + x - 1) * 4)] >= 128 ||
                               shape[std::size_t(((y + 1) * 240 + x) * 4)] >= 128 || shape[std::size_t(((y - 1) * 240 + x) * 4)] >= 128);
      if (!edge) continue;
      ++outline;
      outlineMissed += p[0] > 160 ? 1 : 0;
    }
  CHECK(white > 0.8 * 240 * 180);  // mostly paper: lines, not a filled shape
  CHECK(inked > 300);
  CHECK(grey > inked / 4);  // anti-aliased
  CHECK(outline > 300);
  CHECK(outlineMissed < outline / 50);
}

TEST_CASE("the contact shadow is dark under what touches the ground and fades away from it", "[render][ground]") {
  // Height maps of 41 x 41 texels of 1 cm: a post touching the ground, and the same raised.
  const int n = 41;
  const float inf = std::numeric_limits<float>::infinity(), size = 0.5f;
  std::vector<float> post(std::size_t(n * n), inf), raised = post;
  for (int y = 18; y <= 22; ++y)
    for (int x = 18; x <= 22; ++x) {
      post[std::size_t(y * n + x)] = 0.0f;
      raised[std::size_t(y * n + x)] = 0.5f * size;
    }
  const std::vector<float> s = shadowFromHeights(post, n, n, 0.01f, size);
  const std::vector<float> r = shadowFromHeights(raised, n, n, 0.01f, size);
  auto at = [&](const std::vector<float>& v, int x, int y) { return v[std::size_t(y * n + x)]; };
  CHECK(at(s, 20, 20) > 0.5f);
  CHECK(at(s, 20, 20) > at(s, 26, 20));  // falls off with distance
  CHECK(at(s, 26, 20) > at(s, 34, 20));
  CHECK(at(s, 26, 20) == Approx(at(s, 14, 20)).margin(1e-5));  // and evenly all round
  CHECK(at(s, 20, 26) == Approx(at(s, 26, 20)).margin(1e-5));
  CHECK(at(r, 20, 20) < 0.5f * at(s, 20, 20));  // a raised body casts only a faint shadow
  CHECK(at(r, 20, 20) > 0.0f);
}

TEST_CASE("the ground: a contact shadow under the feet and a ground line in level views, both optional",
          "[render][ground]") {
  GlSession gl(16, 16);
  QuadMesh box = standingBox();
  DrawList l;
  l.skins.push_back({&box});
  // Three-quarter: the shadow darkens the paper around the base; no ground line from above.
  PictureSpec s = specFor(NamedView::ThreeQuarter, 240, 180);
  framePicture(s.camera, pictureFramePoints(l.worldPoints(), true), 240, 180);
  PictureSpec bare = s;
  bare.ground = false;
  const Pixels with = picture(gl, l, s, false, "ground-three-quarter");
  const Pixels without = picture(gl, l, bare, false);
  const Pixels mask = [&] {
    PictureSpec m = bare;
    m.look = PictureLook::Silhouette;
    return picture(gl, l, m, false);
  }();
  int darkened = 0, rowsWithLine = 0;
  for (std::size_t i = 0; i < with.size(); i += 4) {
    if (mask[i] + 2 < mask[0]) continue;  // the box and its outline
    CHECK(std::abs(without[i] - without[0]) <= 2);
    darkened += with[i] + 12 < without[i] ? 1 : 0;
  }
  CHECK(darkened > 200);
  CHECK(with[0] == without[0]);  // the corners stay paper
  // Side view: one row of ground line across the whole picture under the box, none without.
  s = specFor(NamedView::Side, 240, 180);
  const Pixels side = picture(gl, l, s, true, "ground-side");
  bare = s;
  bare.ground = false;
  const Pixels sideBare = picture(gl, l, bare, true);
  for (int y = 0; y < 180; ++y) {
    int dark = 0, darkBare = 0;
    for (int x = 0; x < 240; ++x) {
      dark += side[std::size_t((y * 240 + x) * 4)] + 40 < side[0] ? 1 : 0;
      darkBare += sideBare[std::size_t((y * 240 + x) * 4)] + 40 < sideBare[0] ? 1 : 0;
    }
    if (dark > 230) {
      ++rowsWithLine;
      CHECK(darkBare < 230);
    }
  }
  CHECK(rowsWithLine >= 1);
  CHECK(rowsWithLine <= 3);
  // The line art keeps the ground line and draws no shadow.
  s.look = PictureLook::LineArt;
  const Pixels art = picture(gl, l, s, true);
  int below = 0;  // inked pixels under the ground line (a shadow would put some there)
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 240; ++x) below += art[std::size_t((y * 240 + x) * 4)] < 250 && y > 170 ? 1 : 0;
  CHECK(below == 0);
}

TEST_CASE("scale bar lengths are round and labelled in the unit that reads best", "[render][turnaround]") {
  CHECK(niceLength(0.73f) == Approx(0.5f));
  CHECK(niceLength(0.2f) == Approx(0.2f));
  CHECK(niceLength(3.9f) == Approx(2.0f));
  CHECK(niceLength(12.0f) == Approx(10.0f));
  CHECK(niceLength(0.0042f) == Approx(0.002f));
  CHECK(lengthLabel(0.5f) == "50 cm");
  CHECK(lengthLabel(2.0f) == "2 m");
  CHECK(lengthLabel(0.002f) == "2 mm");
}

TEST_CASE("labels draw as anti-aliased text of the width they measure", "[render][text]") {
  io::FontFile f = io::loadLabelFont();
  INFO(f.error);
  REQUIRE(f.error.empty());
  std::string e;
  std::unique_ptr<Typeface> t = Typeface::fromTtf(f.bytes, e);
  REQUIRE(t);
  Canvas c;
  c.width = 200;
  c.height = 40;
  c.rgba.assign(200 * 40 * 4, 255);
  const float w = t->width("FRONT", 20.0f);
  CHECK(w > 50.0f);
  CHECK(w < 90.0f);
  t->draw(c, "FRONT", 10.0f, 30.0f, 20.0f, glm::vec3(0));
  Box inked;
  int grey = 0;
  for (std::size_t i = 0; i < c.rgba.size(); i += 4) {
    if (c.rgba[i] > 250) continue;
    const int x = int(i / 4) % 200, y = int(i / 4) / 200;
    inked.x0 = std::min(inked.x0, x);
    inked.x1 = std::max(inked.x1, x);
    inked.y0 = std::min(inked.y0, y);
    inked.y1 = std::max(inked.y1, y);
    grey += c.rgba[i] > 10 ? 1 : 0;
  }
  CHECK(inked.x0 >= 10);
  CHECK(inked.x1 - inked.x0 + 1 == Approx(w).margin(3));
  CHECK(inked.y1 <= 30);  // capitals sit on the baseline
  CHECK(inked.y0 >= 30 - int(t->ascent(20.0f)) - 1);
  CHECK(grey > 20);
  CHECK_FALSE(Typeface::fromTtf({1, 2, 3}, e));
}

TEST_CASE("a turnaround sheet: four views to one scale on one ground line, a fifth, labels and a true scale bar",
          "[render][turnaround]") {
  GlSession gl(16, 16);
  io::FontFile f = io::loadLabelFont();
  INFO(f.error);
  REQUIRE(f.error.empty());
  std::string e;
  std::unique_ptr<Typeface> face = Typeface::fromTtf(f.bytes, e);
  REQUIRE(face);
  QuadMesh box = standingBox();
  DrawList l;
  l.skins.push_back({&box});
  TurnaroundSpec spec;
  spec.cells.look = PictureLook::Silhouette;  // flat shapes measure exactly
  spec.cells.camera = namedViewCamera(NamedView::ThreeQuarter);
  spec.typeface = face.get();
  spec.title = "box";
  spec.width = 900;
  Sheet sheet;
  e = renderTurnaround(gl.renderer(), l, l.worldPoints(), spec, sheet);
  INFO(e);
  REQUIRE(e.empty());
  const Canvas& img = sheet.image;
  test::maybeSavePng("turnaround", img.width, img.height, img.rgba);
  CHECK(img.width == 900);
  const float ppm = sheet.pixelsPerMetre;
  // The longest extent (2 m) fills a column less its padding.
  CHECK(2.0f * ppm == Approx(300.0f * (1 - 2 * 0.06f)).margin(1));
  // Each cell's dark shape: front and back 0.5 m wide and 1 m tall, side 2 m long and 1 m tall,
  // all standing on the same row; top 2 m by 0.5 m under the side, centred on it.
  auto shapeIn = [&](int x0, int y0, int x1, int y1, int darkerThan = 100) {
    Box b;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const std::uint8_t* p = &img.rgba[std::size_t((y * img.width + x) * 4)];
        if (p[0] > darkerThan) continue;
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
        ++b.count;
      }
    return b;
  };
  const int row1 = int(std::lround(0.085f * 300 + 2 * 0.06f * 300 + 1.0f * ppm));
  // Below each label band, so the labels' letters do not count.
  const int band = int(0.085f * 300) + 2;
  const Box front = shapeIn(0, band, 300, row1 - 2), side = shapeIn(300, band, 600, row1 - 2),
            back = shapeIn(600, band, 900, row1 - 2), top = shapeIn(300, row1 + band, 600, img.height);
  CHECK(front.x1 - front.x0 + 1 == Approx(0.5f * ppm).margin(2));
  CHECK(front.y1 - front.y0 + 1 == Approx(1.0f * ppm).margin(2));
  CHECK(side.x1 - side.x0 + 1 == Approx(2.0f * ppm).margin(2));
  CHECK(back.x1 - back.x0 + 1 == Approx(0.5f * ppm).margin(2));
  CHECK(front.y1 == side.y1);
  CHECK(back.y1 == side.y1);
  CHECK(top.x1 - top.x0 + 1 == Approx(2.0f * ppm).margin(2));
  CHECK(top.y1 - top.y0 + 1 == Approx(0.5f * ppm).margin(2));
  CHECK(top.x0 == Approx(side.x0).margin(1));  // the plan lines up with the elevation
  // The fifth view has its shape; the labels are ink in the bands.
  CHECK(shapeIn(600, row1 + band, 900, img.height).count > 1000);
  CHECK(shapeIn(0, 0, 300, band - 2, 200).count > 30);
  CHECK(shapeIn(600, row1 + 2, 900, row1 + band - 2, 200).count > 30);
  // The scale bar: a round length, drawn that many metres long at the sheet's scale.
  CHECK(sheet.scaleBarMetres == Approx(niceLength(sheet.scaleBarMetres)));
  CHECK(sheet.scaleBarX1 - sheet.scaleBarX0 == Approx(sheet.scaleBarMetres * ppm).margin(0.5));
  const Box bar = shapeIn(0, int(sheet.scaleBarY) - 1, 300, int(sheet.scaleBarY) + 2);
  CHECK(bar.x0 == Approx(sheet.scaleBarX0).margin(1));
  CHECK(bar.x1 == Approx(sheet.scaleBarX1).margin(1));
}
