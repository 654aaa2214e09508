// The Export menu: the evaluated creature through the io exporters (io/export_*.h). The skin is
// merged with the seam pairs each connection's skin stage recorded, so co-located border vertices
// become one (product.md, "Output contracts"). A failed export writes nothing and says why.
#pragma once

#include <filesystem>

#include "app/editor/model/editor_model.h"
#include "engine/creature/creature_state.h"

namespace bm::app {

enum class ExportFormat { Obj, Glb, Stl };

CommandResult exportCreature(const CreatureState& state, ExportFormat format, const std::filesystem::path& file);

}  // namespace bm::app
