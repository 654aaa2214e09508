// A temporary folder for a test, removed with everything in it when the test ends. Shared by
// the io and app tests.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <catch2/catch.hpp>

namespace bm::testutil {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const char* prefix = "bm_test") {
    std::string templ = (std::filesystem::temp_directory_path() / (std::string(prefix) + "_XXXXXX")).string();
    char* p = ::mkdtemp(templ.data());
    REQUIRE(p != nullptr);
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace bm::testutil
