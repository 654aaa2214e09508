// The menu bar (File, Edit, View, Pose, Export) and the keyboard shortcuts; both call the same
// actions.
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/stand_command.h"
#include "engine/skin/limit_surface.h"

namespace bm::app {
namespace {

void setView(EditorApp& app, render::NamedView v) {
  render::OrbitCamera named = render::namedViewCamera(v);
  app.view.camera.yawDegrees = named.yawDegrees;
  app.view.camera.pitchDegrees = named.pitchDegrees;
  app.view.camera.projection = named.projection;
  app.view.frameRequested = true;
}

// The View menu: named views, framing, display modes, the smooth surface and the navigation style.
void drawViewMenu(EditorApp& app) {
  if (ImGui::MenuItem("Front", "1")) setView(app, render::NamedView::Front);
  if (ImGui::MenuItem("Side", "3")) setView(app, render::NamedView::Side);
  if (ImGui::MenuItem("Top", "7")) setView(app, render::NamedView::Top);
  if (ImGui::MenuItem("Three-quarter", "0")) setView(app, render::NamedView::ThreeQuarter);
  bool ortho = app.view.camera.projection == render::Projection::Orthographic;
  if (ImGui::MenuItem("Orthographic", "5", &ortho))
    app.view.camera.projection = ortho ? render::Projection::Orthographic : render::Projection::Perspective;
  if (ImGui::MenuItem("Frame selected", "F")) app.view.frameRequested = app.view.frameSelection = true;
  if (ImGui::MenuItem("Frame all", "A")) app.view.frameRequested = true;
  ImGui::Separator();
  ImGui::MenuItem("Grid", "G", &app.view.options.grid.show);
  if (ImGui::MenuItem("X-ray bones", "X", &app.view.options.xray)) app.pickerStale = true;
  ImGui::MenuItem("Wireframe", "Z", &app.view.options.wireframe);
  if (ImGui::BeginMenu("Smooth surface")) {
    static const char* const kLevels[] = {"Cage (no smoothing)", "1 level", "2 levels", "3 levels"};
    static const char* const kKeys[] = {"Ctrl+0", "Ctrl+1", "Ctrl+2", "Ctrl+3"};
    for (int l = 0; l <= kMaxSmoothLevels; ++l)
      if (ImGui::MenuItem(kLevels[l], kKeys[l], app.view.smoothLevels == l)) app.view.smoothLevels = l;
    ImGui::EndMenu();
  }
  ImGui::MenuItem("Silhouette", "S", &app.view.options.silhouette);
  ImGui::MenuItem("Outliner (the parts list)", nullptr, &app.view.showOutliner);
  ImGui::MenuItem("Balance (centre of mass over the feet)", nullptr, &app.view.showBalance);
  ImGui::Separator();
  bool maya = app.view.navigation == NavigationStyle::Maya;
  if (ImGui::MenuItem("Maya navigation (Alt + mouse)", nullptr, maya)) {
    app.view.navigation = NavigationStyle::Maya;
    saveSettingsNow(app);
  }
  if (ImGui::MenuItem("Blender navigation (middle mouse)", nullptr, !maya)) {
    app.view.navigation = NavigationStyle::Blender;
    saveSettingsNow(app);
  }
}

// The File menu: new, open (a file, an example, a recent one), save, the dialogs' kind, quit.
void drawFileMenu(EditorApp& app) {
  if (ImGui::MenuItem("New", "Ctrl+N")) newFile(app);
  if (ImGui::BeginMenu("New from animal")) {
    for (const Animal& a : app.lib.library.animals)
      if (ImGui::MenuItem(a.info.name.c_str())) newFromAnimal(app, a.info.id);
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Open...", "Ctrl+O")) openPathDialog(app, "open", openFolder(app));
  // The examples stay one click away whichever folder the Open dialog starts in.
  const std::vector<ExampleFile> examples = listExamples(examplesFolder(app.baseLibraryDirs));
  bool examplesOpen = ImGui::BeginMenu("Open Example", !examples.empty());
  app.recordItem("menu:File:Examples");
  if (examplesOpen) {
    for (const ExampleFile& e : examples) {
      if (ImGui::MenuItem(e.name.c_str())) openFile(app, e.file);
      app.recordItem("menu:File:Example:" + e.file.filename().string());
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Open Recent", !app.settings.recentFiles.empty())) {
    for (const std::string& f : app.settings.recentFiles)
      if (ImGui::MenuItem(f.c_str())) openFile(app, f);
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S")) {
    if (app.file.path.empty()) openPathDialog(app, "saveas", suggestedPath(app, ".beast.json"));
    else saveFile(app);
  }
  if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) openPathDialog(app, "saveas", suggestedPath(app, ".beast.json"));
  ImGui::Separator();
  if (ImGui::MenuItem("Import animal...", "Ctrl+I")) openPathDialog(app, "import", openFolder(app));
  app.recordItem("menu:File:Import");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A rigged glTF model (.glb, .gltf) as a new library animal: see its cuts and joints, then write it");
  ImGui::Separator();
  drawFileDialogsMenuItem(app);
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(app);
}

// The Edit menu: undo, the connect and disconnect actions, and the options for arriving parts.
void drawEditMenu(EditorApp& app) {
  std::string u = "Undo " + app.model.history.undoLabel(), r = "Redo " + app.model.history.redoLabel();
  if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, app.model.history.canUndo())) reportResult(app, undo(app.model));
  if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, app.model.history.canRedo())) reportResult(app, redo(app.model));
  ImGui::Separator();
  if (ImGui::MenuItem("Connect", "C")) reportResult(app, connectSelection(app.model));
  if (ImGui::MenuItem("Unlink, keep shape")) reportResult(app, unlinkSelected(app.model));
  if (ImGui::MenuItem("Reset deformation")) reportResult(app, resetDeformation(app.model));
  if (ImGui::MenuItem("Reset entirely")) reportResult(app, resetEntirely(app.model));
  ImGui::MenuItem("Mirror", "M", &app.model.mirror);
  ImGui::MenuItem("Snap new parts to socket", nullptr, &app.model.snapToSocket);
  ImGui::MenuItem("Size new parts to socket", nullptr, &app.model.matchSizes);
  ImGui::MenuItem("New parts keep their posture", nullptr, &app.model.keepPosture);
  if (ImGui::MenuItem("Stand on the ground", "Shift+G")) reportResult(app, standCreature(app.model));
  ImGui::MenuItem("Keep standing after changes", nullptr, &app.model.autoStand);
}

// The Export menu: each mesh format, the skeleton, the rig and a screenshot.
void drawExportMenu(EditorApp& app) {
  if (ImGui::MenuItem("OBJ (welded quads, a part per object, UVs)...")) openPathDialog(app, "export-obj", suggestedPath(app, ".obj"));
  app.recordItem("menu:Export:OBJ");
  if (ImGui::MenuItem("glb (normals, UVs; a node per part or merged)...")) openPathDialog(app, "export-glb", suggestedPath(app, ".glb"));
  app.recordItem("menu:Export:glb");
  if (ImGui::MenuItem("STL (closed, for printing)...")) openPathDialog(app, "export-stl", suggestedPath(app, ".stl"));
  app.recordItem("menu:Export:STL");
  if (ImGui::MenuItem("Skeleton glb (a node per bone)...")) openPathDialog(app, "export-skeleton", suggestedPath(app, "_skeleton.glb"));
  if (ImGui::MenuItem("Rigged glb (skinned, a joint hierarchy, poses in Blender)..."))
    openPathDialog(app, "export-rig", suggestedPath(app, "_rig.glb"));
  app.recordItem("menu:Export:Rig");
  if (ImGui::MenuItem("Screenshot PNG...")) openPathDialog(app, "screenshot", suggestedPath(app, ".png"));
  app.recordItem("menu:Export:Screenshot");
}

}  // namespace

void drawMenuBar(EditorApp& app) {
  if (!ImGui::BeginMainMenuBar()) return;
  const bool fileOpen = ImGui::BeginMenu("File");
  app.recordItem("menu:File");
  if (fileOpen) {
    drawFileMenu(app);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    drawEditMenu(app);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    drawViewMenu(app);
    ImGui::EndMenu();
  }
  const bool poseOpen = ImGui::BeginMenu("Pose");
  app.recordItem("menu:Pose");
  if (poseOpen) {
    drawPoseMenu(app);
    ImGui::EndMenu();
  }
  const bool exportOpen = ImGui::BeginMenu("Export");
  app.recordItem("menu:Export");
  if (exportOpen) {
    drawExportMenu(app);
    ImGui::EndMenu();
  }
  std::string title = (app.file.path.empty() ? std::string("untitled") : app.file.path.filename().string()) +
                      (isDirty(app.model, app.file) ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 12);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

void handleShortcuts(EditorApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  for (const EditorApp::KeyPress& k : app.keyPresses)  // works over dialogs too: they are worth showing
    if (k.key == GLFW_KEY_F12)
      app.windowShot = app.options.screenshotOnExit.empty() ? windowShotPath() : app.options.screenshotOnExit;
  if (app.question || !app.pathDialog.empty() || app.native.dialog || app.importWindow) return;
  for (const EditorApp::KeyPress& k : app.keyPresses) {
    auto is = [&](int key) { return k.key == key; };
    if (k.ctrl) {
      if (is(GLFW_KEY_Z)) reportResult(app, k.shift ? redo(app.model) : undo(app.model));
      if (is(GLFW_KEY_Y)) reportResult(app, redo(app.model));
      if (is(GLFW_KEY_S)) {
        if (k.shift || app.file.path.empty()) openPathDialog(app, "saveas", suggestedPath(app, ".beast.json"));
        else saveFile(app);
      }
      if (is(GLFW_KEY_O)) openPathDialog(app, "open", openFolder(app));
      if (is(GLFW_KEY_I)) openPathDialog(app, "import", openFolder(app));
      if (is(GLFW_KEY_N)) newFile(app);
      if (is(GLFW_KEY_Q)) requestQuit(app);
      for (int l = 0; l <= kMaxSmoothLevels; ++l)
        if (is(GLFW_KEY_0 + l) || is(GLFW_KEY_KP_0 + l)) app.view.smoothLevels = l;
      continue;
    }
    if (io.WantTextInput) continue;
    if (is(GLFW_KEY_W)) app.gizmo.mode = GizmoMode::Translate;
    if (is(GLFW_KEY_E)) app.gizmo.mode = GizmoMode::Rotate;
    if (is(GLFW_KEY_R)) app.gizmo.mode = GizmoMode::Scale;
    if (is(GLFW_KEY_L)) app.gizmo.space = app.gizmo.space == GizmoSpace::World ? GizmoSpace::Local : GizmoSpace::World;
    if (is(GLFW_KEY_C)) reportResult(app, connectSelection(app.model));
    if (is(GLFW_KEY_M)) app.model.mirror = !app.model.mirror;
    if (is(GLFW_KEY_P)) togglePoseMode(app);
    if (is(GLFW_KEY_F)) app.view.frameRequested = app.view.frameSelection = true;
    if (is(GLFW_KEY_A)) app.view.frameRequested = true;
    if (is(GLFW_KEY_X)) {
      app.view.options.xray = !app.view.options.xray;
      app.pickerStale = true;
    }
    if (is(GLFW_KEY_Z)) app.view.options.wireframe = !app.view.options.wireframe;
    if (is(GLFW_KEY_S)) app.view.options.silhouette = !app.view.options.silhouette;
    if (is(GLFW_KEY_G) && k.shift) reportResult(app, standCreature(app.model));
    else if (is(GLFW_KEY_G)) app.view.options.grid.show = !app.view.options.grid.show;
    if (is(GLFW_KEY_ESCAPE) && app.pose.on) app.pose.joint.clear();
    else if (is(GLFW_KEY_ESCAPE)) clearSelection(app.model);
    if (is(GLFW_KEY_1) || is(GLFW_KEY_KP_1)) setView(app, render::NamedView::Front);
    if (is(GLFW_KEY_3) || is(GLFW_KEY_KP_3)) setView(app, render::NamedView::Side);
    if (is(GLFW_KEY_7) || is(GLFW_KEY_KP_7)) setView(app, render::NamedView::Top);
    if (is(GLFW_KEY_0) || is(GLFW_KEY_KP_0)) setView(app, render::NamedView::ThreeQuarter);
    if (is(GLFW_KEY_5) || is(GLFW_KEY_KP_5))
      app.view.camera.projection = app.view.camera.projection == render::Projection::Orthographic
                                       ? render::Projection::Perspective
                                       : render::Projection::Orthographic;
  }
}

}  // namespace bm::app
