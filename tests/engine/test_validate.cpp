// Structural validation (engine/validate.h) on the fixture animal and on one-fault variants.
#include <catch2/catch.hpp>

#include "engine/validate.h"
#include "tests/data/fixture_box.h"

using namespace bm;

namespace {

PartAsset part(Slot s) { return *testdata::makeFixtureBox().part(s); }

std::string dump(const std::vector<PartProblem>& ps) {
  std::string s;
  for (const PartProblem& p : ps) s += (p.file == PartFile::Mesh ? "[mesh] " : "[sidecar] ") + p.field + ": " + p.message + "\n";
  return s.empty() ? "(no problems)" : s;
}

bool has(const std::vector<PartProblem>& ps, PartFile file, const std::string& field, const std::string& words) {
  for (const PartProblem& p : ps)
    if (p.file == file && p.field == field && p.message.find(words) != std::string::npos) return true;
  return false;
}

#define REQUIRE_PROBLEM(ps, file, field, words) \
  do {                                          \
    INFO(dump(ps));                             \
    REQUIRE(has((ps), (file), (field), (words))); \
  } while (0)

}  // namespace

TEST_CASE("the fixture animal is valid", "[validate]") {
  Animal a = testdata::makeFixtureBox();
  auto problems = validateAnimal(a);
  std::string text;
  for (const auto& p : problems) text += std::string(slotName(p.slot)) + ": " + p.problem.field + ": " + p.problem.message + "\n";
  INFO(text);
  REQUIRE(problems.empty());
  REQUIRE(a.parts.size() == 17);
}

TEST_CASE("skin quads", "[validate]") {
  PartAsset p = part(Slot::Head);
  SECTION("repeated vertex") {
    p.skin.quads[3][2] = p.skin.quads[3][0];
    REQUIRE_PROBLEM(validatePart(p), PartFile::Mesh, "Head/skin.quads[3]", "four distinct vertices");
  }
  SECTION("flipped face") {
    auto& q = p.skin.quads[5];
    q = {q[0], q[3], q[2], q[1]};
    auto ps = validatePart(p);
    INFO(dump(ps));
    REQUIRE(!ps.empty());
    REQUIRE(ps.front().message.find("consistently oriented") != std::string::npos);
  }
}

TEST_CASE("borders", "[validate]") {
  PartAsset p = part(Slot::Chest);
  SECTION("count") {
    p.borders[1].loop.resize(20);
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "borders.Abdomen", "a ChestAbdomen border has 40");
  }
  SECTION("repeat") {
    p.borders[0].loop[3] = p.borders[0].loop[0];
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "borders.Neck[3]", "appears twice");
  }
  SECTION("second border for one neighbour") {
    p.borders.push_back(p.borders[0]);
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "borders.Neck", "a second border");
  }
  SECTION("interior edge") {
    PartAsset t = part(Slot::Tail);
    // Rotate a copy of an interior quad's corners into the loop: four distinct vertices joined by
    // interior edges, padded to the Abdomen count with the real border's other vertices.
    Border& b = t.borders[0];
    const auto& q = t.skin.quads[t.skin.quads.size() / 2];
    std::vector<std::uint32_t> loop{q[0], q[1], q[2], q[3]};
    for (std::uint32_t v : b.loop)
      if (loop.size() < b.loop.size() && std::find(loop.begin(), loop.end(), v) == loop.end()) loop.push_back(v);
    b.loop = loop;
    auto ps = validatePart(t);
    INFO(dump(ps));
    REQUIRE(has(ps, PartFile::Sidecar, "borders.Abdomen[0]", "inside the skin"));
  }
}

TEST_CASE("bones", "[validate]") {
  PartAsset p = part(Slot::LtForearm);
  SECTION("binding length") {
    p.bones[0].binding.pop_back();
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.LtRadius.binding", "one per bone mesh vertex");
  }
  SECTION("joint vertex range") {
    p.bones[1].joints[2].vertices[0] = 8;
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.LtUlna.joints[2].vertices[0]", "out of range");
  }
  SECTION("diameter") {
    p.bones[0].jointDiameters[0].diameter = -0.01f;
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.LtRadius.jointDiameters.proximal", "> 0");
  }
  SECTION("target joint") {
    p.bones[0].targets[0].joint = "elbow";
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.LtRadius.targets.LtHumerus.joint", "no joint named 'elbow'");
  }
  SECTION("duplicate bone") {
    p.bones.push_back(p.bones[0]);
    REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.LtRadius", "appears twice");
  }
  SECTION("locator owner") {
    p.locators.push_back({"LtHumerus/LtRadius/connect", {}});
    REQUIRE_PROBLEM(validatePart(p), PartFile::Mesh, "LtForearm/locator/LtHumerus/LtRadius/connect", "not a bone of this part");
  }
}

TEST_CASE("template vertebra", "[validate]") {
  PartAsset p = part(Slot::Abdomen);
  p.bones[0].targets[0].templateBone = "Pelvis";
  REQUIRE_PROBLEM(validatePart(p), PartFile::Sidecar, "bones.Lumbar01.targets.Thoracic02.template", "not a vertebra");
}

TEST_CASE("connection targets across parts", "[validate]") {
  Animal a = testdata::makeFixtureBox();
  PartAsset p = *a.part(Slot::Chest);
  p.connections[0].entries[0].in = "Cervical*";
  p.bones[0].targets.push_back({"Cervical*", ConnectionType::VertebraToVertebraOrHead, ChainDirection::ProximalToDistal, "", ""});
  REQUIRE(validateConnectionTargets(p, a).empty());
  p.connections[0].entries[0].in = "Lumbar*";
  p.bones[0].targets.push_back({"Lumbar*", ConnectionType::VertebraToVertebraOrHead, ChainDirection::ProximalToDistal, "", ""});
  REQUIRE_PROBLEM(validateConnectionTargets(p, a), PartFile::Sidecar, "connections.Neck[0].in", "series 'Lumbar*' matches no bone");
}

TEST_CASE("left/right mirroring", "[validate]") {
  PartAsset l = part(Slot::LtUpperArm);
  PartAsset r = part(Slot::RtUpperArm);
  REQUIRE(validateMirror(l, r).empty());
  SECTION("vertex count") {
    r.skin.positions.push_back({});
    REQUIRE_PROBLEM(validateMirror(l, r), PartFile::Mesh, "RtUpperArm/skin", "expected the mirror of LtUpperArm");
  }
  SECTION("border indices") {
    std::swap(r.borders[0].loop[0], r.borders[0].loop[1]);
    REQUIRE_PROBLEM(validateMirror(l, r), PartFile::Sidecar, "borders.Chest", "same vertex indices");
  }
  SECTION("bone name") {
    r.bones[0].name = "RtFemur";
    auto ps = validateMirror(l, r);
    REQUIRE_PROBLEM(ps, PartFile::Sidecar, "bones.RtHumerus", "missing");
    REQUIRE_PROBLEM(ps, PartFile::Sidecar, "bones.RtFemur", "no counterpart");
  }
}

TEST_CASE("swapSide", "[validate]") {
  REQUIRE(swapSide("LtRadius") == "RtRadius");
  REQUIRE(swapSide("RtPhalanx3_1") == "LtPhalanx3_1");
  REQUIRE(swapSide("Skull") == "Skull");
}

TEST_CASE("a centre part that is not its own mirror image gets a warning naming how far off it is", "[validate]") {
  PartAsset chest = part(Slot::Chest);
  CHECK(validateCentreSymmetry(chest).empty());
  // A vertex off the sagittal plane moved 1 mm sideways: it and its partner lose their images.
  std::uint32_t v = 0;
  while (std::fabs(chest.skin.positions[v].x) < 1e-3f) ++v;
  chest.skin.positions[v].x += 1e-3f * (chest.skin.positions[v].x > 0 ? 1 : -1);
  const std::vector<PartProblem> ps = validateCentreSymmetry(chest);
  REQUIRE(ps.size() == 1);
  CHECK(ps[0].warning);
  CHECK(ps[0].file == PartFile::Mesh);
  CHECK(ps[0].field == "Chest/skin");
  CHECK(ps[0].message.find("2 of " + std::to_string(chest.skin.positions.size()) + " vertices") != std::string::npos);
  CHECK(ps[0].message.find("1.0 mm") != std::string::npos);
  // The move within the tolerance passes; a left part is never checked for it.
  chest.skin.positions[v].x -= 0.8e-3f * (chest.skin.positions[v].x > 0 ? 1 : -1);
  CHECK(validateCentreSymmetry(chest).empty());
  PartAsset arm = part(Slot::LtUpperArm);
  for (glm::vec3& p : arm.skin.positions) p.x += 0.5f;
  CHECK(validateCentreSymmetry(arm).empty());
  // validateAnimal reports it among the animal's problems, as a warning.
  Animal a = testdata::makeFixtureBox();
  auto shifted = std::make_shared<PartAsset>(*a.part(Slot::Head));
  for (glm::vec3& p : shifted->skin.positions) p.x += 0.01f;
  for (auto& p : a.parts)
    if (p->slot == Slot::Head) p = shifted;
  bool found = false;
  for (const AnimalProblem& p : validateAnimal(a)) found |= p.slot == Slot::Head && p.problem.warning;
  CHECK(found);
}
