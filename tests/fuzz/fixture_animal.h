// The small fixture animal (tests/data/animals/fixture_box), loaded once per fuzzing process:
// the meshes a fuzzed sidecar is joined with, and the library a fuzzed document evaluates on.
#pragma once

#include <cstdio>
#include <cstdlib>

#include "io/library.h"
#include "tests/fuzz/fuzz_support.h"

namespace bm::fuzz {

inline const io::LoadedLibrary& fixtureLibrary() {
  static const io::LoadedLibrary lib = [] {
    io::LoadedLibrary l = io::loadLibrary({testData() / "animals" / "fixture_box"});
    if (io::hasErrors(l.problems) || !l.library.find("fixture_box")) {
      std::fprintf(stderr, "bm fuzz: the fixture animal does not load: %s\n",
                   l.problems.empty() ? "not found" : l.problems.front().str().c_str());
      std::abort();
    }
    return l;
  }();
  return lib;
}

inline const Animal& fixtureAnimal() { return *fixtureLibrary().library.find("fixture_box"); }

}  // namespace bm::fuzz
