// glTF creature export (contract in export_gltf.h).
#include "io/export_gltf.h"

#include <cmath>

#include <tiny_gltf.h>

#include "io/gltf_mesh.h"

namespace bm::io {
namespace {

std::string checkMesh(const std::string& name, const QuadMesh* mesh) {
  if (!mesh) return "part '" + name + "' has no mesh";
  if (mesh->positions.empty() || mesh->quads.empty()) return "part '" + name + "' has an empty skin";
  for (std::size_t v = 0; v < mesh->positions.size(); ++v) {
    const auto& p = mesh->positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "part '" + name + "': vertex " + std::to_string(v) + " has a non-finite coordinate";
  }
  for (const auto& q : mesh->quads)
    for (std::uint32_t v : q)
      if (v >= mesh->positions.size()) return "part '" + name + "': a quad uses vertex " + std::to_string(v) + ", out of range";
  return {};
}

// Adds one triangulated skin as a mesh; returns the mesh index.
int addSkin(tinygltf::Model& m, const std::string& name, const QuadMesh& skin) {
  return gltf::addTriangleMesh(m, name, skin.positions, gltf::quadTriangleIndices(skin), true);
}

// The welded surface as one mesh, a primitive per part over the shared vertices, with normals
// (a vertex no quad uses, which a normal of zero would make invalid, points up).
int addMergedSkin(tinygltf::Model& m, const std::string& name, const MergedSurface& s) {
  std::vector<glm::vec3> normals = vertexNormals(s.mesh);
  for (glm::vec3& n : normals)
    if (n == glm::vec3(0.0f)) n = {0, 1, 0};
  std::vector<gltf::PartIndices> parts;
  for (const MergedGroup& g : s.groups) {
    QuadMesh range;
    range.quads.assign(s.mesh.quads.begin() + long(g.firstQuad), s.mesh.quads.begin() + long(g.firstQuad + g.quadCount));
    parts.push_back({g.name, gltf::quadTriangleIndices(range)});
  }
  return gltf::addPartedMesh(m, name, s.mesh.positions, normals, parts);
}

}  // namespace

bool encodeCreatureGlb(const std::vector<MergeInput>& parts, const GlbOptions& options, std::string& bytes,
                       std::string& error) {
  if (parts.empty()) {
    error = "no parts to export";
    return false;
  }
  for (const MergeInput& p : parts)
    if (std::string e = checkMesh(p.name, p.mesh); !e.empty()) {
      error = e;
      return false;
    }
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "beastmaster";
  m.buffers.emplace_back();
  tinygltf::Scene scene;
  scene.name = "creature";
  if (options.merged) {
    // Only the welded surface: a second copy per part would put every vertex in the file twice.
    const MergedSurface s = mergeParts(parts, options.welds);
    if (!s.ok()) {
      error = "merged mesh: " + s.error;
      return false;
    }
    tinygltf::Node n;
    n.name = options.mergedName;
    n.mesh = addMergedSkin(m, options.mergedName, s);
    m.nodes.push_back(n);
    scene.nodes.push_back(0);
  } else {
    for (const MergeInput& p : parts) {
      tinygltf::Node n;
      n.name = p.name;
      n.mesh = addSkin(m, p.name + "/skin", *p.mesh);
      m.nodes.push_back(n);
      scene.nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
    }
  }
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) & ~std::size_t(3), 0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  if (!gltf::encodeGlb(m, bytes, error)) return false;
  return true;
}

WriteResult writeCreatureGlb(const std::filesystem::path& file, const std::vector<MergeInput>& parts,
                             const GlbOptions& options) {
  std::string bytes, error;
  if (!encodeCreatureGlb(parts, options, bytes, error)) {
    WriteResult r;
    r.ok = false;
    r.error = file.string() + ": " + error + "; nothing written";
    return r;
  }
  return writeFileAtomic(file, bytes);
}

}  // namespace bm::io
