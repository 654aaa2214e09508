// Stand (issue 13 item 3): the creature levelled, turned and lifted as one so its feet meet the
// ground (engine/creature/stand.h). An action of its own, and with the model's autoStand option
// kept up after New from animal and after every part that arrives: a creature that stands goes
// on standing; one the artist tilted or lifted (rearing up) is left where they put it.
#pragma once

#include "app/editor/model/editor_model.h"

namespace bm::app {

// Stands the current creature as one undoable step; fails, changing nothing, without feet.
CommandResult standCreature(EditorModel& m);

// `next` with every part moved by the rigid `motion`, snapped parts carried by their sockets.
EditorSnapshot movedWhole(const Library& lib, const EditorSnapshot& next, const glm::mat4& motion);

// After an edit from `before` to `next`: when `before` stood (Stand would not move it) or had
// no feet, `next` is stood; otherwise, and when `next` has no feet, nothing moves.
void keepStanding(const Library& lib, const Document& before, EditorSnapshot& next);

}  // namespace bm::app
