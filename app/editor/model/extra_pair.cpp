#include "app/editor/model/extra_pair.h"

#include <algorithm>

#include "app/editor/model/display_names.h"
#include "app/editor/model/stand_command.h"
#include "engine/creature/placement.h"
#include "engine/creature/size_match.h"

namespace bm::app {
namespace {

// The pair's slots, each side's chain from the chest outwards.
const Slot kPair[] = {Slot::LtUpperArm2, Slot::LtForearm2, Slot::LtManus2,
                      Slot::RtUpperArm2, Slot::RtForearm2, Slot::RtManus2};

bool connected(const Document& d, Slot out, Slot in) {
  return std::any_of(d.connections.begin(), d.connections.end(),
                     [&](const PartConnection& c) { return c.joins({out, in}) || c.joins({in, out}); });
}

void removePair(Document& d) {
  auto extra = [](Slot s) { return isExtraSlot(s) && slotTrunk(s) == 1; };  // not a second trunk's
  d.parts.erase(std::remove_if(d.parts.begin(), d.parts.end(), [&](const PartPlacement& p) { return extra(p.slot); }),
                d.parts.end());
  d.connections.erase(std::remove_if(d.connections.begin(), d.connections.end(),
                                     [&](const PartConnection& c) { return extra(c.out) || extra(c.in); }),
                      d.connections.end());
}

// Whether the upper arm in `arm`, as `doc` places it, runs into the body: its elbow border lies
// behind its socket (against the socket's outward normal). An eagle's wing keeps its posture and
// spreads; a dog's foreleg kept in its posture would hang down through the chest.
bool runsIntoBody(const Library& lib, const Document& doc, Slot arm) {
  CreatureState placed;
  placeParts(lib, doc, placed);
  const PartState* a = placed.part(arm);
  const PartState* chest = placed.part(Slot::Chest);
  const Border* socket = chest ? chest->findBorder(arm) : nullptr;
  const Border* elbow = nullptr;
  if (a)
    for (const Border& b : a->borders)
      if (b.neighbour != Slot::Chest) elbow = &b;
  if (!socket || !elbow) return false;
  const BorderFrame s = borderFrame(chest->skin, socket->loop), e = borderFrame(a->skin, elbow->loop);
  return s.valid && e.valid && glm::dot(e.centre - s.centre, s.normal) < 0;
}

}  // namespace

std::string extraPairAnimal(const EditorModel& m) {
  for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2})
    if (const PartPlacement* p = m.current.doc.find(s)) return p->animal;
  return "";
}

CommandResult setExtraPair(EditorModel& m, const std::string& animal) {
  if (!m.library) return {false, "no animal library is loaded"};
  EditorSnapshot next = m.current;
  if (animal.empty()) {
    removePair(next.doc);
    if (!commit(m, std::move(next), "Back pair: None")) return {true, ""};
    return {true, "Back pair: None"};
  }
  if (!next.doc.find(Slot::Chest)) return {false, "the back pair hangs from the chest: choose a Chest first"};
  const Animal* a = m.library->find(animal);
  if (!a) return {false, "no animal '" + animal + "' in the library"};
  if (!a->part(Slot::LtUpperArm) || !a->part(Slot::RtUpperArm))
    return {false, "the " + a->info.name + " has no upper arms to make a back pair of"};
  const Document before = next.doc;
  for (Slot s : kPair) {
    if (!a->part(s)) continue;  // an animal without hands gives a pair without them
    if (PartPlacement* p = next.doc.find(s)) {
      p->animal = animal;
      continue;
    }
    PartPlacement p;
    p.slot = s;
    p.animal = animal;
    p.snap = true;  // onto its socket once connected, which this does below
    p.align = m.keepPosture ? SnapAlign::Posture : SnapAlign::Socket;
    if (proximalSlot(s) == Slot::Chest) p.attach = LimbAttachment{Slot::Chest, AttachSite::Back};
    next.doc.parts.push_back(p);
  }
  for (Slot s : kPair) {
    const Slot in = *proximalSlot(s);
    if (next.doc.find(s) && next.doc.find(in) && !connected(next.doc, s, in)) next.doc.connections.push_back({s, in});
  }
  if (m.matchSizes)
    for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2}) matchSizes(*m.library, before, next.doc, s);
  // Posture unless it runs the limb into the body: then the side turns to face its socket.
  for (Slot arm : {Slot::LtUpperArm2, Slot::RtUpperArm2})
    if (next.doc.find(arm) && next.doc.find(arm)->align == SnapAlign::Posture && runsIntoBody(*m.library, next.doc, arm))
      for (Slot s : kPair)
        if (slotSide(s) == slotSide(arm))
          if (PartPlacement* p = next.doc.find(s)) p->align = SnapAlign::Socket;
  if (m.autoStand) keepStanding(*m.library, m.current.doc, next);
  const std::string label = "Back pair: " + animalDisplayName(m.library, animal);
  if (!commit(m, std::move(next), label)) return {true, ""};
  return {true, label + " on the chest's back, connected"};
}

}  // namespace bm::app
