// Helpers for the editor's headless tests: a temporary folder and a two-animal library made of
// the committed fixture_box and a copy of it ("fixture_two", without a tail) so that switching
// animals and missing parts can be tested.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/common/temp_dir.h"

#include "app/editor/model/editor_model.h"
#include "io/library.h"

namespace bm::apptest {
namespace fs = std::filesystem;

using testutil::TempDir;

inline fs::path fixtureDir() { return fs::path(BM_TEST_DATA) / "animals" / "fixture_box"; }

// Loads fixture_box and fixture_two (copied into `tmp`); REQUIREs both loaded.
inline io::LoadedLibrary twoAnimalLibrary(const TempDir& tmp) {
  fs::path two = tmp.path / "lib" / "fixture_two";
  fs::create_directories(two);
  for (const auto& e : fs::directory_iterator(fixtureDir()))
    if (e.path().filename().string().rfind("Tail.", 0) != 0) fs::copy_file(e.path(), two / e.path().filename());
  io::LoadedLibrary lib = io::loadLibrary({fixtureDir(), tmp.path / "lib"});
  REQUIRE(lib.library.find("fixture_box"));
  REQUIRE(lib.library.find("fixture_two"));
  return lib;
}

// An editor model on the two-animal library, with snap to socket and standing off so that
// placements are exactly what a test sets.
struct ModelFixture {
  TempDir tmp;
  io::LoadedLibrary lib = twoAnimalLibrary(tmp);
  app::EditorModel m;
  ModelFixture() {
    m.library = &lib.library;
    m.snapToSocket = false;
    m.autoStand = false;
  }
};

inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bm::apptest
