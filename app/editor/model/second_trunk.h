// The second trunk in the editor (issue 13 item 4: a centaur): "Front trunk (centaur)" adds,
// swaps or removes a second chest with its neck, head and arms, all of one animal, standing on
// the chest's front where its neck leaves it (engine/anatomy.h, Chest2 ...; the socket in
// engine/skin/trunk_socket.h). The chest's own neck and head, and the parts hanging from them, go:
// the socket is made from the neck's border. The parts snap keeping their own animal's posture (a
// man's torso stays upright on a horse, his arms hang at his sides), are sized to their sockets
// and connected chest outwards, as one undoable step.
#pragma once

#include <string>

#include "app/editor/model/editor_model.h"

namespace bm::app {

// Sets the second trunk to `animal`'s chest, neck, head and forelimbs (empty: removes it and its
// connections). Parts present are swapped to the animal keeping their placements; missing ones
// are added and connected. Fails without a chest, or when the animal has no chest.
CommandResult setSecondTrunk(EditorModel& m, const std::string& animal);

// The animal of the second chest ("" when there is none), for the panel's combo.
std::string secondTrunkAnimal(const EditorModel& m);

}  // namespace bm::app
