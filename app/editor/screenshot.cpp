// Pictures: Export > Screenshot draws the shown creature with the command line's picture code
// (app/cli/creature_scene.h, render/picture.h) in the window's GL context, with the same
// options (view or any camera, clay, silhouette or line art, the ground, a turnaround sheet);
// and the window itself (F12 and --screenshot-on-exit, for tests and bug reports).
#include <imgui.h>

#include <algorithm>

#include "app/editor/editor_app.h"
#include "app/editor/model/file_paths.h"
#include "io/png.h"

namespace bm::app {

ScreenshotRequest screenshotRequest(const EditorApp& app, const std::filesystem::path& file) {
  const auto& d = app.screenshotDialog;
  ScreenshotRequest r;
  r.file = file;
  PictureOptions& o = r.picture;
  static const render::NamedView kViews[] = {render::NamedView::ThreeQuarter, render::NamedView::Side,
                                             render::NamedView::Front,        render::NamedView::Back,
                                             render::NamedView::Top,          render::NamedView::ThreeQuarter};
  if (d.view == 0) {  // the viewport's direction and projection, framed on the creature
    const render::OrbitCamera& c = app.view.camera;
    o.yaw = c.yawDegrees;
    o.pitch = c.pitchDegrees;
    o.projection = c.projection;
    if (c.projection == render::Projection::Perspective) o.fov = c.fovYDegrees;
  } else if (d.view == 6) {
    o.yaw = d.yaw;
    o.pitch = d.pitch;
    o.projection = d.ortho ? render::Projection::Orthographic : render::Projection::Perspective;
    if (!d.ortho) o.fov = d.fov;
  } else {
    o.view = kViews[std::clamp(d.view, 0, 5)];
  }
  if (d.fit) o.longSide = std::max(d.width, d.height);
  else o.size = std::pair{d.width, d.height};
  o.silhouette = d.look == 1;
  o.lineArt = d.look == 2;
  o.xray = d.look == 0 && d.xray;
  o.wireframe = d.look == 0 && d.wireframe;
  o.ground = d.ground;
  o.transparent = d.transparent;
  o.turnaround = d.turnaround;
  o.title = app.file.path.empty() ? "untitled" : documentTitle(app.file.path);
  return r;
}

void drawScreenshotOptions(EditorApp& app) {
  auto& d = app.screenshotDialog;
  ImGui::Separator();
  ImGui::SetNextItemWidth(200);
  ImGui::InputInt2("Size (px)", &d.width);
  d.width = std::clamp(d.width, 16, kMaxImageSide);
  d.height = std::clamp(d.height, 16, int(std::min<long>(kMaxImageSide, kMaxImagePixels / d.width)));
  ImGui::SameLine();
  ImGui::Checkbox("Fit to the creature", &d.fit);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Keep the longer side and fit the other to the creature, with a margin all round");
  const char* views[] = {"The viewport's direction", "Side", "Front", "Back", "Top", "Three-quarter", "Custom"};
  ImGui::SetNextItemWidth(200);
  ImGui::Combo("View", &d.view, views, 7);
  if (d.view == 6) {
    ImGui::SetNextItemWidth(200);
    ImGui::SliderFloat("Yaw", &d.yaw, -180.0f, 180.0f, "%.0f deg");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(160);
    ImGui::SliderFloat("Pitch", &d.pitch, -90.0f, 90.0f, "%.0f deg");
    ImGui::Checkbox("Orthographic", &d.ortho);
    if (!d.ortho) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(160);
      ImGui::SliderFloat("Field of view", &d.fov, 5.0f, 120.0f, "%.0f deg");
    }
  }
  const char* looks[] = {"Clay", "Silhouette", "Line art"};
  ImGui::SetNextItemWidth(200);
  ImGui::Combo("Look", &d.look, looks, 3);
  if (d.look == 0) {
    ImGui::SameLine();
    ImGui::Checkbox("X-ray bones", &d.xray);
    ImGui::SameLine();
    ImGui::Checkbox("Wireframe", &d.wireframe);
  }
  ImGui::Checkbox("Ground shadow and line", &d.ground);
  ImGui::SameLine();
  ImGui::Checkbox("Transparent background", &d.transparent);
  ImGui::Checkbox("Turnaround sheet", &d.turnaround);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Front, side, back and top to one scale with a scale bar, and the view above, on one sheet");
  if (!app.model.current.doc.pose.empty()) {
    ImGui::SameLine();
    ImGui::Checkbox("Posed (off: at rest)", &d.posed);
  }
  ImGui::Separator();
}

CommandResult writeScreenshot(EditorApp& app, const ScreenshotRequest& r) {
  if (!app.shown) return {false, "Screenshot: nothing to draw"};
  // At rest: the evaluated state the pose is applied to.
  const bool rest = !app.screenshotDialog.posed && app.pose.rest;
  const CreatureState& state = rest ? *app.pose.rest : *app.shown;
  const MergedSurface& welded = rest ? app.pose.restWelded : app.shownWelded;
  const render::DrawList list = creatureDrawList(state, welded.ok() ? &welded.mesh : nullptr);
  Image image;
  std::string error = renderImageWith(*app.renderer, list, r.picture, image);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!error.empty()) return {false, "Screenshot: " + error};
  if (io::WriteResult w = io::writePng(r.file, image.width, image.height, image.rgba); !w)
    return {false, "Screenshot: " + w.error};
  return {true, "wrote " + displayPath(r.file) + " (" + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + ", " + describePicture(r.picture) + ")"};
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
