// One headless GL context + renderer + offscreen target for a render test. When EGL is not
// available the test FAILS with the context's error: a renderer test that cannot render has
// not passed.
#pragma once

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "render/headless_context.h"
#include "render/offscreen.h"
#include "render/scene_renderer.h"

namespace bm::test {

using Rgba = std::array<std::uint8_t, 4>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
  Rgba at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  std::set<std::uint32_t> colours() const {
    std::set<std::uint32_t> s;
    for (size_t i = 0; i < rgba.size(); i += 4)
      s.insert(rgba[i] | rgba[i + 1] << 8 | rgba[i + 2] << 16 | static_cast<std::uint32_t>(rgba[i + 3]) << 24);
    return s;
  }
};

class GlSession {
 public:
  explicit GlSession(int width = 320, int height = 240, int samples = 4) {
    render::HeadlessContextResult c = render::createHeadlessContext();
    if (!c.context) FAIL("no headless OpenGL context: " << c.error);
    context_ = std::move(c.context);
    render::SceneRendererResult r = render::SceneRenderer::create();
    if (!r.renderer) FAIL("renderer: " << r.error);
    renderer_ = std::move(r.renderer);
    render::OffscreenResult o = render::createOffscreen({width, height, samples});
    if (!o.target) FAIL("offscreen: " << o.error);
    target_ = std::move(o.target);
  }
  ~GlSession() {
    // GL objects go before their context, deleted in it: another session may be current.
    if (context_) context_->makeCurrent();
    target_.reset();
    renderer_.reset();
    context_.reset();
  }

  // Frames the list's bounds in `view` and renders it.
  Image render(const render::DrawList& list, render::NamedView view, const render::RenderOptions& o,
               render::RenderStats* statsOut = nullptr) {
    render::OrbitCamera cam = render::namedViewCamera(view);
    const float aspect = static_cast<float>(target_->width()) / static_cast<float>(target_->height());
    render::framePoints(cam, list.worldPoints(), aspect);
    return render(list, cam, o, statsOut);
  }
  Image render(const render::DrawList& list, const render::OrbitCamera& cam, const render::RenderOptions& o,
               render::RenderStats* statsOut = nullptr) {
    target_->bind();
    render::RenderStats s =
        renderer_->render(list, cam, {0, 0, target_->width(), target_->height()}, o);
    INFO("GL error: " << s.glError);
    CHECK(s.glError.empty());
    if (statsOut) *statsOut = s;
    Image img;
    img.width = target_->width();
    img.height = target_->height();
    img.rgba = target_->readRgba();
    return img;
  }
  render::HeadlessContext& context() { return *context_; }
  render::SceneRenderer& renderer() { return *renderer_; }
  render::OffscreenTarget& target() { return *target_; }

 private:
  std::unique_ptr<render::HeadlessContext> context_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::OffscreenTarget> target_;
};

}  // namespace bm::test
