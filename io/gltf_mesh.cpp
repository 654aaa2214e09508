#include "io/gltf_mesh.h"

#include <sstream>

#include "io/part_tint.h"

namespace bm::io::gltf {
namespace {
void appendBytes(std::vector<unsigned char>& buf, const void* p, size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  buf.insert(buf.end(), b, b + n);
}
// Appends `bytes` as a buffer view of buffer 0 and an accessor over it; returns the accessor.
int addAccessor(tinygltf::Model& m, const void* data, size_t bytes, int target, int componentType, int type,
                size_t count) {
  std::vector<unsigned char>& buf = m.buffers[0].data;
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  v.target = target;
  appendBytes(buf, data, bytes);
  m.bufferViews.push_back(v);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

}  // namespace

std::uint32_t SurfaceVertices::of(const ExportSurface& s, std::uint32_t quad, int corner) {
  const std::uint32_t v = s.surface.mesh.quads[quad][std::size_t(corner)];
  const bool hasUv = s.uv.quads.size() == s.surface.mesh.quads.size();
  const std::uint32_t t = hasUv ? s.uv.quads[quad][std::size_t(corner)] : 0;
  auto [it, fresh] = index.emplace(std::pair{v, t}, static_cast<std::uint32_t>(positions.size()));
  if (fresh) {
    positions.push_back(s.surface.mesh.positions[v]);
    source.push_back(v);
    if (s.normals.size() == s.surface.mesh.positions.size()) normals.push_back(s.normals[v]);
    if (hasUv) uvs.push_back({s.uv.uvs[t].x, 1.0f - s.uv.uvs[t].y});
  }
  return it->second;
}

std::vector<std::uint32_t> SurfaceVertices::triangles(const ExportSurface& s, const MergedGroup& g) {
  std::vector<std::uint32_t> idx;
  idx.reserve(std::size_t(g.quadCount) * 6);
  for (std::uint32_t q = g.firstQuad; q < g.firstQuad + g.quadCount && q < s.surface.mesh.quads.size(); ++q)
    for (int c : {0, 1, 2, 0, 2, 3}) idx.push_back(of(s, q, c));
  return idx;
}

void addSkinAttributes(tinygltf::Model& m, int mesh, const std::vector<std::array<std::uint16_t, 4>>& joints,
                       const std::vector<std::array<float, 4>>& weights) {
  const int j = addAccessor(m, joints.data(), joints.size() * 8, TINYGLTF_TARGET_ARRAY_BUFFER,
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, joints.size());
  const int w = addAccessor(m, weights.data(), weights.size() * 16, TINYGLTF_TARGET_ARRAY_BUFFER,
                            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, weights.size());
  for (tinygltf::Primitive& p : m.meshes[std::size_t(mesh)].primitives) {
    p.attributes["JOINTS_0"] = j;
    p.attributes["WEIGHTS_0"] = w;
  }
}

int addMatrixAccessor(tinygltf::Model& m, const std::vector<std::array<float, 16>>& matrices) {
  return addAccessor(m, matrices.data(), matrices.size() * 64, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4,
                     matrices.size());
}

int addPartedMesh(tinygltf::Model& m, const std::string& name, const std::vector<glm::vec3>& positions,
                  const std::vector<glm::vec3>& normals, const std::vector<glm::vec2>& uvs,
                  const std::vector<PartIndices>& parts) {
  const int pos = addAccessor(m, positions.data(), positions.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER,
                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, positions.size());
  const Aabb box = bounds(positions);  // of the very floats written, as the validator checks
  if (!positions.empty()) {
    m.accessors[size_t(pos)].minValues = {box.min.x, box.min.y, box.min.z};
    m.accessors[size_t(pos)].maxValues = {box.max.x, box.max.y, box.max.z};
  }
  const int nrm = normals.empty() ? -1
                                 : addAccessor(m, normals.data(), normals.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER,
                                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
  const int tex = uvs.empty() ? -1
                              : addAccessor(m, uvs.data(), uvs.size() * 8, TINYGLTF_TARGET_ARRAY_BUFFER,
                                            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, uvs.size());
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (size_t i = 0; i < parts.size(); ++i) {
    tinygltf::Material mat;
    mat.name = parts[i].name;
    const std::array<float, 3> t = partTint(parts[i].tint);
    mat.pbrMetallicRoughness.baseColorFactor = {t[0], t[1], t[2], 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.8;
    m.materials.push_back(mat);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = pos;
    if (nrm >= 0) prim.attributes["NORMAL"] = nrm;
    if (tex >= 0) prim.attributes["TEXCOORD_0"] = tex;
    prim.indices = addAccessor(m, parts[i].indices.data(), parts[i].indices.size() * 4,
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                               TINYGLTF_TYPE_SCALAR, parts[i].indices.size());
    prim.material = static_cast<int>(m.materials.size()) - 1;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Value::Object extras;
    extras["quads"] = tinygltf::Value(true);
    prim.extras = tinygltf::Value(extras);
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);
  return static_cast<int>(m.meshes.size()) - 1;
}

int addTriangleMesh(tinygltf::Model& m, const std::string& name, const std::vector<glm::vec3>& positions,
                    const std::vector<std::uint32_t>& indices, bool quadPairs) {
  std::vector<unsigned char>& buf = m.buffers[0].data;
  const Aabb box = bounds(positions);  // of the very floats written, as the validator checks
  tinygltf::BufferView pv;
  pv.buffer = 0;
  pv.byteOffset = buf.size();
  pv.byteLength = positions.size() * 12;
  pv.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  for (const glm::vec3& p : positions) appendBytes(buf, &p.x, 12);
  m.bufferViews.push_back(pv);
  tinygltf::Accessor pa;
  pa.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  pa.type = TINYGLTF_TYPE_VEC3;
  pa.count = positions.size();
  if (!positions.empty()) {
    pa.minValues = {box.min.x, box.min.y, box.min.z};
    pa.maxValues = {box.max.x, box.max.y, box.max.z};
  }
  m.accessors.push_back(pa);
  const int posAcc = static_cast<int>(m.accessors.size()) - 1;

  tinygltf::BufferView iv;
  iv.buffer = 0;
  iv.byteOffset = buf.size();
  iv.byteLength = indices.size() * 4;
  iv.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  appendBytes(buf, indices.data(), indices.size() * 4);
  m.bufferViews.push_back(iv);
  tinygltf::Accessor ia;
  ia.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  ia.type = TINYGLTF_TYPE_SCALAR;
  ia.count = indices.size();
  m.accessors.push_back(ia);

  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = posAcc;
  prim.indices = static_cast<int>(m.accessors.size()) - 1;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  if (quadPairs) {
    tinygltf::Value::Object extras;
    extras["quads"] = tinygltf::Value(true);
    prim.extras = tinygltf::Value(extras);
  }
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);
  return static_cast<int>(m.meshes.size()) - 1;
}

bool encodeGlb(tinygltf::Model& model, std::string& bytes, std::string& error) {
  std::ostringstream os;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, os, false, true)) {
    error = "glTF encoding failed";
    return false;
  }
  bytes = os.str();
  return true;
}

std::vector<std::uint32_t> quadTriangleIndices(const QuadMesh& mesh) {
  std::vector<std::uint32_t> idx;
  idx.reserve(mesh.quads.size() * 6);
  for (const auto& q : mesh.quads)
    for (std::uint32_t v : {q[0], q[1], q[2], q[0], q[2], q[3]}) idx.push_back(v);
  return idx;
}

std::vector<std::uint32_t> triangleIndices(const TriMesh& mesh) {
  std::vector<std::uint32_t> idx;
  idx.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) idx.push_back(v);
  return idx;
}

}  // namespace bm::io::gltf
