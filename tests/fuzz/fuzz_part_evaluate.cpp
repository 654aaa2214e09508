// libFuzzer target, end to end from a part file: a mutated part glTF for one slot of the fixture
// animal (tests/data/animals/fixture_box) read with io::readPartGeometry (as fuzz_part_gltf
// reads it), joined with the fixture's sidecar of that slot as the library loader joins them
// (bone for bone, both ways), and checked as the loader checks a part (validatePart, then
// connection targets and left/right mirroring against the fixture's other parts). A part that
// passes replaces the fixture's in a copy of the animal, and the fixture creature around it is
// evaluated with the full skin stage, as `assemble` does, and welded: the parts and connections
// of the whole fixture creature (tests/fuzz/seeds/evaluate) that touch the part or its
// neighbours. The rest of the creature never sees the part's data and would only cost time: a
// whole creature takes about 0.3 s under the sanitizers, several times what this one does.
// Issue 11, crash site 1: skin positions of 3e38 passed validation and aborted in Embree.
//
// A limb part must mirror its other side exactly, which a mutated part on its own never does;
// so a limb's mutation is applied to both sides, the other one mirrored (as if both files had
// been changed alike), and the mirror check then holds unless the mutation broke the pairing.
// Contract checked: a part that passes the loader's checks evaluates to a state whose every
// coordinate, and that of the welded skin, is finite.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "engine/validate.h"
#include "io/document_io.h"
#include "io/part_gltf.h"
#include "tests/common/finite_state.h"
#include "tests/fuzz/fixture_animal.h"

namespace {
using namespace bm;

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "bm fuzz: %s\n", what.c_str());
  std::abort();
}

// All 17 fixture parts and their 16 connections.
const Document& wholeCreature() {
  static const Document doc = [] {
    io::LoadedDocument d = io::loadDocument(fuzz::testData().parent_path() / "fuzz/seeds/evaluate/whole_fixture.beast.json");
    if (io::hasErrors(d.problems) || d.document.parts.size() != kSlotCount)
      finding("the whole fixture creature does not load");
    return d.document;
  }();
  return doc;
}

// The geometry joined with the fixture's sidecar of `slot` as io/library.cpp readPart joins
// them: every bone node needs a sidecar entry and every entry a node; nullopt otherwise.
std::optional<PartAsset> joinedWithSidecar(io::PartGeometry geo, const PartAsset& side) {
  PartAsset part;
  part.animal = side.animal;
  part.slot = side.slot;
  part.skin = std::move(geo.skin);
  part.locators = std::move(geo.locators);
  part.borders = side.borders;
  part.connections = side.connections;
  if (geo.bones.size() != side.bones.size()) return std::nullopt;
  for (Bone& b : geo.bones) {
    const Bone* s = side.findBone(b.name);
    if (!s) return std::nullopt;
    b.joints = s->joints;
    b.binding = s->binding;
    b.jointDiameters = s->jointDiameters;
    b.targets = s->targets;
    part.bones.push_back(std::move(b));
  }
  return part;
}

// The fixture's part of the other side with the geometry of `part` mirrored onto it: skin,
// bone meshes (names with Lt/Rt swapped) and locators of the same names.
PartAsset mirroredOnto(const PartAsset& part, const PartAsset& other) {
  PartAsset m = other;
  m.skin = mirrored(part.skin);
  for (Bone& b : m.bones)
    if (const Bone* src = part.findBone(swapSide(b.name))) b.mesh = mirrored(src->mesh);
  for (Locator& l : m.locators)
    if (const Locator* src = part.findLocator(l.name)) l.position = src->position * glm::vec3(-1, 1, 1);
  return m;
}

// The fixture animal with `replaced` parts swapped in, if every part passes the loader's
// cross-part checks (io/library.cpp loadAnimal); nullopt when any would be left out.
std::optional<Animal> animalWith(const std::vector<PartAsset>& replaced) {
  Animal a = fuzz::fixtureAnimal();
  for (const PartAsset& r : replaced) {
    if (!validatePart(r).empty()) return std::nullopt;
    for (auto& p : a.parts)
      if (p->slot == r.slot) p = std::make_shared<const PartAsset>(r);
  }
  for (const auto& p : a.parts) {
    if (!validateConnectionTargets(*p, a).empty()) return std::nullopt;
    if (slotSide(p->slot) == Side::Right)
      if (const PartAsset* left = a.part(mirrorSlot(p->slot)); left && !validateMirror(*left, *p).empty())
        return std::nullopt;
  }
  return a;
}

// The part of the whole creature that touches `slots`: their parts and their neighbours', and the
// connections of each of `slots`.
Document creatureAround(const std::vector<Slot>& slots) {
  const Document& whole = wholeCreature();
  std::vector<Slot> keep = slots;
  for (Slot s : slots) keep.insert(keep.end(), neighbours(s).begin(), neighbours(s).end());
  auto kept = [&](Slot s) { return std::find(keep.begin(), keep.end(), s) != keep.end(); };
  auto touches = [&](Slot s) { return std::find(slots.begin(), slots.end(), s) != slots.end(); };
  Document doc;
  for (const PartPlacement& p : whole.parts)
    if (kept(p.slot)) doc.parts.push_back(p);
  for (const PartConnection& c : whole.connections)
    if (touches(c.out) || touches(c.in)) doc.connections.push_back(c);
  return doc;
}

void evaluateWith(Animal animal, const std::vector<Slot>& slots) {
  Library lib;
  lib.animals.push_back(std::move(animal));
  const Document doc = creatureAround(slots);
  if (std::vector<DocumentProblem> p = checkDocument(lib, doc); !p.empty())
    finding("the creature around an accepted part does not check: " + p.front().field + ": " +
            p.front().message);
  Evaluation e = evaluate(lib, doc, {}, skinStage);
  if (!e.problems.empty() || !e.state)
    finding("an accepted part did not evaluate: " +
            (e.problems.empty() ? std::string("no state") : e.problems.front().field + ": " + e.problems.front().message));
  if (std::string nan = testutil::firstNonFinite(*e.state); !nan.empty())
    finding("an accepted part evaluated to a non-finite coordinate: " + nan);
  MergedSurface welded = mergeCreature(*e.state);
  if (!welded.ok()) finding("the skin of an accepted part does not weld: " + welded.error);
  if (std::string nan = testutil::firstNonFinite(welded.mesh.positions); !nan.empty())
    finding("the welded skin has a non-finite coordinate: " + nan);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path animalDir = [] {
    std::filesystem::path d = fuzz::scratchDir() / "animal";
    std::filesystem::create_directories(d);
    return d;
  }();
  (void)wholeCreature();  // loaded before the first input: a broken seed is a harness bug
  const Slot slot = fuzz::slotOfInput({reinterpret_cast<const char*>(data), size});
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const auto file = fuzz::writeInput(animalDir, std::string(slotName(slot)) + (binary ? ".glb" : ".gltf"), data, size);
  io::PartGeometry geo;
  io::Problems problems;
  const bool ok = io::readPartGeometry(file, animalDir, slot, geo, problems);
  std::filesystem::remove(file);
  if (!ok) return 0;

  const PartAsset* side = fuzz::fixtureAnimal().part(slot);
  if (!side) finding("the fixture animal has no part in a slot");
  std::optional<PartAsset> part = joinedWithSidecar(std::move(geo), *side);
  if (!part) return 0;
  std::vector<PartAsset> replaced{*part};
  std::vector<Slot> slots{slot};
  if (slotSide(slot) != Side::Center) {
    replaced.push_back(mirroredOnto(*part, *fuzz::fixtureAnimal().part(mirrorSlot(slot))));
    slots.push_back(mirrorSlot(slot));
  }
  if (std::optional<Animal> a = animalWith(replaced)) evaluateWith(std::move(*a), slots);
  return 0;
}
