// The 17 part selectors beside the creature silhouette, and the back pair's below them (thesis 4.2, figure 13): a combo per slot
// listing the installed animals that have that part, plus None. A line runs from each left-side
// (and centre) selector to its place on the silhouette; left selectors carry a blue circle,
// right ones a red circle, as in the thesis. Front parts sit right of the silhouette (the
// creature faces right), hind parts left. Each selector is the slot in words over a combo that
// shows the whole animal name. "From a whole animal" fills every slot at once.
#include <algorithm>
#include <iterator>

#include <imgui.h>

#include "app/editor/editor_app.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/extra_pair.h"
#include "app/editor/model/second_trunk.h"
#include "app/editor/model/part_commands.h"

namespace bm::app {
namespace {

// Two lines per selector: the slot's name in words, then a combo wide enough for the longest
// animal name ("Tyrannosaurus rex"). The silhouette keeps its aspect, centred between columns.
constexpr float kTop = Layout::kMenuHeight + 30;
constexpr float kRow = 40, kLabelH = 15;
constexpr float kColumnWidth = 170;
constexpr float kImageX = 182, kImageW = 276, kImageH = kImageW * 450.0f / 580.0f;
constexpr float kImageY = kTop + (9 * kRow - kImageH) * 0.5f;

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
  float circleX = rightColumn ? x + kColumnWidth - 6 : x + 6;
  float comboX = rightColumn ? x : x + 14;
  const PartPlacement* placed = app.model.current.doc.find(slot);
  ImGui::SetCursorScreenPos(ImVec2(win.x + comboX + 2, y));
  if (placed) ImGui::TextUnformatted(slotDisplayName(slot).c_str());
  else ImGui::TextDisabled("%s", slotDisplayName(slot).c_str());
  ImGui::SetCursorScreenPos(ImVec2(win.x + comboX, y + kLabelH));
  std::string preview = "None";
  if (placed) {
    const Animal* a = app.lib.library.find(placed->animal);
    preview = a ? a->info.name : placed->animal;
  }
  ImGui::SetNextItemWidth(kColumnWidth - 16);
  std::string id = "##" + std::string(slotName(slot));
  bool selected = selectionIndexOf(app.model, slot) >= 0;
  if (selected) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.32f, 0.18f, 1.0f));
  bool open = ImGui::BeginCombo(id.c_str(), preview.c_str(), ImGuiComboFlags_HeightLarge);  // no scrolling
  if (selected) ImGui::PopStyleColor();
  app.recordItem("combo:" + std::string(slotName(slot)));
  if (!open && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s: choose the animal this part comes from; None removes it", slotDisplayName(slot).c_str());
  ImVec2 mid = ImGui::GetItemRectMin();
  mid.y = (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f;
  if (open) {
    bool wasEmpty = app.model.current.doc.parts.empty();
    auto choose = [&](const std::string& animalId) {
      CommandResult r = setPart(app.model, slot, animalId, app.shown.get());
      reportResult(app, r);
      if (r.ok && !animalId.empty() && app.view.autoFrame) app.view.frameRequested = true;
      if (r.ok && wasEmpty && !animalId.empty())
        app.say(r.message + ". Next: pick animals for the neighbouring slots, then click a part and Shift-click "
                            "its neighbour to Connect");
    };
    if (ImGui::Selectable("None", !placed)) choose("");
    app.recordItem("item:" + std::string(slotName(slot)) + ":None");
    for (const std::string& animalId : app.lib.library.animalsWith(slot)) {
      const Animal* a = app.lib.library.find(animalId);
      std::string label = (a ? a->info.name : animalId) + "##" + animalId;
      if (ImGui::Selectable(label.c_str(), placed && placed->animal == animalId)) choose(animalId);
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
      float ay = kImageY + it->second.y * kImageH / float(app.silhouetteHeight);
      float sx = rightColumn ? win.x + x - 2 : win.x + x + kColumnWidth + 2;
      dl->AddLine(ImVec2(sx, mid.y), ImVec2(ax, ay), IM_COL32(200, 200, 120, 200), 1.5f);
      dl->AddCircleFilled(ImVec2(ax, ay), 3.0f, IM_COL32(230, 230, 140, 255));
    }
  }
}

// "Whole animal": every slot from one animal, connected (File > New from animal).
void wholeAnimalCombo(EditorApp& app) {
  ImGui::SetNextItemWidth(190);
  if (ImGui::BeginCombo("##whole", "From a whole animal")) {
    for (const Animal& a : app.lib.library.animals) {
      if (ImGui::Selectable((a.info.name + "##whole" + a.info.id).c_str())) newFromAnimal(app, a.info.id);
      app.recordItem("whole:" + a.info.id);
    }
    ImGui::EndCombo();
  }
  app.recordItem("combo:whole");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A new creature with every part of one animal, already connected: a quick start to change");
}

// The back pair (wings, issue 13 item 4): a combo that adds, swaps or removes a second forelimb
// pair on the chest's back, and while it is there its six selectors, left side first.
constexpr float kBackPairComboWidth = 170;  // with the front trunk's combo beside it on one row
const Slot kBackPair[] = {Slot::LtUpperArm2, Slot::LtForearm2, Slot::LtManus2,
                          Slot::RtUpperArm2, Slot::RtForearm2, Slot::RtManus2};

// Draws the back pair's combo at `y` and, when `showParts`, its selectors from `selectorsY` down;
// returns the selectors' height.
float backPair(EditorApp& app, float y, float selectorsY, bool showParts) {
  ImVec2 win = ImGui::GetWindowPos();
  ImGui::SetCursorScreenPos(ImVec2(win.x + 8, y + 3));
  ImGui::TextUnformatted("Back pair (wings)");
  ImGui::SameLine();
  const std::string current = extraPairAnimal(app.model);
  std::string preview = "None";
  if (!current.empty()) preview = animalDisplayName(&app.lib.library, current);
  ImGui::SetNextItemWidth(kBackPairComboWidth);
  if (ImGui::BeginCombo("##backpair", preview.c_str(), ImGuiComboFlags_HeightLarge)) {
    if (ImGui::Selectable("None", current.empty())) reportResult(app, setExtraPair(app.model, ""));
    app.recordItem("backpair:None");
    for (const std::string& animalId : app.lib.library.animalsWith(Slot::LtUpperArm)) {
      const std::string label = animalDisplayName(&app.lib.library, animalId) + "##backpair" + animalId;
      if (ImGui::Selectable(label.c_str(), current == animalId)) {
        CommandResult r = setExtraPair(app.model, animalId);
        reportResult(app, r);
        if (r.ok) app.extrasShowFrontTrunk = false;
        if (r.ok && app.view.autoFrame) app.view.frameRequested = true;
      }
      app.recordItem("backpair:" + animalId);
    }
    ImGui::EndCombo();
  }
  app.recordItem("combo:backpair");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A second pair of forelimbs on the chest's back, in addition to the forelegs: wings for a "
                      "griffin or a pegasus. Any animal's arms; None removes them");
  if (current.empty() || !showParts) return 0;
  for (std::size_t i = 0; i < std::size(kBackPair); ++i)
    selector(app, kBackPair[i], 4 + float(i % 3) * (kColumnWidth + 40), selectorsY + kRow * float(i / 3), false);
  return kRow * 2;
}

// The front trunk (a centaur, issue 13 item 4): a combo that adds, swaps or removes a second
// chest with its neck, head and arms on the chest's front, and while it is there its nine
// selectors: chest, neck and head, then each side's arm.
const Slot kFrontTrunk[] = {Slot::Chest2,      Slot::Neck2,      Slot::Head2,
                            Slot::LtUpperArm3, Slot::LtForearm3, Slot::LtManus3,
                            Slot::RtUpperArm3, Slot::RtForearm3, Slot::RtManus3};

// The front trunk's combo sits beside the back pair's, on its row, from this x.
constexpr float kFrontTrunkX = 336;
constexpr float kFrontTrunkComboWidth = 130;

// Draws the front trunk's combo at `comboY` and, while it is there and `showParts`, its selectors
// from `selectorsY` down; returns the selectors' height.
float frontTrunk(EditorApp& app, float comboY, float selectorsY, bool showParts) {
  ImVec2 win = ImGui::GetWindowPos();
  ImGui::SetCursorScreenPos(ImVec2(win.x + kFrontTrunkX, comboY + 3));
  ImGui::TextUnformatted("Front trunk (centaur)");
  ImGui::SameLine();
  const std::string current = secondTrunkAnimal(app.model);
  std::string preview = "None";
  if (!current.empty()) preview = animalDisplayName(&app.lib.library, current);
  ImGui::SetNextItemWidth(kFrontTrunkComboWidth);
  if (ImGui::BeginCombo("##fronttrunk", preview.c_str(), ImGuiComboFlags_HeightLarge)) {
    if (ImGui::Selectable("None", current.empty())) reportResult(app, setSecondTrunk(app.model, ""));
    app.recordItem("fronttrunk:None");
    for (const std::string& animalId : app.lib.library.animalsWith(Slot::Chest)) {
      const std::string label = animalDisplayName(&app.lib.library, animalId) + "##fronttrunk" + animalId;
      if (ImGui::Selectable(label.c_str(), current == animalId)) {
        CommandResult r = setSecondTrunk(app.model, animalId);
        reportResult(app, r);
        if (r.ok) app.extrasShowFrontTrunk = true;
        if (r.ok && app.view.autoFrame) app.view.frameRequested = true;
      }
      app.recordItem("fronttrunk:" + animalId);
    }
    ImGui::EndCombo();
  }
  app.recordItem("combo:fronttrunk");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A second chest with its neck, head and arms on the chest's front, in place of its neck and "
                      "head: a man's torso on a horse for a centaur. None removes it");
  if (current.empty() || !showParts) return 0;
  for (std::size_t i = 0; i < std::size(kFrontTrunk); ++i)
    selector(app, kFrontTrunk[i], 4 + float(i % 3) * (kColumnWidth + 40), selectorsY + kRow * float(i / 3), false);
  return kRow * 3;
}

// With both groups, the panel would run past a 900-pixel screen: a switch row chooses whose
// selectors are listed.
constexpr float kSwitchRow = 24;

bool bothExtras(const EditorApp& app) {
  return !extraPairAnimal(app.model).empty() && !secondTrunkAnimal(app.model).empty();
}

bool inFrontTrunk(Slot s) { return std::find(std::begin(kFrontTrunk), std::end(kFrontTrunk), s) != std::end(kFrontTrunk); }
bool inBackPair(Slot s) { return std::find(std::begin(kBackPair), std::end(kBackPair), s) != std::end(kBackPair); }

// Whether the front trunk's selectors are listed (rather than the back pair's): with both
// groups, the group of the part selected last in the view or the outliner, else the one chosen
// last; with one, that one.
bool showsFrontTrunk(EditorApp& app) {
  if (!bothExtras(app)) return !secondTrunkAnimal(app.model).empty();
  // A newly selected part chooses once; the switch row can then change it.
  const std::optional<Slot> last =
      app.model.selection.empty() ? std::nullopt : std::optional<Slot>(app.model.selection.back().part);
  if (last && last != app.extrasSeenSelection) {
    if (inFrontTrunk(*last)) app.extrasShowFrontTrunk = true;
    if (inBackPair(*last)) app.extrasShowFrontTrunk = false;
  }
  app.extrasSeenSelection = last;
  return app.extrasShowFrontTrunk;
}

void extrasSwitch(EditorApp& app, float y) {
  ImVec2 win = ImGui::GetWindowPos();
  ImGui::SetCursorScreenPos(ImVec2(win.x + 8, y));
  ImGui::TextDisabled("Parts of the");
  ImGui::SameLine();
  if (ImGui::RadioButton("back pair", !app.extrasShowFrontTrunk)) app.extrasShowFrontTrunk = false;
  app.recordItem("extras:backpair");
  ImGui::SameLine();
  if (ImGui::RadioButton("front trunk", app.extrasShowFrontTrunk)) app.extrasShowFrontTrunk = true;
  app.recordItem("extras:fronttrunk");
}

}  // namespace

void drawPartSelectors(EditorApp& app) {
  ImVec2 win = ImGui::GetWindowPos();
  ImGui::SetCursorScreenPos(ImVec2(win.x + 8, Layout::kMenuHeight + 6));
  ImGui::TextUnformatted("Parts");
  ImGui::SameLine();
  ImGui::TextDisabled("pick an animal for each slot (%zu installed)", app.lib.library.animals.size());
  ImGui::SameLine(Layout::kPanelWidth - 198);
  wholeAnimalCombo(app);
  if (app.silhouetteTexture) {
    ImGui::SetCursorScreenPos(ImVec2(win.x + kImageX, kImageY));
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(app.silhouetteTexture)),
                 ImVec2(kImageW, kImageH));
  }
  for (std::size_t i = 0; i < std::size(kLeftColumn); ++i) selector(app, kLeftColumn[i], 4, kTop + i * kRow, false);
  for (std::size_t i = 0; i < std::size(kRightColumn); ++i)
    selector(app, kRightColumn[i], Layout::kPanelWidth - kColumnWidth - 4, kTop + i * kRow, true);
  const float comboY = kTop + 9 * kRow + 4;
  const float selectorsY = comboY + kRow + (bothExtras(app) ? kSwitchRow : 0);
  const bool trunkShown = showsFrontTrunk(app);
  if (bothExtras(app)) extrasSwitch(app, comboY + kRow - 6);
  const float pair = backPair(app, comboY, selectorsY, !trunkShown);
  const float trunk = frontTrunk(app, comboY, selectorsY + pair, trunkShown);
  ImGui::SetCursorScreenPos(ImVec2(win.x + 8, selectorsY + pair + trunk));
}

}  // namespace bm::app
