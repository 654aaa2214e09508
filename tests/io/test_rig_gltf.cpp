// The rigged glTF (io/rig_gltf.h) on the fixture creature, read back as raw glTF JSON and binary:
// joint nodes whose own transforms, composed as an importer composes them, undo the inverse bind
// matrices; skin attributes on every primitive; bone meshes that land on the evaluated bones;
// deterministic bytes; refusals that write nothing; and the Khronos validator.
#include <array>
#include <cmath>
#include <map>
#include <cstring>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "engine/rig/pose.h"
#include "engine/skin/creature_surface.h"
#include "io/rig_gltf.h"
#include "tests/io/evaluated_fixture.h"

using namespace bm;
using namespace bm::iotest;

namespace {

ExportSurface surfaceOf(const CreatureState& st) {
  ExportSurface s = exportSurface(mergeCreature(st), {});
  REQUIRE(s.ok());
  return s;
}

Glb encoded(const CreatureState& st, const io::RigGlbOptions& o, const TempDir& tmp, std::string* raw = nullptr) {
  std::string bytes, error;
  REQUIRE(io::encodeRigGlb(st, surfaceOf(st), o, bytes, error));
  writeText(tmp.path / "rig.glb", bytes);
  if (raw) *raw = bytes;
  return Glb::read(tmp.path / "rig.glb");
}

template <typename T>
std::vector<T> floats(const Glb& g, int accessor, int components) {
  const Json& a = g.json["accessors"][accessor];
  const Json& v = g.json["bufferViews"][a["bufferView"].get<int>()];
  const size_t at = v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
  const size_t n = a["count"].get<size_t>() * size_t(components);
  REQUIRE(at + n * sizeof(T) <= g.bin.size());
  std::vector<T> out(n);
  std::memcpy(out.data(), g.bin.data() + at, n * sizeof(T));
  return out;
}

// A node's local matrix from its translation and rotation, as a glTF importer builds it.
glm::mat4 local(const Json& node) {
  glm::mat4 m(1.0f);
  if (node.contains("rotation")) {
    const Json& r = node["rotation"];
    m = glm::mat4_cast(glm::quat(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(), r[2].get<float>()));
  }
  if (node.contains("translation")) {
    const Json& t = node["translation"];
    m[3] = glm::vec4(t[0].get<float>(), t[1].get<float>(), t[2].get<float>(), 1);
  }
  return m;
}

std::vector<glm::mat4> globals(const Glb& g) {
  const Json& nodes = g.json["nodes"];
  std::vector<glm::mat4> out(nodes.size(), glm::mat4(1.0f));
  std::vector<int> parent(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i)
    for (const Json& c : nodes[i].value("children", Json::array())) parent[c.get<size_t>()] = int(i);
  for (size_t i = 0; i < nodes.size(); ++i) {  // parents come first in our files
    REQUIRE(parent[i] < int(i));
    out[i] = parent[i] < 0 ? local(nodes[i]) : out[size_t(parent[i])] * local(nodes[i]);
  }
  return out;
}

}  // namespace

TEST_CASE("rigged glTF: a joint per moving bone, one skinned mesh, inverse bind matrices that undo the joints",
          "[io][rig]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  const Glb g = encoded(*st, {}, tmp);
  const Json& skins = g.json["skins"];
  REQUIRE(skins.size() == 1);
  const Json& joints = skins[0]["joints"];
  REQUIRE(joints.size() > 5);
  std::set<std::string> names;
  for (const Json& j : joints) {
    const Json& node = g.json["nodes"][j.get<int>()];
    const std::string name = node["name"];
    CHECK(validJointName(name));
    CHECK(names.insert(name).second);
    // extras name the slot and bone, and keep the bone's length and axis.
    const Json& x = node["extras"];
    const PartState* part = st->part(*slotFromName(x["slot"].get<std::string>()));
    REQUIRE(part);
    CHECK(x["animal"] == part->animal);
    if (!x["bone"].get<std::string>().empty()) CHECK(part->findBone(x["bone"].get<std::string>()));
    CHECK(x["length"].get<double>() >= 0);
    const glm::vec3 axis(x["axis"][0].get<float>(), x["axis"][1].get<float>(), x["axis"][2].get<float>());
    CHECK(std::fabs(glm::length(axis) - 1.0f) < 1e-5f);
  }
  for (const char* n : {"Chest_Thoracic01", "Neck_Cervical01", "Head_Skull", "Head_Mandible", "Chest_LtScapula", "LtUpperArm_Humerus"})
    CHECK(names.count(n));
  CHECK_FALSE(names.count("Chest_LtRib01"));  // ribs move with their thoracic
  const std::vector<float> ibm = floats<float>(g, skins[0]["inverseBindMatrices"].get<int>(), 16);
  REQUIRE(ibm.size() == joints.size() * 16);
  const std::vector<glm::mat4> world = globals(g);
  for (size_t k = 0; k < joints.size(); ++k) {
    glm::mat4 inv;
    std::memcpy(&inv[0][0], ibm.data() + k * 16, 64);
    CHECK(inv[0][3] == 0.0f);
    CHECK(inv[3][3] == 1.0f);
    const glm::mat4 id = world[joints[k].get<size_t>()] * inv;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) CHECK(std::fabs(id[c][r] - (c == r ? 1.0f : 0.0f)) < 1e-5f);
  }
  // One node at the scene's root holds the skinned mesh; every primitive carries the weights.
  int skinned = 0;
  for (const Json& n : g.json["nodes"])
    if (n.contains("skin")) {
      ++skinned;
      for (const Json& p : g.json["meshes"][n["mesh"].get<int>()]["primitives"]) {
        CHECK(p["attributes"].contains("JOINTS_0"));
        CHECK(p["attributes"].contains("WEIGHTS_0"));
      }
      const std::vector<float> w = floats<float>(g, g.json["meshes"][n["mesh"].get<int>()]["primitives"][0]["attributes"]["WEIGHTS_0"].get<int>(), 4);
      for (size_t v = 0; v < w.size(); v += 4) CHECK(std::fabs(w[v] + w[v + 1] + w[v + 2] + w[v + 3] - 1.0f) < 1e-6f);
    }
  CHECK(skinned == 1);
  CHECK(g.json["scenes"][0]["nodes"].size() == 2);
  std::string a, b;
  encoded(*st, {}, tmp, &a);
  encoded(*st, {}, tmp, &b);
  CHECK(a == b);
}

TEST_CASE("rigged glTF: bone meshes under their joints land on the evaluated bones", "[io][rig]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  io::RigGlbOptions o;
  o.boneMeshes = true;
  const Glb g = encoded(*st, o, tmp);
  const std::vector<glm::mat4> world = globals(g);
  int checked = 0;
  for (size_t i = 0; i < g.json["nodes"].size(); ++i) {
    const Json& n = g.json["nodes"][i];
    if (!n.contains("mesh") || n.contains("skin")) continue;
    const std::string name = n["name"];  // <Slot>_<Bone>_mesh
    const size_t cut = name.find('_');
    const PartState* part = st->part(*slotFromName(name.substr(0, cut)));
    REQUIRE(part);
    const BoneState* bone = part->findBone(name.substr(cut + 1, name.size() - cut - 1 - 5));
    REQUIRE(bone);
    const std::vector<float> p = floats<float>(g, g.json["meshes"][n["mesh"].get<int>()]["primitives"][0]["attributes"]["POSITION"].get<int>(), 3);
    REQUIRE(p.size() == bone->mesh.positions.size() * 3);
    for (size_t v = 0; v < bone->mesh.positions.size(); ++v) {
      const glm::vec3 at = glm::vec3(world[i] * glm::vec4(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1));
      CHECK(glm::length(at - bone->mesh.positions[v]) < 1e-5f);
    }
    ++checked;
  }
  size_t bones = 0;
  for (Slot s : allPartSlots())
    if (const PartState* p = st->part(s)) bones += p->bones.size();
  CHECK(size_t(checked) == bones);
}

TEST_CASE("rigged glTF: a posed export, skinned by its own joints and inverse bind matrices, is our posed skin",
          "[io][rig][pose]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  io::RigGlbOptions o;
  o.pose = {{"LtUpperArm_Humerus", {25, 10, -5}}, {"Chest_Thoracic01", {5, 0, 3}}, {"Neck_Cervical01", {-10, 20, 0}}};
  SECTION("default names") {}
  SECTION("Rigify names: the pose still names the default ones") { o.naming = RigNaming::Rigify; }
  ExportSurfaceOptions so;
  so.uvs = false;  // one glTF vertex per welded vertex
  const ExportSurface surface = exportSurface(mergeCreature(*st), so);
  std::string bytes, error;
  REQUIRE(io::encodeRigGlb(*st, surface, o, bytes, error));
  writeText(tmp.path / "rig.glb", bytes);
  const Glb g = Glb::read(tmp.path / "rig.glb");
  // Linear blend skinning from the file alone: node transforms composed as an importer does, the
  // file's inverse bind matrices, joints and weights.
  const std::vector<glm::mat4> world = globals(g);
  const Json& skin = g.json["skins"][0];
  const std::vector<float> ibm = floats<float>(g, skin["inverseBindMatrices"].get<int>(), 16);
  const Json* prim = nullptr;
  for (const Json& n : g.json["nodes"])
    if (n.contains("skin")) prim = &g.json["meshes"][n["mesh"].get<int>()]["primitives"][0];
  REQUIRE(prim);
  const std::vector<float> pos = floats<float>(g, (*prim)["attributes"]["POSITION"].get<int>(), 3);
  const std::vector<std::uint16_t> jnt = floats<std::uint16_t>(g, (*prim)["attributes"]["JOINTS_0"].get<int>(), 4);
  const std::vector<float> wgt = floats<float>(g, (*prim)["attributes"]["WEIGHTS_0"].get<int>(), 4);
  // Ours: the engine's posed skin of the same state.
  const PoseRig rig = makePoseRig(*st);
  REQUIRE(rig.ok());
  const PosedCreature posed = poseCreature(rig, st, o.pose);
  REQUIRE(posed.ok());
  REQUIRE(pos.size() / 3 == posed.welded.mesh.positions.size());
  // The file's vertices are in its own order: each is found by its rest position (those two welded
  // vertices share are left out).
  std::map<std::array<float, 3>, int> byRest;
  for (size_t v = 0; v < rig.welded.mesh.positions.size(); ++v) {
    const glm::vec3& q = rig.welded.mesh.positions[v];
    auto [it, fresh] = byRest.insert({{q.x, q.y, q.z}, int(v)});
    if (!fresh) it->second = -1;
  }
  float worst = 0, moved = 0;
  size_t compared = 0;
  for (size_t v = 0; v < pos.size() / 3; ++v) {
    const glm::vec4 rest(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1);
    glm::vec3 p(0);
    for (int k = 0; k < 4; ++k) {
      const size_t j = jnt[4 * v + size_t(k)];
      glm::mat4 inv;
      std::memcpy(&inv[0][0], ibm.data() + j * 16, 64);
      p += wgt[4 * v + size_t(k)] * glm::vec3(world[size_t(skin["joints"][j].get<int>())] * inv * rest);
    }
    const auto it = byRest.find({rest.x, rest.y, rest.z});
    REQUIRE(it != byRest.end());
    if (it->second < 0) continue;
    ++compared;
    worst = std::max(worst, glm::length(p - posed.welded.mesh.positions[size_t(it->second)]));
    moved = std::max(moved, glm::length(p - glm::vec3(rest)));
  }
  CHECK(compared > pos.size() / 3 * 9 / 10);
  CHECK(worst < 1e-5f);
  CHECK(moved > 1e-2f);  // the pose did turn something
  // A joint the creature lacks is refused, naming it.
  o.pose["LtWing_Nothing"] = {1, 0, 0};
  CHECK_FALSE(io::encodeRigGlb(*st, surface, o, bytes, error));
  CHECK_THAT(error, Catch::Contains("\"LtWing_Nothing\""));
}

TEST_CASE("rigged glTF: Rigify names on the main chains", "[io][rig]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  io::RigGlbOptions o;
  o.naming = RigNaming::Rigify;
  const Glb g = encoded(*st, o, tmp);
  std::set<std::string> names;
  for (const Json& n : g.json["nodes"]) names.insert(n["name"].get<std::string>());
  for (const char* n : {"spine", "spine.001", "spine.002", "jaw", "shoulder.L", "upper_arm.L"}) CHECK(names.count(n));
}

TEST_CASE("rigged glTF: bad input is refused and nothing is written", "[io][rig]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  std::string bytes, error;
  CHECK_FALSE(io::encodeRigGlb(CreatureState{}, surfaceOf(*st), {}, bytes, error));
  CHECK_THAT(error, Catch::Contains("no bones"));
  ExportSurface broken = surfaceOf(*st);
  broken.surface.mesh.positions[0].x = std::nanf("");
  CHECK_FALSE(io::encodeRigGlb(*st, broken, {}, bytes, error));
  CHECK_THAT(error, Catch::Contains("finite"));
  const io::WriteResult w = io::writeRigGlb(tmp.path / "missing" / "rig.glb", *st, surfaceOf(*st));
  CHECK_FALSE(w.ok);
  CHECK_FALSE(fs::exists(tmp.path / "missing"));
  const io::WriteResult bad = io::writeRigGlb(tmp.path / "rig.glb", *st, broken);
  CHECK_FALSE(bad.ok);
  CHECK_THAT(bad.error, Catch::Contains("rig.glb"));
  CHECK_FALSE(fs::exists(tmp.path / "rig.glb"));
}

TEST_CASE("rigged glTF: the Khronos validator reports no error and no warning", "[io][rig][validator]") {
  const fs::path validator = fs::path(BM_TEST_TOOLS) / "node_modules" / "gltf-validator";
  {
    INFO("no node or no " << validator.string() << " (scripts/deps.sh test installs it)");
    REQUIRE(fs::exists(validator));
    REQUIRE(std::system("node --version > /dev/null 2>&1") == 0);
  }
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  io::RigGlbOptions o;
  o.boneMeshes = true;
  REQUIRE(io::writeRigGlb(tmp.path / "rig.glb", *st, surfaceOf(*st), o).ok);
  const std::string cmd = "node '" + (fs::path(BM_TEST_TOOLS) / "validate_gltf.js").string() + "' '" +
                          (tmp.path / "rig.glb").string() + "' > '" + (tmp.path / "out.txt").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string out = readText(tmp.path / "out.txt");
  INFO(out);
  REQUIRE(rc == 0);
  const Json report = Json::parse(out);
  CHECK(report["errors"] == 0);
  CHECK(report["warnings"] == 0);
}
