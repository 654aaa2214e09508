// The outliner on the right (View > Outliner): every placed part as "Left upper arm: Golden
// eagle", listed by connected group. A click on a part's row selects that part, a double-click its
// whole group, Shift or Ctrl adds (as in the view); a group's header selects the group. A dot
// before each part says how it is connected: filled when a connection joins it to another part,
// a ring when it hangs free, a ring with a gap when its connections are unlinked (it keeps their
// shape but moves on its own). Hovering a row highlights the part in the view.
#include <imgui.h>

#include <algorithm>

#include "app/editor/editor_app.h"
#include "app/editor/model/display_names.h"

namespace bm::app {
namespace {

// A selected row's background: its tint this dark, so the tinted text on it reads.
constexpr float kRowShade = 0.3f;

// Anatomical order, left before right: how the list reads from head to feet.
const Slot kOrder[] = {Slot::Head,      Slot::Neck,      Slot::Chest,     Slot::Abdomen,    Slot::Tail,
                       Slot::LtUpperArm, Slot::RtUpperArm, Slot::LtForearm, Slot::RtForearm, Slot::LtManus,
                       Slot::RtManus,   Slot::LtThigh,   Slot::RtThigh,   Slot::LtLowerLeg, Slot::RtLowerLeg,
                       Slot::LtPes,     Slot::RtPes};

int orderOf(Slot s) { return int(std::find(std::begin(kOrder), std::end(kOrder), s) - std::begin(kOrder)); }

// The placed parts, one list per connected group, each in anatomical order; connected groups by
// their first part, then the parts connected to nothing.
std::vector<std::vector<Slot>> outlinerGroups(const EditorSnapshot& snap) {
  std::vector<std::vector<Slot>> out;
  std::vector<Slot> seen;
  for (Slot s : kOrder) {
    if (!snap.doc.find(s) || std::find(seen.begin(), seen.end(), s) != seen.end()) continue;
    std::vector<Slot> g = groupOf(snap, s);
    std::sort(g.begin(), g.end(), [](Slot a, Slot b) { return orderOf(a) < orderOf(b); });
    seen.insert(seen.end(), g.begin(), g.end());
    out.push_back(std::move(g));
  }
  std::stable_partition(out.begin(), out.end(), [](const std::vector<Slot>& g) { return g.size() > 1; });
  return out;
}

enum class Link { Joined, Free, Unlinked };

struct PartLinks {
  Link state = Link::Free;
  std::vector<Slot> meets, metBy;  // linked connections it is the out part of, the in part of
};

PartLinks linksOf(const Document& doc, Slot s) {
  PartLinks l;
  bool unlinked = false;
  for (const PartConnection& c : doc.connections) {
    if (c.out != s && c.in != s) continue;
    if (c.unlinked) {
      unlinked = true;
      continue;
    }
    (c.out == s ? l.meets : l.metBy).push_back(c.out == s ? c.in : c.out);
  }
  l.state = !l.meets.empty() || !l.metBy.empty() ? Link::Joined : unlinked ? Link::Unlinked : Link::Free;
  return l;
}

std::string linksTooltip(const PartLinks& l) {
  switch (l.state) {
    case Link::Free: return "Not connected: Shift-click a neighbouring part, then Connect";
    case Link::Unlinked: return "Unlinked: it keeps the shape its connections gave it and moves on its own";
    case Link::Joined: break;
  }
  std::string out;
  if (!l.meets.empty()) out += "Deforms to meet the " + joinSlotNames(l.meets);
  if (!l.metBy.empty())
    out += std::string(out.empty() ? "" : "\n") + "The " + joinSlotNames(l.metBy) + (l.metBy.size() == 1 ? " meets" : " meet") + " it";
  return out + "\nDouble-click selects the whole group";
}

void drawLinkDot(ImDrawList* dl, ImVec2 c, Link state, ImU32 colour) {
  constexpr float kRadius = 4.0f;
  if (state == Link::Joined) dl->AddCircleFilled(c, kRadius, colour);
  else if (state == Link::Free) dl->AddCircle(c, kRadius, colour, 12, 1.5f);
  else {
    dl->PathArcTo(c, kRadius, 0.6f, 5.7f, 10);  // a ring with a gap
    dl->PathStroke(colour, false, 1.5f);
  }
}

// Shift or Ctrl adds, as in the view; a double-click takes the part's whole group.
void clickPart(EditorApp& app, Slot s) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool add = io.KeyShift || io.KeyCtrl;
  if (app.lastPressDouble) selectGroup(app.model, s, add);
  else selectPart(app.model, s, add);
  app.say(selectionSentence(app.model));
}

void partRow(EditorApp& app, Slot s) {
  const int index = selectionIndexOf(app.model, s);
  const glm::vec3 t = selectionTint(index);
  const PartLinks links = linksOf(app.model.current.doc, s);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  const ImU32 dot = index >= 0 ? ImGui::GetColorU32(ImVec4(t.r, t.g, t.b, 1)) : IM_COL32(170, 170, 175, 255);
  drawLinkDot(dl, ImVec2(at.x + 6, at.y + h * 0.5f), links.state, dot);
  ImGui::SetCursorScreenPos(ImVec2(at.x + 15, at.y));
  const std::string label = partDisplayName(app.model.library, app.model.current.doc, s) + "##outliner" + std::string(slotName(s));
  // A selected row: its tint on a dark shade of it, as the part is tinted in the view.
  if (index >= 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(t.r, t.g, t.b, 1));
    ImGui::PushStyleColor(ImGuiCol_Header, ImVec4(t.r * kRowShade, t.g * kRowShade, t.b * kRowShade, 1));
  }
  if (ImGui::Selectable(label.c_str(), index >= 0, ImGuiSelectableFlags_AllowDoubleClick)) clickPart(app, s);
  if (index >= 0) ImGui::PopStyleColor(2);
  app.recordItem("outliner:" + std::string(slotName(s)));
  if (ImGui::IsItemHovered()) {
    app.view.hoverInList = s;
    ImGui::SetTooltip("%s\n%s", partDisplayName(app.model.library, app.model.current.doc, s).c_str(), linksTooltip(links).c_str());
  }
}

// A connected group's header: selects the group as a double-click on one of its parts does.
void groupHeader(EditorApp& app, const std::vector<Slot>& g) {
  const Slot anchor = std::find(g.begin(), g.end(), Slot::Chest) != g.end() ? Slot::Chest : g.front();
  const int index = selectionIndexOf(app.model, anchor);
  const bool whole = index >= 0 && app.model.selection[std::size_t(index)].group;
  const std::string label = "Connected group, " + std::to_string(g.size()) + " parts##group" + std::string(slotName(anchor));
  if (ImGui::Selectable(label.c_str(), whole)) {
    const ImGuiIO& io = ImGui::GetIO();
    selectGroup(app.model, anchor, io.KeyShift || io.KeyCtrl);
    app.say(selectionSentence(app.model));
  }
  app.recordItem("outliner:group:" + std::string(slotName(anchor)));
}

}  // namespace

void drawOutliner(EditorApp& app) {
  app.view.hoverInList.reset();
  if (!app.view.showOutliner) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - Layout::kOutlinerWidth, Layout::kMenuHeight));
  ImGui::SetNextWindowSize(ImVec2(Layout::kOutlinerWidth, io.DisplaySize.y - Layout::kMenuHeight - Layout::kStatusHeight));
  ImGui::Begin("##outliner", nullptr, fixedPanelFlags());
  ImGui::TextUnformatted("Outliner");
  ImGui::SameLine();
  ImGui::TextDisabled("%zu parts", app.model.current.doc.parts.size());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Click selects a part, double-click its group; Shift or Ctrl-click adds.");
  ImGui::PopStyleColor();
  ImGui::Separator();
  if (app.model.current.doc.parts.empty()) ImGui::TextDisabled("(no parts yet)");
  bool freeHeader = false;
  for (const std::vector<Slot>& g : outlinerGroups(app.model.current)) {
    if (g.size() > 1) {
      groupHeader(app, g);
    } else if (!freeHeader) {
      ImGui::TextDisabled("Not connected");
      freeHeader = true;
    }
    for (Slot s : g) partRow(app, s);
  }
  ImGui::End();
}

}  // namespace bm::app
