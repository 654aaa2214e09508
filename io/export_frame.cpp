// Export frames (contract in export_frame.h).
#include "io/export_frame.h"

namespace bm::io {

std::optional<UpAxis> parseUpAxis(const std::string& w) {
  if (w == "y" || w == "Y") return UpAxis::Y;
  if (w == "z" || w == "Z") return UpAxis::Z;
  return std::nullopt;
}

std::optional<Unit> parseUnit(const std::string& w) {
  if (w == "m") return Unit::Metre;
  if (w == "cm") return Unit::Centimetre;
  if (w == "mm") return Unit::Millimetre;
  return std::nullopt;
}

float unitsPerMetre(Unit u) {
  switch (u) {
    case Unit::Centimetre: return 100.0f;
    case Unit::Millimetre: return 1000.0f;
    case Unit::Metre: break;
  }
  return 1.0f;
}

const char* unitWord(Unit u) {
  switch (u) {
    case Unit::Centimetre: return "centimetres";
    case Unit::Millimetre: return "millimetres";
    case Unit::Metre: break;
  }
  return "metres";
}

std::string describeFrame(const ExportFrame& f) {
  return std::string(unitWord(f.unit)) + (f.up == UpAxis::Z ? ", +Z up, facing -Y" : ", +Y up, facing +Z");
}

glm::vec3 toFrame(const glm::vec3& p, const ExportFrame& f) {
  const glm::vec3 turned = f.up == UpAxis::Z ? glm::vec3(p.x, -p.z, p.y) : p;
  return turned * unitsPerMetre(f.unit);
}

glm::vec3 turnToFrame(const glm::vec3& d, const ExportFrame& f) {
  return f.up == UpAxis::Z ? glm::vec3(d.x, -d.z, d.y) : d;
}

QuadMesh inFrame(QuadMesh m, const ExportFrame& f) {
  for (glm::vec3& p : m.positions) p = toFrame(p, f);
  ++m.version;
  return m;
}

}  // namespace bm::io
