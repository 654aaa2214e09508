// The extra limb pair in the editor (issue 13 item 4): "Back pair (wings)" adds, swaps or
// removes a second forelimb pair on the chest's back (engine/anatomy.h, LtUpperArm2 ...): both
// sides' upper arm, forearm and manus of one animal, snapped with their posture (unless that runs
// the arm into the body, as a foreleg that hangs down in its own animal would: then turned to face
// its socket), sized to the sockets cut into the chest, and connected chest outwards, as one
// undoable step.
#pragma once

#include <string>

#include "app/editor/model/editor_model.h"

namespace bm::app {

// Sets the back pair to `animal`'s forelimbs (empty: removes the pair and its connections). The
// pair's parts present are swapped to the animal keeping their placements; missing ones are added
// and connected. Fails without a chest, or when the animal has no forelimb.
CommandResult setExtraPair(EditorModel& m, const std::string& animal);

// The animal of the back pair's upper arms ("" when there is none), for the panel's combo.
std::string extraPairAnimal(const EditorModel& m);

}  // namespace bm::app
