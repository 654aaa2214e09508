// What people read: "Left upper arm" for the slot documents call "LtUpperArm", "Golden eagle"
// for the animal folder "eagle", and a placed part as "Left upper arm: Golden eagle". Every
// status line, undo label and panel names parts with these; files and the command line keep the
// internal names.
#pragma once

#include <string>
#include <vector>

#include "app/editor/model/editor_model.h"
#include "engine/document.h"
#include "engine/part.h"

namespace bm::app {

// "Left upper arm", "Right pes (foot)", "Chest".
std::string slotDisplayName(Slot s);
// The animal's own name (its animal.json "name"), else its folder name when the library lacks it.
std::string animalDisplayName(const Library* lib, const std::string& animal);
// "Left upper arm: Golden eagle"; the slot's name alone when the document has no part there.
std::string partDisplayName(const Library* lib, const Document& doc, Slot s);
// "Neck, Chest and Left upper arm".
std::string joinSlotNames(const std::vector<Slot>& slots, const char* lastSeparator = " and ");

// A selected item: "Neck: Dog"; a whole group "the group of Neck: Dog (Neck, Chest and Head)",
// past kNamedGroupParts parts "the group of Chest: Dog (17 parts)". `parts`: the item's parts as
// selectionGroups gives them.
std::string selectedItemName(const EditorModel& m, const Selected& item, const std::vector<Slot>& parts);
// The whole selection for the status line: "selected Neck: Dog, then Chest: Dog", or
// "selection cleared".
std::string selectionSentence(const EditorModel& m);

}  // namespace bm::app
