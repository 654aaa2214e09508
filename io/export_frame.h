// The frame a mesh export is written in (issue 15): which axis is up and which unit a coordinate
// counts. The creature lives in metres with +Y up, facing +Z (the glTF frame, which glb exports
// always keep, as the format requires). Printing and sculpting tools expect otherwise: slicers
// and Blender put +Z up, and slicers read STL numbers as millimetres. A Z-up frame turns the
// creature +90 degrees about X, (x, y, z) -> (x, -z, y): it then faces -Y, Blender's front view.
#pragma once

#include <optional>
#include <string>

#include "engine/mesh.h"

namespace bm::io {

enum class UpAxis { Y, Z };
enum class Unit { Metre, Centimetre, Millimetre };

struct ExportFrame {
  UpAxis up = UpAxis::Y;
  Unit unit = Unit::Metre;
};

// STL's default: what a slicer or Blender reads without a setting changed.
constexpr ExportFrame kStlDefaultFrame{UpAxis::Z, Unit::Millimetre};

std::optional<UpAxis> parseUpAxis(const std::string& word);  // "y" or "z"
std::optional<Unit> parseUnit(const std::string& word);      // "m", "cm" or "mm"
float unitsPerMetre(Unit u);
const char* unitWord(Unit u);  // "metres", "centimetres", "millimetres"
// "millimetres, +Z up, facing -Y": for a file's header or comment.
std::string describeFrame(const ExportFrame& f);

// The creature's point in the export frame.
glm::vec3 toFrame(const glm::vec3& p, const ExportFrame& f);
// A direction (a normal) in the export frame: turned, not scaled.
glm::vec3 turnToFrame(const glm::vec3& d, const ExportFrame& f);
// Every position of `m` in the export frame (quads and their winding unchanged: a rotation and a
// positive scale keep the outside out).
QuadMesh inFrame(QuadMesh m, const ExportFrame& f);

}  // namespace bm::io
