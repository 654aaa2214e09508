#include "app/editor/model/connect_commands.h"

#include <algorithm>

#include "app/editor/model/display_names.h"
#include "engine/creature/pairing.h"
#include "engine/creature/placement.h"

namespace bm::app {
namespace {

std::string name(Slot s) { return slotDisplayName(s); }

bool linked(const std::vector<PartConnection>& v, const PartConnection& c) {
  return std::find_if(v.begin(), v.end(), [&](const PartConnection& x) { return x.joins(c) && !x.unlinked; }) !=
         v.end();
}

// Connect: a new connection goes last; one that was unlinked (either way) is dropped and made
// anew, so it runs from the parts where they are now (thesis 4.6: connect again from the shape).
void addOrRelink(Document& doc, const PartConnection& c) {
  auto& cs = doc.connections;
  cs.erase(std::remove_if(cs.begin(), cs.end(),
                          [&](const PartConnection& x) {
                            return x.unlinked && (x.joins(c) || x.joins({c.in, c.out}));
                          }),
           cs.end());
  cs.push_back({c.out, c.in});
}

// The first selected part and, with mirror on, its mirror when that is placed.
std::vector<Slot> targets(const EditorModel& m) {
  std::vector<Slot> out;
  if (m.selection.empty()) return out;
  Slot s = m.selection.front().part;
  out.push_back(s);
  if (m.mirror && mirrorSlot(s) != s && m.current.doc.find(mirrorSlot(s))) out.push_back(mirrorSlot(s));
  return out;
}

// After "no part of the first group borders a part of the second": what the artist can do
// instead, naming the slots that do border the first group.
std::string nextStepHint(const EditorModel& m, const std::vector<Slot>& first) {
  std::vector<Slot> placed, missing;
  for (Slot s : first)
    for (Slot n : neighbours(s)) {
      if (std::find(first.begin(), first.end(), n) != first.end()) continue;
      auto& list = m.current.doc.find(n) ? placed : missing;
      if (std::find(list.begin(), list.end(), n) == list.end()) list.push_back(n);
    }
  if (!placed.empty()) return ". Shift-click a part it borders instead: " + joinSlotNames(placed, " or ");
  if (!missing.empty()) return ". It borders " + joinSlotNames(missing, " or ") + ": choose an animal for one of them first";
  return "";
}

// When the selected parts do not border but their connected groups do: the parts that would
// connect, or empty.
std::string groupHint(const EditorModel& m) {
  const std::vector<Slot> a = groupOf(m.current, m.selection[0].part), b = groupOf(m.current, m.selection[1].part);
  if (a.size() + b.size() == 2) return "";
  for (Slot s : a)
    if (std::find(b.begin(), b.end(), s) != b.end()) return "";
  const PairingResult pr = findPairing(m.current.doc, a, b);
  if (!pr.connection) return "";
  return ". In their groups the " + name(pr.connection->out) + " borders the " + name(pr.connection->in) +
         ": select those, or double-click a part to select its whole group";
}

// Why findPairing found no pair, in the names people read (its own message names slots as files do).
std::string noPairing(const EditorModel& m, const std::vector<Slot>& first, const std::vector<Slot>& second) {
  bool neighboursLinked = false;
  for (Slot a : first)
    for (Slot b : second)
      if (connectionAllowed(a, b))
        for (const PartConnection& c : m.current.doc.connections)
          neighboursLinked |= !c.unlinked && (c.joins({a, b}) || c.joins({b, a}));
  std::string msg = "Connect: no valid connection between " + joinSlotNames(first) + " and " + joinSlotNames(second);
  if (neighboursLinked) return msg + ": the neighbouring parts are already connected";
  const std::string viaGroups = groupHint(m);
  return msg + ": no part of the first borders a part of the second" + (viaGroups.empty() ? nextStepHint(m, first) : viaGroups);
}

}  // namespace

CommandResult connectSelection(EditorModel& m) {
  auto groups = selectionGroups(m);
  if (groups.empty())
    return {false, "Connect: click the part that should deform, then Shift-click the part it connects to"};
  if (groups.size() < 2)
    return {false, "Connect: now Shift-click the part that " + name(m.selection[0].part) + " should connect to"};
  PairingResult pr = findPairing(m.current.doc, groups[0], groups[1]);
  if (!pr.connection) return {false, noPairing(m, groups[0], groups[1])};
  EditorSnapshot next = m.current;
  const PartConnection c = *pr.connection;
  addOrRelink(next.doc, c);
  std::string msg = "connected " + name(c.out) + " to " + name(c.in);
  if (m.mirror) {
    PartConnection mc{mirrorSlot(c.out), mirrorSlot(c.in)};
    bool present = next.doc.find(mc.out) && next.doc.find(mc.in);
    bool already = linked(next.doc.connections, mc) || linked(next.doc.connections, {mc.in, mc.out});
    if (!mc.joins(c) && present && !already && connectionAllowed(mc.out, mc.in)) {
      addOrRelink(next.doc, mc);
      msg += " and " + name(mc.out) + " to " + name(mc.in);
    }
  }
  if (pr.candidates > 1)
    msg += " (" + std::to_string(pr.candidates) + " possible connections; chose " + name(c.out) + " to " + name(c.in) + ")";
  commit(m, std::move(next), msg);
  // Both groups are one now: keep the first selected part as the selection.
  m.selection.resize(1);
  return {true, msg + ": " + name(c.out) + " now deforms to meet " + name(c.in) + " and moves with it (Ctrl+Z undoes)"};
}

CommandResult unlinkSelected(EditorModel& m) {
  auto ts = targets(m);
  if (ts.empty()) return {false, "Unlink: select the part to unlink"};
  EditorSnapshot next = m.current;
  int n = 0;
  for (Slot s : ts)
    for (PartConnection& c : next.doc.connections)
      if ((c.out == s || c.in == s) && !c.unlinked) {
        c.unlinked = true;
        ++n;
      }
  if (n == 0) return {false, "Unlink: " + name(ts[0]) + " is not linked to any part"};
  if (m.library) holdUnlinked(*m.library, next.doc);
  std::string msg = "unlinked " + name(ts[0]) + " (shape kept)";
  commit(m, std::move(next), msg);
  return {true, msg};
}

namespace {
CommandResult resetPart(EditorModel& m, bool placementToo) {
  auto ts = targets(m);
  const char* what = placementToo ? "Reset" : "Reset deformation";
  if (ts.empty()) return {false, std::string(what) + ": select a part"};
  EditorSnapshot next = m.current;
  for (Slot s : ts) {
    auto isOut = [&](const PartConnection& c) { return c.out == s; };
    auto& cs = next.doc.connections;
    cs.erase(std::remove_if(cs.begin(), cs.end(), isOut), cs.end());
    if (placementToo)
      if (PartPlacement* p = next.doc.find(s)) {
        p->translate = glm::vec3(0);
        p->rotateDegrees = glm::vec3(0);
        p->scale = 1;
        p->length = p->thickness = 1;
        p->snap = false;
      }
  }
  std::string msg = std::string(placementToo ? "reset " : "reset the deformation of ") + name(ts[0]);
  if (!commit(m, std::move(next), msg))
    return {false, std::string(what) + ": " + name(ts[0]) +
                       (placementToo ? " is already as imported" : " is not deformed by any connection")};
  return {true, msg};
}
}  // namespace

CommandResult resetDeformation(EditorModel& m) { return resetPart(m, false); }
CommandResult resetEntirely(EditorModel& m) { return resetPart(m, true); }

bool dragTouchesConnections(const EditorSnapshot& s, const std::vector<Slot>& slots) {
  auto moved = [&](Slot x) { return std::find(slots.begin(), slots.end(), x) != slots.end(); };
  for (const PartConnection& c : s.doc.connections)
    if (moved(c.out) != moved(c.in)) return true;
  return false;
}

}  // namespace bm::app
