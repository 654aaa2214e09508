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

#include <unistd.h>

#include "engine/anatomy.h"

namespace bm::fuzz {

// The scratch folder of this process, bm_fuzz_<pid>, removed at a normal exit. A crash (the
// point of fuzzing) skips that, so each new process first removes the folders of processes that
// are gone. Aborts (a harness bug, not a finding) when the folder cannot be made.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    const std::string prefix = "bm_fuzz_";
    for (const auto& e : fs::directory_iterator(base, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) continue;
      const std::string pid = name.substr(prefix.size());
      if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (!fs::exists(fs::path("/proc") / pid, ec)) fs::remove_all(e.path(), ec);
    }
    static fs::path made = base / (prefix + std::to_string(::getpid()));
    fs::remove_all(made, ec);
    if (!fs::create_directory(made, ec)) {
      std::fprintf(stderr, "bm fuzz: cannot make the scratch folder %s (%s)\n", made.string().c_str(),
                   ec.message().c_str());
      std::abort();
    }
    std::atexit([] {
      std::error_code e;
      fs::remove_all(made, e);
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
