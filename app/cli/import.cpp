// beastmaster import MODEL --id ID [--name NAME] [--map MAP.json] [--out DIR]: a rigged glTF model
// becomes a library animal (issue 16; docs/formats.md "Importing a rigged model"), written all or
// nothing into DIR/ID (default: the user library, ~/.local/share/beastmaster/animals).
#include <cstdio>
#include <string>

#include "app/cli/commands.h"
#include "engine/import/import_animal.h"
#include "io/animal_file.h"
#include "io/import_gltf.h"
#include "io/library.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: beastmaster import MODEL.glb --id ID [--name NAME] [--map MAP.json] [--out DIR]\n"
    "Makes a library animal from a rigged glTF model (one skinned mesh and its joints): joints are\n"
    "matched to the 17 slots by our rig's, Rigify's or Mixamo's names (or MAP.json), the skin is cut\n"
    "into parts at the joints, bones are made along the joint chain; MAP.json may also move cuts along\n"
    "their limbs by edge loops (its \"cuts\", as the editor's File > Import animal does). Writes DIR/ID\n"
    "(default: the user library, $XDG_DATA_HOME/beastmaster/animals or ~/.local/share/beastmaster/animals);\n"
    "nothing is written when anything is wrong. ID is [a-z0-9_-]+ and must not be an animal already.";

struct Args {
  fs::path model, map, out;
  std::string id, name;
};

// 0: parsed; otherwise the exit code (help printed, or a usage error reported).
int parseArgs(const Words& args, Args& a) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& w = args[i];
    if (w == "-h" || w == "--help") {
      std::puts(kUsage);
      return -1;
    }
    if (w == "--id" || w == "--name" || w == "--map" || w == "--out") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "beastmaster import: %s needs a value\n", w.c_str());
        return 2;
      }
      const std::string& v = args[++i];
      if (w == "--id") a.id = v;
      else if (w == "--name") a.name = v;
      else if (w == "--map") a.map = v;
      else a.out = v;
      continue;
    }
    if (!w.empty() && w[0] == '-') {
      std::fprintf(stderr, "beastmaster import: unknown option '%s' (try 'beastmaster import --help')\n", w.c_str());
      return 2;
    }
    if (!a.model.empty()) {
      std::fprintf(stderr, "beastmaster import: one model at a time ('%s' and '%s')\n", a.model.c_str(), w.c_str());
      return 2;
    }
    a.model = w;
  }
  if (a.model.empty() || a.id.empty()) {
    std::fprintf(stderr, "beastmaster import: %s\n", a.model.empty() ? "no MODEL given" : "--id ID is required");
    return 2;
  }
  if (!io::isValidAnimalId(a.id)) {
    std::fprintf(stderr, "beastmaster import: --id '%s': an id is lower-case letters, digits, '_' and '-'\n", a.id.c_str());
    return 2;
  }
  // A name is 1 to 64 characters (docs/formats.md, animal.json).
  constexpr std::size_t kMaxNameChars = 64;
  if (a.name.size() > kMaxNameChars) {
    std::fprintf(stderr, "beastmaster import: --name: at most %zu characters\n", kMaxNameChars);
    return 2;
  }
  return 0;
}

// The id must not be an animal of any library already (the same id in two folders is an error).
bool idIsFree(const std::string& id, const fs::path& out) {
  std::error_code ec;
  auto taken = [&](const fs::path& d) { return fs::exists(d / id / "animal.json", ec); };
  for (const fs::path& d : defaultLibraryDirs()) {
    if (!taken(d)) continue;
    std::fprintf(stderr, "beastmaster import: --id '%s': %s is already an animal; choose another id\n", id.c_str(),
                 (d / id).c_str());
    return false;
  }
  if (taken(out)) {
    std::fprintf(stderr, "beastmaster import: --id '%s': %s is already an animal; choose another id\n", id.c_str(),
                 (out / id).c_str());
    return false;
  }
  return true;
}

}  // namespace

int runImport(const Words& args) {
  Args a;
  if (int rc = parseArgs(args, a); rc != 0) return rc < 0 ? 0 : rc;
  if (a.out.empty()) a.out = userLibraryDir();
  if (a.out.empty()) {
    std::fputs("beastmaster import: no user library (HOME is not set); give --out DIR\n", stderr);
    return 2;
  }
  if (!idIsFree(a.id, a.out)) return 1;
  import::ImportOptions options;
  options.id = a.id;
  options.name = a.name;
  if (!a.map.empty()) {
    io::JointMapResult m = io::readJointMap(a.map);
    if (!m.entries) {
      std::fprintf(stderr, "beastmaster import: %s\n", m.error.c_str());
      return 1;
    }
    options.map = *m.entries;
    options.cuts = m.cuts;
  }
  io::ModelReadResult read = io::readSkinnedModel(a.model);
  if (!read.model) {
    std::fprintf(stderr, "beastmaster import: %s\n", read.error.c_str());
    return 1;
  }
  const import::ImportResult r = import::importAnimal(*read.model, options);
  for (const std::string& n : r.notes) std::printf("%s: %s\n", a.model.c_str(), n.c_str());
  if (!r.animal) {
    for (const std::string& p : r.problems) std::fprintf(stderr, "beastmaster import: %s: %s\n", a.model.c_str(), p.c_str());
    std::fputs("beastmaster import: nothing written\n", stderr);
    return 1;
  }
  const io::WriteResult w = io::writeNewAnimal(*r.animal, a.out);
  if (!w) {
    std::fprintf(stderr, "beastmaster import: %s\n", w.error.c_str());
    return 1;
  }
  int bones = 0;
  for (const auto& p : r.animal->parts) bones += static_cast<int>(p->bones.size());
  std::printf("imported '%s' (%zu parts, %d bones) into %s\n", a.id.c_str(), r.animal->parts.size(), bones,
              (a.out / a.id).c_str());
  return 0;
}

}  // namespace bm::app
