// An evaluated creature made of fixture_box parts, for the tests of what is written from a
// CreatureState (skeleton glTF, assembly report). The library is loaded once per process.
#pragma once

#include <memory>

#include "engine/creature/evaluate.h"
#include "io/library.h"
#include "tests/io/io_test_util.h"

namespace bm::iotest {

inline const io::LoadedLibrary& fixtureLibrary() {
  static const io::LoadedLibrary lib = io::loadLibrary({fs::path(BM_TEST_DATA) / "animals"});
  return lib;
}

// Chest, a neck raised and tilted (vertebrae get inserted), a snapped head and a shifted left
// upper arm; connections Neck -> Chest, Head -> Neck, LtUpperArm -> Chest.
inline Document fixtureCreature() {
  auto part = [](Slot s) {
    PartPlacement p;
    p.slot = s;
    p.animal = "fixture_box";
    return p;
  };
  Document d;
  PartPlacement neck = part(Slot::Neck), head = part(Slot::Head), arm = part(Slot::LtUpperArm);
  neck.translate = {0, 0.1f, 0.05f};
  neck.rotateDegrees = {-30, 0, 0};
  head.snap = true;
  arm.translate = {0.05f, -0.05f, 0};
  d.parts = {part(Slot::Chest), neck, head, arm};
  d.connections = {{Slot::Neck, Slot::Chest}, {Slot::Head, Slot::Neck}, {Slot::LtUpperArm, Slot::Chest}};
  return d;
}

inline std::shared_ptr<const CreatureState> evaluatedFixtureCreature() {
  const io::LoadedLibrary& lib = fixtureLibrary();
  REQUIRE_FALSE(io::hasErrors(lib.problems));
  Evaluation ev = evaluate(lib.library, fixtureCreature());
  REQUIRE(ev.problems.empty());
  REQUIRE(ev.state);
  return ev.state;
}

}  // namespace bm::iotest
