// The Export menu: the evaluated creature through the io exporters (io/export_*.h), with the same
// options and the same surface as `beastmaster assemble` (io/export_options.h): the skin welded
// with the seam pairs each connection's skin stage recorded and missing neighbours capped
// (engine/skin/creature_surface.h), as the cage or the smooth surface, with UVs and normals. A
// failed export writes nothing and says why.
#pragma once

#include <filesystem>

#include "app/editor/model/editor_model.h"
#include "engine/creature/creature_state.h"
#include "io/export_options.h"

namespace bm::app {

enum class ExportFormat { Obj, Glb, Stl, Skeleton, Rig };

CommandResult exportCreature(const CreatureState& state, ExportFormat format, const std::filesystem::path& file,
                             const io::MeshExportOptions& options = {});

// Exports what the command line would write for this document: evaluated again with the full skin
// stage (bones kept under the skin, engine/skin/skin_stage.h) rather than the interactive one the
// viewport shows. Falls back to `shown` when that evaluation fails. With options.posed (the
// default) it is posed by the document's pose (the joints of it the creature has): meshes and the
// skeleton posed, the rigged glb's joints turned over its rest skin.
CommandResult exportDocument(const Library& lib, const Document& doc, const CreatureState& shown,
                             ExportFormat format, const std::filesystem::path& file,
                             const io::MeshExportOptions& options = {});

}  // namespace bm::app
