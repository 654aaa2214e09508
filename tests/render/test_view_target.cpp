// The editor's multisampled view (render/view_target.h): drawn with its samples, resolved into
// the window's framebuffer at the view's place and nowhere else.
#include <catch2/catch.hpp>

#include <epoxy/gl.h>

#include <cstdlib>

#include "render/view_target.h"
#include "tests/render/fixtures.h"
#include "tests/render/gl_session.h"

using namespace bm;
using namespace bm::render;
using bm::test::GlSession;
using bm::test::Image;
using bm::test::Rgba;

namespace {

constexpr int kWindowW = 96, kWindowH = 80;  // the "window": one sample, as the editor's
constexpr int kViewX = 16, kViewY = 8, kViewW = 64, kViewH = 48;

// Colours within `tolerance` per channel (a resolve and the clear round as they like).
bool same(const Rgba& a, const Rgba& b, int tolerance = 1) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
  return true;
}

struct Scene {
  QuadMesh ball = test::quadSphere(0.5f, 12);
  DrawList list;
  OrbitCamera camera = namedViewCamera(NamedView::ThreeQuarter);
  RenderOptions options;
  Scene() {
    list.skins.push_back({&ball});
    framePoints(camera, list.worldPoints(), float(kViewW) / float(kViewH));
    options.background = {0.2f, 0.3f, 0.4f, 1.0f};
  }
};

// The window cleared to red, the view drawn with `samples` and presented into it.
Image drawView(GlSession& gl, const Scene& s, int samples) {
  gl.target().bind();
  GLint window = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &window);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ViewTarget view;
  std::string error;
  REQUIRE(view.prepare(kViewW, kViewH, samples, error));
  CHECK(view.prepare(kViewW, kViewH, samples, error));  // kept
  CHECK(view.width() == kViewW);
  view.bind();
  RenderStats st = gl.renderer().render(s.list, s.camera, {0, 0, kViewW, kViewH}, s.options);
  CHECK(st.glError.empty());
  view.present(kViewX, kViewY, unsigned(window));
  CHECK(glGetError() == GL_NO_ERROR);
  Image img;
  img.width = kWindowW;
  img.height = kWindowH;
  img.rgba = gl.target().readRgba(false);
  return img;
}

bool inView(int x, int row) {  // row: from the top, as Image stores it
  const int y = kWindowH - 1 - row;
  return x >= kViewX && x < kViewX + kViewW && y >= kViewY && y < kViewY + kViewH;
}

}  // namespace

TEST_CASE("the view target lands at the view's place, multisampled, and nowhere else", "[render][gl][view]") {
  GlSession gl(kWindowW, kWindowH, 1);
  Scene s;
  const Image one = drawView(gl, s, 1), four = drawView(gl, s, 4);
  const Rgba red{255, 0, 0, 255}, bg{51, 76, 102, 255};
  int inside = 0, ball = 0, edges = 0;
  for (int row = 0; row < kWindowH; ++row)
    for (int x = 0; x < kWindowW; ++x) {
      if (!inView(x, row)) {
        CHECK(same(one.at(x, row), red));
        CHECK(same(four.at(x, row), red));
        continue;
      }
      ++inside;
      ball += !same(one.at(x, row), bg);
      edges += !same(one.at(x, row), four.at(x, row), 2);
    }
  // The view's corners are background, its middle the ball.
  CHECK(same(one.at(kViewX + 1, kWindowH - kViewY - 2), bg));
  CHECK(same(one.at(kViewX + kViewW - 2, kWindowH - kViewY - kViewH + 1), bg));
  CHECK_FALSE(same(one.at(kViewX + kViewW / 2, kWindowH - kViewY - kViewH / 2), bg));
  CHECK(ball > inside / 10);
  // Four samples change only the pixels along the ball's outline, and some of them.
  CHECK(edges > 0);
  CHECK(edges < ball / 3);
}

TEST_CASE("the view target refuses a size the driver cannot make and says so", "[render][gl][view]") {
  GlSession gl(16, 16, 1);
  ViewTarget view;
  std::string error;
  CHECK_FALSE(view.prepare(0, 10, 4, error));
  CHECK(error.find("0x10") != std::string::npos);
  CHECK(view.prepare(20, 10, 4, error));
  CHECK(view.samples() >= 1);
  CHECK(view.prepare(30, 12, 4, error));  // another size: made anew
  CHECK(view.width() == 30);
}
