// What the libFuzzer targets share (docs/robustness.md). The loaders read files, so each input is
// written to a file in a private scratch folder (in /dev/shm when it exists: no disk traffic)
// and handed to the loader exactly as the program would; nothing under test is changed for it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "engine/anatomy.h"

namespace bm::fuzz {

// The scratch folder of this process, removed at exit. Aborts (a harness bug, not a finding)
// when it cannot be made.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                                                : std::filesystem::temp_directory_path();
    std::string templ = (base / "bm_fuzz_XXXXXX").string();
    if (!::mkdtemp(templ.data())) {
      std::perror("bm fuzz: cannot make a scratch folder");
      std::abort();
    }
    static std::filesystem::path made = templ;
    std::atexit([] {
      std::error_code e;
      std::filesystem::remove_all(made, e);
    });
    return made;
  }();
  return dir;
}

// Writes the input to `name` inside folder `dir` (replacing it) and returns its path.
inline std::filesystem::path writeInput(const std::filesystem::path& dir, const std::string& name,
                                        const std::uint8_t* data, std::size_t size) {
  std::filesystem::path p = dir / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "bm fuzz: cannot write %s\n", p.string().c_str());
    std::abort();
  }
  return p;
}

// The slot a part file is about, without a file name to tell: the first slot name that appears
// quoted in the input (a sidecar's "slot", a glTF's root node name), so that seeds taken from any
// animal keep their own slot; Chest when none does. A name counts when a quote or a slash follows
// it ("Neck" or the glTF node "Neck/skin").
inline Slot slotOfInput(std::string_view text) {
  std::optional<Slot> best;
  std::size_t bestAt = std::string_view::npos;
  for (Slot s : allSlots()) {
    std::string quoted = "\"" + std::string(slotName(s));
    for (std::size_t at = text.find(quoted); at != std::string_view::npos; at = text.find(quoted, at + 1)) {
      std::size_t end = at + quoted.size();
      if (end < text.size() && text[end] != '"' && text[end] != '/') continue;
      if (at < bestAt) {
        bestAt = at;
        best = s;
      }
      break;
    }
  }
  return best.value_or(Slot::Chest);
}

// The source tree's tests/data (the fixture animal), compiled in by tests/fuzz/CMakeLists.txt.
inline std::filesystem::path testData() { return BM_FUZZ_TEST_DATA; }

}  // namespace bm::fuzz
