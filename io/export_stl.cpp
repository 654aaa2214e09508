// STL export (contract in export_stl.h).
#include "io/export_stl.h"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

namespace bm::io {
namespace {

void put(std::string& s, const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); }

}  // namespace

std::string encodeStl(const TriMesh& mesh, const std::string& text) {
  std::string s;
  s.reserve(84 + mesh.triangles.size() * 50);
  char header[80] = {};
  std::strncpy(header, text.c_str(), sizeof header - 1);
  put(s, header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
  put(s, &n, 4);
  for (const auto& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    glm::vec3 nrm = glm::cross(b - a, c - a);
    const float l = glm::length(nrm);
    nrm = l > 0 ? nrm / l : glm::vec3(0.0f);
    for (const glm::vec3& v : {nrm, a, b, c}) put(s, &v.x, 12);
    const std::uint16_t attr = 0;
    put(s, &attr, 2);
  }
  return s;
}

bool encodeClosedStl(const QuadMesh& welded, std::string& bytes, std::string& error, StlStats* stats,
                     const ExportFrame& frame) {
  for (std::size_t v = 0; v < welded.positions.size(); ++v) {
    const auto& p = welded.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      error = "vertex " + std::to_string(v) + " has a non-finite coordinate; nothing written";
      return false;
    }
  }
  QuadMesh capped = inFrame(welded, frame);
  StlStats st;
  st.caps = capWithQuads(capped);
  CapStats fans;
  const TriMesh closed = closedTriangles(capped, &fans);
  st.caps.fanCaps = fans.fanCaps;
  st.triangles = static_cast<int>(closed.triangles.size());
  if (stats) *stats = st;
  bytes = encodeStl(closed, "beastmaster creature skin, " + describeFrame(frame));
  return true;
}

WriteResult writeStl(const std::filesystem::path& file, const QuadMesh& welded, StlStats* stats,
                     const ExportFrame& frame) {
  std::string bytes, error;
  if (!encodeClosedStl(welded, bytes, error, stats, frame)) return {false, file.string() + ": " + error};
  return writeFileAtomic(file, bytes);
}

}  // namespace bm::io
