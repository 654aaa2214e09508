// The editor's file dialogs: the desktop's own (app/platform/file_dialog.h: the portal, else
// zenity or kdialog) when there is one and they are on, else our typed-path dialog
// (dialogs.cpp), which is also what the tests drive (BM_NATIVE_DIALOGS=0). While the desktop's
// dialog is open the editor keeps drawing and shows a modal note; Open and Save As act on the
// chosen file at once, exports and screenshots show their options with it first.
#include <imgui.h>

#include <cstdlib>
#include <ctime>

#include "app/editor/editor_app.h"
#include "app/platform/user_dirs.h"

namespace bm::app {
namespace fs = std::filesystem;

unsigned long x11WindowOf(GLFWwindow* window);  // x11_window.cpp

namespace {

struct PathKind {
  const char* kind;
  const char* title;   // the desktop dialog's title
  const char* accept;  // its OK button
  const char* extension;
  const char* filterName;
};
constexpr PathKind kKinds[] = {
    {"open", "Open a creature", "Open", ".beast.json", "Creature documents"},
    {"saveas", "Save the creature as", "Save", ".beast.json", "Creature documents"},
    {"export-obj", "Export OBJ", "Export", ".obj", "OBJ meshes"},
    {"export-glb", "Export glb", "Export", ".glb", "glTF binary"},
    {"export-stl", "Export STL", "Export", ".stl", "STL meshes"},
    {"export-skeleton", "Export the skeleton", "Export", ".glb", "glTF binary"},
    {"export-rig", "Export the rigged creature", "Export", ".glb", "glTF binary"},
    {"screenshot", "Screenshot", "Choose", ".png", "PNG images"},
    {"import", "Import a rigged model as an animal", "Import", ".glb|.gltf", "glTF models"},
};

const PathKind& kindOf(const std::string& kind) {
  for (const PathKind& k : kKinds)
    if (kind == k.kind) return k;
  return kKinds[3];  // a glb, as the typed dialog assumes for unknown kinds
}

platform::FileDialogRequest requestFor(const EditorApp& app, const std::string& kind, const std::string& initial) {
  const PathKind& k = kindOf(kind);
  platform::FileDialogRequest q;
  q.save = kind != "open" && kind != "import";
  q.title = std::string("beastmaster: ") + k.title;
  q.acceptLabel = k.accept;
  fs::path p = absolutePath(initial);
  std::error_code ec;
  bool folder = initial.empty() || initial.back() == '/' || fs::is_directory(p, ec);
  q.folder = folder ? p : p.parent_path();
  if (q.folder.filename().empty() && q.folder.has_parent_path()) q.folder = q.folder.parent_path();  // "examples/"
  if (q.save && !folder) q.name = p.filename().string();
  std::vector<std::string> patterns;  // ".glb|.gltf": either
  for (std::string rest = k.extension; !rest.empty();) {
    const auto bar = rest.find('|');
    patterns.push_back("*" + rest.substr(0, bar));
    rest = bar == std::string::npos ? std::string() : rest.substr(bar + 1);
  }
  q.filters.push_back({k.filterName, patterns});
  if (!q.save) q.filters.push_back({"All files", {"*"}});
  q.parentWindow = app.window ? x11WindowOf(app.window) : 0;
  return q;
}

// None of the desktop's dialogs could be shown: ours, saying why the first time.
void fallBack(EditorApp& app, const std::string& kind, const std::string& initial, const std::string& why) {
  if (!app.native.saidMissing) {
    app.native.saidMissing = true;
    app.say("no desktop file dialog here (" + why + "); using the built-in one (File > Desktop file dialogs turns them off)");
  }
  openTypedPathDialog(app, kind, initial);
}

void useChosen(EditorApp& app, const std::string& kind, const fs::path& chosen) {
  if (kind == "open") return openFile(app, chosen);
  if (kind == "import") return startImport(app, chosen);
  fs::path target = withExtension(chosen, pathKindExtension(kind));
  if (kind != "saveas") {  // exports and screenshots: their options, with the chosen path
    openTypedPathDialog(app, kind, target.string());
    app.pathChosen = true;
    return;
  }
  std::error_code ec;
  if (target == chosen || !fs::exists(target, ec)) return saveFile(app, target);
  // The dialog asked about replacing the name as typed, not the one with the extension added.
  PendingQuestion q;
  q.title = "Replace the file?";
  q.text = displayPath(target) + " already exists. Replace it?";
  q.answers.push_back({"Replace", [&app, target] { saveFile(app, target); }});
  q.answers.push_back({"Cancel", [] {}});
  q.enterAnswer = q.escapeAnswer = 1;
  app.question = std::move(q);
}

constexpr const char* kWaitPopup = "Desktop file dialog";

void drawWaiting(EditorApp& app) {
  if (app.native.dialog) ImGui::OpenPopup(kWaitPopup);
  ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(520, 0));
  if (!ImGui::BeginPopupModal(kWaitPopup, nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) return;
  if (!app.native.dialog) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::TextWrapped("Choose the file in the desktop's file dialog (%s); the editor goes on when it closes.",
                     app.native.dialog->backend().c_str());
  app.recordItem("dialog:native-wait");
  if (ImGui::Button("Cancel", ImVec2(150, 0))) app.native.dialog.reset();  // closes it
  app.recordItem("dialog:native-cancel");
  ImGui::SameLine();
  if (ImGui::Button("Use the built-in dialog", ImVec2(200, 0))) {
    app.native.dialog.reset();
    openTypedPathDialog(app, app.native.kind, app.native.initial);
  }
  if (!app.native.dialog) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace

const char* pathKindExtension(const std::string& kind) { return kindOf(kind).extension; }

bool nativeDialogsOn(const EditorApp& app) {
  if (const char* e = std::getenv("BM_NATIVE_DIALOGS"); e && *e) return std::string(e) != "0";
  return app.settings.nativeDialogs;
}

void openTypedPathDialog(EditorApp& app, const std::string& kind, const std::string& initial) {
  app.pathDialog = kind;
  app.pathListingKey.clear();
  app.pathSelectName = true;
  app.pathChosen = false;
  std::snprintf(app.pathBuffer, sizeof app.pathBuffer, "%s", initial.c_str());
}

void openPathDialog(EditorApp& app, const std::string& kind, const std::string& initial) {
  if (app.native.dialog) return;  // one at a time
  if (!nativeDialogsOn(app)) return openTypedPathDialog(app, kind, initial);
  auto d = platform::startFirstAvailable(platform::desktopBackends(platform::desktopEnvironment()),
                                         requestFor(app, kind, initial));
  platform::DialogOutcome o = d->poll();
  if (o.state == platform::DialogState::Failed) return fallBack(app, kind, initial, o.error);
  app.native.dialog = std::move(d);
  app.native.kind = kind;
  app.native.initial = initial;
}

void drawNativeDialog(EditorApp& app) {
  EditorApp::NativeDialog& n = app.native;
  if (n.dialog) {
    platform::DialogOutcome o = n.dialog->poll();
    if (o.state != platform::DialogState::Pending) {
      n.dialog.reset();
      if (o.state == platform::DialogState::Chosen) useChosen(app, n.kind, o.path);
      else if (o.state == platform::DialogState::Failed) fallBack(app, n.kind, n.initial, o.error);
      // Cancelled: nothing changes.
    }
  }
  drawWaiting(app);
}

bool drawChosenPath(EditorApp& app) {
  ImGui::TextDisabled("Chosen in the desktop's file dialog");
  ImGui::SameLine();
  bool change = ImGui::SmallButton("Change...");
  app.recordItem("dialog:change");
  return change;
}

void drawFileDialogsMenuItem(EditorApp& app) {
  const char* forced = std::getenv("BM_NATIVE_DIALOGS");
  bool byEnvironment = forced && *forced;
  bool on = nativeDialogsOn(app);
  if (ImGui::MenuItem("Desktop file dialogs", nullptr, &on, !byEnvironment)) {
    app.settings.nativeDialogs = on;
    saveSettingsNow(app);
  }
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(byEnvironment ? "Set for this session by BM_NATIVE_DIALOGS=%s"
                                    : "Open, Save As and Export in the desktop's own file dialog%s",
                      byEnvironment ? forced : "");
}

fs::path windowShotPath() {
  std::time_t now = std::time(nullptr);
  char stamp[32] = "";
  std::tm local{};
  if (localtime_r(&now, &local)) std::strftime(stamp, sizeof stamp, "%Y-%m-%d-%H%M%S", &local);
  return platform::documentsFolderForWriting() / (std::string("beastmaster-window-") + stamp + ".png");
}

}  // namespace bm::app
