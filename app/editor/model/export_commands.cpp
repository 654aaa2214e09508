#include "app/editor/model/export_commands.h"

#include <array>

#include "app/editor/model/file_paths.h"
#include "app/editor/model/pose_commands.h"
#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/export_gltf.h"
#include "io/export_obj.h"
#include "io/export_stl.h"
#include "io/rig_gltf.h"
#include "io/skeleton_gltf.h"

namespace bm::app {

CommandResult exportCreature(const CreatureState& state, ExportFormat format, const std::filesystem::path& file,
                             const io::MeshExportOptions& options) {
  io::WriteResult w;
  if (format == ExportFormat::Skeleton) {
    w = io::writeSkeletonGlb(file, state);
  } else {
    const MergedSurface welded = mergeCreature(state);
    if (!welded.ok()) return {false, "Export: " + welded.error};
    if (welded.groups.empty()) return {false, "Export: the creature has no parts"};
    const bool rig = format == ExportFormat::Rig;
    const ExportSurface s = exportSurface(welded, io::surfaceOptionsFor(options, format == ExportFormat::Obj,
                                                                        format == ExportFormat::Glb || rig));
    if (!s.ok()) return {false, "Export: " + s.error};
    if (format == ExportFormat::Obj) {
      w = io::writeObj(file, io::forObj(s, options), io::frameOf(options, io::MeshFormat::Obj), options.mtl);
    } else if (rig) {
      w = io::writeRigGlb(file, state, s, options.rig);
    } else if (format == ExportFormat::Glb) {
      io::GlbOptions o;
      o.merged = options.merged;
      w = io::writeCreatureGlb(file, s, o);
    } else {
      w = io::writeStl(file, s.surface.mesh, nullptr, io::frameOf(options, io::MeshFormat::Stl));
    }
  }
  if (!w) return {false, "Export failed: " + w.error};
  return {true, "exported " + displayPath(file)};
}

CommandResult exportDocument(const Library& lib, const Document& doc, const CreatureState& shown,
                             ExportFormat format, const std::filesystem::path& file, const io::MeshExportOptions& options) {
  Evaluation full = evaluate(lib, doc, {}, &skinStage);
  if (!full.state) return exportCreature(shown, format, file, options);
  if (!options.posed || isRestPose(doc.pose)) return exportCreature(*full.state, format, file, options);
  // Posed: the pose's joints this creature has (a part change may have removed some).
  const PoseRig rig = makePoseRig(*full.state);
  if (!rig.ok()) return {false, "Export: " + rig.error};
  const Pose pose = knownJointsOf(rig.rig, doc.pose);
  if (format == ExportFormat::Rig) {
    io::MeshExportOptions o = options;
    o.rig.pose = pose;
    return exportCreature(*full.state, format, file, o);
  }
  const PosedCreature posed = poseCreature(rig, full.state, pose);
  if (!posed.ok()) return {false, "Export: " + posed.error};
  return exportCreature(*posed.state, format, file, options);
}

}  // namespace bm::app
