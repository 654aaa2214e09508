// All-or-nothing writes (contract in atomic_file.h).
#include "io/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace bm::io {
namespace fs = std::filesystem;
namespace {

constexpr const char* kJournalPrefix = ".beastmaster.";
constexpr const char* kJournalSuffix = ".journal";
constexpr const char* kJournalEnd = "end";  // last line: a journal without it was cut short

std::string errnoText() { return std::strerror(errno); }

std::string uniqueTag() {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  char buf[48];
  std::snprintf(buf, sizeof buf, "%ld-%016llx", static_cast<long>(::getpid()),
                static_cast<unsigned long long>(rng()));
  return buf;
}

fs::path folderOf(const fs::path& target) {
  fs::path dir = target.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// Whether `p` is `dir` or lies under it (both weakly canonical).
bool isWithin(const fs::path& p, const fs::path& dir) {
  auto q = p.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++q) {
    if (d->empty()) continue;  // trailing separator
    if (q == p.end() || *q != *d) return false;
  }
  return true;
}

bool processIsGone(long pid) { return pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH); }

bool olderThanStaleAge(const fs::path& p) {
  struct stat st;
  if (::lstat(p.c_str(), &st) != 0) return false;
  return std::difftime(std::time(nullptr), st.st_mtime) > kStaleTemporarySeconds;
}

// "<pid>-<16 hex>" -> pid; "<16 hex>" (earlier builds) -> 0; anything else -> -1.
long tagPid(const std::string& tag) {
  auto isHex16 = [](const std::string& s) {
    return s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
  };
  size_t dash = tag.find('-');
  if (dash == std::string::npos) return isHex16(tag) ? 0 : -1;
  std::string pid = tag.substr(0, dash);
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  return isHex16(tag.substr(dash + 1)) ? std::stol(pid) : -1;
}

// Absolute first: weakly_canonical keeps a relative path relative when no part of it exists yet,
// so "a.obj" (new) and "b.glb" (existing) would name one folder two ways.
fs::path canonicalPath(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  fs::path c = fs::weakly_canonical(ec ? p : a, ec);
  return ec ? a : c;
}

// The tag of one of our temporaries or journals ("" when the name is not ours).
std::string ourTag(const std::string& name, bool& journal) {
  journal = name.rfind(kJournalPrefix, 0) == 0 && name.size() > std::strlen(kJournalPrefix) + std::strlen(kJournalSuffix) &&
            name.compare(name.size() - std::strlen(kJournalSuffix), std::string::npos, kJournalSuffix) == 0;
  if (journal)
    return name.substr(std::strlen(kJournalPrefix),
                       name.size() - std::strlen(kJournalPrefix) - std::strlen(kJournalSuffix));
  if (name.size() < 6 || name[0] != '.' || name.compare(name.size() - 4, 4, ".tmp") != 0) return {};
  size_t dot = name.rfind('.', name.size() - 5);
  if (dot == std::string::npos || dot == 0) return {};
  return name.substr(dot + 1, name.size() - 4 - dot - 1);
}

bool isStale(const fs::path& p, long pid) { return (pid > 0 && processIsGone(pid)) || olderThanStaleAge(p); }

void syncFolder(const fs::path& dir) {
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

// Writes `bytes` to the new file `path` with `mode`, synced; on failure removes it.
std::string writeNewFile(const fs::path& path, std::string_view bytes, mode_t mode) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return "cannot create a file in its folder: " + errnoText();
  std::string why;
  for (const char* p = bytes.data(); why.empty() && p < bytes.data() + bytes.size();) {
    ssize_t n = ::write(fd, p, static_cast<size_t>(bytes.data() + bytes.size() - p));
    if (n < 0 && errno != EINTR) why = "write failed (" + errnoText() + ")";
    if (n > 0) p += n;
  }
  if (why.empty() && ::fchmod(fd, mode) != 0) why = "cannot set its mode (" + errnoText() + ")";
  if (why.empty() && ::fsync(fd) != 0) why = "flush to disk failed (" + errnoText() + ")";
  if (::close(fd) != 0 && why.empty()) why = "close failed (" + errnoText() + ")";
  if (!why.empty()) ::unlink(path.c_str());
  return why;
}

// The mode a replacement gets: the replaced file's, else what a new file would get.
mode_t modeFor(const fs::path& target) {
  struct stat st;
  if (::stat(target.c_str(), &st) == 0) return st.st_mode & 07777;
  mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Finishes the renames a journal lists; false when it is incomplete (cut short while written).
bool replayJournal(const fs::path& journal, std::vector<fs::path>& journalCopies, int& done) {
  std::ifstream in(journal);
  std::vector<std::pair<fs::path, fs::path>> renames;
  std::string line;
  bool complete = false;
  while (std::getline(in, line)) {
    if (line == kJournalEnd) {
      complete = true;
      break;
    }
    size_t tab = line.find('\t');
    if (tab == std::string::npos) return false;
    renames.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  if (!complete) return false;
  std::error_code ec;
  for (const auto& [tmp, target] : renames) {
    if (fs::is_regular_file(fs::symlink_status(tmp, ec)) && ::rename(tmp.c_str(), target.c_str()) == 0) ++done;
    journalCopies.push_back(folderOf(target) / journal.filename());
  }
  return true;
}

}  // namespace

int cleanStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> journals, temps;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    bool journal = false;
    std::string tag = ourTag(e.path().filename().string(), journal);
    long pid = tag.empty() ? -1 : tagPid(tag);
    if (pid < 0 || !isStale(e.path(), pid)) continue;
    (journal ? journals : temps).push_back(e.path());
  }
  int done = 0;
  for (const fs::path& j : journals) {
    std::vector<fs::path> copies{j};
    replayJournal(j, copies, done);
    for (const fs::path& c : copies) done += fs::remove(c, ec) ? 1 : 0;
  }
  for (const fs::path& t : temps) done += fs::remove(t, ec) ? 1 : 0;
  if (done > 0) syncFolder(dir);
  return done;
}

void OutputSet::protect(const fs::path& input, std::string what) {
  protected_.push_back({canonicalPath(input), std::move(what)});
}

std::string OutputSet::check(const fs::path& target) const {
  const std::string name = target.string();
  if (target.empty() || target.filename().empty() || target.filename() == "." || target.filename() == "..")
    return name + ": no file name given";
  std::error_code ec;
  fs::path dir = folderOf(target);
  if (!fs::is_directory(dir, ec)) return name + ": folder '" + dir.string() + "' does not exist";
  if (::access(dir.c_str(), W_OK) != 0) return name + ": folder '" + dir.string() + "' is not writable";
  fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) return name + ": is a folder, not a file";
  if (fs::exists(st) && !fs::is_regular_file(st))
    return name + ": exists and is not a regular file (a FIFO, socket or device); not replaced";
  if (fs::exists(st) && (static_cast<unsigned>(st.permissions()) & 0222) == 0)
    return name + ": is read-only; not replaced (make it writable to allow it)";
  fs::path canon = canonicalPath(target);
  for (const Protected& p : protected_) {
    bool same = isWithin(canon, p.path) || (fs::exists(st) && fs::equivalent(target, p.path, ec));
    if (same)
      return name + ": is " + p.what + " ('" + p.path.string() + "'), which this command reads; not overwritten";
  }
  return {};
}

void OutputSet::add(fs::path target, std::string bytes) { files_.push_back({std::move(target), std::move(bytes)}); }

WriteResult OutputSet::commit() {
  auto fail = [](const fs::path& f, const std::string& what) { return WriteResult{false, f.string() + ": " + what}; };
  std::vector<fs::path> canon, dirs;
  for (const Pending& p : files_) {
    if (std::string why = check(p.target); !why.empty()) return {false, why};
    std::error_code ec;
    fs::path c = canonicalPath(p.target);
    if (std::find(canon.begin(), canon.end(), c) != canon.end()) return fail(p.target, "named twice as an output");
    canon.push_back(c);
    fs::path d = folderOf(c);
    if (std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
  }
  for (const fs::path& d : dirs) cleanStaleTemporaries(d);

  const std::string tag = uniqueTag();
  std::vector<fs::path> temps;
  auto removeTemps = [&] {
    for (const fs::path& t : temps) ::unlink(t.c_str());
  };
  for (size_t i = 0; i < files_.size(); ++i) {
    fs::path tmp = folderOf(canon[i]) / ("." + canon[i].filename().string() + "." + tag + ".tmp");
    if (std::string why = writeNewFile(tmp, files_[i].bytes, modeFor(canon[i])); !why.empty()) {
      removeTemps();
      return fail(files_[i].target, why + "; nothing was written");
    }
    temps.push_back(tmp);
  }
  // Several files: a journal in each folder lets the next run finish renames a kill interrupted.
  std::vector<fs::path> journals;
  if (files_.size() > 1) {
    std::string text;
    for (size_t i = 0; i < files_.size(); ++i) text += temps[i].string() + "\t" + canon[i].string() + "\n";
    text += std::string(kJournalEnd) + "\n";
    for (const fs::path& d : dirs) {
      fs::path j = d / (kJournalPrefix + tag + kJournalSuffix);
      if (std::string why = writeNewFile(j, text, 0600); !why.empty()) {
        for (const fs::path& w : journals) ::unlink(w.c_str());
        removeTemps();
        return fail(j, why + "; nothing was written");
      }
      journals.push_back(j);
    }
    for (const fs::path& d : dirs) syncFolder(d);
  }
  std::string replaced;
  for (size_t i = 0; i < files_.size(); ++i) {
    if (::rename(temps[i].c_str(), canon[i].c_str()) != 0) {
      std::string why = errnoText();
      for (size_t k = i; k < temps.size(); ++k) ::unlink(temps[k].c_str());
      for (const fs::path& j : journals) ::unlink(j.c_str());
      return fail(files_[i].target, "rename failed (" + why + ")" +
                                        (replaced.empty() ? "; nothing was replaced" : "; already replaced: " + replaced));
    }
    replaced += (replaced.empty() ? "" : ", ") + files_[i].target.string();
  }
  for (const fs::path& d : dirs) syncFolder(d);  // make the renames durable before the journal goes
  for (const fs::path& j : journals) ::unlink(j.c_str());
  return {};
}

WriteResult writeFileAtomic(const fs::path& target, std::string_view bytes) {
  OutputSet set;
  set.add(target, std::string(bytes));
  return set.commit();
}

}  // namespace bm::io
