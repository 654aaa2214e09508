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
#include <set>
#include <sstream>

#include <tiny_gltf.h>

#include "engine/mesh_checks.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/limit_surface.h"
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

// The welded creature as an export writes it: the cage, with (by default) UVs and normals.
ExportSurface surfaceOf(const Creature& c, bool uvs = true, bool normals = true, int levels = 0) {
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  REQUIRE(s.ok());
  ExportSurface e = exportSurface(s, {levels, uvs, normals});
  REQUIRE(e.ok());
  return e;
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

TEST_CASE("OBJ export keeps quads, one group per part, welded", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  REQUIRE(s.ok());
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.obj";
  REQUIRE(io::writeObj(file, io::plainSurface(s)).ok);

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

namespace {

// An OBJ read back line by line, independently of our writer: v, vt, vn, and per face its
// corners (v, vt, vn; 0 when absent) and the o / g / usemtl names in force.
struct ObjFile {
  std::vector<glm::vec3> v, vn;
  std::vector<glm::vec2> vt;
  struct Face {
    std::array<std::array<long, 3>, 4> corner;
    std::string object, group, material;
  };
  std::vector<Face> faces;
  std::vector<std::string> objects;
};
ObjFile readObj(const fs::path& file) {
  ObjFile o;
  std::ifstream in(file);
  std::string line, object, group, material;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v" || tag == "vn") {
      glm::vec3 p;
      ls >> p.x >> p.y >> p.z;
      (tag == "v" ? o.v : o.vn).push_back(p);
    } else if (tag == "vt") {
      glm::vec2 t;
      ls >> t.x >> t.y;
      o.vt.push_back(t);
    } else if (tag == "o") {
      ls >> object;
      o.objects.push_back(object);
    } else if (tag == "g") {
      ls >> group;
    } else if (tag == "usemtl") {
      ls >> material;
    } else if (tag == "f") {
      ObjFile::Face f{{}, object, group, material};
      std::string c;
      for (int k = 0; k < 4 && ls >> c; ++k) {
        long a = 0, b = 0, n = 0;
        if (std::sscanf(c.c_str(), "%ld/%ld/%ld", &a, &b, &n) == 3 || std::sscanf(c.c_str(), "%ld//%ld", &a, &n) == 2 ||
            std::sscanf(c.c_str(), "%ld/%ld", &a, &b) == 2 || std::sscanf(c.c_str(), "%ld", &a) == 1)
          f.corner[std::size_t(k)] = {a, b, n};
      }
      o.faces.push_back(f);
    }
  }
  return o;
}

}  // namespace

TEST_CASE("OBJ export: an object, group and material per part, UVs that do not overlap, smooth normals", "[io][export]") {
  const Creature c = creature();
  const ExportSurface es = surfaceOf(c);
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.obj";
  REQUIRE(io::writeObj(file, es).ok);
  const ObjFile o = readObj(file);
  CHECK(o.objects == std::vector<std::string>{"Neck", "Chest", "Tail"});
  REQUIRE(o.faces.size() == es.surface.mesh.quads.size());
  for (const ObjFile::Face& f : o.faces) {
    CHECK(f.object == f.group);
    CHECK(f.material == f.group);
  }
  REQUIRE(o.v.size() == es.surface.mesh.positions.size());
  REQUIRE(o.vn.size() == o.v.size());
  // The normals the file's own quads give (area-weighted, computed here): every corner of a
  // vertex, in whichever part, uses the one normal, and it is the file's smooth normal there.
  std::vector<glm::vec3> normal(o.v.size(), glm::vec3(0.0f));
  std::vector<std::set<long>> normalsUsed(o.v.size());
  for (const ObjFile::Face& f : o.faces) {
    glm::vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = o.v[std::size_t(f.corner[std::size_t(k)][0] - 1)];
    const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]) + glm::cross(p[2] - p[0], p[3] - p[0]);
    for (const auto& corner : f.corner) {
      normal[std::size_t(corner[0] - 1)] += n;
      normalsUsed[std::size_t(corner[0] - 1)].insert(corner[2]);
    }
  }
  for (std::size_t v = 0; v < o.v.size(); ++v) {
    CHECK(normalsUsed[v].size() == 1);
    CHECK(glm::dot(glm::normalize(normal[v]), o.vn[std::size_t(*normalsUsed[v].begin() - 1)]) > 0.9999f);
  }
  // UVs: every one inside the unit square, and no two of the file's UV triangles overlap.
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const ObjFile::Face& f : o.faces) {
    const std::uint32_t t[4] = {std::uint32_t(f.corner[0][1] - 1), std::uint32_t(f.corner[1][1] - 1),
                                std::uint32_t(f.corner[2][1] - 1), std::uint32_t(f.corner[3][1] - 1)};
    tris.push_back({t[0], t[1], t[2]});
    tris.push_back({t[0], t[2], t[3]});
  }
  for (const glm::vec2& t : o.vt) CHECK((t.x >= 0 && t.x <= 1 && t.y >= 0 && t.y <= 1));
  CHECK(overlappingUvTriangles(o.vt, tris).empty());
  // assimp, which we did not write, reads the UVs and normals too: written out again by it, the
  // file has every UV and a normal per vertex (it merges equal normals).
  const std::string info = assimpInfo(file);
  CHECK(assimpField(info, "Meshes:") == 3);
  int st = 0;
  run("assimp export '" + file.string() + "' '" + (dir.path / "assimp.obj").string() + "' >/dev/null 2>&1", &st);
  REQUIRE(st == 0);
  const ObjFile back = readObj(dir.path / "assimp.obj");
  CHECK(back.vt.size() == o.vt.size());
  CHECK(back.vn.size() > 0);
  CHECK(back.faces.size() == o.faces.size());
  // Deterministic: the same surface writes the same bytes.
  iotest::TempDir other;
  REQUIRE(io::writeObj(other.path / "creature.obj", surfaceOf(c)).ok);
  CHECK(iotest::readText(other.path / "creature.obj") == iotest::readText(file));
}

TEST_CASE("a smooth export is the limit surface the editor shows, with the cage's UV islands subdivided", "[io][export]") {
  const Creature c = creature();
  const ExportSurface cage = surfaceOf(c), smooth = surfaceOf(c, true, true, 2);
  REQUIRE(smooth.surface.mesh.quads.size() == 16 * cage.surface.mesh.quads.size());
  for (std::size_t g = 0; g < cage.surface.groups.size(); ++g) {
    CHECK(smooth.surface.groups[g].firstQuad == 16 * cage.surface.groups[g].firstQuad);
    CHECK(smooth.surface.groups[g].quadCount == 16 * cage.surface.groups[g].quadCount);
  }
  CHECK(smooth.surface.mesh.positions == limitSurface(cage.surface.mesh, 2).positions);
  CHECK(smooth.uv.islands.size() == cage.uv.islands.size());
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const auto& q : smooth.uv.quads) {
    tris.push_back({q[0], q[1], q[2]});
    tris.push_back({q[0], q[2], q[3]});
  }
  CHECK(overlappingUvTriangles(smooth.uv.uvs, tris).empty());
  CHECK(measureUvDistortion(smooth.surface.mesh, smooth.uv).flipped == 0);
  // A corner of the cage keeps its UV: a texture painted on the cage fits the smooth mesh.
  for (std::size_t q = 0; q < cage.surface.mesh.quads.size(); ++q)
    CHECK(smooth.uv.uvs[smooth.uv.quads[16 * q][0]] == cage.uv.uvs[cage.uv.quads[q][0]]);
  CHECK_FALSE(exportSurface(mergeParts(c.parts(), c.welds), {4, true, true}).ok());  // past kMaxSmoothLevels
}

TEST_CASE("OBJ export without its material library writes the OBJ alone", "[io][export]") {
  const Creature c = creature();
  const MergedSurface s = mergeParts(c.parts(), c.welds);
  iotest::TempDir dir;
  REQUIRE(io::writeObj(dir.path / "bare.obj", io::plainSurface(s), {}, false).ok);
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
  const io::WriteResult r = io::writeObj(dir.path / "bad.obj", io::plainSurface(s));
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
  REQUIRE(io::writeObj(dir.path / "c.obj", io::plainSurface(s)).ok);
  REQUIRE(io::writeObj(dir.path / "z.obj", io::plainSurface(s), {io::UpAxis::Z, io::Unit::Millimetre}).ok);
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


TEST_CASE("glb export: a node per part with normals and UVs, and it validates", "[io][export]") {
  const Creature c = creature();
  const ExportSurface es = surfaceOf(c);
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.glb";
  REQUIRE(io::writeCreatureGlb(file, es, {}).ok);
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&m, &err, &warn, file.string()));
  REQUIRE(m.nodes.size() == 3);
  CHECK(m.nodes[0].name == "Neck");
  std::size_t totalV = 0, totalT = 0;
  for (int i = 0; i < 3; ++i) {
    const MergedGroup& g = es.surface.groups[std::size_t(i)];
    const auto& prim = m.meshes[std::size_t(m.nodes[std::size_t(i)].mesh)].primitives.at(0);
    const auto& pos = m.accessors[std::size_t(prim.attributes.at("POSITION"))];
    CHECK(pos.minValues.size() == 3);
    CHECK(m.accessors[std::size_t(prim.attributes.at("NORMAL"))].count == pos.count);
    CHECK(m.accessors[std::size_t(prim.attributes.at("TEXCOORD_0"))].count == pos.count);
    CHECK(m.accessors[std::size_t(prim.indices)].count == std::size_t(g.quadCount) * 6);
    // The part's vertices once per UV each has (a seam's vertices twice).
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t q = g.firstQuad; q < g.firstQuad + g.quadCount; ++q)
      for (int k = 0; k < 4; ++k) pairs.insert({es.surface.mesh.quads[q][k], es.uv.quads[q][k]});
    CHECK(pos.count == pairs.size());
    totalV += pos.count;
    totalT += std::size_t(g.quadCount) * 2;
  }
  const std::string info = assimpInfo(file);
  CHECK(assimpField(info, "Meshes:") == 3);
  CHECK(assimpField(info, "Vertices:") == static_cast<long>(totalV));
  CHECK(assimpField(info, "Faces:") == static_cast<long>(totalT));
  const std::string report = validatorReport(file);
  CHECK(report.find("\"errors\":0,") != std::string::npos);
  CHECK(report.find("\"warnings\":0,") != std::string::npos);
}

namespace {

// Reads a glb's triangles back as positions (tinygltf, every primitive of every mesh).
std::vector<std::array<glm::vec3, 3>> glbTriangles(const tinygltf::Model& m) {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const auto& mesh : m.meshes)
    for (const auto& prim : mesh.primitives) {
      const auto& pa = m.accessors[std::size_t(prim.attributes.at("POSITION"))];
      const auto& pv = m.bufferViews[std::size_t(pa.bufferView)];
      const auto* pos = reinterpret_cast<const float*>(m.buffers[0].data.data() + pv.byteOffset + pa.byteOffset);
      const auto& ia = m.accessors[std::size_t(prim.indices)];
      const auto& iv = m.bufferViews[std::size_t(ia.bufferView)];
      const auto* idx = reinterpret_cast<const std::uint32_t*>(m.buffers[0].data.data() + iv.byteOffset + ia.byteOffset);
      for (std::size_t t = 0; t + 2 < ia.count; t += 3) {
        std::array<glm::vec3, 3> tri;
        for (int k = 0; k < 3; ++k) tri[std::size_t(k)] = {pos[3 * idx[t + std::size_t(k)]], pos[3 * idx[t + std::size_t(k)] + 1], pos[3 * idx[t + std::size_t(k)] + 2]};
        out.push_back(tri);
      }
    }
  return out;
}

}  // namespace

TEST_CASE("glb export --merged: one welded mesh, a primitive per part, no surface twice", "[io][export]") {
  const Creature c = creature();
  const ExportSurface es = surfaceOf(c);
  io::GlbOptions o;
  o.merged = true;
  iotest::TempDir dir;
  const fs::path file = dir.path / "creature.glb";
  REQUIRE(io::writeCreatureGlb(file, es, o).ok);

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
    CHECK(prims[i].attributes.at("POSITION") == prims[0].attributes.at("POSITION"));  // shared
    CHECK(prims[i].attributes.at("NORMAL") == prims[0].attributes.at("NORMAL"));
    CHECK(prims[i].attributes.at("TEXCOORD_0") == prims[0].attributes.at("TEXCOORD_0"));
    CHECK(m.materials[size_t(prims[i].material)].name == es.surface.groups[i].name);
    triangles += m.accessors[std::size_t(prims[i].indices)].count / 3;
  }
  CHECK(triangles == es.surface.mesh.quads.size() * 2);
  // Every vertex once per UV it has: the welded vertices, plus a copy on each UV seam.
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t q = 0; q < es.surface.mesh.quads.size(); ++q)
    for (int k = 0; k < 4; ++k) pairs.insert({es.surface.mesh.quads[q][k], es.uv.quads[q][k]});
  CHECK(m.accessors[std::size_t(prims[0].attributes.at("POSITION"))].count == pairs.size());
  // No surface twice: no two triangles have the same three corners.
  std::set<std::array<std::array<float, 3>, 3>> seen;
  for (const auto& t : glbTriangles(m)) {
    std::array<std::array<float, 3>, 3> key;
    for (int k = 0; k < 3; ++k) key[std::size_t(k)] = {t[std::size_t(k)].x, t[std::size_t(k)].y, t[std::size_t(k)].z};
    std::sort(key.begin(), key.end());
    CHECK(seen.insert(key).second);
  }
  // Read by tools we did not write: valid, normals and UVs accepted.
  const std::string info = assimpInfo(file);
  CHECK(assimpField(info, "Meshes:") == 3);  // assimp splits a mesh per primitive
  const std::string report = validatorReport(file);
  CHECK(report.find("\"errors\":0,") != std::string::npos);
  CHECK(report.find("\"warnings\":0,") != std::string::npos);
}

TEST_CASE("glb export without UVs keeps every welded vertex once", "[io][export]") {
  const Creature c = creature();
  const ExportSurface es = surfaceOf(c, false, true);
  io::GlbOptions o;
  o.merged = true;
  std::string bytes, error;
  REQUIRE(io::encodeCreatureGlb(es, o, bytes, error));
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                      static_cast<unsigned>(bytes.size())));
  const auto& prim = m.meshes.at(0).primitives.at(0);
  CHECK(prim.attributes.count("TEXCOORD_0") == 0);
  CHECK(m.accessors[std::size_t(prim.attributes.at("POSITION"))].count == es.surface.mesh.positions.size());
}

TEST_CASE("glb export refuses an empty or broken surface and leaves no file", "[io][export]") {
  Creature c = creature();
  iotest::TempDir dir;
  CHECK_FALSE(io::writeCreatureGlb(dir.path / "a.glb", io::plainSurface(MergedSurface{})).ok);
  ExportSurface es = surfaceOf(c);
  es.surface.mesh.positions[5].x = std::nanf("");
  const io::WriteResult r = io::writeCreatureGlb(dir.path / "b.glb", es);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("vertex 5") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "a.glb"));
  CHECK_FALSE(fs::exists(dir.path / "b.glb"));
}
