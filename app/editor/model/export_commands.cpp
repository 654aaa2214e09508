#include "app/editor/model/export_commands.h"

#include <array>

#include "app/editor/model/file_paths.h"
#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/export_gltf.h"
#include "io/export_obj.h"
#include "io/export_stl.h"
#include "io/skeleton_gltf.h"

namespace bm::app {

CommandResult exportCreature(const CreatureState& state, ExportFormat format, const std::filesystem::path& file) {
  CreatureSurfaceInput in = creatureSurfaceInput(state);
  if (in.parts.empty()) return {false, "Export: the creature has no parts"};
  io::WriteResult w;
  if (format == ExportFormat::Skeleton) {
    w = io::writeSkeletonGlb(file, state);
  } else if (format == ExportFormat::Glb) {
    io::GlbOptions o;
    o.merged = true;
    o.welds = in.welds;
    w = io::writeCreatureGlb(file, in.parts, o);
  } else {
    MergedSurface merged = mergeParts(in.parts, in.welds);
    if (!merged.ok()) return {false, "Export: " + merged.error};
    w = format == ExportFormat::Obj ? io::writeObj(file, merged) : io::writeStl(file, merged.mesh);
  }
  if (!w) return {false, "Export failed: " + w.error};
  return {true, "exported " + displayPath(file)};
}

CommandResult exportDocument(const Library& lib, const Document& doc, const CreatureState& shown,
                             ExportFormat format, const std::filesystem::path& file) {
  Evaluation full = evaluate(lib, doc, {}, &skinStage);
  return exportCreature(full.state ? *full.state : shown, format, file);
}

}  // namespace bm::app
