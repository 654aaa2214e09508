#include "io/import_gltf.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include <cerrno>
#include <csignal>
#include <unistd.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include "io/library.h"
#include <tiny_gltf.h>

namespace bm::io {
namespace fs = std::filesystem;
using import::SkinnedModel;

namespace {

// A rigged model of a creature is tens of megabytes at most; past this the file is refused
// before it is parsed.
constexpr std::uintmax_t kMaxModelBytes = 512ull << 20;
// A leaf joint without a child or a stated length gets this fraction of its parent's length.
constexpr float kLeafLengthOfParent = 0.5f;
// A root leaf joint (no parent, no child): a bone this long, metres.
constexpr float kLoneJointLength = 0.05f;

struct Failure {
  std::string message;
};

glm::mat4 localMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    m *= glm::mat4_cast(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                  static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

struct Tree {
  std::vector<int> parent;
  std::vector<glm::mat4> world;
};

Tree nodeTree(const tinygltf::Model& m) {
  Tree t;
  t.parent.assign(m.nodes.size(), -1);
  t.world.assign(m.nodes.size(), glm::mat4(1.0f));
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children)
      if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size() && t.parent[c] < 0) t.parent[c] = static_cast<int>(i);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    glm::mat4 w = localMatrix(m.nodes[i]);
    std::size_t guard = 0;
    for (int p = t.parent[i]; p >= 0 && guard < m.nodes.size(); p = t.parent[p], ++guard)
      w = localMatrix(m.nodes[p]) * w;
    if (guard >= m.nodes.size()) throw Failure{"its node hierarchy has a cycle"};
    t.world[i] = w;
  }
  return t;
}

// Accessor element `i` as `n` floats (normalized integers scaled to 0..1, others converted).
void readElement(const tinygltf::Model& m, const tinygltf::Accessor& a, std::size_t i, float* out, int n) {
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
    throw Failure{"an accessor has no buffer view"};
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  const tinygltf::Buffer& b = m.buffers.at(v.buffer);
  const int csize = tinygltf::GetComponentSizeInBytes(a.componentType);
  const int stride = a.ByteStride(v);
  if (csize <= 0 || stride <= 0) throw Failure{"an accessor has an unknown component type"};
  const std::size_t at = v.byteOffset + a.byteOffset + i * static_cast<std::size_t>(stride);
  if (at + static_cast<std::size_t>(csize) * n > b.data.size()) throw Failure{"an accessor runs past its buffer"};
  const unsigned char* p = b.data.data() + at;
  for (int k = 0; k < n; ++k, p += csize) {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&out[k], p, 4); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[k] = a.normalized ? *p / 255.0f : *p; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        out[k] = a.normalized ? s / 65535.0f : s;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        out[k] = static_cast<float>(u);
        break;
      }
      default: throw Failure{"an accessor has a component type import does not read"};
    }
    if (!std::isfinite(out[k])) throw Failure{"a number in its buffers is not finite"};
  }
}

const tinygltf::Accessor& attribute(const tinygltf::Model& m, const tinygltf::Primitive& p, const char* name,
                                    std::size_t count) {
  auto it = p.attributes.find(name);
  if (it == p.attributes.end()) {
    if (std::strcmp(name, "POSITION") == 0) throw Failure{"a primitive has no POSITION"};
    throw Failure{std::string("its mesh has no skin weights (") + name +
                  "): weight the mesh to the armature before exporting"};
  }
  const tinygltf::Accessor& a = m.accessors.at(it->second);
  if (count && a.count != count) throw Failure{std::string(name) + " has another count than POSITION"};
  return a;
}

// Where each node of the skin sits in `joints`, -1 when it is not a joint.
std::vector<int> jointIndexOfNode(const tinygltf::Model& m, const tinygltf::Skin& skin) {
  std::vector<int> of(m.nodes.size(), -1);
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int n = skin.joints[j];
    if (n < 0 || static_cast<std::size_t>(n) >= m.nodes.size()) throw Failure{"a skin joint is not a node"};
    of[n] = static_cast<int>(j);
  }
  return of;
}

void readJoints(const tinygltf::Model& m, const tinygltf::Skin& skin, const Tree& t, SkinnedModel& out) {
  const std::vector<int> of = jointIndexOfNode(m, skin);
  out.joints.resize(skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const tinygltf::Node& n = m.nodes[skin.joints[j]];
    import::ModelJoint& mj = out.joints[j];
    mj.name = n.name.empty() ? "joint" + std::to_string(j) : n.name;
    for (int p = t.parent[skin.joints[j]]; p >= 0; p = t.parent[p])
      if (of[p] >= 0) {
        mj.parent = of[p];
        break;
      }
    mj.head = glm::vec3(t.world[skin.joints[j]][3]);
    if (n.extras.Has("slot") && n.extras.Get("slot").IsString()) mj.slotHint = n.extras.Get("slot").Get<std::string>();
    if (n.extras.Has("bone") && n.extras.Get("bone").IsString()) mj.boneHint = n.extras.Get("bone").Get<std::string>();
  }
  // Tails: extras.length along extras.axis (a rig this project wrote), else the child joint
  // that lies most along the joint's own +Y (glTF exporters' bone axis), else along +Y.
  for (std::size_t j = 0; j < out.joints.size(); ++j) {
    import::ModelJoint& mj = out.joints[j];
    const tinygltf::Node& n = m.nodes[skin.joints[j]];
    const glm::vec3 axis = glm::normalize(glm::vec3(t.world[skin.joints[j]][1]));
    if (n.extras.Has("length") && n.extras.Has("axis") && n.extras.Get("axis").IsArray() &&
        n.extras.Get("axis").ArrayLen() == 3) {
      glm::vec3 a;
      for (int k = 0; k < 3; ++k) a[k] = static_cast<float>(n.extras.Get("axis").Get(k).GetNumberAsDouble());
      mj.tail = mj.head + a * static_cast<float>(n.extras.Get("length").GetNumberAsDouble());
      continue;
    }
    float best = -2;
    for (std::size_t c = 0; c < out.joints.size(); ++c) {
      if (out.joints[c].parent != static_cast<int>(j)) continue;
      const glm::vec3 d = out.joints[c].head - mj.head;
      const float along = glm::length(d) > 0 ? glm::dot(glm::normalize(d), axis) : -1.0f;
      if (along > best) {
        best = along;
        mj.tail = out.joints[c].head;
      }
    }
    if (best > -2) continue;
    float length = kLoneJointLength;
    if (mj.parent >= 0) length = kLeafLengthOfParent * glm::length(mj.head - out.joints[mj.parent].head);
    mj.tail = mj.head + axis * length;
  }
}

// The rest position of a vertex: through each influencing joint's world matrix times its inverse
// bind matrix (the identity pair when the model is at its bind pose).
struct Skinner {
  std::vector<glm::mat4> jointMatrix;
  glm::vec3 rest(const glm::vec3& p, const std::array<std::uint16_t, 4>& j, const std::array<float, 4>& w) const {
    glm::vec4 sum(0);
    for (int k = 0; k < 4; ++k)
      if (w[k] > 0) sum += w[k] * (jointMatrix[j[k]] * glm::vec4(p, 1.0f));
    return glm::vec3(sum);
  }
};

Skinner skinner(const tinygltf::Model& m, const tinygltf::Skin& skin, const Tree& t) {
  Skinner s;
  s.jointMatrix.resize(skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    glm::mat4 ibm(1.0f);
    if (skin.inverseBindMatrices >= 0) {
      const tinygltf::Accessor& a = m.accessors.at(skin.inverseBindMatrices);
      if (a.count < skin.joints.size()) throw Failure{"its skin has fewer inverse bind matrices than joints"};
      readElement(m, a, j, glm::value_ptr(ibm), 16);
    }
    s.jointMatrix[j] = t.world[skin.joints[j]] * ibm;
  }
  return s;
}

struct Welder {
  std::map<std::array<float, 3>, std::uint32_t> index;
  std::uint32_t add(SkinnedModel& out, const glm::vec3& p, const std::array<std::uint16_t, 4>& j,
                    const std::array<float, 4>& w) {
    const std::array<float, 3> key{p.x, p.y, p.z};
    auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (added) {
      out.positions.push_back(p);
      out.influenceJoints.push_back(j);
      out.influenceWeights.push_back(w);
    }
    return it->second;
  }
};

std::vector<std::uint32_t> primitiveIndices(const tinygltf::Model& m, const tinygltf::Primitive& p, std::size_t count) {
  std::vector<std::uint32_t> idx;
  if (p.indices < 0) {
    for (std::size_t i = 0; i < count; ++i) idx.push_back(static_cast<std::uint32_t>(i));
    return idx;
  }
  const tinygltf::Accessor& a = m.accessors.at(p.indices);
  idx.resize(a.count);
  for (std::size_t i = 0; i < a.count; ++i) {
    float f = 0;
    readElement(m, a, i, &f, 1);
    if (f >= static_cast<float>(count)) throw Failure{"an index is past its primitive's vertices"};
    idx[i] = static_cast<std::uint32_t>(f);
  }
  if (idx.size() % 3) throw Failure{"a primitive's index count is not a multiple of 3"};
  return idx;
}

void addFaces(const std::vector<std::uint32_t>& tri, bool quadPairs, SkinnedModel& out) {
  const std::size_t n = tri.size() / 3;
  for (std::size_t t = 0; t < n; ++t) {
    const std::uint32_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
    if (quadPairs && t + 1 < n && tri[3 * t + 3] == a && tri[3 * t + 4] == c) {
      out.faces.push_back({a, b, c, tri[3 * t + 5]});
      ++t;
      continue;
    }
    out.faces.push_back({a, b, c});
  }
}

void readPrimitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const Skinner& sk, Welder& weld,
                   SkinnedModel& out) {
  if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) throw Failure{"a primitive is not TRIANGLES"};
  const tinygltf::Accessor& pos = attribute(m, p, "POSITION", 0);
  const tinygltf::Accessor& jo = attribute(m, p, "JOINTS_0", pos.count);
  const tinygltf::Accessor& we = attribute(m, p, "WEIGHTS_0", pos.count);
  std::vector<std::uint32_t> local(pos.count);
  for (std::size_t i = 0; i < pos.count; ++i) {
    float xyz[3], jf[4], wf[4];
    readElement(m, pos, i, xyz, 3);
    readElement(m, jo, i, jf, 4);
    readElement(m, we, i, wf, 4);
    std::array<std::uint16_t, 4> j{};
    std::array<float, 4> w{};
    float sum = 0;
    for (int k = 0; k < 4; ++k) {
      if (wf[k] <= 0) continue;
      if (jf[k] >= static_cast<float>(sk.jointMatrix.size())) throw Failure{"a vertex names a joint the skin lacks"};
      j[k] = static_cast<std::uint16_t>(jf[k]);
      w[k] = wf[k];
      sum += wf[k];
    }
    if (!(sum > 0)) throw Failure{"vertex " + std::to_string(i) + " has no skin weight"};
    for (float& x : w) x /= sum;
    local[i] = weld.add(out, sk.rest(glm::vec3(xyz[0], xyz[1], xyz[2]), j, w), j, w);
  }
  std::vector<std::uint32_t> tri = primitiveIndices(m, p, pos.count);
  for (std::uint32_t& v : tri) v = local[v];
  const bool quads = p.extras.Has("quads") && p.extras.Get("quads").IsBool() && p.extras.Get("quads").Get<bool>();
  addFaces(tri, quads, out);
}

bool isBoneMeshNode(const tinygltf::Model& m, const Tree& t, const std::vector<int>& jointOf, std::size_t i) {
  const tinygltf::Node& n = m.nodes[i];
  const std::string suffix = "_mesh";
  return n.skin < 0 && t.parent[i] >= 0 && jointOf[t.parent[i]] >= 0 && n.name.size() > suffix.size() &&
         n.name.compare(n.name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void readBoneMesh(const tinygltf::Model& m, const Tree& t, int node, int joint, SkinnedModel& out) {
  import::ModelBoneMesh bm;
  const std::string& nodeName = m.nodes[node].name;
  bm.name = nodeName.substr(0, nodeName.size() - std::string("_mesh").size());
  bm.joint = joint;
  for (const tinygltf::Primitive& p : m.meshes.at(m.nodes[node].mesh).primitives) {
    const tinygltf::Accessor& pos = attribute(m, p, "POSITION", 0);
    const auto base = static_cast<std::uint32_t>(bm.mesh.positions.size());
    for (std::size_t i = 0; i < pos.count; ++i) {
      float xyz[3];
      readElement(m, pos, i, xyz, 3);
      bm.mesh.positions.push_back(glm::vec3(t.world[node] * glm::vec4(xyz[0], xyz[1], xyz[2], 1.0f)));
    }
    const std::vector<std::uint32_t> tri = primitiveIndices(m, p, pos.count);
    for (std::size_t k = 0; k + 2 < tri.size(); k += 3)
      bm.mesh.triangles.push_back({base + tri[k], base + tri[k + 1], base + tri[k + 2]});
  }
  out.boneMeshes.push_back(std::move(bm));
}

SkinnedModel extract(const tinygltf::Model& m) {
  const Tree t = nodeTree(m);
  std::vector<std::size_t> skinned, plain;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].mesh >= 0) (m.nodes[i].skin >= 0 ? skinned : plain).push_back(i);
  if (skinned.empty() && plain.empty()) throw Failure{"it holds no mesh"};
  if (skinned.empty())
    throw Failure{"no skin: mesh '" + m.nodes[plain[0]].name +
                  "' is not bound to joints (parent it to the armature with weights, then export with skinning)"};
  if (skinned.size() > 1) {
    std::string names;
    for (std::size_t i : skinned) names += (names.empty() ? "'" : ", '") + m.nodes[i].name + "'";
    throw Failure{"several skinned meshes (" + names + "): import takes one; join them into one mesh first"};
  }
  const tinygltf::Node& node = m.nodes[skinned[0]];
  const tinygltf::Skin& skin = m.skins.at(node.skin);
  const std::vector<int> jointOf = jointIndexOfNode(m, skin);
  for (std::size_t i : plain)
    if (!isBoneMeshNode(m, t, jointOf, i))
      throw Failure{"several meshes: '" + node.name + "' and '" + m.nodes[i].name +
                    "'; import takes one skinned mesh (bone meshes are named <joint>_mesh under their joint)"};
  SkinnedModel out;
  readJoints(m, skin, t, out);
  const Skinner sk = skinner(m, skin, t);
  Welder weld;
  for (const tinygltf::Primitive& p : m.meshes.at(node.mesh).primitives) readPrimitive(m, p, sk, weld, out);
  for (std::size_t i : plain) readBoneMesh(m, t, static_cast<int>(i), jointOf[t.parent[i]], out);
  return out;
}

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

ModelReadResult readSkinnedModel(const fs::path& file) {
  ModelReadResult r;
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    r.error = name + ": no such file";
    return r;
  }
  if (fs::file_size(file, ec) > kMaxModelBytes) {
    r.error = name + ": larger than " + std::to_string(kMaxModelBytes >> 20) + " MiB";
    return r;
  }
  const std::string ext = file.extension().string();
  if (ext != ".glb" && ext != ".gltf") {
    r.error = name + ": not a glTF file (.glb or .gltf); export the rigged model as glTF 2.0";
    return r;
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignoreImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, name)
                       : loader.LoadASCIIFromFile(&model, &err, &warn, name);
  } catch (const std::exception& e) {
    err = e.what();
  }
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    r.error = name + ": not a valid glTF file: " + (err.empty() ? std::string("unknown error") : err);
    return r;
  }
  try {
    r.model = extract(model);
  } catch (const Failure& f) {
    r.error = name + ": " + f.message;
  } catch (const std::exception& e) {
    r.error = name + ": " + e.what();
  }
  return r;
}

JointMapResult readJointMap(const fs::path& file) {
  JointMapResult r;
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    r.error = name + ": cannot be read";
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    r.error = name + ": not a JSON object";
    return r;
  }
  if (j.value("format", std::string()) != "beastmaster-import-map") {
    r.error = name + ": format: expected \"beastmaster-import-map\"";
    return r;
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1) {
    r.error = name + ": version: expected 1";
    return r;
  }
  if (!j.contains("joints") || !j["joints"].is_object()) {
    r.error = name + ": joints: expected an object of joint name -> slot name";
    return r;
  }
  std::vector<std::pair<std::string, std::string>> entries;
  for (auto it = j["joints"].begin(); it != j["joints"].end(); ++it) {
    if (!it.value().is_string()) {
      r.error = name + ": joints." + it.key() + ": expected a slot name (a string)";
      return r;
    }
    entries.emplace_back(it.key(), it.value().get<std::string>());
  }
  if (j.contains("cuts")) {
    if (!j["cuts"].is_object()) {
      r.error = name + ": cuts: expected an object of slot name -> edge loops";
      return r;
    }
    for (auto it = j["cuts"].begin(); it != j["cuts"].end(); ++it) {
      if (!it.value().is_number_integer()) {
        r.error = name + ": cuts." + it.key() + ": expected a whole number of edge loops";
        return r;
      }
      r.cuts.emplace_back(it.key(), it.value().get<int>());
    }
  }
  r.entries = std::move(entries);
  return r;
}

}  // namespace bm::io

namespace bm::io {

namespace {

// Temporary folders of imports whose process is gone (killed before its rename) are removed, so
// the library never shows one as an animal with an invalid name.
void removeStaleImports(const fs::path& libraryDir) {
  const std::string mark = ".import-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(libraryDir, ec)) {
    const std::string n = e.path().filename().string();
    const auto at = n.rfind(mark);
    if (n.empty() || n[0] != '.' || at == std::string::npos || n.size() < 4 || n.compare(n.size() - 4, 4, ".tmp") != 0)
      continue;
    const std::string pid = n.substr(at + mark.size(), n.size() - 4 - at - mark.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

WriteResult writeNewAnimal(const Animal& animal, const fs::path& libraryDir) {
  WriteResult r;
  std::error_code ec;
  const fs::path target = libraryDir / animal.info.id;
  if (fs::exists(fs::symlink_status(target, ec))) {
    r.ok = false;
    r.error = target.string() + ": already exists; choose another --id or remove it first";
    return r;
  }
  fs::create_directories(libraryDir, ec);
  if (ec || !fs::is_directory(libraryDir, ec)) {
    r.ok = false;
    r.error = libraryDir.string() + ": cannot be made a folder";
    return r;
  }
  removeStaleImports(libraryDir);
  const fs::path temp = libraryDir / ("." + animal.info.id + ".import-" + std::to_string(::getpid()) + ".tmp");
  fs::remove_all(temp, ec);
  r = writeAnimal(animal, temp);
  if (r) {
    fs::rename(temp, target, ec);
    if (ec) {
      r.ok = false;
      r.error = target.string() + ": cannot be written (" + ec.message() + ")";
    }
  }
  if (!r) fs::remove_all(temp, ec);
  return r;
}

}  // namespace bm::io
