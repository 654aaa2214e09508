// Issue 11: a kill -9 at any moment of the write phase of `beastmaster assemble`, of the
// editor's Save or of its autosave leaves every output set all old or all new once the next run
// has cleaned up, never a torn file, and no temporary of ours after that next run. Each trial
// puts the old outputs in place, starts the write of the new ones and kills it at one of the
// stops write_killer.h counts, spread evenly over the whole write phase; then the next run (a
// command writing another file into the same folder, or the editor starting up for the
// autosave) must leave the set whole. Release build only (label cli: it runs the executable).
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "app/editor/model/document_files.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/app/write_killer.h"
#include "tests/common/temp_dir.h"

using namespace bm;
using namespace bm::app;
namespace fs = std::filesystem;

namespace {

// Kill points per kind of write, at most: a write phase with fewer stops is killed at every one
// of them (Save: 19); a longer one (autosave: 51, assemble's four outputs: 83) at this many
// spread evenly, every second or third stop, so that two or more land between two renames. A
// trial of assemble costs its 2,600 or so stops, about 1 s on a loaded machine.
constexpr int kMaxTrials = 30;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  REQUIRE(readBytes(p) == bytes);
}

using Files = std::map<std::string, std::string>;  // file name -> bytes

std::vector<std::string> hiddenFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
  return out;
}

enum class SetState { Old, New, Mixed };

// Every file of the set is byte for byte its old or its new version (REQUIREd: a torn file is
// never acceptable); which of the three the set is.
SetState stateOf(const fs::path& dir, const Files& old, const Files& fresh) {
  int olds = 0, news = 0;
  for (const auto& [name, bytes] : old) {
    const std::string now = readBytes(dir / name);
    INFO(name << ": " << now.size() << " bytes; old " << bytes.size() << ", new " << fresh.at(name).size());
    REQUIRE((now == bytes || now == fresh.at(name)));
    (now == bytes ? olds : news) += 1;
  }
  return news == 0 ? SetState::Old : olds == 0 ? SetState::New : SetState::Mixed;
}

struct Tally {
  int trials = 0, killed = 0, tornLeftovers = 0, mixedBeforeCleanup = 0, old = 0, fresh = 0;
};

// One kind of write, at most kMaxTrials times: put `old` in `dir`, kill `write` at stops spread over its
// write phase, run `next` (which must clean up), check. `write` runs in the traced child.
Tally killTrials(const fs::path& dir, const Files& old, const Files& fresh, const std::function<void()>& write,
                 const std::function<void()>& next) {
  for (const auto& [name, bytes] : old) writeBytes(dir / name, bytes);
  const killtest::TracedRun whole = killtest::traceAndKill(write, -1);
  REQUIRE(whole.exitCode == 0);
  REQUIRE(whole.writeStops > 0);  // the write phase was found
  REQUIRE(stateOf(dir, old, fresh) == SetState::New);
  REQUIRE(hiddenFiles(dir).empty());
  Tally t;
  t.trials = std::min(kMaxTrials, whole.writeStops);
  for (int i = 0; i < t.trials; ++i) {
    for (const auto& [name, bytes] : old) writeBytes(dir / name, bytes);
    const int at = i * whole.writeStops / t.trials;
    INFO("trial " << i << ": killed at write stop " << at << " of " << whole.writeStops);
    const killtest::TracedRun run = killtest::traceAndKill(write, at);
    t.killed += run.killed ? 1 : 0;
    t.tornLeftovers += hiddenFiles(dir).empty() ? 0 : 1;
    t.mixedBeforeCleanup += stateOf(dir, old, fresh) == SetState::Mixed ? 1 : 0;
    next();
    INFO("left after the next run: " << (hiddenFiles(dir).empty() ? "" : hiddenFiles(dir).front()));
    CHECK(hiddenFiles(dir).empty());
    const SetState after = stateOf(dir, old, fresh);
    CHECK(after != SetState::Mixed);
    (after == SetState::Old ? t.old : t.fresh) += 1;
  }
  return t;
}

// The kill points reached every part of the write phase: temporaries left behind, a set caught
// between its renames, and sets that ended both old and new.
void requireSpread(const Tally& t, bool severalFiles) {
  INFO(t.trials << " trials: killed " << t.killed << ", temporaries left " << t.tornLeftovers << ", mixed before cleanup "
                 << t.mixedBeforeCleanup << ", then old " << t.old << ", new " << t.fresh);
  // A run may make a few stops fewer than the uninterrupted one the kill points were spread over
  // (the worker threads' timing still shows in the main thread's calls under load), so the last
  // kill point can fall past its end: that run ended whole, and was checked like the others.
  CHECK(t.killed * 10 >= t.trials * 9);
  CHECK(t.tornLeftovers > 0);
  CHECK(t.old > 0);
  CHECK(t.fresh > 0);
  if (severalFiles) CHECK(t.mixedBeforeCleanup > 0);
}

fs::path data() { return BM_TEST_DATA; }

// small_creature.beast.json, with its library folder made absolute, and a variant with the neck
// moved (every output differs).
void writeDocuments(const fs::path& dir, fs::path& a, fs::path& b) {
  std::string text = readBytes(data() / "documents" / "small_creature.beast.json");
  const std::string lib = "\"library\": [\"../animals\"]";
  REQUIRE(text.find(lib) != std::string::npos);
  text.replace(text.find(lib), lib.size(), "\"library\": [\"" + (data() / "animals").string() + "\"]");
  b = dir / "b.beast.json";
  writeBytes(b, text);
  const std::string neck = "\"translate\": [0, 0.1, 0.05]";
  REQUIRE(text.find(neck) != std::string::npos);
  text.replace(text.find(neck), neck.size(), "\"translate\": [0, 0.12, 0.04]");
  a = dir / "a.beast.json";
  writeBytes(a, text);
}

const std::vector<std::string> kAssembleOutputs{"c.glb", "c.obj", "c.skeleton.glb", "c.stl"};

// `beastmaster assemble DOC` writing kAssembleOutputs into `out`, output to /dev/null.
void execAssemble(const fs::path& doc, const fs::path& out, const std::vector<std::string>& only = {}) {
  const std::vector<std::string>& names = only.empty() ? kAssembleOutputs : only;
  std::vector<std::string> args{BM_BEASTMASTER_EXE, "assemble", doc.string()};
  for (const std::string& n : names) {
    const bool skeleton = n.find(".skeleton.") != std::string::npos;
    const std::string ext = fs::path(n).extension().string();
    args.push_back(skeleton ? "--skeleton" : ext == ".glb" ? "--glb" : ext == ".obj" ? "--obj" : "--stl");
    args.push_back((out / n).string());
  }
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  int null = ::open("/dev/null", O_WRONLY);
  ::dup2(null, 1);
  ::dup2(null, 2);
  ::execv(argv[0], argv.data());
  ::_exit(126);
}

int runAssemble(const fs::path& doc, const fs::path& out, const std::vector<std::string>& only = {}) {
  pid_t pid = ::fork();
  if (pid == 0) execAssemble(doc, out, only);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Files filesIn(const fs::path& dir, const std::vector<std::string>& names) {
  Files f;
  for (const std::string& n : names) f[n] = readBytes(dir / n);
  return f;
}

}  // namespace

TEST_CASE("kill -9 during assemble's writes leaves all old or all new outputs", "[cli][kill]") {
  testutil::TempDir tmp;
  fs::path a, b;
  writeDocuments(tmp.path, a, b);
  for (const char* d : {"old", "new", "out"}) fs::create_directory(tmp.path / d);
  REQUIRE(runAssemble(a, tmp.path / "old") == 0);
  REQUIRE(runAssemble(b, tmp.path / "new") == 0);
  const Files old = filesIn(tmp.path / "old", kAssembleOutputs), fresh = filesIn(tmp.path / "new", kAssembleOutputs);
  for (const std::string& n : kAssembleOutputs) REQUIRE(old.at(n) != fresh.at(n));
  const fs::path out = tmp.path / "out";
  // The next run: another assemble writing one other file into the same folder.
  auto next = [&] {
    REQUIRE(runAssemble(a, out, {"next.stl"}) == 0);
    fs::remove(out / "next.stl");
  };
  Tally t = killTrials(out, old, fresh, [&] { execAssemble(b, out); }, next);
  requireSpread(t, true);
}

namespace {
struct EditorFiles {
  testutil::TempDir tmp;
  io::LoadedLibrary lib = io::loadLibrary({data() / "animals" / "fixture_box"});
  EditorModel m;
  DocumentFile f;
  Document a, b;
  EditorFiles() {
    fs::path pa, pb;
    writeDocuments(tmp.path, pa, pb);
    a = io::loadDocument(pa).document;
    b = io::loadDocument(pb).document;
    REQUIRE(!(a == b));
    reset(m, &lib.library, EditorSnapshot{b});
  }
  // The bytes Save writes for `doc` to `file`.
  std::string saved(const Document& doc, const fs::path& file) { return io::encodeDocument(file, doc, {}); }
};
}  // namespace

TEST_CASE("kill -9 during the editor's Save leaves the old or the new document", "[cli][kill]") {
  EditorFiles x;
  const fs::path dir = x.tmp.path / "docs";
  fs::create_directory(dir);
  const fs::path file = dir / "c.beast.json";
  const Files old{{"c.beast.json", x.saved(x.a, file)}}, fresh{{"c.beast.json", x.saved(x.b, file)}};
  auto save = [&] {
    x.f.path = file;
    ::_exit(saveDocument(x.m, x.f).ok ? 0 : 1);
  };
  // The next run: Save As of another document into the same folder.
  auto next = [&] {
    DocumentFile other;
    REQUIRE(saveDocument(x.m, other, dir / "other.beast.json").ok);
    fs::remove(dir / "other.beast.json");
  };
  requireSpread(killTrials(dir, old, fresh, save, next), false);
}

TEST_CASE("kill -9 during autosave leaves the old or the new autosave, document and source together", "[cli][kill]") {
  EditorFiles x;
  Autosave as;
  as.dir = x.tmp.path / "state";
  fs::create_directory(as.dir);
  const fs::path docA = x.tmp.path / "a.beast.json", docB = x.tmp.path / "b.beast.json";
  const Files old{{"autosave.beast.json", x.saved(x.a, as.file())}, {"autosave.source", docA.string()}};
  const Files fresh{{"autosave.beast.json", x.saved(x.b, as.file())}, {"autosave.source", docB.string()}};
  auto autosave = [&] {
    x.f.path = docB;
    x.m.revision += 1;  // unsaved changes newer than the last autosave
    ::_exit(autosaveIfDue(x.m, x.f, as, 0, true).empty() ? 0 : 1);
  };
  // The next run: the editor starting up, which offers the autosave for recovery.
  auto next = [&] { REQUIRE(pendingRecovery(as)); };
  requireSpread(killTrials(as.dir, old, fresh, autosave, next), true);
}
