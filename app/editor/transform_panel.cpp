// Gizmo mode and space, the numeric transform of the first selected part, and which way live
// re-connection runs (every frame or on release) given the last evaluation time.
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/part_commands.h"
#include "engine/creature/proportions.h"

namespace bm::app {

namespace {

// Length and Thickness of the part (issue 13 item 2): the bone rules make it longer or thicker
// (a longer neck gains vertebrae), committed as one undo step when a slider is let go. A head has
// neither: its skull never deforms.
// Both sliders share one row, so the panel keeps its height (330 px is the transform fields' width).
constexpr float kProportionSliderWidth = 125;

void drawProportions(EditorApp& app, Slot slot) {
  auto& n = app.numeric;
  if (!takesProportions(slot)) {
    ImGui::TextDisabled("Length, thickness: a skull never deforms (scale the head instead)");
    return;
  }
  const PartState* shown = app.shown ? app.shown->part(slot) : nullptr;
  if (shown && !lengthChangesPart(*shown))
    ImGui::TextDisabled("Length changes nothing here: no vertebral column or long bone to lengthen");
  const ImGuiSliderFlags flags = ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp;
  bool commitNow = false;
  ImGui::SetNextItemWidth(kProportionSliderWidth);
  ImGui::SliderFloat("Length", &n.length, kMinProportion, kMaxProportion, "x%.2f", flags);
  app.recordItem("slider:length");
  commitNow |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Longer or shorter by the bone rules: a neck or tail gains or loses vertebrae,\n"
                      "a limb's bones stretch and thicken allometrically. Ctrl-click to type a value.");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(kProportionSliderWidth);
  ImGui::SliderFloat("Thickness", &n.thickness, kMinProportion, kMaxProportion, "x%.2f", flags);
  app.recordItem("slider:thickness");
  commitNow |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Bones and skin widen across the part's axis. Ctrl-click to type a value.");
  if (commitNow) reportResult(app, setProportions(app.model, slot, n.length, n.thickness));
}

}  // namespace

void drawTransformPanel(EditorApp& app) {
  ImGui::Separator();
  int mode = static_cast<int>(app.gizmo.mode);
  ImGui::TextUnformatted("Gizmo");
  ImGui::SameLine();
  ImGui::RadioButton("Move (W)", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Rotate (E)", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("Scale (R)", &mode, 2);
  app.gizmo.mode = static_cast<GizmoMode>(mode);
  ImGui::SameLine();
  int space = static_cast<int>(app.gizmo.space);
  ImGui::RadioButton("World", &space, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Local (L)", &space, 1);
  app.gizmo.space = static_cast<GizmoSpace>(space);
  ImGui::TextDisabled(app.gizmo.mode == GizmoMode::Scale
                          ? "Ctrl snaps (0.1x). The yellow diamond drags one part's length."
                          : "Ctrl snaps (5 cm, 15 deg, 0.1x). Shift-drag: live re-connection.");
  bool everyFrame = app.lastEvaluationMs <= EditorApp::kFrameBudgetMs;
  ImGui::Text("Evaluation %.1f ms: a live drag re-connects %s", app.lastEvaluationMs,
              everyFrame ? "every frame" : "on release (too slow for a frame)");

  if (app.model.selection.empty()) {
    app.numeric.slot.reset();
    return;
  }
  Slot slot = app.model.selection[0].part;
  const PartPlacement* p = app.model.current.doc.find(slot);
  if (!p) return;
  auto& n = app.numeric;
  if (!ImGui::IsAnyItemActive() || n.slot != slot) {
    n.slot = slot;
    n.translate = p->translate;
    n.rotate = p->rotateDegrees;
    n.scale = p->scale;
    n.length = p->length;
    n.thickness = p->thickness;
  }
  ImGui::TextUnformatted(partDisplayName(app.model.library, app.model.current.doc, slot).c_str());
  bool commitNow = false;
  ImGui::SetNextItemWidth(330);
  ImGui::DragFloat3("Translate m", &n.translate.x, 0.005f, -100, 100, "%.3f");
  commitNow |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SetNextItemWidth(330);
  ImGui::DragFloat3("Rotate deg", &n.rotate.x, 0.5f, -360, 360, "%.1f");
  commitNow |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SetNextItemWidth(330);
  ImGui::DragFloat("Scale", &n.scale, 0.005f, 0.01f, 1000, "%.3f");
  commitNow |= ImGui::IsItemDeactivatedAfterEdit();
  if (commitNow) reportResult(app, setPlacementValues(app.model, slot, n.translate, n.rotate, n.scale));
  drawProportions(app, slot);
  bool snapped = p->snap;
  if (ImGui::Checkbox("Snap onto its first connection's socket", &snapped)) {
    EditorSnapshot next = app.model.current;
    next.doc.find(slot)->snap = snapped;
    commit(app.model, next, std::string(snapped ? "snap " : "unsnap ") + partDisplayName(app.model.library, next.doc, slot));
  }

  // What the last evaluation did to this part's connections.
  if (app.shown)
    for (const ConnectionStats& c : app.shown->connections)
      if (c.connection.out == slot)
        ImGui::TextDisabled("meets the %s: %zu bone%s changed, %+d vertebrae, %.1f ms",
                            slotDisplayName(c.connection.in).c_str(), c.bones.size(), c.bones.size() == 1 ? "" : "s",
                            c.made.vertebraeAdded - c.made.vertebraeRemoved, c.milliseconds);
}

}  // namespace bm::app
