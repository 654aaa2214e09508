// Plausibility advice (issue 14 item 5) on the shipped animals: an animal as it is built has no
// advice, and each kind of finding appears when, and only when, the creature earns it.
#include <catch2/catch.hpp>

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/advice/plausibility.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "engine/creature/stand.h"
#include "io/document_io.h"
#include "io/library.h"

using namespace bm;

namespace {

const Library& animals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

Document wholeAnimal(const std::string& id) {
  Document d;
  for (Slot s : allSlots())
    if (animals().part(id, s)) d.parts.push_back({s, id});
  return d;
}

CreatureState placed(const Document& d) {
  CreatureState st;
  placeParts(animals(), d, st);
  return st;
}

bool mentions(const Plausibility& p, const std::string& what) {
  return std::any_of(p.advice.begin(), p.advice.end(), [&](const std::string& a) { return a.find(what) != std::string::npos; });
}

}  // namespace

TEST_CASE("Every built-in animal as built stands balanced on bones made for it, its sides alike", "[advice]") {
  for (const Animal& a : animals().animals) {
    INFO(a.info.id);
    const Document d = wholeAnimal(a.info.id);
    const Plausibility p = assessPlausibility(animals(), d, placed(d));
    CHECK(p.balance.massKg == Approx(animalMassKg(a)).epsilon(1e-4));
    REQUIRE(p.balance.margin);
    CHECK(*p.balance.margin > 0);
    CHECK(p.limbs.size() == 2 * creatureFeet(animals(), d).size());  // two long-bone parts over each foot
    for (const LimbLoad& l : p.limbs) CHECK(l.diameterRatio == Approx(1).epsilon(1e-3));
    for (const SideDifference& s : p.sides) CHECK(s.metres < 1e-3f);
    std::string lines;
    for (const std::string& line : p.advice) lines += line + "\n";
    for (const glm::vec3& v : p.balance.support) lines += "(" + std::to_string(v.x) + ", " + std::to_string(v.z) + ") ";
    lines += "com " + std::to_string(p.balance.centreOfMass.x) + ", " + std::to_string(p.balance.centreOfMass.z);
    INFO(lines);
    CHECK(p.advice.empty());
  }
}

TEST_CASE("Mass grows with the cube of size and bones fall behind their load only slowly", "[advice]") {
  const Document d = wholeAnimal("dog");
  const Plausibility one = assessPlausibility(animals(), d, placed(d));
  CreatureState scaled = placed(d);  // the whole dog three times as large
  for (Slot s : allSlots())
    if (PartState* p = scaled.edit(s)) p->transform(glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)));
  const Plausibility three = assessPlausibility(animals(), d, scaled);
  CHECK(three.balance.massKg == Approx(27 * one.balance.massKg).epsilon(1e-3));
  // d ~ M^0.36: bones three times as thick for 27 times the mass are 3 / 27^0.36 = 0.92 of the need.
  for (const LimbLoad& l : three.limbs) CHECK(l.diameterRatio == Approx(3.0 / std::pow(27.0, 0.36)).epsilon(2e-3));
  CHECK(three.advice.empty());
}

TEST_CASE("Legs too thin for the body are named, with the load they carry", "[advice]") {
  io::LoadedDocument ld = io::loadDocument(std::string(BM_ASSETS_DIR) + "/../examples/horse_on_cat_legs.beast.json");
  REQUIRE(ld.problems.empty());
  const Evaluation ev = evaluate(animals(), ld.document);
  REQUIRE(ev.state);
  const Plausibility p = assessPlausibility(animals(), ld.document, *ev.state);
  bool thin = false;
  for (const LimbLoad& l : p.limbs)
    if (ld.document.find(l.slot)->animal == "cat") thin |= l.diameterRatio < kThinBoneFraction;
  CHECK(thin);
  CHECK(mentions(p, "Both Forearm parts (cat) are thin for the load"));
}

TEST_CASE("A creature whose weight is off its feet is told it would tip, and which way", "[advice]") {
  Document d = wholeAnimal("dog");
  d.parts.erase(std::remove_if(d.parts.begin(), d.parts.end(),
                               [](const PartPlacement& p) { return slotRegion(p.slot) == Region::Manus; }),
                d.parts.end());  // no forefeet: the dog rests on its hind paws alone
  const Plausibility p = assessPlausibility(animals(), d, placed(d));
  REQUIRE(p.balance.margin);
  CHECK(*p.balance.margin < 0);
  CHECK(mentions(p, "in front of its feet"));
}

TEST_CASE("Sides from different animals, or moved apart, are named", "[advice]") {
  Document d = wholeAnimal("dog");
  d.find(Slot::LtManus)->animal = "bear";
  Plausibility p = assessPlausibility(animals(), d, placed(d));
  CHECK(mentions(p, "left and right Manus differ"));
  CHECK(mentions(p, "different animals"));
  Document moved = wholeAnimal("dog");
  moved.find(Slot::RtPes)->translate = glm::vec3(0, 0, 0.05f);  // 5 cm forward on one side
  p = assessPlausibility(animals(), moved, placed(moved));
  CHECK(mentions(p, "left and right Pes differ by 5 cm"));
}
