// Helpers for the io tests: temporary folders, the committed fixture, file edits, and a
// matcher for problems that names what it looked for.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/common/temp_dir.h"
#include <nlohmann/json.hpp>

#include "io/problem.h"

namespace bm::iotest {

namespace fs = std::filesystem;

inline fs::path fixtureDir() { return fs::path(BM_TEST_DATA) / "animals" / "fixture_box"; }

using testutil::TempDir;

inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
  REQUIRE(out.good());
}

// A copy of the committed fixture in `tmp`/fixture_box.
inline fs::path copyFixture(const TempDir& tmp, const std::string& id = "fixture_box") {
  fs::path dst = tmp.path / id;
  fs::copy(fixtureDir(), dst, fs::copy_options::recursive);
  return dst;
}

using Json = nlohmann::ordered_json;

inline Json readJson(const fs::path& p) { return Json::parse(readText(p)); }
inline void writeJson(const fs::path& p, const Json& j) { writeText(p, j.dump(2)); }

// A binary glTF split into its JSON and BIN chunks, and put back together.
struct Glb {
  Json json;
  std::string bin;

  static Glb read(const fs::path& p) {
    std::string b = readText(p);
    REQUIRE(b.size() >= 20);
    auto u32 = [&](size_t at) {
      return std::uint32_t(std::uint8_t(b[at])) | std::uint32_t(std::uint8_t(b[at + 1])) << 8 |
             std::uint32_t(std::uint8_t(b[at + 2])) << 16 | std::uint32_t(std::uint8_t(b[at + 3])) << 24;
    };
    Glb g;
    std::uint32_t jl = u32(12);
    g.json = Json::parse(b.substr(20, jl));
    size_t at = 20 + jl;
    if (at + 8 <= b.size()) g.bin = b.substr(at + 8, u32(at));
    return g;
  }

  void write(const fs::path& p) const {
    std::string j = json.dump();
    while (j.size() % 4) j += ' ';
    std::string bb = bin;
    while (bb.size() % 4) bb += '\0';
    auto put = [](std::string& s, std::uint32_t v) {
      for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xff);
    };
    std::string out = "glTF";
    put(out, 2);
    put(out, static_cast<std::uint32_t>(12 + 8 + j.size() + (bb.empty() ? 0 : 8 + bb.size())));
    put(out, static_cast<std::uint32_t>(j.size()));
    out += "JSON";
    out += j;
    if (!bb.empty()) {
      put(out, static_cast<std::uint32_t>(bb.size()));
      out += std::string("BIN\0", 4);
      out += bb;
    }
    writeText(p, out);
  }
};

inline std::string dump(const io::Problems& ps) {
  std::string s;
  for (const io::Problem& p : ps) s += p.str() + "\n";
  return s.empty() ? "(no problems)\n" : s;
}

// Whether an error names a file ending in `fileSuffix`, exactly `field`, and a message that
// contains `words`.
inline bool hasError(const io::Problems& ps, const std::string& fileSuffix, const std::string& field,
                     const std::string& words) {
  for (const io::Problem& p : ps) {
    bool fileOk = p.file.size() >= fileSuffix.size() &&
                  p.file.compare(p.file.size() - fileSuffix.size(), fileSuffix.size(), fileSuffix) == 0;
    if (p.severity == io::Problem::Severity::Error && fileOk && p.field == field &&
        p.message.find(words) != std::string::npos)
      return true;
  }
  return false;
}

inline bool hasErrorIn(const io::Problems& ps, const std::string& fileSuffix) {
  for (const io::Problem& p : ps)
    if (p.severity == io::Problem::Severity::Error && p.file.size() >= fileSuffix.size() &&
        p.file.compare(p.file.size() - fileSuffix.size(), fileSuffix.size(), fileSuffix) == 0)
      return true;
  return false;
}

#define REQUIRE_ERROR(problems, file, field, words)                                        \
  do {                                                                                     \
    INFO("looking for " << (file) << ": " << (field) << ": ..." << (words) << "...\n"      \
                        << "found:\n" << bm::iotest::dump(problems));                      \
    REQUIRE(bm::iotest::hasError((problems), (file), (field), (words)));                   \
  } while (0)

}  // namespace bm::iotest
