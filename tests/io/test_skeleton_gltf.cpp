// The skeleton glTF: node names and hierarchy, base points and extras, meshes relative to their
// node reproducing the evaluated bones exactly, exact POSITION bounds, refusal of bad states,
// deterministic bytes, and the Khronos validator (when tests/tools has it installed).
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include <glm/geometric.hpp>

#include "io/skeleton_gltf.h"
#include "tests/io/evaluated_fixture.h"

using namespace bm;
using namespace bm::iotest;

namespace {

// Element `i` of a float VEC3 or uint32 SCALAR accessor of a glb written by us (tightly packed).
template <typename T>
T element(const Glb& g, int accessor, size_t i, int components) {
  const Json& a = g.json["accessors"][accessor];
  const Json& v = g.json["bufferViews"][a["bufferView"].get<int>()];
  size_t at = v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)) + i * sizeof(T) * components;
  REQUIRE(at + sizeof(T) * components <= g.bin.size());
  T out;
  std::memcpy(&out, g.bin.data() + at, sizeof(T));
  return out;
}

glm::vec3 position(const Glb& g, int accessor, size_t i) {
  const Json& a = g.json["accessors"][accessor];
  const Json& v = g.json["bufferViews"][a["bufferView"].get<int>()];
  size_t at = v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)) + i * 12;
  REQUIRE(at + 12 <= g.bin.size());
  glm::vec3 p;
  std::memcpy(&p.x, g.bin.data() + at, 12);
  return p;
}

glm::vec3 vec3(const Json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

Glb encoded(const CreatureState& st, const TempDir& tmp) {
  std::string bytes, error;
  REQUIRE(io::encodeSkeletonGlb(st, bytes, error));
  writeText(tmp.path / "skel.glb", bytes);
  return Glb::read(tmp.path / "skel.glb");
}

// A bone with a mesh of `points` (one triangle fan) and joints over single vertices.
BoneState syntheticBone(Bone& asset, const std::vector<glm::vec3>& points,
                        const std::vector<std::pair<std::string, std::uint32_t>>& joints) {
  asset.joints.clear();
  for (const auto& [name, v] : joints) asset.joints.push_back({name, {v}});
  BoneState b;
  b.name = "Test";
  b.asset = &asset;
  b.mesh.positions = points;
  for (std::uint32_t i = 1; i + 1 < points.size(); ++i) b.mesh.triangles.push_back({0, i, i + 1});
  return b;
}

}  // namespace

TEST_CASE("skeleton glTF: one root per part, one node per bone, named <Slot>/<Bone>", "[io][skeleton]") {
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  Glb g = encoded(*st, tmp);
  REQUIRE(g.json["asset"]["version"] == "2.0");
  const Json& nodes = g.json["nodes"];
  const Json& roots = g.json["scenes"][g.json["scene"].get<int>()]["nodes"];

  std::map<std::string, int> rootOf;
  for (const Json& r : roots) rootOf[nodes[r.get<int>()]["name"]] = r.get<int>();
  int parts = 0, bones = 0, inserted = 0;
  for (Slot s : allSlots()) {
    const PartState* p = st->part(s);
    if (!p) continue;
    ++parts;
    std::string slot(slotName(s));
    REQUIRE(rootOf.count(slot) == 1);
    const Json& root = nodes[rootOf[slot]];
    CHECK_FALSE(root.contains("translation"));
    CHECK(root["extras"]["animal"] == "fixture_box");
    REQUIRE(root["children"].size() == p->bones.size());
    for (size_t k = 0; k < p->bones.size(); ++k) {
      const BoneState& b = p->bones[k];
      const Json& n = nodes[root["children"][k].get<int>()];
      INFO(slot << "/" << b.name);
      CHECK(n["name"] == slot + "/" + b.name);
      io::BoneFrame f = io::boneFrame(b);
      glm::vec3 t = n.contains("translation") ? vec3(n["translation"]) : glm::vec3(0);
      CHECK(t == f.base);
      const Json& x = n["extras"];
      CHECK(x["length"].get<float>() == f.length);
      glm::vec3 axis = vec3(x["axis"]);
      CHECK(std::fabs(glm::length(axis) - 1.0f) < 1e-5f);
      CHECK(axis == f.axis);
      CHECK(x["animal"] == "fixture_box");
      CHECK(x["inserted"].get<bool>() == b.inserted);
      inserted += b.inserted ? 1 : 0;
      ++bones;

      // The mesh, moved by the node's translation, is the evaluated bone.
      const Json& prim = g.json["meshes"][n["mesh"].get<int>()]["primitives"][0];
      int pa = prim["attributes"]["POSITION"], ia = prim["indices"];
      REQUIRE(g.json["accessors"][pa]["count"] == b.mesh.positions.size());
      REQUIRE(g.json["accessors"][ia]["count"] == b.mesh.triangles.size() * 3);
      CHECK(g.json["accessors"][ia]["componentType"] == 5125);  // UNSIGNED_INT
      Aabb box;
      float worst = 0;
      for (size_t i = 0; i < b.mesh.positions.size(); ++i) {
        glm::vec3 rel = position(g, pa, i);
        box.extend(rel);
        worst = std::max(worst, glm::length(rel + t - b.mesh.positions[i]));
      }
      CHECK(worst < 1e-6f);
      CHECK(vec3(g.json["accessors"][pa]["min"]) == box.min);
      CHECK(vec3(g.json["accessors"][pa]["max"]) == box.max);
      bool same = true;
      for (size_t tri = 0; tri < b.mesh.triangles.size(); ++tri)
        for (int c = 0; c < 3; ++c) same = same && element<std::uint32_t>(g, ia, tri * 3 + c, 1) == b.mesh.triangles[tri][c];
      CHECK(same);
    }
  }
  CHECK(roots.size() == size_t(parts));
  CHECK(nodes.size() == size_t(parts + bones));
  CHECK(inserted > 0);  // the raised neck got vertebrae, and they are marked
}

TEST_CASE("skeleton glTF: bone frames from the standard joints", "[io][skeleton]") {
  Bone asset;
  SECTION("long bone: base at proximal, axis to distal") {
    BoneState b = syntheticBone(asset, {{0, 1, 0}, {0.01f, 0.5f, 0}, {0, 0, 0}, {-0.01f, 0.5f, 0}},
                                {{"proximal", 0}, {"distal", 2}});
    io::BoneFrame f = io::boneFrame(b);
    CHECK(f.base == glm::vec3(0, 1, 0));
    CHECK(f.axis == glm::vec3(0, -1, 0));
    CHECK(f.length == 1.0f);
  }
  SECTION("vertebra: base midway, axis back to front") {
    BoneState b = syntheticBone(asset, {{0, 0, -0.02f}, {0, 0.01f, 0}, {0, 0, 0.02f}},
                                {{"front", 2}, {"mid", 1}, {"back", 0}});
    io::BoneFrame f = io::boneFrame(b);
    CHECK(glm::length(f.base) < 1e-7f);
    CHECK(f.axis == glm::vec3(0, 0, 1));
    CHECK(f.length == Approx(0.04f));
  }
  SECTION("no standard joints: centroid and principal direction") {
    // A thin slab along x, centred at (1, 2, 3).
    BoneState b = syntheticBone(asset,
                                {{0.8f, 2, 3}, {1.2f, 2, 3}, {1.2f, 2.01f, 3}, {0.8f, 2.01f, 3}, {1, 1.995f, 3.002f},
                                 {1, 2.015f, 2.998f}},
                                {{"centre", 0}});
    io::BoneFrame f = io::boneFrame(b);
    CHECK(glm::length(f.base - glm::vec3(1, 2.005f, 3)) < 1e-5f);
    CHECK(f.axis.x > 0.999f);
    CHECK(f.length == Approx(0.4f).margin(1e-4));
  }
  SECTION("coincident joints fall back too, and the axis stays unit") {
    BoneState b = syntheticBone(asset, {{0, 0, 0}, {0, 0, 0.3f}, {0, 0.01f, 0.1f}}, {{"proximal", 0}, {"distal", 0}});
    io::BoneFrame f = io::boneFrame(b);
    CHECK(std::fabs(f.axis.z) > 0.99f);
    CHECK(std::fabs(glm::length(f.axis) - 1.0f) < 1e-6f);
  }
}

TEST_CASE("skeleton glTF: same state, same bytes; bad states are refused and write nothing", "[io][skeleton]") {
  auto st = evaluatedFixtureCreature();
  std::string a, b, error;
  REQUIRE(io::encodeSkeletonGlb(*st, a, error));
  REQUIRE(io::encodeSkeletonGlb(*st, b, error));
  CHECK(a == b);

  TempDir tmp;
  CreatureState broken = *st;
  PartState* neck = broken.edit(Slot::Neck);
  REQUIRE(neck);
  neck->bones[1].mesh.positions[0].y = std::nanf("");
  std::string bytes;
  CHECK_FALSE(io::encodeSkeletonGlb(broken, bytes, error));
  CHECK_THAT(error, Catch::Contains("Neck/" + neck->bones[1].name) && Catch::Contains("not a finite number"));
  io::WriteResult w = io::writeSkeletonGlb(tmp.path / "never.glb", broken);
  CHECK_FALSE(w.ok);
  CHECK_THAT(w.error, Catch::Contains("never.glb"));
  CHECK_FALSE(fs::exists(tmp.path / "never.glb"));

  neck->bones[1].mesh.positions[0].y = 0;
  neck->bones[1].mesh.triangles[0][2] = 1u << 30;
  CHECK_FALSE(io::encodeSkeletonGlb(broken, bytes, error));
  CHECK_THAT(error, Catch::Contains("triangle 0"));

  CHECK_FALSE(io::encodeSkeletonGlb(CreatureState{}, bytes, error));
  CHECK_THAT(error, Catch::Contains("no parts"));
}

TEST_CASE("skeleton glTF: the Khronos validator reports no errors", "[io][skeleton][validator]") {
  fs::path validator = fs::path(BM_TEST_TOOLS) / "node_modules" / "gltf-validator";
  {
    INFO("no node or no " << validator.string() << " (scripts/deps.sh test installs it)");
    REQUIRE(fs::exists(validator));
    REQUIRE(std::system("node --version > /dev/null 2>&1") == 0);
  }
  auto st = evaluatedFixtureCreature();
  TempDir tmp;
  REQUIRE(io::writeSkeletonGlb(tmp.path / "skel.glb", *st).ok);
  // tests/tools/validate_gltf.js prints one JSON line: {"errors": N, "warnings": N, ...}.
  std::string cmd = "node '" + (fs::path(BM_TEST_TOOLS) / "validate_gltf.js").string() + "' '" +
                    (tmp.path / "skel.glb").string() + "' > '" + (tmp.path / "out.txt").string() + "' 2>&1";
  int rc = std::system(cmd.c_str());
  std::string out = readText(tmp.path / "out.txt");
  INFO(out);
  REQUIRE(rc == 0);
  Json report = Json::parse(out);
  CHECK(report["errors"] == 0);
  CHECK(report["vertices"].get<int>() > 0);
}
