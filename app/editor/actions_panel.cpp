// Connect, the three disconnect modes, mirror and snap (thesis 4.2's action buttons), with the
// selection order spelled out because it decides which part deforms.
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/stand_command.h"

namespace bm::app {

namespace {

// Two lines, whatever is selected, so the buttons under them never move under the cursor: the
// first item (or how to start), the second (or how to pick it) and how many more there are.
void drawSelectionLines(EditorApp& app) {
  const auto groups = selectionGroups(app.model);
  auto item = [&](std::size_t i, const char* role) {
    const glm::vec3 t = selectionTint(int(i));
    std::string more = i == 1 && groups.size() > 2 ? "; and " + std::to_string(groups.size() - 2) + " more" : "";
    ImGui::TextColored(ImVec4(t.r, t.g, t.b, 1), "%s %s%s", role,
                       selectedItemName(app.model, app.model.selection[i], groups[i]).c_str(), more.c_str());
  };
  if (groups.empty()) {
    if (app.model.current.doc.parts.size() < 2)
      ImGui::TextDisabled("Pick animals above; then click a part in the view, Shift-click its neighbour, Connect.");
    else
      ImGui::TextDisabled("Click a part to select it (double-click: its connected group); Shift-click adds.");
  } else {
    item(0, "1st (connects, deforms):");
  }
  if (groups.size() >= 2) item(1, "2nd (stays):");
  else if (groups.empty())
    ImGui::TextDisabled(app.view.showOutliner ? "Or select in the parts list on the right (Shift or Ctrl-click adds)."
                                              : "View > Outliner lists every part to select from.");
  else ImGui::TextDisabled("Shift-click the part it should connect to, then Connect.");
}

// One line, so the panel keeps its height: the plausibility advice of the settled creature (the
// first finding, the rest on hover), or that there is none.
void drawAdvice(EditorApp& app) {
  if (app.model.current.doc.parts.empty()) return;
  if (!app.advice) {
    ImGui::TextDisabled("Advice: once the edit settles");
    return;
  }
  const std::vector<std::string>& lines = app.advice->advice;
  if (lines.empty()) {
    ImGui::TextDisabled("Advice: none (it stands, its bones carry it, its sides match)");
    app.recordItem("advice");
    return;
  }
  ImGui::TextColored(ImVec4(0.96f, 0.62f, 0.25f, 1), "Advice (%zu): %s", lines.size(), lines[0].c_str());
  app.recordItem("advice");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    for (const std::string& l : lines) ImGui::BulletText("%s", l.c_str());
    ImGui::TextDisabled("View > Balance shows the centre of mass over the feet. Advice never blocks an edit.");
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace

void drawActionsPanel(EditorApp& app) {
  ImGui::Separator();
  drawSelectionLines(app);
  if (ImGui::Button("Connect (C)", ImVec2(150, 0))) reportResult(app, connectSelection(app.model));
  app.recordItem("button:Connect");
  ImGui::SameLine();
  if (ImGui::Button("Undo", ImVec2(70, 0))) reportResult(app, undo(app.model));
  app.recordItem("button:Undo");
  ImGui::SameLine();
  if (ImGui::Button("Redo", ImVec2(70, 0))) reportResult(app, redo(app.model));
  app.recordItem("button:Redo");
  ImGui::SameLine();
  ImGui::Checkbox("Mirror (M)", &app.model.mirror);
  ImGui::SameLine();
  ImGui::Checkbox("Snap new parts", &app.model.snapToSocket);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new part lands on the socket of the part it hangs from");
  ImGui::Checkbox("Size new parts to their socket", &app.model.matchSizes);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A new or swapped part is scaled so it is as wide as its socket; the parts hanging from it follow");
  ImGui::SameLine();
  ImGui::Checkbox("Keep posture", &app.model.keepPosture);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A new part keeps the pose it has in its own animal (legs down, wings spread);\n"
                      "off: it turns to face its socket");
  if (ImGui::Button("Stand (Shift+G)", ImVec2(150, 0))) reportResult(app, standCreature(app.model));
  app.recordItem("button:Stand");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Turns and lifts the creature so that all its feet meet the ground");
  ImGui::SameLine();
  ImGui::Checkbox("Keep standing", &app.model.autoStand);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("After New from animal and after a part arrives, the creature stands as it stood");
  ImGui::TextUnformatted("Disconnect the 1st selected part:");
  if (ImGui::Button("Unlink, keep shape", ImVec2(170, 0))) reportResult(app, unlinkSelected(app.model));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Its connections keep shaping it, but it selects and moves on its own again");
  ImGui::SameLine();
  if (ImGui::Button("Reset deformation", ImVec2(170, 0))) reportResult(app, resetDeformation(app.model));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Removes the connections it deforms in; keeps where you put it");
  ImGui::SameLine();
  if (ImGui::Button("Reset entirely", ImVec2(150, 0))) reportResult(app, resetEntirely(app.model));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Also puts it back where it was imported");
  drawAdvice(app);
}

}  // namespace bm::app
