// Pictures: a screenshot of the creature at a chosen size and view (offscreen, render/offscreen.h,
// written with io/png.h), optionally on a transparent background; and the window itself
// (F12 and --screenshot-on-exit, for tests and bug reports).
#include <algorithm>

#include "app/editor/editor_app.h"
#include "app/editor/model/file_paths.h"
#include "io/png.h"
#include "render/offscreen.h"

namespace bm::app {

CommandResult writeScreenshot(EditorApp& app, const ScreenshotRequest& r) {
  if (!app.shown) return {false, "Screenshot: nothing to draw"};
  auto target = render::createOffscreen({r.width, r.height, 4});
  if (!target.target) return {false, "Screenshot: " + target.error};
  render::DrawList list;
  for (Slot s : allSlots())
    if (const PartState* p = app.shown->part(s)) {
      list.skins.push_back({&p->skin, glm::mat4(1.0f), glm::vec3(1.0f)});
      for (const BoneState& b : p->bones) list.bones.push_back({&b.mesh, glm::mat4(1.0f), glm::vec3(1.0f)});
    }
  // The current view's direction and projection, or a named view; either way framed on the
  // creature itself at the picture's aspect (the viewport's framing leaves room to build in).
  render::OrbitCamera cam = r.useCurrentView ? app.view.camera : render::namedViewCamera(r.view);
  render::framePoints(cam, list.worldPoints(), float(r.width) / float(r.height));
  render::RenderOptions o = app.view.options;
  o.silhouette = r.silhouette;
  o.grid.show = false;
  o.background = r.transparent ? glm::vec4(0) : glm::vec4(0.93f, 0.93f, 0.94f, 1.0f);
  target.target->bind();
  app.renderer->render(list, cam, {0, 0, r.width, r.height}, o);
  std::vector<std::uint8_t> rgba = target.target->readRgba();
  target.target.reset();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (io::WriteResult w = io::writePng(r.file, r.width, r.height, rgba); !w) return {false, "Screenshot: " + w.error};
  return {true, "wrote " + displayPath(r.file) + " (" + std::to_string(r.width) + "x" + std::to_string(r.height) + ")"};
}

CommandResult writeWindowPng(EditorApp& app, const std::filesystem::path& file) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(app.window, &w, &h);
  if (w <= 0 || h <= 0) return {false, "window screenshot: the window has no size"};
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4), flipped(rgba.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (int y = 0; y < h; ++y)
    std::copy_n(&rgba[std::size_t(h - 1 - y) * w * 4], std::size_t(w) * 4, &flipped[std::size_t(y) * w * 4]);
  for (std::size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
  if (io::WriteResult r = io::writePng(file, w, h, flipped); !r) return {false, "window screenshot: " + r.error};
  return {true, "wrote " + displayPath(file)};
}

}  // namespace bm::app
