// Connect, the three disconnect modes, mirror and snap (thesis 4.2's action buttons), with the
// selection order spelled out because it decides which part deforms.
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/stand_command.h"

namespace bm::app {

void drawActionsPanel(EditorApp& app) {
  ImGui::Separator();
  auto groups = selectionGroups(app.model);
  if (groups.empty()) {
    if (app.model.current.doc.parts.size() < 2)
      ImGui::TextDisabled("Pick animals above; then click a part in the view, Shift-click its neighbour, Connect.");
    else
      ImGui::TextDisabled("Click a part to select its group; Shift-click a second group, then Connect.");
  } else {
    for (std::size_t i = 0; i < groups.size() && i < 4; ++i) {
      glm::vec3 t = selectionTint(int(i));
      std::string names;
      if (groups[i].size() > 4)
        names = std::string(slotName(app.model.selection[i])) + " with " + std::to_string(groups[i].size() - 1) +
                " connected parts";
      else
        for (Slot s : groups[i]) names += (names.empty() ? "" : " + ") + std::string(slotName(s));
      ImGui::TextColored(ImVec4(t.r, t.g, t.b, 1), "%s %s", i == 0 ? "1st (connects, deforms):" : i == 1 ? "2nd (stays):" : "next:",
                         names.c_str());
    }
  }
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
}

}  // namespace bm::app
