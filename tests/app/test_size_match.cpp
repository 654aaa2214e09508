// Size matching (issue 13 item 1): a part that arrives in a slot meets its socket at the socket's
// width, the parts hanging from it follow in proportion, and the newcomer's walkthrough (a dog
// with a golden eagle's head, neck and arms and a Nile crocodile's tail) comes out in proportion
// without any scaling by hand. Widths are measured here on the placed skins (placeParts), not
// from the scales size matching wrote.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/model/document_files.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/stand_command.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "engine/creature/size_match.h"
#include "engine/creature/stand.h"
#include "io/document_io.h"
#include "io/library.h"

using namespace bm;
using namespace bm::app;

namespace {

const Library& animals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

// A border and its socket agree in width to this fraction (float rounding of the scale and of
// the ring radius: the rings are the same width by construction).
constexpr float kWidthTolerance = 1e-3f;

BorderFrame placedBorder(const CreatureState& placed, Slot s, Slot towards) {
  const PartState* p = placed.part(s);
  const Border* b = p ? p->findBorder(towards) : nullptr;
  return b ? borderFrame(p->skin, b->loop) : BorderFrame{};
}

// Every placed part's border towards its size reference against that reference's socket:
// widths as ratio (own / socket), for parts that have one.
std::vector<std::pair<Slot, float>> widthRatios(const Document& doc) {
  CreatureState placed;
  placeParts(animals(), doc, placed);
  std::vector<std::pair<Slot, float>> out;
  for (const PartPlacement& p : doc.parts) {
    const std::optional<Slot> ref = sizeReference(doc, p.slot);
    if (!ref) continue;
    const BorderFrame own = placedBorder(placed, p.slot, *ref), socket = placedBorder(placed, *ref, p.slot);
    if (own.valid && socket.valid) out.emplace_back(p.slot, own.radius / socket.radius);
  }
  return out;
}

float extent(const PartState& p, int axis) {
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec3& v : p.skin.positions) lo = std::min(lo, v[axis]), hi = std::max(hi, v[axis]);
  return hi - lo;
}

struct Walkthrough {
  EditorModel m;
  Walkthrough() {
    m.library = &animals();
    m.snapToSocket = true;
  }
  void set(Slot s, const char* animal) {
    CommandResult r = setPart(m, s, animal);
    INFO(slotName(s) << " -> " << animal << ": " << r.message);
    REQUIRE(r.ok);
  }
};

}  // namespace

TEST_CASE("The newcomer's dog with eagle head, neck and wings and a crocodile tail comes out in proportion",
          "[size]") {
  Walkthrough w;
  REQUIRE(placeWholeAnimal(w.m, "dog").ok);
  w.m.mirror = true;
  w.set(Slot::Head, "eagle");
  w.set(Slot::Neck, "eagle");
  for (Slot s : {Slot::LtUpperArm, Slot::LtForearm, Slot::LtManus}) w.set(s, "eagle");
  w.set(Slot::Tail, "crocodile");
  const Document& doc = w.m.current.doc;
  for (const auto& [slot, ratio] : widthRatios(doc)) {
    INFO(slotName(slot) << " is " << ratio << " times as wide as its socket");
    CHECK(std::abs(ratio - 1) < kWidthTolerance);
  }
  // The eagle's chain keeps the eagle's proportions: head and neck at one scale, arm parts too.
  CHECK(doc.find(Slot::Head)->scale == Approx(doc.find(Slot::Neck)->scale).epsilon(1e-3));
  CHECK(doc.find(Slot::RtManus)->scale == Approx(doc.find(Slot::RtUpperArm)->scale).epsilon(1e-3));
  CHECK(doc.find(Slot::LtForearm)->scale == Approx(doc.find(Slot::RtForearm)->scale).epsilon(1e-6));

  Evaluation e = evaluate(animals(), doc);
  REQUIRE(e.state);
  const CreatureState& s = *e.state;
  // What the walkthrough saw before: a tail longer than the whole dog and as thick as its hips,
  // and an eagle head that was a stub on the dog's neck.
  const float body = extent(*s.part(Slot::Chest), 2) + extent(*s.part(Slot::Abdomen), 2);
  CHECK(extent(*s.part(Slot::Tail), 2) < body);
  CHECK(extent(*s.part(Slot::Tail), 0) < 0.5f * extent(*s.part(Slot::Abdomen), 0));
  CHECK(extent(*s.part(Slot::Head), 0) > 0.6f * extent(*s.part(Slot::Neck), 0));
  for (const JointCheck& j : e.joints) {
    INFO(j.name);
    CHECK(j.holds);
  }
}

TEST_CASE("Any part that arrives in a slot meets its socket's width, hanging parts follow, undo restores",
          "[size]") {
  const std::vector<std::string> ids = [] {
    std::vector<std::string> v;
    for (const Animal& a : animals().animals) v.push_back(a.info.id);
    return v;
  }();
  std::mt19937 rng(13);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  for (int round = 0; round < 6; ++round) {
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, ids[pick(ids.size())]).ok);
    w.m.mirror = round % 2 == 0;
    for (int step = 0; step < 8; ++step) {
      const Slot slot = allSlots()[pick(kSlotCount)];
      const std::string& animal = ids[pick(ids.size())];
      if (!animals().part(animal, slot)) continue;
      // A hand-made scale on a part hanging from the slot is kept relative to its socket.
      const std::vector<Slot> hanging = partsHangingFrom(w.m.current.doc, slot);
      EditorSnapshot before = w.m.current;
      const std::optional<float> fitBefore =
          hanging.empty() ? std::nullopt : socketScale(animals(), before.doc, hanging.back());
      w.set(slot, animal.c_str());
      INFO("round " << round << " step " << step << ": " << slotName(slot) << " -> " << animal);
      const Document& doc = w.m.current.doc;
      for (const auto& [s, ratio] : widthRatios(doc))
        if (s == slot || std::find(hanging.begin(), hanging.end(), s) != hanging.end()) {
          INFO(slotName(s) << " is " << ratio << " times as wide as its socket");
          CHECK(std::abs(ratio - 1) < kWidthTolerance);
        }
      if (fitBefore && before.doc.find(slot)->animal != animal) {
        const float kept = doc.find(hanging.back())->scale / *socketScale(animals(), doc, hanging.back());
        CHECK(kept == Approx(before.doc.find(hanging.back())->scale / *fitBefore).epsilon(1e-4));
      }
      if (step == 4) {  // undo takes the whole resize back, and the document keeps it
        const EditorSnapshot after = w.m.current;
        REQUIRE(undo(w.m).ok);
        CHECK(w.m.current == before);
        REQUIRE(redo(w.m).ok);
        CHECK(w.m.current == after);
      }
    }
  }
}

TEST_CASE("Parts chosen one by one stay on their sockets when the part they hang from is swapped", "[size]") {
  Walkthrough w;
  for (Slot s : {Slot::Chest, Slot::Neck, Slot::Head}) w.set(s, "dog");
  REQUIRE_FALSE(w.m.current.doc.find(Slot::Head)->snap);  // baked: the path under test
  w.set(Slot::Neck, "giraffe");
  CreatureState placed;
  placeParts(animals(), w.m.current.doc, placed);
  for (Slot s : {Slot::Neck, Slot::Head}) {
    const Slot prox = *proximalSlot(s);
    const BorderFrame own = placedBorder(placed, s, prox), socket = placedBorder(placed, prox, s);
    INFO(slotName(s));
    REQUIRE(own.valid);
    CHECK(glm::length(own.centre - socket.centre) < 1e-3f * socket.radius + 1e-5f);
    CHECK(own.radius == Approx(socket.radius).epsilon(kWidthTolerance));
  }
}

namespace {

glm::mat3 rotationOf(const glm::mat4& placement) {
  const glm::mat3 a(placement);
  return a / std::cbrt(glm::determinant(a));
}

glm::vec3 centroid(const PartState& p) {
  glm::vec3 c(0);
  for (const glm::vec3& v : p.skin.positions) c += v;
  return c / float(p.skin.positions.size());
}

// A human with a dog's abdomen, hind legs and tail, the walkthrough's centaur-like case.
Document dogLegsOnHuman(bool keepPosture) {
  Walkthrough w;
  w.m.keepPosture = keepPosture;
  REQUIRE(placeWholeAnimal(w.m, "human").ok);
  w.m.mirror = true;
  for (Slot s : {Slot::Abdomen, Slot::LtThigh, Slot::LtLowerLeg, Slot::LtPes}) w.set(s, "dog");
  return w.m.current.doc;
}

}  // namespace

TEST_CASE("Kept posture: a snapped part turns as the part it hangs from, on its socket, in any chimera",
          "[size][posture]") {
  std::mt19937 rng(31);
  std::vector<std::string> ids;
  for (const Animal& a : animals().animals) ids.push_back(a.info.id);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  for (int round = 0; round < 6; ++round) {
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, ids[pick(ids.size())]).ok);
    for (int step = 0; step < 6; ++step) {
      const Slot slot = allSlots()[pick(kSlotCount)];
      const std::string& animal = ids[pick(ids.size())];
      if (animals().part(animal, slot)) w.set(slot, animal.c_str());
    }
    CreatureState placed;
    placeParts(animals(), w.m.current.doc, placed);
    for (const PartPlacement& p : w.m.current.doc.parts) {
      const std::optional<Slot> prox = proximalSlot(p.slot);
      if (!p.snap || !prox || !placed.part(*prox)) continue;
      INFO("round " << round << ": " << slotName(p.slot) << " (" << p.animal << ")");
      REQUIRE(p.align == SnapAlign::Posture);
      const glm::mat3 d = rotationOf(placed.part(p.slot)->placement) - rotationOf(placed.part(*prox)->placement);
      for (int c = 0; c < 3; ++c) CHECK(glm::length(d[c]) < 1e-5f);
      const BorderFrame own = placedBorder(placed, p.slot, *prox), socket = placedBorder(placed, *prox, p.slot);
      CHECK(glm::length(own.centre - socket.centre) < 1e-5f * (1 + socket.radius));
    }
  }
}

TEST_CASE("Kept posture is the animal's own at rest and keeps legs down under an upright chest", "[size][posture]") {
  for (const Animal& a : animals().animals) {  // a whole animal sits where its builder put it
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, a.info.id).ok);
    CreatureState placed;
    placeParts(animals(), w.m.current.doc, placed);
    for (const PartPlacement& p : w.m.current.doc.parts) {
      const PartAsset* asset = animals().part(a.info.id, p.slot);
      const PartState* s = placed.part(p.slot);
      INFO(a.info.id << " " << slotName(p.slot));
      float worst = 0;
      for (size_t i = 0; i < asset->skin.positions.size(); ++i)
        worst = std::max(worst, glm::length(s->skin.positions[i] - asset->skin.positions[i]));
      CHECK(worst < 1e-5f);
    }
  }
  // The human chest's abdomen socket faces down. Turned to face it, the dog's abdomen stands on
  // end and its legs point forward (the "sitting" look); kept, they hang below the hips.
  for (bool keep : {true, false}) {
    const Document doc = dogLegsOnHuman(keep);
    CreatureState placed;
    placeParts(animals(), doc, placed);
    const glm::vec3 hip = centroid(*placed.part(Slot::LtThigh)), foot = centroid(*placed.part(Slot::LtPes));
    const glm::vec3 leg = glm::normalize(foot - hip);
    INFO((keep ? "kept posture" : "socket alignment") << ": leg direction " << leg.x << " " << leg.y << " " << leg.z);
    if (keep) CHECK(leg.y < -0.7f);
    else CHECK(leg.y > -0.5f);
  }
}

TEST_CASE("Moving a connected group moves every part of it by the same motion, snapped parts included",
          "[size][group]") {
  std::mt19937 rng(7);
  std::vector<std::string> ids;
  for (const Animal& a : animals().animals) ids.push_back(a.info.id);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  auto uniform = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  for (int round = 0; round < 8; ++round) {
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, ids[pick(ids.size())]).ok);
    w.m.mirror = round % 2 == 1;
    for (int step = 0; step < 4; ++step) {
      const Slot slot = allSlots()[pick(kSlotCount)];
      if (animals().part(ids[pick(ids.size())], slot)) w.set(slot, ids[pick(ids.size())].c_str());
    }
    CreatureState before;
    placeParts(animals(), w.m.current.doc, before);
    // A turn about a random axis, a shift and a scale about a point near the creature.
    const glm::vec3 axis = glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) + 1e-3f);
    const glm::vec3 at(uniform(-0.5f, 0.5f), uniform(0, 1), uniform(-0.5f, 0.5f));
    const glm::mat4 delta = glm::translate(glm::mat4(1.0f), at + glm::vec3(uniform(-1, 1), 0, uniform(-1, 1))) *
                            glm::rotate(glm::mat4(1.0f), uniform(-2, 2), axis) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(uniform(0.7f, 1.4f))) *
                            glm::translate(glm::mat4(1.0f), -at);
    const std::vector<Slot> group = groupOf(w.m.current, Slot::Chest);
    const EditorSnapshot moved = transformedSnapshot(w.m.current, animals(), group, delta, w.m.mirror, &before);
    CreatureState after;
    placeParts(animals(), moved.doc, after);
    for (Slot s : group) {
      const PartState* a = before.part(s);
      const PartState* b = after.part(s);
      if (!a) continue;
      INFO("round " << round << ": " << slotName(s) << " (" << a->animal << ")");
      float worst = 0;
      for (size_t i = 0; i < a->skin.positions.size(); ++i)
        worst = std::max(worst, glm::length(glm::vec3(delta * glm::vec4(a->skin.positions[i], 1)) - b->skin.positions[i]));
      CHECK(worst < 1e-4f);
    }
  }
}

namespace {

// The lowest point of each foot the creature stands on, placed.
std::vector<float> footHeights(const Document& doc) {
  CreatureState placed;
  placeParts(animals(), doc, placed);
  std::vector<float> out;
  for (Slot s : creatureFeet(animals(), doc)) {
    float lo = 1e9f;
    for (const glm::vec3& v : placed.part(s)->skin.positions) lo = std::min(lo, v.y);
    out.push_back(lo);
  }
  return out;
}

}  // namespace

TEST_CASE("Every built-in animal stands on its own feet, and Stand leaves it as it is", "[stand]") {
  for (const Animal& a : animals().animals) {
    INFO(a.info.id);
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, a.info.id).ok);
    for (const PartPlacement& p : w.m.current.doc.parts) CHECK(p.translate == glm::vec3(0));
    const std::vector<float> feet = footHeights(w.m.current.doc);
    CHECK(feet.size() == (a.info.stance == Stance::Avian || a.info.id == "human" || a.info.id == "trex" || a.info.id == "bat" ? 2u : 4u));
    for (float y : feet) CHECK(std::abs(y) < 1e-4f);
    const EditorSnapshot before = w.m.current;
    CommandResult r = standCreature(w.m);
    CHECK(r.ok);
    CHECK(w.m.current == before);
  }
}

TEST_CASE("Stand puts every foot of a chimera on the ground, once for all, and undo takes it back", "[stand]") {
  std::mt19937 rng(5);
  std::vector<std::string> ids;
  for (const Animal& a : animals().animals) ids.push_back(a.info.id);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  for (int round = 0; round < 10; ++round) {
    Walkthrough w;
    w.m.autoStand = false;  // the chimera as it comes, floating feet and all
    REQUIRE(placeWholeAnimal(w.m, ids[pick(ids.size())]).ok);
    w.m.mirror = round % 3 != 0;
    for (int step = 0; step < 6; ++step) {
      const Slot slot = allSlots()[pick(kSlotCount)];
      const std::string& animal = ids[pick(ids.size())];
      if (animals().part(animal, slot)) w.set(slot, animal.c_str());
    }
    INFO("round " << round);
    const EditorSnapshot before = w.m.current;
    CommandResult r = standCreature(w.m);
    const std::vector<float> feet = footHeights(w.m.current.doc);
    if (feet.empty()) {
      CHECK_FALSE(r.ok);
      CHECK(w.m.current == before);
      continue;
    }
    REQUIRE(r.ok);
    float lowest = 1e9f, highest = -1e9f;
    for (float y : feet) lowest = std::min(lowest, y), highest = std::max(highest, y);
    CHECK(std::abs(lowest) < 1e-4f);  // on the ground, none below it
    if (w.m.mirror) CHECK(highest < 2e-3f);  // mirrored feet lie in one plane: every one meets it
    EditorModel twice = w.m;  // standing again moves nothing: no foot, and no sliding along the ground
    standCreature(twice);
    const std::vector<float> again = footHeights(twice.current.doc);
    if (w.m.mirror) {  // (uneven sides stand on the plane fitted through their feet)
      for (size_t i = 0; i < feet.size(); ++i) CHECK(again[i] == Approx(feet[i]).margin(1e-4));
      CreatureState a, b;
      placeParts(animals(), w.m.current.doc, a);
      placeParts(animals(), twice.current.doc, b);
      CHECK(glm::length(centroid(*a.part(Slot::Chest)) - centroid(*b.part(Slot::Chest))) < 1e-4f);
    }
    REQUIRE(undo(w.m).ok);
    CHECK(w.m.current == before);
  }
}

TEST_CASE("A forefoot on a body that walks on two legs is a hand: the creature stands upright on its pedes",
          "[stand]") {
  Walkthrough w;
  REQUIRE(placeWholeAnimal(w.m, "human").ok);
  w.m.mirror = true;
  for (Slot s : {Slot::LtThigh, Slot::LtLowerLeg, Slot::LtPes, Slot::LtManus}) w.set(s, "dog");
  CHECK(creatureFeet(animals(), w.m.current.doc) == std::vector<Slot>{Slot::LtPes, Slot::RtPes});
  CreatureState placed;
  placeParts(animals(), w.m.current.doc, placed);
  const glm::vec3 up = glm::mat3(placed.part(Slot::Chest)->placement) * glm::vec3(0, 1, 0);
  CHECK(glm::normalize(up).y > std::cos(glm::radians(5.0f)));  // the human chest stays upright
  for (float y : footHeights(w.m.current.doc)) CHECK(std::abs(y) < 2e-3f);
}

TEST_CASE("Legs of two lengths on the two sides never tip the creature on its side", "[stand]") {
  for (const char* body : {"horse", "human"}) {
    INFO(body);
    Walkthrough w;
    REQUIRE(placeWholeAnimal(w.m, body).ok);
    for (Slot s : {Slot::LtThigh, Slot::LtLowerLeg, Slot::LtPes}) w.set(s, "cat");  // one side only
    CreatureState placed;
    placeParts(animals(), w.m.current.doc, placed);
    const glm::vec3 across = glm::normalize(glm::mat3(placed.part(Slot::Chest)->placement) * glm::vec3(1, 0, 0));
    CHECK(std::abs(across.y) < 1e-4f);  // no roll
    const std::vector<float> feet = footHeights(w.m.current.doc);
    CHECK(*std::min_element(feet.begin(), feet.end()) == Approx(0).margin(1e-4));
  }
}

TEST_CASE("Keep standing: a part that arrives keeps the creature standing as it stood", "[stand]") {
  Walkthrough w;
  REQUIRE(placeWholeAnimal(w.m, "horse").ok);
  w.m.mirror = true;
  for (Slot s : {Slot::LtUpperArm, Slot::LtForearm, Slot::LtManus}) w.set(s, "cat");  // short forelegs
  for (float y : footHeights(w.m.current.doc)) CHECK(std::abs(y) < 2e-3f);
  // Reared up by hand (turned 30 degrees nose up about the hind feet), then another head: the
  // creature stays reared, its hind feet where they were.
  const glm::mat4 rear = glm::rotate(glm::mat4(1.0f), glm::radians(-30.0f), glm::vec3(1, 0, 0));
  w.m.current = movedWhole(animals(), w.m.current, rear);
  const std::vector<float> reared = footHeights(w.m.current.doc);
  w.set(Slot::Head, "giraffe");
  const std::vector<float> after = footHeights(w.m.current.doc);
  REQUIRE(after.size() == reared.size());
  for (size_t i = 0; i < after.size(); ++i) CHECK(after[i] == Approx(reared[i]).margin(2e-3));
  w.m.autoStand = false;
  w.set(Slot::LtManus, "horse");  // without it, the other forefoot leaves the feet uneven
  const std::vector<float> uneven = footHeights(w.m.current.doc);
  CHECK(*std::max_element(uneven.begin(), uneven.end()) - *std::min_element(uneven.begin(), uneven.end()) > 0.01f);
}

TEST_CASE("Stand levels a creature tilted by hand and keeps the way it faces", "[stand]") {
  Walkthrough w;
  REQUIRE(placeWholeAnimal(w.m, "dog").ok);
  const glm::mat4 face = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
  const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(1, 0, 0.3f)) *
                         glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.4f, 0));
  const EditorSnapshot facing = movedWhole(animals(), w.m.current, face);
  w.m.current = movedWhole(animals(), facing, tilt);
  REQUIRE(standCreature(w.m).ok);
  CreatureState want, got;
  placeParts(animals(), facing.doc, want);
  placeParts(animals(), w.m.current.doc, got);
  for (const PartPlacement& p : facing.doc.parts) {
    INFO(slotName(p.slot));
    const glm::vec3 d = centroid(*got.part(p.slot)) - centroid(*want.part(p.slot));
    CHECK(std::abs(d.y) < 1e-4f);  // level and on the ground again
  }
  // Facing +X as turned (the heading is read off the tilted forward axis: a tilt about a slanted
  // axis turns that a degree or two).
  const glm::vec3 f = glm::vec3(got.part(Slot::Chest)->placement * glm::vec4(0, 0, 1, 0));
  CHECK(f.x == Approx(1).margin(1e-3));
}

namespace {

// A document as a person writes it by hand: slots and animals, no scale anywhere.
std::filesystem::path writeUnscaled(const std::string& name, const std::vector<std::pair<Slot, std::string>>& parts) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream f(file);
  f << "{ \"format\": \"beastmaster-creature\", \"version\": 1, \"library\": [\"" << BM_ASSETS_DIR << "\"],\n"
    << "  \"parts\": [\n";
  for (size_t i = 0; i < parts.size(); ++i)
    f << "    { \"slot\": \"" << slotName(parts[i].first) << "\", \"animal\": \"" << parts[i].second << "\", \"snap\": true }"
      << (i + 1 < parts.size() ? ",\n" : "\n");
  f << "  ] }\n";
  return file;
}

std::vector<std::pair<Slot, std::string>> wholeAnimal(const std::string& id) {
  std::vector<std::pair<Slot, std::string>> out;
  for (Slot s : allSlots())
    if (animals().part(id, s)) out.emplace_back(s, id);
  return out;
}

}  // namespace

TEST_CASE("A document that gives no scale opens with its parts sized to their sockets, and saves the scales",
          "[size][files]") {
  auto parts = wholeAnimal("dog");
  for (auto& [slot, animal] : parts) {
    if (slot == Slot::Head || slot == Slot::Neck) animal = "eagle";
    if (slot == Slot::Tail) animal = "crocodile";
  }
  const std::filesystem::path file = writeUnscaled("bm_unscaled_chimera.beast.json", parts);
  const io::LoadedDocument loaded = io::loadDocument(file);
  REQUIRE(loaded.withoutScale.size() == parts.size());
  const OpenedDocument opened = readDocument(file, animals());
  REQUIRE(opened.snapshot);
  const Document& doc = opened.snapshot->doc;
  for (const auto& [slot, ratio] : widthRatios(doc)) {
    INFO(slotName(slot) << " is " << ratio << " times as wide as its socket");
    CHECK(std::abs(ratio - 1) < kWidthTolerance);
  }
  CHECK(doc.find(Slot::Head)->scale == doc.find(Slot::Neck)->scale);  // the eagle's own proportions
  CHECK(doc.find(Slot::Chest)->scale == 1.0f);                       // the root keeps its size

  // Saved, every part names its scale: it reopens the same and nothing is sized again.
  const std::filesystem::path saved = std::filesystem::temp_directory_path() / "bm_unscaled_chimera_saved.beast.json";
  {
    std::ofstream f(saved);
    f << io::encodeDocument(saved, doc, {BM_ASSETS_DIR});
  }
  const io::LoadedDocument again = io::loadDocument(saved);
  CHECK(again.withoutScale.empty());
  const OpenedDocument reopened = readDocument(saved, animals());
  REQUIRE(reopened.snapshot);
  CHECK(reopened.snapshot->doc == doc);
  std::filesystem::remove(file);
  std::filesystem::remove(saved);
}

TEST_CASE("A whole animal written without scales opens exactly as built", "[size][files]") {
  for (const Animal& a : animals().animals) {
    INFO(a.info.id);
    const std::filesystem::path file = writeUnscaled("bm_unscaled_" + a.info.id + ".beast.json", wholeAnimal(a.info.id));
    const OpenedDocument opened = readDocument(file, animals());
    REQUIRE(opened.snapshot);
    for (const PartPlacement& p : opened.snapshot->doc.parts) CHECK(p.scale == 1.0f);
    std::filesystem::remove(file);
  }
}
