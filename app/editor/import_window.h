// File > Import animal (issue 16 item 6; README "Importing an animal"): a rigged glTF model picked
// in the file dialog is shown cut into its parts, each part in its slot's colour and each cut as a
// loop in its colour, with the joints listed by slot; a slider per cut moves it along its limb by
// whole edge loops, a combo per joint gives it another slot, and Write makes the animal in the
// user library, which is then scanned again so the new animal is in every selector. The import
// runs off the UI thread (model/import_session.h).
#pragma once

#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "app/editor/model/import_session.h"
#include "render/camera.h"
#include "render/view_target.h"

namespace bm::app {

struct EditorApp;

struct ImportWindow {
  std::unique_ptr<ImportSession> session;
  render::OrbitCamera camera = render::namedViewCamera(render::NamedView::ThreeQuarter);
  bool frameRequested = true;
  render::ViewTarget target;
  unsigned texture = 0;  // the target's resolved picture, drawn as the preview image
  // What the picture in `texture` shows: drawn again only when one of these changed (a software
  // renderer takes tens of milliseconds for it).
  struct Drawn {
    std::uint64_t surface = ~0ull;
    int width = 0, height = 0;
    float yaw = 0, pitch = 0, distance = 0;
    glm::vec3 target{0};
    bool operator==(const Drawn& o) const {
      return surface == o.surface && width == o.width && height == o.height && yaw == o.yaw && pitch == o.pitch &&
             distance == o.distance && target == o.target;
    }
  } drawn;
  // The preview image this frame (window pixels; width 0: not shown).
  float x = 0, y = 0, width = 0, height = 0;
  // The cut surface with its quads in slot order, and each slot's range of them.
  QuadMesh surface;
  std::vector<std::pair<Slot, std::pair<std::uint32_t, std::uint32_t>>> slotQuads;
  const import::ImportResult* surfaceOf = nullptr;  // the result `surface` was made from
  char id[64] = {}, name[65] = {};
  std::string writeError;  // the last Write's failure, shown until the next change
};

// Opens the window on `model` (the file dialog's answer): its import starts at once.
void startImport(EditorApp& app, const std::filesystem::path& model);
// The window, while open (a modal over the editor).
void drawImportWindow(EditorApp& app);
// The preview into its image (after ImGui::Render, before ImGui's draw data is drawn).
void renderImportPreview(EditorApp& app);
// Collects the background run's outcome (each frame loop pass); true when a frame should be drawn.
bool pollImport(EditorApp& app);
bool importBusy(const EditorApp& app);

}  // namespace bm::app
