// Modal dialogs: a path prompt (open, save as, export, screenshot; the fallback when the
// desktop has no file dialog of its own or they are off, file_dialogs.cpp, and what the tests
// drive) that lists the folder the path points into (click a file to take its name,
// double-click to use it, click a folder to go in) and says the full path that will be
// written; after the desktop's dialog chose an export's path, the same prompt shows that path
// and the options; and yes/no/cancel questions (unsaved work, crash recovery).
#include <imgui.h>

#include <cstdlib>

#include "app/editor/editor_app.h"
#include "app/editor/model/export_commands.h"
#include "app/platform/user_dirs.h"

namespace bm::app {
namespace fs = std::filesystem;
namespace {

const char* extensionOf(const std::string& kind) { return pathKindExtension(kind); }

// Buttons to the folders people go to (as a desktop dialog's side bar): the examples (when
// opening), the documents folder and the home folder. The typed name is kept when saving.
void drawPlaces(EditorApp& app) {
  const bool open = app.pathDialog == "open";
  const std::string name = open ? std::string() : fs::path(app.pathBuffer).filename().string();
  auto place = [&](const char* label, const fs::path& folder) {
    std::error_code ec;
    if (folder.empty() || !fs::is_directory(folder, ec)) return;
    ImGui::SameLine();
    if (ImGui::SmallButton(label)) std::snprintf(app.pathBuffer, sizeof app.pathBuffer, "%s", (folder / name).c_str());
    app.recordItem(std::string("place:") + label);
  };
  ImGui::TextDisabled("Go to");
  if (open) place("Examples", examplesFolder(app.baseLibraryDirs));
  place("Documents", platform::documentsFolder());
  if (const char* home = std::getenv("HOME"); home && *home) place("Home", home);
}

// The folder listing under the path field; returns a path to use at once (double-click) or empty.
fs::path drawListing(EditorApp& app) {
  const std::string& kind = app.pathDialog;
  std::string key = fs::path(app.pathBuffer).parent_path().string() + "|" + kind;
  std::error_code ec;
  if (fs::is_directory(app.pathBuffer, ec)) key = std::string(app.pathBuffer) + "|" + kind;
  if (key != app.pathListingKey) {
    app.pathListing = listFolder(app.pathBuffer, extensionOf(kind));
    app.pathListingKey = key;
  }
  const FolderListing& l = app.pathListing;
  drawPlaces(app);
  ImGui::TextDisabled("In %s:", displayPath(l.folder).c_str());
  fs::path use;
  ImGui::BeginChild("##listing", ImVec2(0, 180), true);
  if (!l.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%s", l.error.c_str());
  auto setBuffer = [&](const fs::path& p) { std::snprintf(app.pathBuffer, sizeof app.pathBuffer, "%s", p.c_str()); };
  if (l.folder.has_parent_path() && l.folder != l.folder.root_path() && ImGui::Selectable("../", false))
    setBuffer(l.folder.parent_path() / "");
  for (const fs::path& d : l.folders)
    if (ImGui::Selectable((d.string() + "/").c_str(), false)) setBuffer(l.folder / d / "");
  std::string name = fs::path(app.pathBuffer).filename().string();
  for (const fs::path& f : l.files) {
    if (ImGui::Selectable(f.c_str(), f == name, ImGuiSelectableFlags_AllowDoubleClick)) {
      setBuffer(l.folder / f);
      if (ImGui::IsMouseDoubleClicked(0)) use = l.folder / f;
    }
    app.recordItem("file:" + f.string());
  }
  if (l.error.empty() && l.files.empty())
    ImGui::TextDisabled("(no %s files here)", extensionOf(kind));
  ImGui::EndChild();
  return use;
}

void runPathAction(EditorApp& app, const std::string& kind, const std::filesystem::path& path) {
  if (kind == "open") return openFile(app, path);
  if (kind == "import") return startImport(app, path);
  if (kind == "saveas") return saveFile(app, path);
  if (kind == "screenshot") return reportResult(app, writeScreenshot(app, screenshotRequest(app, path)));
  if (!app.shown) return app.say("Export: nothing to export", true);
  ExportFormat f = kind == "export-obj"        ? ExportFormat::Obj
                   : kind == "export-glb"      ? ExportFormat::Glb
                   : kind == "export-skeleton" ? ExportFormat::Skeleton
                   : kind == "export-rig"      ? ExportFormat::Rig
                                               : ExportFormat::Stl;
  app.progress = 0.5f;
  const io::MeshExportOptions& options = exportOptionsFor(app, kind);
  reportResult(app, app.model.library ? exportDocument(*app.model.library, app.shownSnapshot.doc, *app.shown, f, path, options)
                                      : exportCreature(*app.shown, f, path, options));
  app.progress = -1;
}

// The path field's callback: a typed "~/" is the home folder, as in a shell; when the dialog
// opens, the file name (its stem) is selected, so typing replaces it and keeps the folder and
// extension.
int selectFileName(ImGuiInputTextCallbackData* d) {
  auto* a = static_cast<EditorApp*>(d->UserData);
  const char* home = std::getenv("HOME");
  if (d->BufTextLen >= 2 && d->Buf[0] == '~' && d->Buf[1] == '/' && home && *home) {
    d->DeleteChars(0, 1);
    d->InsertChars(0, home);
  }
  if (!a->pathSelectName) return 0;
  a->pathSelectName = false;
  std::string text(d->Buf, d->BufTextLen);
  std::size_t slash = text.find_last_of('/');
  int start = slash == std::string::npos ? 0 : int(slash) + 1;
  std::size_t dot = text.find('.', start);
  d->SelectionStart = start;
  d->SelectionEnd = d->CursorPos = dot == std::string::npos ? d->BufTextLen : int(dot);
  return 0;
}

// The line under the path: what the action will do with it, or why it cannot; a line in every
// case, so the buttons stay where they are.
void drawPathLine(const EditorApp& app, const fs::path& target, bool writes, bool isFolder) {
  std::error_code ec;
  if (!app.pathBuffer[0] || isFolder) {
    ImGui::TextDisabled(writes ? "Type a file name after the folder" : "Pick a file above, or type its path");
  } else if (writes) {
    bool exists = fs::exists(target, ec);
    ImGui::TextWrapped("Writes %s%s", displayPath(target).c_str(), exists ? " (replaces the file there)" : "");
  } else if (!fs::is_regular_file(target, ec)) {
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1), "No such file: %s", displayPath(target).c_str());
  } else {
    ImGui::TextDisabled("Opens %s", displayPath(target).c_str());
  }
}

// The path dialog of Open, Save as, Screenshot, Import and the exports.
void drawPathDialog(EditorApp& app, ImVec2 centre) {
  if (!app.pathDialog.empty()) {
    ImGui::OpenPopup("File");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(640, 0));
  }
  if (ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
    const std::string& k = app.pathDialog;
    bool writes = k != "open" && k != "import";
    ImGui::TextUnformatted(k == "open" ? "Open a creature document (.beast.json)" : k == "saveas" ? "Save the creature as"
                           : k == "screenshot" ? "Screenshot to PNG" : k == "import" ? "Import a rigged model (.glb, .gltf) as an animal"
                           : "Export to");
    bool change = app.pathChosen && drawChosenPath(app);  // chosen in the desktop's dialog
    if (ImGui::IsWindowAppearing() && !app.pathChosen) ImGui::SetKeyboardFocusHere();
    if (!app.pathChosen) ImGui::SetNextItemWidth(-1);
    bool enter = !app.pathChosen && ImGui::InputText("##path", app.pathBuffer, sizeof app.pathBuffer,
                                  ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackAlways, selectFileName, &app);
    // Enter also when the field lost focus (opened from a menu, or after clicking the listing).
    bool escape = ImGui::IsKeyPressed(GLFW_KEY_ESCAPE);
    for (const EditorApp::KeyPress& kp : app.keyPresses) {
      enter |= !ImGui::IsWindowAppearing() && (kp.key == GLFW_KEY_ENTER || kp.key == GLFW_KEY_KP_ENTER);
      escape |= kp.key == GLFW_KEY_ESCAPE;
    }
    if (!app.pathChosen) app.recordItem("dialog:path");
    fs::path use = k.empty() || app.pathChosen ? fs::path() : drawListing(app);
    fs::path target = writes ? withExtension(app.pathBuffer, extensionOf(k)) : fs::path(app.pathBuffer);
    std::error_code ec;
    bool isFolder = app.pathBuffer[0] && fs::is_directory(app.pathBuffer, ec);
    drawPathLine(app, target, writes, isFolder);
    if (k == "screenshot") drawScreenshotOptions(app);
    drawExportOptions(app, k);
    bool ok = ImGui::Button(k == "open" ? "Open" : k == "saveas" ? "Save" : k == "import" ? "Import" : "Write", ImVec2(120, 0));
    app.recordItem("dialog:ok");
    if (!use.empty()) target = use;
    if ((ok || enter || !use.empty()) && app.pathBuffer[0] && !isFolder) {
      std::string kind = app.pathDialog;
      app.pathDialog.clear();
      ImGui::CloseCurrentPopup();
      runPathAction(app, kind, absolutePath(target));
    } else if ((ok || enter) && isFolder) {
      app.pathListingKey.clear();  // Enter on a folder goes into it
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || escape || change) {
      std::string kind = app.pathDialog, path = app.pathBuffer;
      app.pathDialog.clear();
      ImGui::CloseCurrentPopup();
      if (change) openPathDialog(app, kind, path);
    }
    ImGui::EndPopup();
  }
}

// A question (unsaved changes, replace a file) with its answers; Enter and Escape give theirs.
void drawQuestion(EditorApp& app, ImVec2 centre) {
  if (app.question) {
    ImGui::OpenPopup("Question");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(520, 0));
  }
  if (ImGui::BeginPopupModal("Question", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
    if (app.question) {
      ImGui::TextUnformatted(app.question->title.c_str());
      ImGui::Separator();
      ImGui::TextWrapped("%s", app.question->text.c_str());
      std::function<void()> chosen;
      const PendingQuestion& q = *app.question;
      for (std::size_t i = 0; i < q.answers.size(); ++i) {
        if (i) ImGui::SameLine();
        const bool byEnter = int(i) == q.enterAnswer;
        // The answer Enter gives is marked and drawn as the default button.
        if (byEnter) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        const std::string label = q.answers[i].first + (byEnter ? " (Enter)" : "") + "##" + q.answers[i].first;
        if (ImGui::Button(label.c_str(), ImVec2(150, 0))) chosen = q.answers[i].second;
        if (byEnter) ImGui::PopStyleColor();
        app.recordItem("answer:" + q.answers[i].first);
      }
      if (!ImGui::IsWindowAppearing())
        for (const EditorApp::KeyPress& kp : app.keyPresses) {
          const bool enter = kp.key == GLFW_KEY_ENTER || kp.key == GLFW_KEY_KP_ENTER;
          const int answer = enter ? q.enterAnswer : kp.key == GLFW_KEY_ESCAPE ? q.escapeAnswer : -1;
          if (!chosen && answer >= 0 && answer < int(q.answers.size())) chosen = q.answers[std::size_t(answer)].second;
        }
      if (chosen) {
        app.question.reset();
        ImGui::CloseCurrentPopup();
        chosen();
      }
    } else {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace

void drawDialogs(EditorApp& app) {
  drawNativeDialog(app);
  const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  drawPathDialog(app, centre);
  drawQuestion(app, centre);
}

void drawStatusBar(EditorApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - Layout::kStatusHeight));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, Layout::kStatusHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (app.progress >= 0) {
    ImGui::ProgressBar(app.progress, ImVec2(160, 16));
    ImGui::SameLine();
  }
  ImVec4 col = app.statusIsError ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(0.85f, 0.85f, 0.85f, 1);
  std::string first = app.status.substr(0, app.status.find('\n'));
  ImGui::TextColored(col, "%s", first.c_str());
  if (ImGui::IsItemHovered() && first != app.status) ImGui::SetTooltip("%s", app.status.c_str());
  char right[128];
  std::snprintf(right, sizeof right, "frame %.1f ms | evaluate %.1f ms | %zu parts, %zu connections", app.frameMs,
                app.lastEvaluationMs, app.model.current.doc.parts.size(), app.model.current.doc.connections.size());
  ImGui::SameLine(io.DisplaySize.x - ImGui::CalcTextSize(right).x - 12);
  ImGui::TextDisabled("%s", right);
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace bm::app
