// The 17 part selectors beside the creature silhouette (thesis 4.2, figure 13): a combo per slot
// listing the installed animals that have that part, plus None. A line runs from each left-side
// (and centre) selector to its place on the silhouette; left selectors carry a blue circle,
// right ones a red circle, as in the thesis. Front parts sit right of the silhouette (the
// creature faces right), hind parts left.
#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/part_commands.h"

namespace bm::app {
namespace {

constexpr float kTop = Layout::kMenuHeight + 30;
constexpr float kRow = 25;
constexpr float kColumnWidth = 165;
constexpr float kImageX = 175, kImageW = 290, kImageH = 9 * kRow;

const Slot kLeftColumn[] = {Slot::Tail,     Slot::Abdomen,    Slot::Chest,      Slot::LtThigh, Slot::RtThigh,
                            Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes,    Slot::RtPes};
const Slot kRightColumn[] = {Slot::Head,      Slot::Neck,      Slot::LtUpperArm, Slot::RtUpperArm,
                             Slot::LtForearm, Slot::RtForearm, Slot::LtManus,    Slot::RtManus};

ImU32 sideColour(Slot s) {
  switch (slotSide(s)) {
    case Side::Left: return IM_COL32(70, 120, 240, 255);
    case Side::Right: return IM_COL32(225, 60, 60, 255);
    default: return IM_COL32(150, 150, 150, 255);
  }
}

void selector(EditorApp& app, Slot slot, float x, float y, bool rightColumn) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 win = ImGui::GetWindowPos();
  float circleX = rightColumn ? x + kColumnWidth - 8 : x + 6;
  float comboX = rightColumn ? x : x + 14;
  ImGui::SetCursorScreenPos(ImVec2(win.x + comboX, y));
  const PartPlacement* placed = app.model.current.doc.find(slot);
  std::string preview = std::string(slotName(slot)) + ": ";
  if (placed) {
    const Animal* a = app.lib.library.find(placed->animal);
    preview += a ? a->info.name : placed->animal;
  } else {
    preview += "None";
  }
  ImGui::SetNextItemWidth(kColumnWidth - 16);
  std::string id = "##" + std::string(slotName(slot));
  bool selected = selectionIndexOf(app.model, slot) >= 0;
  if (selected) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.32f, 0.18f, 1.0f));
  bool open = ImGui::BeginCombo(id.c_str(), preview.c_str());
  if (selected) ImGui::PopStyleColor();
  app.recordItem("combo:" + std::string(slotName(slot)));
  ImVec2 mid = ImGui::GetItemRectMin();
  mid.y = (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f;
  if (open) {
    if (ImGui::Selectable("None", !placed)) reportResult(app, setPart(app.model, slot, "", app.shown.get()));
    app.recordItem("item:" + std::string(slotName(slot)) + ":None");
    for (const std::string& animalId : app.lib.library.animalsWith(slot)) {
      const Animal* a = app.lib.library.find(animalId);
      std::string label = (a ? a->info.name : animalId) + "##" + animalId;
      if (ImGui::Selectable(label.c_str(), placed && placed->animal == animalId))
        reportResult(app, setPart(app.model, slot, animalId, app.shown.get()));
      app.recordItem("item:" + std::string(slotName(slot)) + ":" + animalId);
    }
    ImGui::EndCombo();
  }
  dl->AddCircleFilled(ImVec2(win.x + circleX, mid.y), 5.0f, sideColour(slot));
  // One line per left/centre selector; a right selector shares its left twin's line.
  if (slotSide(slot) != Side::Right && app.silhouetteTexture) {
    auto it = app.silhouetteAnchor.find(slot);
    if (it != app.silhouetteAnchor.end()) {
      float ax = win.x + kImageX + it->second.x * kImageW / float(app.silhouetteWidth);
      float ay = kTop + it->second.y * kImageH / float(app.silhouetteHeight);
      float sx = rightColumn ? win.x + x - 2 : win.x + x + kColumnWidth + 2;
      dl->AddLine(ImVec2(sx, mid.y), ImVec2(ax, ay), IM_COL32(200, 200, 120, 200), 1.5f);
      dl->AddCircleFilled(ImVec2(ax, ay), 3.0f, IM_COL32(230, 230, 140, 255));
    }
  }
}

}  // namespace

void drawPartSelectors(EditorApp& app) {
  ImGui::SetCursorScreenPos(ImVec2(ImGui::GetWindowPos().x + 8, Layout::kMenuHeight + 6));
  ImGui::TextUnformatted("Parts");
  ImGui::SameLine();
  ImGui::TextDisabled("(%zu animals installed)", app.lib.library.animals.size());
  ImVec2 win = ImGui::GetWindowPos();
  if (app.silhouetteTexture) {
    ImGui::SetCursorScreenPos(ImVec2(win.x + kImageX, kTop));
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(app.silhouetteTexture)),
                 ImVec2(kImageW, kImageH));
  }
  for (std::size_t i = 0; i < std::size(kLeftColumn); ++i) selector(app, kLeftColumn[i], 4, kTop + i * kRow, false);
  for (std::size_t i = 0; i < std::size(kRightColumn); ++i)
    selector(app, kRightColumn[i], kImageX + kImageW + 6, kTop + i * kRow, true);
  ImGui::SetCursorScreenPos(ImVec2(win.x + 8, kTop + kImageH + 8));
}

}  // namespace bm::app
