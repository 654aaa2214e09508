// OBJ export (contract in export_obj.h).
#include "io/export_obj.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "io/part_tint.h"

namespace bm::io {
namespace {

std::string groupName(const std::string& name) {
  std::string s = name.empty() ? std::string("part") : name;
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace

std::filesystem::path mtlPathFor(const std::filesystem::path& obj) {
  std::filesystem::path m = obj;
  return m.replace_extension(".mtl");
}

std::string encodeMtl(const MergedSurface& surface) {
  std::string out = "# beastmaster creature skin materials: one per part\n";
  char buf[160];
  for (std::size_t i = 0; i < surface.groups.size(); ++i) {
    const std::array<float, 3> t = partTint(i);
    std::snprintf(buf, sizeof buf, "newmtl %s\nKd %.3f %.3f %.3f\nKa 0 0 0\nKs 0.05 0.05 0.05\nNs 20\nd 1\nillum 2\n\n",
                  groupName(surface.groups[i].name).c_str(), t[0], t[1], t[2]);
    out += buf;
  }
  return out;
}

std::string encodeObj(const MergedSurface& surface, const ExportFrame& frame, const std::string& mtl) {
  std::string out;
  out.reserve(surface.mesh.positions.size() * 40 + surface.mesh.quads.size() * 32 + 64);
  out += "# beastmaster creature skin: " + describeFrame(frame) + "; quads, one group per part\n";
  if (!mtl.empty()) out += "mtllib " + mtl + "\n";
  char buf[128];
  for (const auto& creature : surface.mesh.positions) {
    const glm::vec3 p = toFrame(creature, frame);
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    out += buf;
  }
  for (const MergedGroup& g : surface.groups) {
    out += "g " + groupName(g.name) + "\n";
    if (!mtl.empty()) out += "usemtl " + groupName(g.name) + "\n";
    for (std::uint32_t f = g.firstQuad; f < g.firstQuad + g.quadCount && f < surface.mesh.quads.size(); ++f) {
      const auto& q = surface.mesh.quads[f];
      std::snprintf(buf, sizeof buf, "f %u %u %u %u\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
      out += buf;
    }
  }
  return out;
}

WriteResult writeObj(const std::filesystem::path& file, const MergedSurface& surface, const ExportFrame& frame,
                     bool withMtl) {
  WriteResult r;
  if (!surface.ok()) {
    r.ok = false;
    r.error = file.string() + ": cannot export the creature skin: " + surface.error;
    return r;
  }
  for (std::size_t v = 0; v < surface.mesh.positions.size(); ++v) {
    const auto& p = surface.mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      r.ok = false;
      r.error = file.string() + ": vertex " + std::to_string(v) + " has a non-finite coordinate; nothing written";
      return r;
    }
  }
  OutputSet out;
  const std::filesystem::path mtl = mtlPathFor(file);
  out.add(file, encodeObj(surface, frame, withMtl ? mtl.filename().string() : std::string()));
  if (withMtl) out.add(mtl, encodeMtl(surface));
  return out.commit();
}

}  // namespace bm::io
