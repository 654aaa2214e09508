#include "app/editor/model/stand_command.h"

#include "app/editor/model/part_commands.h"
#include "engine/creature/placement.h"
#include "engine/creature/stand.h"

namespace bm::app {

namespace {

// How far from the origin a creature reaches, for isStill: the largest animal's size.
constexpr float kCreatureReach = 10.0f;
// A creature stands when Stand would move none of it by more than this (metres): a millimetre
// over ten metres is a tenth of a milliradian, past the rounding of a fit but not a tilt by hand.
constexpr float kStandingTolerance = 1e-3f;

}  // namespace

EditorSnapshot movedWhole(const Library& lib, const EditorSnapshot& next, const glm::mat4& motion) {
  if (isStill(motion, kCreatureReach)) return next;
  CreatureState placed;
  placeParts(lib, next.doc, placed);
  std::vector<Slot> all;
  for (const PartPlacement& p : next.doc.parts) all.push_back(p.slot);
  return transformedSnapshot(next, lib, all, motion, false, &placed);
}

CommandResult standCreature(EditorModel& m) {
  if (!m.library) return {false, "no animal library is loaded"};
  const StandResult s = standMotion(*m.library, m.current.doc);
  if (!s.motion) return {false, "nothing to stand on: the creature has no feet (a pes, or a forefoot it walks on)"};
  if (!commit(m, movedWhole(*m.library, m.current, *s.motion), "stand"))
    return {true, "already standing on " + std::to_string(s.feet) + (s.feet == 1 ? " foot" : " feet")};
  return {true, "stood on " + std::to_string(s.feet) + (s.feet == 1 ? " foot" : " feet")};
}

void keepStanding(const Library& lib, const Document& before, EditorSnapshot& next) {
  const StandResult was = standMotion(lib, before);
  if (was.motion && !isStill(*was.motion, kCreatureReach, kStandingTolerance)) return;  // tilted or lifted by hand
  if (const StandResult after = standMotion(lib, next.doc); after.motion) next = movedWhole(lib, next, *after.motion);
}

}  // namespace bm::app
