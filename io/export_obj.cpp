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

std::string encodeObj(const ExportSurface& es, const ExportFrame& frame, const std::string& mtl) {
  const MergedSurface& surface = es.surface;
  const bool uvs = !es.uv.empty() && es.uv.quads.size() == surface.mesh.quads.size();
  const bool normals = es.normals.size() == surface.mesh.positions.size();
  std::string out;
  out.reserve(surface.mesh.positions.size() * (normals ? 80 : 40) + es.uv.uvs.size() * 24 + surface.mesh.quads.size() * 64 + 64);
  out += "# beastmaster creature skin: " + describeFrame(frame) + "; quads, an object, group and material per part";
  if (es.smoothLevels > 0) out += "; the smooth surface after " + std::to_string(es.smoothLevels) + " Catmull-Clark level(s)";
  out += std::string(uvs ? "; UVs" : "") + (normals ? "; normals" : "") + "\n";
  if (!mtl.empty()) out += "mtllib " + mtl + "\n";
  char buf[160];
  for (const auto& creature : surface.mesh.positions) {
    const glm::vec3 p = toFrame(creature, frame);
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    out += buf;
  }
  if (uvs)
    for (const glm::vec2& t : es.uv.uvs) {
      std::snprintf(buf, sizeof buf, "vt %.7g %.7g\n", t.x, t.y);
      out += buf;
    }
  if (normals)
    for (const glm::vec3& creature : es.normals) {
      const glm::vec3 n = turnToFrame(creature, frame);
      std::snprintf(buf, sizeof buf, "vn %.6g %.6g %.6g\n", n.x, n.y, n.z);
      out += buf;
    }
  for (const MergedGroup& g : surface.groups) {
    const std::string name = groupName(g.name);
    out += "o " + name + "\ng " + name + "\n";
    if (!mtl.empty()) out += "usemtl " + name + "\n";
    for (std::uint32_t f = g.firstQuad; f < g.firstQuad + g.quadCount && f < surface.mesh.quads.size(); ++f) {
      const auto& q = surface.mesh.quads[f];
      out += "f";
      for (int k = 0; k < 4; ++k) {
        if (uvs && normals) std::snprintf(buf, sizeof buf, " %u/%u/%u", q[k] + 1, es.uv.quads[f][k] + 1, q[k] + 1);
        else if (uvs) std::snprintf(buf, sizeof buf, " %u/%u", q[k] + 1, es.uv.quads[f][k] + 1);
        else if (normals) std::snprintf(buf, sizeof buf, " %u//%u", q[k] + 1, q[k] + 1);
        else std::snprintf(buf, sizeof buf, " %u", q[k] + 1);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

ExportSurface plainSurface(const MergedSurface& welded) {
  ExportSurface s;
  s.surface = welded;
  s.error = welded.error;
  return s;
}

WriteResult writeObj(const std::filesystem::path& file, const ExportSurface& es, const ExportFrame& frame,
                     bool withMtl) {
  const MergedSurface& surface = es.surface;
  WriteResult r;
  if (!es.ok() || !surface.ok()) {
    r.ok = false;
    r.error = file.string() + ": cannot export the creature skin: " + (es.ok() ? surface.error : es.error);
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
  out.add(file, encodeObj(es, frame, withMtl ? mtl.filename().string() : std::string()));
  if (withMtl) out.add(mtl, encodeMtl(surface));
  return out.commit();
}

}  // namespace bm::io
