// beastmaster import (issue 16): rigged models become library animals that validate and connect
// to the built-in ones. The round trip: a built-in animal exported with the rig export and
// imported back; a model this project did not make: a box creature with Rigify joint names and
// its own weights, triangulated as exporters write it; and every kind of bad model.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>

#include <glm/geometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/import/cut_parts.h"
#include "engine/import/import_animal.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/import_gltf.h"
#include "io/library.h"
#include "io/rig_gltf.h"
#include "tests/common/parity_inside.h"
#include "tests/common/temp_dir.h"
#include "tests/io/box_creature.h"

namespace bm {
namespace {
namespace fs = std::filesystem;

const io::LoadedLibrary& builtIn() {
  static const io::LoadedLibrary lib = io::loadLibrary({BM_ANIMALS_DIR});
  return lib;
}

// Every part of one animal, each connected to the part it hangs from.
Document wholeAnimal(const std::string& animal, const Library& lib) {
  Document d;
  for (Slot s : allSlots()) {
    if (!lib.part(animal, s)) continue;
    PartPlacement p;
    p.slot = s;
    p.animal = animal;
    d.parts.push_back(p);
  }
  for (Slot s : allSlots())
    if (auto prox = proximalSlot(s); prox && lib.part(animal, s) && lib.part(animal, *prox)) d.connections.push_back({s, *prox});
  return d;
}

// The built-in animal at rest as the rig export writes it.
fs::path exportRig(const std::string& animal, const fs::path& dir) {
  const Evaluation ev = evaluate(builtIn().library, wholeAnimal(animal, builtIn().library), {}, &skinStage);
  REQUIRE(ev.state);
  const ExportSurface surface = exportSurface(mergeCreature(*ev.state), {});
  const fs::path file = dir / (animal + "_rig.glb");
  REQUIRE(io::writeRigGlb(file, *ev.state, surface));
  return file;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

import::ImportResult importFile(const fs::path& file, const std::string& id) {
  io::ModelReadResult read = io::readSkinnedModel(file);
  INFO(read.error);
  REQUIRE(read.model);
  import::ImportOptions o;
  o.id = id;
  import::ImportResult r = import::importAnimal(*read.model, o);
  UNSCOPED_INFO(file.string() << ": " << joined(r.problems));
  return r;
}

// The parts of `doc` evaluated with the skin stage: one closed welded skin, no bone outside it
// (by the engine's count, and with `parityToo` by the independent parity test as well).
void checkConnects(const Library& lib, const Document& doc, bool parityToo = false) {
  const Evaluation ev = evaluate(lib, doc, {}, &skinStage);
  for (const auto& p : ev.problems) INFO(p.message);
  REQUIRE(ev.state);
  const MergedSurface m = mergeCreature(*ev.state);
  REQUIRE(m.ok());
  CHECK(parity::boundaryEdgeCount(m.mesh) == 0);
  std::vector<Slot> all;
  std::vector<glm::vec3> bones;
  for (Slot s : allPartSlots())
    if (const PartState* p = ev.state->part(s)) {
      all.push_back(s);
      for (const BoneState& b : p->bones) bones.insert(bones.end(), b.mesh.positions.begin(), b.mesh.positions.end());
    }
  CHECK(boneVerticesOutsideSkins(*ev.state, all) == 0);
  if (!parityToo) return;
  // The independent count (its own rays and triangles) is brute force (every ray against every
  // quad): a spread sample of the bone vertices keeps it to a second. By winding, as the engine
  // counts: a bone where two parts' skins overlap is covered twice, which parity would call
  // outside (one eagle vertex of the round trip's chimera).
  constexpr std::size_t kParityStride = 10;
  std::vector<glm::vec3> sample;
  for (std::size_t i = 0; i < bones.size(); i += kParityStride) sample.push_back(bones[i]);
  CHECK(parity::outsideByWinding(m.mesh, sample) == 0);
}

// `base` with the slots in `from` taken from animal `other`, snapped onto their sockets.
Document chimera(const Library& lib, const std::string& base, const std::string& other, const std::vector<Slot>& from) {
  Document d = wholeAnimal(base, lib);
  for (PartPlacement& p : d.parts)
    if (std::find(from.begin(), from.end(), p.slot) != from.end()) {
      p.animal = other;
      p.snap = true;
    }
  return d;
}

fs::path writeBox(const fs::path& dir, const std::string& name, const testmodel::BoxCreatureOptions& o) {
  const fs::path file = dir / (name + ".glb");
  std::ofstream(file, std::ios::binary) << testmodel::boxCreatureGlb(o);
  return file;
}

// What import says about a bad model: the reader's error, else the import's problems.
std::string importError(const fs::path& file) {
  io::ModelReadResult read = io::readSkinnedModel(file);
  if (!read.model) return read.error;
  import::ImportOptions o;
  o.id = "bad";
  const import::ImportResult r = import::importAnimal(*read.model, o);
  CHECK_FALSE(r.animal);
  std::string all;
  for (const std::string& p : r.problems) all += p + "\n";
  return all;
}

}  // namespace

TEST_CASE("a built-in animal exported with --rig imports back, validates and connects to the built-in animals",
          "[import][roundtrip]") {
  testutil::TempDir tmp("bm_import");
  // A quadruped, a biped, a reptile and a bird.
  for (const std::string animal : {"dog", "human", "crocodile", "eagle"}) {
    INFO(animal);
    const fs::path file = exportRig(animal, tmp.path);
    const std::string id = animal + "_imported";
    const import::ImportResult r = importFile(file, id);
    REQUIRE(r.animal);
    const fs::path lib = tmp.path / "lib";
    REQUIRE(io::writeNewAnimal(*r.animal, lib));
    // What was written loads back without an error, as `beastmaster validate` checks it.
    const io::LoadedAnimal back = io::loadAnimal(lib / id);
    for (const io::Problem& p : back.problems) INFO(p.str());
    CHECK_FALSE(io::hasErrors(back.problems));
    CHECK(back.animal.parts.size() == builtIn().library.find(animal)->parts.size());
    // The skin is the built-in animal's: as many quads (cut at edge loops near the joints, not
    // necessarily the built-in seams), every vertex one of its vertices.
    std::size_t quads = 0, origQuads = 0, away = 0;
    for (Slot s : allSlots())
      if (const PartAsset* orig = builtIn().library.part(animal, s)) {
        INFO(slotName(s));
        REQUIRE(back.animal.part(s));
        quads += back.animal.part(s)->skin.quads.size();
        origQuads += orig->skin.quads.size();
      }
    // Cells of 10 um: a vertex is the built-in's when one lies in its cell or a neighbouring one.
    constexpr float kCell = 1e-5f;
    auto cell = [&](const glm::vec3& v, int dx, int dy, int dz) {
      return std::array<long, 3>{std::lround(v.x / kCell) + dx, std::lround(v.y / kCell) + dy, std::lround(v.z / kCell) + dz};
    };
    std::set<std::array<long, 3>> origCells;
    for (const auto& p : builtIn().library.find(animal)->parts)
      for (const glm::vec3& v : p->skin.positions) origCells.insert(cell(v, 0, 0, 0));
    for (const auto& p : back.animal.parts)
      for (const glm::vec3& v : p->skin.positions) {
        bool found = false;
        for (int d = 0; d < 27 && !found; ++d) found = origCells.count(cell(v, d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1)) > 0;
        away += found ? 0 : 1;
      }
    CHECK(quads == origQuads);
    // The rig export closed a border towards a missing part (the human's tail) with an n x n grid
    // (4n the tail border's count), whose inner vertices are its own; import opens a tail border
    // of n x n quads again.
    const bool tailless = !builtIn().library.part(animal, Slot::Tail);
    CHECK(away <= (tailless ? 1u : 0u));
    // The built-in animal's own folder and the new one (loading the other animals costs time).
    const io::LoadedLibrary both = io::loadLibrary({fs::path(BM_ANIMALS_DIR) / animal, lib});
    REQUIRE_FALSE(io::hasErrors(both.problems));
    // The imported animal whole, and with a built-in animal's head and neck (and the reverse).
    checkConnects(both.library, wholeAnimal(id, both.library));
    checkConnects(both.library, chimera(both.library, id, animal, {Slot::Head, Slot::Neck}), true);
    checkConnects(both.library, chimera(both.library, animal, id, {Slot::LtForearm, Slot::LtManus, Slot::Head}));
  }
}

TEST_CASE("a box creature with Rigify joint names, triangulated, imports and connects to the built-in animals",
          "[import][rigify]") {
  testutil::TempDir tmp("bm_import");
  const fs::path file = writeBox(tmp.path, "box", {});
  const import::ImportResult r = importFile(file, "box");
  REQUIRE(r.animal);
  bool toldSymmetric = false;
  for (const std::string& n : r.notes) toldSymmetric = toldSymmetric || n.rfind("left and right are mirrors", 0) == 0;
  CHECK(toldSymmetric);
  // Its triangles paired back into the voxels' quads: every part all quads, none subdivided.
  std::size_t quads = 0;
  for (const auto& p : r.animal->parts) quads += p->skin.quads.size();
  CHECK(quads == testmodel::boxSurface().quads.size());
  const fs::path lib = tmp.path / "lib";
  REQUIRE(io::writeNewAnimal(*r.animal, lib));
  const io::LoadedLibrary both = io::loadLibrary({fs::path(BM_ANIMALS_DIR) / "dog", lib});
  REQUIRE_FALSE(io::hasErrors(both.problems));
  REQUIRE(both.library.find("box"));
  CHECK(both.library.find("box")->parts.size() == 17);
  checkConnects(both.library, wholeAnimal("box", both.library));
  checkConnects(both.library, chimera(both.library, "box", "dog", {Slot::Head, Slot::Neck}), true);
  checkConnects(both.library, chimera(both.library, "dog", "box", {Slot::LtManus, Slot::RtManus, Slot::Tail}));
}

TEST_CASE("a model whose edge loops have other counts than the border kinds imports through transition bands",
          "[import][band]") {
  // The box creature with every quad split in four: each loop at a joint has twice its kind's
  // count (80 around the trunk, 32 at a leg's joints). Each cut is kept where the weights put it
  // and a band in each of its two parts takes it to the kind's count.
  testutil::TempDir tmp("bm_import");
  testmodel::BoxCreatureOptions o;
  o.split = true;
  const import::ImportResult r = importFile(writeBox(tmp.path, "fine", o), "fine");
  REQUIRE(r.animal);
  // No loop of the fine mesh has a kind's count (a leg's rings have 32, the trunk's 80): every
  // cut is banded, and said so.
  int banded = 0;
  for (const std::string& n : r.notes) banded += n.find("row(s) of quads take it to the") != std::string::npos ? 1 : 0;
  CHECK(banded == 16);
  for (const auto& p : r.animal->parts) {
    INFO(slotName(p->slot));
    for (const Border& b : p->borders)
      CHECK(b.loop.size() == static_cast<std::size_t>(borderVertexCount(*borderKind(p->slot, b.neighbour))));
  }
  const fs::path lib = tmp.path / "lib";
  REQUIRE(io::writeNewAnimal(*r.animal, lib));
  const io::LoadedLibrary both = io::loadLibrary({fs::path(BM_ANIMALS_DIR) / "dog", lib});
  for (const auto& p : both.problems) UNSCOPED_INFO(p.file << ": " << p.message);
  REQUIRE_FALSE(io::hasErrors(both.problems));
  REQUIRE(both.library.find("fine"));
  checkConnects(both.library, wholeAnimal("fine", both.library), true);
  checkConnects(both.library, chimera(both.library, "fine", "dog", {Slot::Head, Slot::Neck}), true);
  checkConnects(both.library, chimera(both.library, "dog", "fine", {Slot::LtManus, Slot::RtManus, Slot::Tail}));
}

TEST_CASE("Mixamo joint names, and a mapping file for the joints they lack (the tail)", "[import][mixamo]") {
  testutil::TempDir tmp("bm_import");
  testmodel::BoxCreatureOptions o;
  o.mixamo = true;
  const fs::path file = writeBox(tmp.path, "mixamo_box", o);
  io::ModelReadResult read = io::readSkinnedModel(file);
  REQUIRE(read.model);
  import::ImportOptions options;
  options.id = "mixamo_box";
  const import::ImportResult unmapped = import::importAnimal(*read.model, options);
  REQUIRE_FALSE(unmapped.animal);
  CHECK(joined(unmapped.problems).find("joints not mapped to a slot: 'TailBone1', 'TailBone2'") != std::string::npos);
  std::ofstream(tmp.path / "map.json") << R"({"format": "beastmaster-import-map", "version": 1,
      "joints": {"TailBone1": "Tail", "TailBone2": "Tail"}})";
  const io::JointMapResult map = io::readJointMap(tmp.path / "map.json");
  INFO(map.error);
  REQUIRE(map.entries);
  options.map = *map.entries;
  const import::ImportResult r = import::importAnimal(*read.model, options);
  UNSCOPED_INFO(joined(r.problems));
  REQUIRE(r.animal);
  CHECK(r.animal->parts.size() == 17);
  // A mapping file that is not one is refused naming the file and the field.
  std::ofstream(tmp.path / "bad_map.json") << R"({"format": "beastmaster-import-map", "version": 2, "joints": {}})";
  const io::JointMapResult bad = io::readJointMap(tmp.path / "bad_map.json");
  CHECK_FALSE(bad.entries);
  CHECK(bad.error == (tmp.path / "bad_map.json").string() + ": version: expected 1");
}

TEST_CASE("an asymmetric model is told so and gets mirrored right parts", "[import][rigify]") {
  testutil::TempDir tmp("bm_import");
  testmodel::BoxCreatureOptions o;
  o.rightForelegShift = 0.3f;
  const import::ImportResult r = importFile(writeBox(tmp.path, "lopsided", o), "lopsided");
  REQUIRE(r.animal);
  bool told = false;
  for (const std::string& n : r.notes) told = told || n.find("not symmetric") != std::string::npos;
  CHECK(told);
}

TEST_CASE("bad models are refused with a message naming the file and the problem, and nothing is written",
          "[import][bad]") {
  testutil::TempDir tmp("bm_import");
  struct Case {
    const char* name;
    testmodel::BoxCreatureOptions options;
    const char* says;
  };
  std::vector<Case> cases;
  auto add = [&](const char* name, const char* says, auto&& change) {
    testmodel::BoxCreatureOptions o;
    change(o);
    cases.push_back({name, o, says});
  };
  add("unskinned", "no skin", [](auto& o) { o.skinned = false; });
  add("two_meshes", "several skinned meshes", [](auto& o) { o.secondMesh = true; });
  add("holed", "open mesh", [](auto& o) { o.openHole = true; });
  add("nonmanifold", "non-manifold mesh", [](auto& o) { o.duplicateFace = true; });
  add("armless", "missing joints for a chain: no joint for LtUpperArm", [](auto& o) { o.leftArm = false; });
  add("far", "the mesh is far from its joints", [](auto& o) { o.meshOffset = {0, 0, 5}; });
  add("millimetres", "absurd scale", [](auto& o) { o.scale = 1000; });
  for (const Case& c : cases) {
    INFO(c.name);
    const fs::path file = writeBox(tmp.path, c.name, c.options);
    const std::string error = importError(file);
    INFO(error);
    CHECK(error.find(c.says) != std::string::npos);
  }
  // The reader's errors name the file.
  CHECK(importError(tmp.path / "unskinned.glb").rfind((tmp.path / "unskinned.glb").string() + ": ", 0) == 0);
  std::ofstream(tmp.path / "junk.glb") << "not a model";
  CHECK(importError(tmp.path / "junk.glb").find("junk.glb: not a valid glTF file") != std::string::npos);
  // An unmapped joint is named; a mapping file maps it.
  std::vector<std::pair<std::string, std::string>> none;
  io::ModelReadResult read = io::readSkinnedModel(writeBox(tmp.path, "renamed", {}));
  REQUIRE(read.model);
  for (auto& j : read.model->joints)
    if (j.name == "forearm.L") j.name = "Bip01_L_Forearm";
  import::ImportOptions o;
  o.id = "renamed";
  import::ImportResult r = import::importAnimal(*read.model, o);
  REQUIRE_FALSE(r.animal);
  REQUIRE_FALSE(r.problems.empty());
  CHECK(r.problems[0].find("'Bip01_L_Forearm'") != std::string::npos);
  o.map = {{"Bip01_L_Forearm", "LtForearm"}};
  r = import::importAnimal(*read.model, o);
  CHECK(r.animal);
  o.map = {{"Bip01_L_Forearm", "LeftForearm"}};
  r = import::importAnimal(*read.model, o);
  REQUIRE_FALSE(r.problems.empty());
  CHECK(r.problems[0].find("'LeftForearm' is not a slot name") != std::string::npos);
  // Nothing was written anywhere: the folder holds only the models.
  for (const auto& e : fs::directory_iterator(tmp.path)) CHECK(e.path().extension() == ".glb");
}

TEST_CASE("a new animal is written all or nothing and never over an existing folder", "[import][write]") {
  testutil::TempDir tmp("bm_import");
  const import::ImportResult r = importFile(writeBox(tmp.path, "box", {}), "box");
  REQUIRE(r.animal);
  const fs::path lib = tmp.path / "lib";
  // A temporary folder left by an import that was killed (its pid long gone) is cleaned up.
  const fs::path stale = lib / ".old.import-4194302.tmp";
  fs::create_directories(stale);
  std::ofstream(stale / "animal.json") << "{}";
  REQUIRE(io::writeNewAnimal(*r.animal, lib));
  CHECK_FALSE(fs::exists(stale));
  const io::WriteResult again = io::writeNewAnimal(*r.animal, lib);
  CHECK_FALSE(again);
  CHECK(again.error.find("already exists") != std::string::npos);
  // No temporary folder is left beside the animal.
  CHECK(std::distance(fs::directory_iterator(lib), fs::directory_iterator()) == 1);
}

}  // namespace bm

namespace bm {
namespace {

const import::CutLoop* cutOf(const import::ImportResult& r, Slot s) {
  for (const import::CutLoop& c : r.preview.cuts)
    if (c.slot == s) return &c;
  return nullptr;
}

std::size_t quadsOf(const import::ImportResult& r, Slot s) {
  const PartAsset* p = r.animal ? r.animal->part(s) : nullptr;
  return p ? p->skin.quads.size() : 0;
}

// How far along the limb (down, in the box creature) a part's border towards `n` lies: its mean y.
float borderHeight(const import::ImportResult& r, Slot s, Slot n) {
  const PartAsset* p = r.animal->part(s);
  const Border* b = p ? p->findBorder(n) : nullptr;
  REQUIRE(b);
  float y = 0;
  for (std::uint32_t v : b->loop) y += p->skin.positions[v].y;
  return y / static_cast<float>(b->loop.size());
}

}  // namespace

TEST_CASE("a cut moves by whole edge loops and a joint changes slot, from the options or the mapping file",
          "[import][override]") {
  testutil::TempDir tmp("bm_import");
  io::ModelReadResult read = io::readSkinnedModel(writeBox(tmp.path, "box", {}));
  REQUIRE(read.model);
  import::ImportOptions o;
  o.id = "box";
  const import::ImportResult base = import::importAnimal(*read.model, o);
  REQUIRE(base.animal);
  // Every cut but the missing ones is in the preview, at its found loop, with room to move.
  CHECK(base.preview.cuts.size() == 16);
  CHECK(base.preview.quadSlot.size() == base.preview.surface.quads.size());
  const import::CutLoop* elbow = cutOf(base, Slot::LtForearm);
  REQUIRE(elbow);
  CHECK(elbow->shift == 0);
  CHECK(elbow->loop.size() == static_cast<std::size_t>(borderVertexCount(*borderKind(Slot::LtUpperArm, Slot::LtForearm))));
  REQUIRE(elbow->most >= 1);
  REQUIRE(elbow->fewest <= -1);

  // One loop towards the hand: the forearm loses a ring of quads (one per loop vertex) to the
  // upper arm, on both sides, and the elbow's border lies lower (the box's legs hang down).
  o.cuts = {{"LtForearm", 1}};
  const import::ImportResult down = import::importAnimal(*read.model, o);
  UNSCOPED_INFO(joined(down.problems));
  REQUIRE(down.animal);
  const std::size_t ring = elbow->loop.size();
  CHECK(quadsOf(down, Slot::LtForearm) + ring == quadsOf(base, Slot::LtForearm));
  CHECK(quadsOf(down, Slot::LtUpperArm) == quadsOf(base, Slot::LtUpperArm) + ring);
  CHECK(quadsOf(down, Slot::RtForearm) == quadsOf(down, Slot::LtForearm));
  CHECK(borderHeight(down, Slot::LtUpperArm, Slot::LtForearm) < borderHeight(base, Slot::LtUpperArm, Slot::LtForearm));
  CHECK(cutOf(down, Slot::LtForearm)->shift == 1);
  CHECK(cutOf(down, Slot::RtForearm)->shift == 1);
  // And one towards the chest: the other way.
  o.cuts = {{"RtForearm", -1}};
  const import::ImportResult up = import::importAnimal(*read.model, o);
  REQUIRE(up.animal);
  CHECK(quadsOf(up, Slot::LtForearm) == quadsOf(base, Slot::LtForearm) + ring);

  // Past the part's length, not a slot, the chest, and two sides that disagree: named problems.
  auto problemsWith = [&](const import::CutShiftEntries& cuts) {
    o.cuts = cuts;
    const import::ImportResult r = import::importAnimal(*read.model, o);
    CHECK_FALSE(r.animal);
    return joined(r.problems);
  };
  CHECK(problemsWith({{"LtForearm", elbow->most + 1}}).find("the cut between LtUpperArm and LtForearm can move from") !=
        std::string::npos);
  CHECK(problemsWith({{"Forearm", 1}}).find("cut entry 'Forearm': not a slot name") != std::string::npos);
  CHECK(problemsWith({{"Chest", 1}}).find("cut entry 'Chest': no cut ends at the Chest") != std::string::npos);
  CHECK(problemsWith({{"LtForearm", 1}, {"RtForearm", 2}}).find("both sides move together") != std::string::npos);

  // A joint given another slot: the mapping keeps every other joint where the names put it.
  o.cuts.clear();
  o.map = {{"spine.004", "Chest"}};
  const import::ImportResult moved = import::importAnimal(*read.model, o);
  INFO(joined(moved.problems));
  auto slotOfJoint = [&](const import::ImportResult& r, const std::string& name) {
    for (std::size_t j = 0; j < read.model->joints.size(); ++j)
      if (read.model->joints[j].name == name) return r.mapping.slotOf[j];
    return std::optional<Slot>();
  };
  CHECK(slotOfJoint(base, "spine.004") == Slot::Neck);
  CHECK(slotOfJoint(moved, "spine.004") == Slot::Chest);
  for (const char* j : {"spine", "spine.001", "spine.002", "spine.003", "spine.005", "spine.006"})
    CHECK(slotOfJoint(moved, j) == slotOfJoint(base, j));
  REQUIRE(moved.animal);
  CHECK(quadsOf(moved, Slot::Chest) > quadsOf(base, Slot::Chest));

  // The mapping file says the same in "joints" and "cuts": the command line's --map.
  std::ofstream(tmp.path / "map.json") << R"({"format": "beastmaster-import-map", "version": 1,
      "joints": {"spine.001": "Chest"}, "cuts": {"LtForearm": 1}})";
  const io::JointMapResult file = io::readJointMap(tmp.path / "map.json");
  INFO(file.error);
  REQUIRE(file.entries);
  CHECK(*file.entries == import::JointMapEntries{{"spine.001", "Chest"}});
  CHECK(file.cuts == import::CutShiftEntries{{"LtForearm", 1}});
  std::ofstream(tmp.path / "bad_cuts.json") << R"({"format": "beastmaster-import-map", "version": 1,
      "joints": {}, "cuts": {"LtForearm": "down"}})";
  const io::JointMapResult bad = io::readJointMap(tmp.path / "bad_cuts.json");
  CHECK_FALSE(bad.entries);
  CHECK(bad.error == (tmp.path / "bad_cuts.json").string() + ": cuts.LtForearm: expected a whole number of edge loops");
}

}  // namespace bm

namespace bm {

TEST_CASE("a joint's mirror joint by the usual side conventions", "[import][names]") {
  using import::mirrorJointName;
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"thigh.L", "thigh.R"},           {"upper_arm.R.001", "upper_arm.L.001"}, {"mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"},
      {"RightHandIndex1", "LeftHandIndex1"}, {"LtThigh_Femur", "RtThigh_Femur"},    {"Bip01_L_Calf", "Bip01_R_Calf"},
      {"L_knee", "R_knee"},             {"foot_R", "foot_L"}};
  for (const auto& [a, b] : pairs) {
    INFO(a);
    CHECK(mirrorJointName(a) == b);
    CHECK(mirrorJointName(b) == a);
  }
  for (const char* centre : {"spine.003", "Hips", "mixamorig:Spine1", "Lthing", "Leftover", "tail.001", "LOL"})
    CHECK_FALSE(mirrorJointName(centre));
}

}  // namespace bm

namespace bm {

TEST_CASE("a model's own bone meshes are the imported animal's bones", "[import][bonemeshes]") {
  // The dog's rig with its bones (`assemble --rig --rig-bones`): each bone the import makes takes
  // the model's mesh of it, and the animal still validates and connects.
  testutil::TempDir tmp("bm_import");
  const Evaluation ev = evaluate(builtIn().library, wholeAnimal("dog", builtIn().library), {}, &skinStage);
  REQUIRE(ev.state);
  const fs::path file = tmp.path / "dog_bones.glb";
  io::RigGlbOptions options;
  options.boneMeshes = true;
  REQUIRE(io::writeRigGlb(file, *ev.state, exportSurface(mergeCreature(*ev.state), {}), options));
  const import::ImportResult r = importFile(file, "dog_bones");
  REQUIRE(r.animal);
  bool told = false;
  for (const std::string& n : r.notes) told = told || n.find("bone(s) take the model's own bone meshes") != std::string::npos;
  CHECK(told);
  // Every bone of the built-in dog that the import makes is the dog's own bone, vertex for vertex
  // (the rig carries them at rest; the skin is cut elsewhere, the bones are not moved).
  std::size_t same = 0, made = 0;
  for (const auto& p : r.animal->parts)
    for (const Bone& b : p->bones) {
      ++made;
      const PartAsset* orig = builtIn().library.part("dog", p->slot);
      REQUIRE(orig);
      for (const Bone& o : orig->bones)
        if (o.name == b.name && o.mesh.positions.size() == b.mesh.positions.size()) {
          float d = 0;
          for (std::size_t i = 0; i < o.mesh.positions.size(); ++i) d = std::max(d, glm::distance(o.mesh.positions[i], b.mesh.positions[i]));
          same += d < 1e-5f ? 1 : 0;
        }
    }
  INFO(same << " of " << made << " bones are the dog's own");
  CHECK(same == made);
  const fs::path lib = tmp.path / "lib";
  REQUIRE(io::writeNewAnimal(*r.animal, lib));
  const io::LoadedLibrary both = io::loadLibrary({fs::path(BM_ANIMALS_DIR) / "dog", lib});
  REQUIRE_FALSE(io::hasErrors(both.problems));
  checkConnects(both.library, wholeAnimal("dog_bones", both.library), true);
  // Connected where it sits, the animal with its own bones changes nothing: every joint of its
  // bone meshes is where the chain's joint is.
  Document apart = wholeAnimal("dog_bones", both.library);
  apart.connections.clear();
  const Evaluation connected = evaluate(both.library, wholeAnimal("dog_bones", both.library), {}, &skinStage);
  const Evaluation placed = evaluate(both.library, apart, {}, &skinStage);
  REQUIRE(connected.state);
  REQUIRE(placed.state);
  for (Slot s : allSlots()) {
    const PartState* a = placed.state->part(s);
    const PartState* b = connected.state->part(s);
    REQUIRE(a);
    REQUIRE(b);
    REQUIRE(a->skin.positions.size() == b->skin.positions.size());
    float moved = 0;
    for (std::size_t i = 0; i < a->skin.positions.size(); ++i)
      moved = std::max(moved, glm::distance(a->skin.positions[i], b->skin.positions[i]));
    for (std::size_t k = 0; k < a->bones.size() && k < b->bones.size(); ++k)
      for (std::size_t i = 0; i < a->bones[k].mesh.positions.size(); ++i)
        moved = std::max(moved, glm::distance(a->bones[k].mesh.positions[i], b->bones[k].mesh.positions[i]));
    INFO(slotName(s) << " moved " << moved << " m");
    CHECK(moved < 1e-4f);
  }
  checkConnects(both.library, chimera(both.library, "dog", "dog_bones", {Slot::Head, Slot::Neck}), true);
}

}  // namespace bm
