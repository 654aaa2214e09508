// Atomic file writing: every file the program writes goes through here (docs/formats.md,
// "Writing files"). The bytes go to a temporary file in the target's folder, are flushed and
// fsync'ed, then renamed over the target. On any failure the temporary is removed and the
// previous file, if any, is untouched.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace bm::io {

struct WriteResult {
  bool ok = true;
  std::string error;  // names the file and what failed
  explicit operator bool() const { return ok; }
};

WriteResult writeFileAtomic(const std::filesystem::path& target, std::string_view bytes);

}  // namespace bm::io
