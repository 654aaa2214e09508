// Modal dialogs: a path prompt (open, save as, export, screenshot; there is no native file
// dialog in our packages, and a typed path works everywhere), and yes/no/cancel questions
// (unsaved work, crash recovery).
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/export_commands.h"

namespace bm::app {
namespace {

void runPathAction(EditorApp& app, const std::string& kind, const std::filesystem::path& path) {
  if (kind == "open") return openFile(app, path);
  if (kind == "saveas") return saveFile(app, path);
  if (kind == "screenshot") {
    ScreenshotRequest r;
    r.file = path;
    auto& d = app.screenshotDialog;
    r.width = d.width;
    r.height = d.height;
    r.useCurrentView = d.view == 0;
    const render::NamedView views[] = {render::NamedView::Side, render::NamedView::Side, render::NamedView::Front,
                                       render::NamedView::Top, render::NamedView::ThreeQuarter};
    r.view = views[d.view];
    r.transparent = d.transparent;
    r.silhouette = d.silhouette;
    return reportResult(app, writeScreenshot(app, r));
  }
  if (!app.shown) return app.say("Export: nothing to export", true);
  ExportFormat f = kind == "export-obj"        ? ExportFormat::Obj
                   : kind == "export-glb"      ? ExportFormat::Glb
                   : kind == "export-skeleton" ? ExportFormat::Skeleton
                                               : ExportFormat::Stl;
  app.progress = 0.5f;
  reportResult(app, app.model.library ? exportDocument(*app.model.library, app.shownSnapshot.doc, *app.shown, f, path)
                                      : exportCreature(*app.shown, f, path));
  app.progress = -1;
}

}  // namespace

void drawDialogs(EditorApp& app) {
  ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  if (!app.pathDialog.empty()) {
    ImGui::OpenPopup("File");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(640, 0));
  }
  if (ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
    const std::string& k = app.pathDialog;
    ImGui::TextUnformatted(k == "open" ? "Open a creature document" : k == "saveas" ? "Save the creature as"
                           : k == "screenshot" ? "Screenshot to PNG" : "Export to");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    bool enter = ImGui::InputText("##path", app.pathBuffer, sizeof app.pathBuffer, ImGuiInputTextFlags_EnterReturnsTrue);
    if (k == "screenshot") {
      auto& d = app.screenshotDialog;
      ImGui::SetNextItemWidth(200);
      ImGui::InputInt2("Size (px)", &d.width);
      d.width = std::clamp(d.width, 16, 8192);
      d.height = std::clamp(d.height, 16, 8192);
      const char* views[] = {"Current view", "Side", "Front", "Top", "Three-quarter"};
      ImGui::SetNextItemWidth(200);
      ImGui::Combo("View", &d.view, views, 5);
      ImGui::Checkbox("Transparent background", &d.transparent);
      ImGui::SameLine();
      ImGui::Checkbox("Flat silhouette", &d.silhouette);
    }
    if (ImGui::Button("OK", ImVec2(120, 0)) || enter) {
      std::string kind = app.pathDialog;
      app.pathDialog.clear();
      ImGui::CloseCurrentPopup();
      if (app.pathBuffer[0]) runPathAction(app, kind, app.pathBuffer);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      app.pathDialog.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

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
      for (std::size_t i = 0; i < app.question->answers.size(); ++i) {
        if (i) ImGui::SameLine();
        if (ImGui::Button(app.question->answers[i].first.c_str(), ImVec2(150, 0))) chosen = app.question->answers[i].second;
        app.recordItem("answer:" + app.question->answers[i].first);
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
