// Issue 11, items 2 and 3: writes are all or nothing per command, keep the mode of what they
// replace, never replace an input, and clean up the temporaries a killed run left behind.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ctime>
#include <utime.h>

#include "io/atomic_file.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

namespace {

unsigned modeOf(const fs::path& p) {
  struct stat st;
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

// A pid that ran and is gone: a child that exited and was reaped.
long deadPid() {
  pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  REQUIRE(child > 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void makeOld(const fs::path& p) {
  struct utimbuf t;
  t.actime = t.modtime = std::time(nullptr) - io::kStaleTemporarySeconds - 60;
  REQUIRE(::utime(p.c_str(), &t) == 0);
}

std::vector<std::string> hiddenFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("a replaced file keeps its mode", "[io][write]") {
  TempDir tmp;
  fs::path f = tmp.path / "private.json";
  writeText(f, "old");
  REQUIRE(::chmod(f.c_str(), 0600) == 0);
  REQUIRE(io::writeFileAtomic(f, "new").ok);
  REQUIRE(readText(f) == "new");
  REQUIRE(modeOf(f) == 0600);
  REQUIRE(::chmod(f.c_str(), 0640) == 0);
  REQUIRE(io::writeFileAtomic(f, "newer").ok);
  REQUIRE(modeOf(f) == 0640);
}

TEST_CASE("a read-only file, a FIFO and a folder are not replaced", "[io][write]") {
  TempDir tmp;
  fs::path ro = tmp.path / "frozen.json";
  writeText(ro, "keep");
  REQUIRE(::chmod(ro.c_str(), 0444) == 0);
  io::WriteResult w = io::writeFileAtomic(ro, "new");
  REQUIRE_FALSE(w.ok);
  REQUIRE(w.error.find("frozen.json: is read-only") != std::string::npos);
  REQUIRE(readText(ro) == "keep");

  fs::path fifo = tmp.path / "pipe.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  w = io::writeFileAtomic(fifo, "new");
  REQUIRE_FALSE(w.ok);
  REQUIRE(w.error.find("not a regular file") != std::string::npos);

  fs::create_directory(tmp.path / "dir.json");
  REQUIRE_FALSE(io::writeFileAtomic(tmp.path / "dir.json", "x").ok);
  REQUIRE(hiddenFiles(tmp.path).empty());
}

TEST_CASE("an output set with one bad target writes none of its files", "[io][write]") {
  TempDir tmp;
  fs::path a = tmp.path / "a.obj", b = tmp.path / "b.glb";
  writeText(a, "old a");
  io::OutputSet set;
  set.add(a, "new a");
  set.add(b, "new b");
  set.add(tmp.path / "nodir" / "c.stl", "new c");
  io::WriteResult w = set.commit();
  REQUIRE_FALSE(w.ok);
  REQUIRE(w.error.find("nodir/c.stl: folder") != std::string::npos);
  REQUIRE(readText(a) == "old a");
  REQUIRE_FALSE(fs::exists(b));
  REQUIRE(hiddenFiles(tmp.path).empty());
}

TEST_CASE("an output set writes every file and leaves no temporary or journal", "[io][write]") {
  TempDir tmp;
  fs::create_directory(tmp.path / "other");
  io::OutputSet set;
  set.add(tmp.path / "a.obj", "A");
  set.add(tmp.path / "other" / "b.glb", "B");
  REQUIRE(set.commit().ok);
  REQUIRE(readText(tmp.path / "a.obj") == "A");
  REQUIRE(readText(tmp.path / "other" / "b.glb") == "B");
  REQUIRE(hiddenFiles(tmp.path).empty());
  REQUIRE(hiddenFiles(tmp.path / "other").empty());
}

TEST_CASE("relative outputs in the current folder, some new and some replaced, are one folder", "[io][write]") {
  // weakly_canonical keeps a new relative name relative: "a.obj" (new) and "b.glb" (existing)
  // named the folder two ways, and the second journal of the same set already existed.
  TempDir tmp;
  const fs::path was = fs::current_path();
  fs::current_path(tmp.path);
  writeText(tmp.path / "b.glb", "old");
  io::OutputSet set;
  set.add("a.obj", "A");
  set.add("a.mtl", "M");
  set.add("b.glb", "B");
  const io::WriteResult r = set.commit();
  fs::current_path(was);
  INFO(r.error);
  REQUIRE(r.ok);
  CHECK(readText(tmp.path / "a.obj") == "A");
  CHECK(readText(tmp.path / "b.glb") == "B");
  CHECK(hiddenFiles(tmp.path).empty());
}

TEST_CASE("the same output named twice is refused", "[io][write]") {
  TempDir tmp;
  io::OutputSet set;
  set.add(tmp.path / "a.obj", "A");
  set.add(tmp.path / "." / "a.obj", "B");
  io::WriteResult w = set.commit();
  REQUIRE_FALSE(w.ok);
  REQUIRE(w.error.find("named twice") != std::string::npos);
  REQUIRE_FALSE(fs::exists(tmp.path / "a.obj"));
}

TEST_CASE("an output that is an input, or lies in an input folder, is refused", "[io][write]") {
  TempDir tmp;
  fs::path doc = tmp.path / "c.beast.json", lib = tmp.path / "animals";
  writeText(doc, "document");
  fs::create_directories(lib / "dog");
  writeText(lib / "dog" / "Head.json", "head");
  fs::create_symlink(doc, tmp.path / "link.png");
  io::OutputSet set;
  set.protect(doc, "the creature document");
  set.protect(lib, "in the animal library folder");
  REQUIRE(set.check(doc).find("is the creature document") != std::string::npos);
  REQUIRE(set.check(tmp.path / "animals" / ".." / "c.beast.json").find("creature document") != std::string::npos);
  REQUIRE(set.check(tmp.path / "link.png").find("creature document") != std::string::npos);
  REQUIRE(set.check(lib / "dog" / "Head.json").find("is in the animal library folder") != std::string::npos);
  fs::create_directories(lib / "cat");
  REQUIRE(set.check(lib / "cat" / "Head.glb").find("library") != std::string::npos);  // a new file there too
  REQUIRE(set.check(tmp.path / "c.beast.json.png").empty());
  REQUIRE(set.check(tmp.path / "animals.png").empty());
  set.add(lib / "dog" / "Head.json", "png bytes");
  REQUIRE_FALSE(set.commit().ok);
  REQUIRE(readText(lib / "dog" / "Head.json") == "head");
}

TEST_CASE("stale temporaries of dead or long-gone runs are cleaned on the next write", "[io][write]") {
  TempDir tmp;
  long dead = deadPid();
  fs::path deadTemp = tmp.path / (".a.obj." + std::to_string(dead) + "-0123456789abcdef.tmp");
  fs::path liveTemp = tmp.path / (".a.obj." + std::to_string(::getpid()) + "-0123456789abcdef.tmp");
  fs::path oldStyle = tmp.path / ".b.glb.fedcba9876543210.tmp";  // earlier builds: no pid
  fs::path freshOldStyle = tmp.path / ".c.glb.fedcba9876543211.tmp";
  fs::path notOurs = tmp.path / ".notes.tmp";
  for (const fs::path& p : {deadTemp, liveTemp, oldStyle, freshOldStyle, notOurs}) writeText(p, "partial");
  makeOld(oldStyle);
  makeOld(notOurs);
  REQUIRE(io::writeFileAtomic(tmp.path / "x.json", "x").ok);
  CHECK_FALSE(fs::exists(deadTemp));
  CHECK_FALSE(fs::exists(oldStyle));
  CHECK(fs::exists(liveTemp));       // a running process may still rename it
  CHECK(fs::exists(freshOldStyle));  // no pid: only age makes it stale
  CHECK(fs::exists(notOurs));        // not our pattern
}

TEST_CASE("a journal left by a run killed during its renames is finished on the next write", "[io][write]") {
  TempDir tmp;
  fs::create_directory(tmp.path / "b");
  long dead = deadPid();
  std::string tag = std::to_string(dead) + "-00000000000000aa";
  fs::path a = tmp.path / "a.obj", b = tmp.path / "b" / "b.glb";
  writeText(a, "new a");  // renamed before the kill
  writeText(b, "old b");
  fs::path tb = tmp.path / "b" / (".b.glb." + tag + ".tmp");
  writeText(tb, "new b");
  std::string journal = (tmp.path / (".a.obj." + tag + ".tmp")).string() + "\t" + a.string() + "\n" + tb.string() +
                        "\t" + b.string() + "\nend\n";
  writeText(tmp.path / (".beastmaster." + tag + ".journal"), journal);
  writeText(tmp.path / "b" / (".beastmaster." + tag + ".journal"), journal);
  REQUIRE(io::cleanStaleTemporaries(tmp.path) > 0);
  REQUIRE(readText(b) == "new b");  // all new
  REQUIRE(readText(a) == "new a");
  REQUIRE(hiddenFiles(tmp.path).empty());
  REQUIRE(hiddenFiles(tmp.path / "b").empty());
}

TEST_CASE("a journal cut short while it was written leaves the old outputs", "[io][write]") {
  TempDir tmp;
  std::string tag = std::to_string(deadPid()) + "-00000000000000bb";
  fs::path a = tmp.path / "a.obj";
  writeText(a, "old a");
  fs::path ta = tmp.path / (".a.obj." + tag + ".tmp");
  writeText(ta, "new a");
  writeText(tmp.path / (".beastmaster." + tag + ".journal"), ta.string() + "\t" + a.string() + "\n");  // no "end"
  io::cleanStaleTemporaries(tmp.path);
  REQUIRE(readText(a) == "old a");
  REQUIRE(hiddenFiles(tmp.path).empty());
}
