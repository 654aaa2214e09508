// glTF creature export (contract in export_gltf.h).
#include "io/export_gltf.h"

#include <cmath>
#include <utility>

#include <tiny_gltf.h>

#include "io/gltf_mesh.h"

namespace bm::io {
namespace {

std::string checkSurface(const ExportSurface& s) {
  if (!s.ok()) return s.error;
  const QuadMesh& mesh = s.surface.mesh;
  if (mesh.positions.empty() || mesh.quads.empty() || s.surface.groups.empty()) return "the creature has an empty skin";
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto& p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "vertex " + std::to_string(v) + " has a non-finite coordinate";
  }
  for (const auto& q : mesh.quads)
    for (std::uint32_t v : q)
      if (v >= mesh.positions.size()) return "a quad uses vertex " + std::to_string(v) + ", out of range";
  for (const auto& q : s.uv.quads)
    for (std::uint32_t t : q)
      if (t >= s.uv.uvs.size()) return "a quad uses UV " + std::to_string(t) + ", out of range";
  return {};
}

}  // namespace

bool encodeCreatureGlb(const ExportSurface& s, const GlbOptions& options, std::string& bytes, std::string& error) {
  if (std::string e = checkSurface(s); !e.empty()) {
    error = e;
    return false;
  }
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "beastmaster";
  m.buffers.emplace_back();
  tinygltf::Scene scene;
  scene.name = "creature";
  const std::vector<MergedGroup>& groups = s.surface.groups;
  auto addNode = [&](const std::string& name, int mesh) {
    tinygltf::Node n;
    n.name = name;
    n.mesh = mesh;
    m.nodes.push_back(n);
    scene.nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
  };
  if (options.merged) {
    // One mesh: a second copy per part would put every vertex in the file twice.
    gltf::SurfaceVertices v;
    std::vector<gltf::PartIndices> parts;
    for (std::size_t i = 0; i < groups.size(); ++i) parts.push_back({groups[i].name, i, v.triangles(s, groups[i])});
    addNode(options.mergedName, gltf::addPartedMesh(m, options.mergedName, v.positions, v.normals, v.uvs, parts));
  } else {
    for (std::size_t i = 0; i < groups.size(); ++i) {
      gltf::SurfaceVertices v;
      std::vector<gltf::PartIndices> parts{{groups[i].name, i, v.triangles(s, groups[i])}};
      addNode(groups[i].name, gltf::addPartedMesh(m, groups[i].name + "/skin", v.positions, v.normals, v.uvs, parts));
    }
  }
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) & ~std::size_t(3), 0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return gltf::encodeGlb(m, bytes, error);
}

WriteResult writeCreatureGlb(const std::filesystem::path& file, const ExportSurface& surface, const GlbOptions& options) {
  std::string bytes, error;
  if (!encodeCreatureGlb(surface, options, bytes, error)) {
    WriteResult r;
    r.ok = false;
    r.error = file.string() + ": " + error + "; nothing written";
    return r;
  }
  return writeFileAtomic(file, bytes);
}

}  // namespace bm::io
