// Writing files all or nothing: every file the program writes goes through here
// (docs/formats.md, "Writing files").
//
// An OutputSet is one command's outputs. Before anything is written, every target is checked:
// its folder exists, it is not a folder, a FIFO or another non-regular file, it is writable, and
// it is none of the command's inputs (`protect`). Then every file goes to a temporary beside its
// target (flushed and fsync'ed, with the mode of the file it replaces), and only when all are
// complete are they renamed over their targets together. Any failure before the renames removes
// the temporaries and leaves every target as it was.
//
// A process killed while writing leaves temporaries named `.NAME.<pid>-<16 hex>.tmp`; one killed
// during the renames also leaves a journal `.beastmaster.<pid>-<16 hex>.journal` in each output
// folder. The next commit into such a folder first cleans up (cleanStaleTemporaries): a journal
// of a dead process has its renames finished (all new outputs), then temporaries of dead
// processes are removed (all old outputs).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bm::io {

struct WriteResult {
  bool ok = true;
  std::string error;  // names the file and what failed
  explicit operator bool() const { return ok; }
};

// A temporary of ours older than this is stale even if its pid runs again (pid reuse): no write
// of ours takes minutes.
inline constexpr int kStaleTemporarySeconds = 10 * 60;

class OutputSet {
 public:
  // A file or folder that no output may replace (a folder: nothing under it); `what` names it
  // in the message, e.g. "the document" or "the animal library folder".
  void protect(const std::filesystem::path& input, std::string what);

  // Why `target` cannot be written, naming it; empty when it can. Touches nothing.
  std::string check(const std::filesystem::path& target) const;

  // Queues `bytes` for `target` (checked again at commit).
  void add(std::filesystem::path target, std::string bytes);

  // Checks every target (and that none is named twice), cleans stale temporaries in their
  // folders, writes the temporaries and renames them all. On failure nothing was replaced,
  // except when a rename itself fails midway, which the error then says.
  WriteResult commit();

  std::size_t size() const { return files_.size(); }

 private:
  struct Protected {
    std::filesystem::path path;  // weakly canonical
    std::string what;
  };
  struct Pending {
    std::filesystem::path target;
    std::string bytes;
  };
  std::vector<Protected> protected_;
  std::vector<Pending> files_;
};

// One file through an OutputSet: the same checks, mode kept, stale temporaries cleaned.
WriteResult writeFileAtomic(const std::filesystem::path& target, std::string_view bytes);

// In `dir`: finishes the renames of journals left by dead processes, then removes our temporaries
// (`.NAME.<pid>-<hex>.tmp` of a dead pid, or any of ours older than kStaleTemporarySeconds,
// including the `.NAME.<16 hex>.tmp` of earlier builds). Returns how many files it removed or
// renamed into place.
int cleanStaleTemporaries(const std::filesystem::path& dir);

}  // namespace bm::io
