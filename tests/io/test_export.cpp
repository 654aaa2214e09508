// Exporters: OBJ, STL and glb of a merged creature skin, read back by our own parsers, by
// tinygltf, and by independent tools (assimp, the Khronos glTF validator), which the tests
// require: scripts/deps.sh test installs them.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <tiny_gltf.h>

#include "engine/mesh_checks.h"
#include "engine/skin/merge.h"
#include "engine/skin/seam.h"
#include "io/export_frame.h"
#include "io/export_gltf.h"
#include "io/export_obj.h"
#include "io/export_stl.h"
#include "tests/engine/skin/skin_fixtures.h"
#include "tests/io/io_test_util.h"

using namespace bm;
namespace fs = std::filesystem;

namespace {

// A three-part "creature": a body tube with a neck and a tail tube welded on at its ends.
struct Creature {
  test::TubeSkin neck, body, tail;
  std::vector<Weld> welds;
  std::vector<MergeInput> parts() const { return {{"Neck", &neck.mesh}, {"Chest", &body.mesh}, {"Tail", &tail.mesh}}; }
};
Creature creature() {
  Creature c;
  c.tail = test::tube(-0.6f, 0.0f, 4, 8, 0.15f);
  c.body = test::tube(0.0f, 1.0f, 6, 8, 0.15f);
  c.neck = test::tube(1.0f, 1.5f, 4, 8, 0.15f);
  appendWelds(c.welds, 0, 1, pairBorders(c.neck.mesh, c.neck.start, c.body.mesh, c.body.end).pairs);
  appendWelds(c.welds, 2, 1, pairBorders(c.tail.mesh, c.tail.end, c.body.mesh, c.body.start).pairs);
  return c;
}

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = ::pclose(p);
  return out;
}

bool haveCommand(const std::string& name) {
  int st = 0;
  run("command -v " + name + " >/dev/null 2>&1", &st);
  return st == 0;
}

long assimpField(const std::string& text, const std::string& field) {
  const auto at = text.find(field);
  if (at == std::string::npos) return -1;
  return std::strtol(text.c_str() + at + field.size(), nullptr, 10);
}

}  // namespace

TEST_CASE("OBJ export keeps quads, one group per part, welded", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  REQUIRE(s.ok());
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.obj";
  REQUIRE(io::writeObj(file, s).ok);

  std::ifstream in(file);
  std::string line;
  std::size_t v = 0, f = 0;
  std::vector<std::string> groups;
  std::map<std::string, std::size_t> facesPerGroup;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") ++v;
    if (tag == "g") {
      groups.emplace_back();
      ls >> groups.back();
    }
    if (tag == "f") {
      int idx, corners = 0;
      while (ls >> idx) {
        CHECK(idx >= 1);
        CHECK(static_cast<std::size_t>(idx) <= s.mesh.positions.size());
        ++corners;
      }
      CHECK(corners == 4);
      ++f;
      ++facesPerGroup[groups.back()];
    }
  }
  CHECK(v == s.mesh.positions.size());
  CHECK(v == c.neck.mesh.positions.size() + c.body.mesh.positions.size() + c.tail.mesh.positions.size() - 16);
  CHECK(f == s.mesh.quads.size());
  CHECK(groups == std::vector<std::string>{"Neck", "Chest", "Tail"});
  CHECK(facesPerGroup["Chest"] == c.body.mesh.quads.size());

  // The independent read-back is part of the test: without the tool it fails (scripts/deps.sh test installs it).
  {
    INFO("assimp not installed (package assimp-utils; scripts/deps.sh test installs it)");
    REQUIRE(haveCommand("assimp"));
  }
  int st = 0;
  const std::string info = run("assimp info '" + file.string() + "' -r 2>&1", &st);
  REQUIRE(st == 0);
  CHECK(assimpField(info, "Faces:") == static_cast<long>(s.mesh.quads.size()));
  CHECK(assimpField(info, "Meshes:") == 3);
  CHECK(info.find("polygon") != std::string::npos);  // raw import: the quads stayed quads
  // A material per part, from the .mtl written beside it (Blender's default import keeps these).
  REQUIRE(fs::exists(dir.path / "creature.mtl"));
  CHECK(assimpField(info, "Materials:") == 1 + 3);  // assimp lists its own DefaultMaterial first
  for (const char* part : {"'Neck'", "'Chest'", "'Tail'"}) CHECK(info.find(part) != std::string::npos);
}

TEST_CASE("OBJ export without its material library writes the OBJ alone", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  iotest::TempDir dir;
  REQUIRE(io::writeObj(dir.path / "bare.obj", s, {}, false).ok);
  CHECK_FALSE(fs::exists(dir.path / "bare.mtl"));
  const std::string text = iotest::readText(dir.path / "bare.obj");
  CHECK(text.find("mtllib") == std::string::npos);
  CHECK(text.find("usemtl") == std::string::npos);
}

TEST_CASE("OBJ export refuses a bad surface and leaves no file", "[io][export]") {
  Creature c = creature();
  MergedSurface s = mergeParts(c.parts(), c.welds);
  s.mesh.positions[3].y = std::nanf("");
  iotest::TempDir dir;
  const io::WriteResult r = io::writeObj(dir.path / "bad.obj", s);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("bad.obj") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "bad.obj"));
}

namespace {

// assimp's "Minimum point (x y z)" or "Maximum point (x y z)".
glm::vec3 assimpPoint(const std::string& info, const std::string& field) {
  const auto at = info.find(field);
  REQUIRE(at != std::string::npos);
  glm::vec3 p;
  REQUIRE(std::sscanf(info.c_str() + at + field.size(), " (%f %f %f)", &p.x, &p.y, &p.z) == 3);
  return p;
}

}  // namespace

TEST_CASE("STL stands on Z in millimetres by default, and any mesh export takes --up and --units", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  REQUIRE(s.ok());
  CHECK(io::toFrame({1, 2, 3}, io::kStlDefaultFrame) == glm::vec3(1000, -3000, 2000));
  CHECK(io::toFrame({1, 2, 3}, {io::UpAxis::Y, io::Unit::Centimetre}) == glm::vec3(100, 200, 300));
  // A turn and a positive scale keep the outside out: the enclosed volume scales by 1e9.
  const TriMesh tri = closedTriangles(s.mesh), mm = closedTriangles(io::inFrame(s.mesh, io::kStlDefaultFrame));
  CHECK(enclosedVolume(mm) == Approx(1e9 * enclosedVolume(tri)).epsilon(1e-3));

  iotest::TempDir dir;
  REQUIRE(io::writeStl(dir.path / "c.stl", s.mesh).ok);
  REQUIRE(io::writeObj(dir.path / "c.obj", s).ok);
  REQUIRE(io::writeObj(dir.path / "z.obj", s, {io::UpAxis::Z, io::Unit::Millimetre}).ok);
  CHECK(iotest::readText(dir.path / "c.stl").rfind("beastmaster creature skin, millimetres, +Z up", 0) == 0);
  CHECK(iotest::readText(dir.path / "z.obj").find("millimetres, +Z up") != std::string::npos);
  // Read back by assimp, which we did not write: the STL's height (Z) is the OBJ's Y in mm, its
  // depth (Y) the OBJ's Z turned, and an OBJ asked for Z up in mm matches the STL.
  {
    INFO("assimp not installed (package assimp-utils; scripts/deps.sh test installs it)");
    REQUIRE(haveCommand("assimp"));
  }
  int st = 0;
  auto box = [&](const char* name) {
    const std::string info = run("assimp info '" + (dir.path / name).string() + "' 2>&1", &st);
    REQUIRE(st == 0);
    return std::pair<glm::vec3, glm::vec3>{assimpPoint(info, "Minimum point"), assimpPoint(info, "Maximum point")};
  };
  const auto [stlMin, stlMax] = box("c.stl");
  const auto [objMin, objMax] = box("c.obj");
  const auto [zMin, zMax] = box("z.obj");
  CHECK(stlMin.z == Approx(1000 * objMin.y).margin(0.01));
  CHECK(stlMax.z == Approx(1000 * objMax.y).margin(0.01));
  CHECK(stlMin.y == Approx(-1000 * objMax.z).margin(0.01));
  CHECK(stlMax.x == Approx(1000 * objMax.x).margin(0.01));
  CHECK(glm::length(zMin - stlMin) < 0.01f);
  CHECK(glm::length(zMax - stlMax) < 0.01f);
}

TEST_CASE("STL export is welded and closed", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.stl";
  io::StlStats st;
  REQUIRE(io::writeStl(file, s.mesh, &st).ok);
  CHECK(st.caps.quadCaps == 2);  // the tail and neck ends, 8 vertices each
  const std::string bytes = iotest::readText(file);
  REQUIRE(bytes.size() >= 84);
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  CHECK(n == static_cast<std::uint32_t>(st.triangles));
  REQUIRE(bytes.size() == 84 + 50 * static_cast<std::size_t>(n));
  // Rebuild the triangles by welding equal corner positions: every edge must be used twice,
  // once each way (closed, consistently oriented 2-manifold).
  std::map<std::array<float, 3>, std::uint32_t> index;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  TriMesh back;
  for (std::uint32_t t = 0; t < n; ++t) {
    std::array<std::uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      std::array<float, 3> p;
      std::memcpy(p.data(), bytes.data() + 84 + 50 * t + 12 + 12 * k, 12);
      auto it = index.emplace(p, static_cast<std::uint32_t>(back.positions.size())).first;
      if (it->second == back.positions.size()) back.positions.push_back({p[0], p[1], p[2]});
      tri[k] = it->second;
    }
    back.triangles.push_back(tri);
    for (int k = 0; k < 3; ++k) ++edges[{tri[k], tri[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    CHECK(count == 1);
    CHECK(edges.count({e.second, e.first}) == 1);
  }
  CHECK(enclosedVolume(back) > 0);
}

namespace {

// The Khronos validator's JSON report of `file` (fails the test when the tool is missing).
std::string validatorReport(const fs::path& file) {
  const fs::path tools(BM_TEST_TOOLS);
  {
    INFO("Khronos glTF validator not installed (scripts/deps.sh test runs npm ci --prefix tests/tools)");
    REQUIRE(fs::exists(tools / "node_modules" / "gltf-validator"));
    REQUIRE(haveCommand("node"));
  }
  int st = 0;
  const std::string report = run("node '" + (tools / "validate_gltf.js").string() + "' '" + file.string() + "' 2>&1", &st);
  INFO(report);
  REQUIRE(st == 0);
  return report;
}

std::string assimpInfo(const fs::path& file) {
  {
    INFO("assimp not installed (package assimp-utils; scripts/deps.sh test installs it)");
    REQUIRE(haveCommand("assimp"));
  }
  int st = 0;
  const std::string info = run("assimp info '" + file.string() + "' -r 2>&1", &st);
  REQUIRE(st == 0);
  return info;
}

}  // namespace

TEST_CASE("glb export: a node per part, and it validates", "[io][export]") {
  const Creature c = creature();
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.glb";
  REQUIRE(io::writeCreatureGlb(file, c.parts(), {}).ok);
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&m, &err, &warn, file.string()));
  REQUIRE(m.nodes.size() == 3);
  CHECK(m.nodes[0].name == "Neck");
  const std::size_t expectV[3] = {c.neck.mesh.positions.size(), c.body.mesh.positions.size(), c.tail.mesh.positions.size()};
  const std::size_t expectT[3] = {c.neck.mesh.quads.size() * 2, c.body.mesh.quads.size() * 2, c.tail.mesh.quads.size() * 2};
  std::size_t totalV = 0, totalT = 0;
  for (int i = 0; i < 3; ++i) {
    const auto& prim = m.meshes[m.nodes[i].mesh].primitives.at(0);
    const auto& pos = m.accessors[prim.attributes.at("POSITION")];
    CHECK(pos.count == expectV[i]);
    CHECK(pos.minValues.size() == 3);
    CHECK(m.accessors[prim.indices].count == expectT[i] * 3);
    totalV += expectV[i];
    totalT += expectT[i];
  }
  const std::string info = assimpInfo(file);
  CHECK(assimpField(info, "Meshes:") == 3);
  CHECK(assimpField(info, "Vertices:") == static_cast<long>(totalV));
  CHECK(assimpField(info, "Faces:") == static_cast<long>(totalT));
  const std::string report = validatorReport(file);
  CHECK(report.find("\"errors\":0,") != std::string::npos);
  CHECK(report.find("\"vertices\":" + std::to_string(totalV)) != std::string::npos);
}

TEST_CASE("glb export --merged: one welded mesh, each vertex once with a normal, a primitive per part", "[io][export]") {
  const Creature c = creature();
  io::GlbOptions o;
  o.merged = true;
  o.welds = c.welds;
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.glb";
  REQUIRE(io::writeCreatureGlb(file, c.parts(), o).ok);
  const MergedSurface s = mergeParts(c.parts(), c.welds);

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&m, &err, &warn, file.string()));
  REQUIRE(m.nodes.size() == 1);  // no second copy of the skin per part
  CHECK(m.nodes[0].name == "merged");
  REQUIRE(m.meshes.size() == 1);
  const auto& prims = m.meshes[0].primitives;
  REQUIRE(prims.size() == 3);
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < prims.size(); ++i) {
    CHECK(prims[i].attributes.at("POSITION") == prims[0].attributes.at("POSITION"));  // shared, welded
    CHECK(m.accessors[prims[i].attributes.at("NORMAL")].count == s.mesh.positions.size());
    CHECK(m.materials[size_t(prims[i].material)].name == s.groups[i].name);
    triangles += m.accessors[prims[i].indices].count / 3;
  }
  CHECK(m.accessors[prims[0].attributes.at("POSITION")].count == s.mesh.positions.size());
  CHECK(triangles == s.mesh.quads.size() * 2);
  // Read by tools we did not write: no coincident duplicate vertices, valid, normals accepted.
  const std::string info = assimpInfo(file);
  CHECK(assimpField(info, "Meshes:") == 3);  // assimp splits a mesh per primitive, over one vertex list each
  const std::string report = validatorReport(file);
  CHECK(report.find("\"errors\":0,") != std::string::npos);
  CHECK(report.find("\"warnings\":0,") != std::string::npos);
}

TEST_CASE("glb export refuses empty or broken parts and leaves no file", "[io][export]") {
  Creature c = creature();
  iotest::TempDir dir;
  QuadMesh empty;
  CHECK_FALSE(io::writeCreatureGlb(dir.path / "a.glb", {{"Neck", &empty}}).ok);
  c.body.mesh.quads[0][2] = 9999;
  const io::WriteResult r = io::writeCreatureGlb(dir.path / "b.glb", c.parts());
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("Chest") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "a.glb"));
  CHECK_FALSE(fs::exists(dir.path / "b.glb"));
}
