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

#include "io/library.h"

namespace bm::apptest {
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "bm_app_test_XXXXXX").string();
    char* p = ::mkdtemp(templ.data());
    REQUIRE(p != nullptr);
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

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

inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bm::apptest
