// The choices every mesh export offers, the same on the command line (`assemble`) and in the
// editor's Export dialog (issue 15 items 1-3, issue 12 item 4): frame and units for OBJ and STL,
// the material library, normals and UVs for OBJ, the merged glb, the rig's joint names and bone
// meshes, and the cage or the smooth surface for all of them.
#pragma once

#include <optional>

#include "engine/skin/export_surface.h"
#include "io/export_frame.h"
#include "io/rig_gltf.h"

namespace bm::io {

enum class MeshFormat { Obj, Glb, Stl };

struct MeshExportOptions {
  std::optional<UpAxis> up;  // OBJ and STL; unset: the format's default (kStlDefaultFrame for STL)
  std::optional<Unit> unit;
  bool mtl = true;       // OBJ: the .mtl beside it
  bool normals = false;  // OBJ: `vn` lines (glb always carries normals: glTF viewers need them)
  bool uvs = true;       // OBJ and glb: the UV layout
  bool merged = false;   // glb: one welded mesh instead of a node per part
  int smoothLevels = 0;  // 0: the quad cage; 1-3: the Catmull-Clark limit surface after so many levels
  RigGlbOptions rig;     // the rigged glb: joint names, bone meshes under their joints
  // The document's pose (engine/rig/pose.h): meshes and the skeleton posed, the rig's joints
  // turned to it over its rest skin. False: the rest pose.
  bool posed = true;
};

// The frame of an OBJ or STL file: the format's default, with what the options say.
inline ExportFrame frameOf(const MeshExportOptions& o, MeshFormat f) {
  ExportFrame frame = f == MeshFormat::Stl ? kStlDefaultFrame : ExportFrame{};
  if (o.up) frame.up = *o.up;
  if (o.unit) frame.unit = *o.unit;
  return frame;
}

// What the surface must carry for these formats (UVs and normals only where a format writes them).
inline ExportSurfaceOptions surfaceOptionsFor(const MeshExportOptions& o, bool obj, bool glb) {
  ExportSurfaceOptions s;
  s.smoothLevels = o.smoothLevels;
  s.uvs = o.uvs && (obj || glb);
  s.normals = glb || (obj && o.normals);
  return s;
}

// The surface as the OBJ writes it: without normals unless asked for.
inline ExportSurface forObj(const ExportSurface& s, const MeshExportOptions& o) {
  ExportSurface out = s;
  if (!o.normals) out.normals.clear();
  return out;
}

}  // namespace bm::io
