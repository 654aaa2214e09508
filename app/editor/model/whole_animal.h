// New from animal: the very common first step of taking one animal whole and changing it from
// there. Replaces the document's parts by every part `animal` has, at rest (where the animal's
// own borders meet), and connects each to its proximal neighbour (limb to the part it hangs
// from, abdomen to chest, tail to abdomen), except at the head: there the neck connects to the
// head, so the skull stays rigid and the neck stretches to meet it when the head is moved, as
// the example creatures do. Every part but the chest snaps onto the part it hangs from (its first
// connection), so switching a slot to another animal afterwards puts the new part on its socket
// instead of where that animal has it. One undo step; the selection is cleared.
#pragma once

#include <string>
#include <vector>

#include "app/editor/model/editor_model.h"

namespace bm::app {

// The connections of a whole animal for the slots `present` (others are skipped), proximal first.
std::vector<PartConnection> wholeAnimalConnections(const std::vector<Slot>& present);

// Fails, changing nothing, when the animal is not in the library.
CommandResult placeWholeAnimal(EditorModel& m, const std::string& animal);

}  // namespace bm::app
