#include "io/library.h"

#include <algorithm>
#include <set>

#include "engine/validate.h"
#include "io/animal_file.h"
#include "io/part_gltf.h"
#include "io/part_sidecar.h"

namespace bm::io {
namespace fs = std::filesystem;
namespace {

Problem error(const fs::path& file, std::string field, std::string message) {
  return {Problem::Severity::Error, file.string(), std::move(field), std::move(message)};
}

struct PartFiles {
  fs::path mesh;     // <Slot>.glb or <Slot>.gltf
  fs::path sidecar;  // <Slot>.json
};

// Reads both files of one part and joins them; nullptr when either cannot be used.
std::shared_ptr<PartAsset> readPart(const fs::path& dir, const std::string& id, Slot slot, const PartFiles& files,
                                    Problems& problems) {
  PartGeometry geo;
  PartSidecar side;
  bool meshOk = readPartGeometry(files.mesh, dir, slot, geo, problems);
  bool sideOk = readPartSidecar(files.sidecar, slot, side, problems);
  if (!meshOk || !sideOk) return nullptr;

  auto part = std::make_shared<PartAsset>();
  part->animal = id;
  part->slot = slot;
  part->skin = std::move(geo.skin);
  part->locators = std::move(geo.locators);
  part->borders = std::move(side.borders);
  part->connections = std::move(side.connections);
  bool ok = true;
  const std::string slotStr(slotName(slot));
  std::set<std::string> inMesh;
  for (Bone& b : geo.bones) {
    inMesh.insert(b.name);
    auto it = std::find_if(side.bones.begin(), side.bones.end(), [&](const Bone& s) { return s.name == b.name; });
    if (it == side.bones.end()) {
      problems.push_back(error(files.sidecar, "bones." + b.name,
                               "missing; " + files.mesh.filename().string() + " has the bone node '" + slotStr +
                                   "/bone/" + b.name + "'"));
      ok = false;
      continue;
    }
    b.joints = std::move(it->joints);
    b.binding = std::move(it->binding);
    b.jointDiameters = std::move(it->jointDiameters);
    b.targets = std::move(it->targets);
    part->bones.push_back(std::move(b));
  }
  for (const Bone& s : side.bones)
    if (!inMesh.count(s.name)) {
      problems.push_back(error(files.sidecar, "bones." + s.name,
                               "no bone node '" + slotStr + "/bone/" + s.name + "' in " +
                                   files.mesh.filename().string() + "; expected one entry per bone node"));
      ok = false;
    }
  return ok ? part : nullptr;
}

void report(const std::vector<PartProblem>& found, const PartFiles& files, Problems& problems) {
  for (const PartProblem& p : found)
    problems.push_back({p.warning ? Problem::Severity::Warning : Problem::Severity::Error,
                        (p.file == PartFile::Mesh ? files.mesh : files.sidecar).string(), p.field, p.message});
}

std::string animalIdOf(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  std::string id = d.filename().string();
  if (id.empty() || id == "." || id == "..") {
    std::error_code ec;
    id = fs::weakly_canonical(dir, ec).filename().string();
  }
  return id;
}

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

enum class FileState { Missing, Usable, Refused };

// Whether the animal's file `p` can be read: a regular file that stays inside the animal's folder
// after symbolic links are followed. One that exists but cannot be read gets a problem naming it.
FileState animalFileState(const fs::path& p, const fs::path& canonicalDir, Problems& problems) {
  std::error_code ec;
  fs::file_status st = fs::status(p, ec);
  if (!fs::exists(st)) return FileState::Missing;
  if (!fs::is_regular_file(st)) {
    problems.push_back(error(p, "", fs::is_directory(st) ? "is a folder, not a file"
                                                         : "is not a regular file (a FIFO, socket or device); not read"));
    return FileState::Refused;
  }
  fs::path real = fs::canonical(p, ec);
  auto d = canonicalDir.begin();
  auto q = real.begin();
  bool inside = !ec && !canonicalDir.empty();
  for (; inside && d != canonicalDir.end(); ++d, ++q)
    inside = d->empty() || (q != real.end() && *q == *d);
  if (!inside) {
    problems.push_back(error(p, "", "is a symbolic link to '" + real.string() +
                                        "', outside the animal's folder; part files must be inside it (not read)"));
    return FileState::Refused;
  }
  return FileState::Usable;
}

}  // namespace

// Which files of an animal folder belong to which slot; anything else is pointed out.
std::vector<std::pair<Slot, PartFiles>> partFilesOf(const fs::path& dir, const fs::path& canonicalDir,
                                                    Problems& problems) {
  std::error_code ec;
  std::vector<std::pair<Slot, PartFiles>> found;
  for (Slot s : allSlots()) {
    std::string name(slotName(s));
    fs::path glb = dir / (name + ".glb"), gltf = dir / (name + ".gltf"), json = dir / (name + ".json");
    FileState sGlb = animalFileState(glb, canonicalDir, problems);
    FileState sGltf = animalFileState(gltf, canonicalDir, problems);
    FileState sJson = animalFileState(json, canonicalDir, problems);
    if (sGlb == FileState::Refused || sGltf == FileState::Refused || sJson == FileState::Refused) continue;
    bool hasGlb = sGlb == FileState::Usable, hasGltf = sGltf == FileState::Usable, hasJson = sJson == FileState::Usable;
    if (hasGlb && hasGltf) {
      problems.push_back(error(gltf, "", "both " + name + ".glb and " + name + ".gltf exist; expected one"));
      continue;
    }
    if (!hasGlb && !hasGltf) {
      if (hasJson)
        problems.push_back(error(json, "", "sidecar without a mesh; expected " + name + ".glb beside it"));
      continue;
    }
    fs::path mesh = hasGlb ? glb : gltf;
    if (!hasJson) {
      problems.push_back(error(mesh, "", "mesh without a sidecar; expected " + name + ".json beside it"));
      continue;
    }
    found.push_back({s, {mesh, json}});
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::string stem = entry.path().stem().string();
    if ((ext == ".glb" || ext == ".gltf" || ext == ".json") && !slotFromName(stem) && stem != "animal" &&
        stem != "specimen")
      problems.push_back({Problem::Severity::Warning, entry.path().string(), "",
                              "'" + stem + "' is not a slot name (Head, Neck, ..., LtPes); file ignored"});
  }
  return found;
}

LoadedAnimal loadAnimal(const fs::path& dir) {
  LoadedAnimal out;
  out.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    out.problems.push_back(error(dir, "", "not a folder"));
    return out;
  }
  const std::string id = animalIdOf(dir);
  out.animal.info.id = id;
  bool infoOk = true;
  if (!isValidAnimalId(id)) {
    out.problems.push_back(error(dir, "", "folder name '" + id + "' is not a valid animal id; expected [a-z0-9_-]+"));
    infoOk = false;
  }
  const fs::path canonicalDir = fs::canonical(dir, ec);
  fs::path animalFile = dir / "animal.json";
  FileState info = animalFileState(animalFile, canonicalDir, out.problems);
  if (info == FileState::Missing)
    out.problems.push_back(error(animalFile, "", "missing; every animal folder needs an animal.json"));
  if (info != FileState::Usable) infoOk = false;
  else infoOk &= readAnimalFile(animalFile, out.animal.info, out.problems);

  const std::vector<std::pair<Slot, PartFiles>> found = partFilesOf(dir, canonicalDir, out.problems);

  // Load each part and check it on its own, then the checks across parts.
  std::vector<std::pair<std::shared_ptr<PartAsset>, PartFiles>> loaded;
  for (const auto& [slot, files] : found) {
    auto part = readPart(dir, id, slot, files, out.problems);
    if (!part) continue;
    std::vector<PartProblem> own = validatePart(*part);
    report(own, files, out.problems);
    if (own.empty()) loaded.push_back({part, files});
  }
  Animal candidate = out.animal;
  for (auto& lp : loaded) candidate.parts.push_back(lp.first);
  for (auto& [part, files] : loaded) {
    std::vector<PartProblem> cross = validateConnectionTargets(*part, candidate);
    if (slotSide(part->slot) == Side::Right)
      if (const PartAsset* left = candidate.part(mirrorSlot(part->slot))) {
        std::vector<PartProblem> m = validateMirror(*left, *part);
        cross.insert(cross.end(), m.begin(), m.end());
      }
    std::vector<PartProblem> symmetry = validateCentreSymmetry(*part);
    report(cross, files, out.problems);
    report(symmetry, files, out.problems);
    if (cross.empty() && infoOk) out.animal.parts.push_back(part);
  }
  std::sort(out.problems.begin(), out.problems.end(), [](const Problem& a, const Problem& b) {
    return a.file < b.file;  // stable order per file; within a file, the order found
  });
  return out;
}

LoadedLibrary loadLibrary(const std::vector<fs::path>& dirs) {
  LoadedLibrary out;
  for (const fs::path& root : dirs) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) {
      out.problems.push_back(error(root, "", "library folder not found"));
      continue;
    }
    std::vector<fs::path> animalDirs;
    if (isRegularFile(root / "animal.json")) {
      animalDirs.push_back(root);
    } else {
      for (const auto& entry : fs::directory_iterator(root, ec))
        if (entry.is_directory(ec) && isRegularFile(entry.path() / "animal.json")) animalDirs.push_back(entry.path());
      std::sort(animalDirs.begin(), animalDirs.end());
    }
    for (const fs::path& d : animalDirs) {
      LoadedAnimal a = loadAnimal(d);
      const std::string& id = a.animal.info.id;
      if (auto it = out.dirs.find(id); it != out.dirs.end()) {
        out.problems.push_back(error(d, "", "animal id '" + id + "' is also in '" + it->second.string() +
                                                "'; ids must be unique across library folders (this one is skipped)"));
        continue;
      }
      out.dirs[id] = d;
      out.problems.insert(out.problems.end(), a.problems.begin(), a.problems.end());
      if (!a.animal.parts.empty()) out.library.animals.push_back(std::move(a.animal));
    }
  }
  std::sort(out.library.animals.begin(), out.library.animals.end(),
            [](const Animal& a, const Animal& b) { return a.info.id < b.info.id; });
  return out;
}

WriteResult writeAnimal(const Animal& animal, const fs::path& dir, const std::string& measurementsJson) {
  auto fail = [&](const std::string& what) { return WriteResult{false, dir.string() + ": " + what}; };
  std::set<Slot> slots;
  for (const auto& p : animal.parts) {
    if (!p) return fail("a part is missing (null)");
    if (!slots.insert(p->slot).second) return fail("two parts for slot " + std::string(slotName(p->slot)));
  }
  // Refuse to write what the loader would refuse to read.
  std::vector<AnimalProblem> problems = validateAnimal(animal);
  problems.erase(std::remove_if(problems.begin(), problems.end(), [](const AnimalProblem& p) { return p.problem.warning; }),
                 problems.end());
  if (!problems.empty()) {
    std::string msg = "not written: " + std::to_string(problems.size()) + " problem(s), first: ";
    const AnimalProblem& p = problems.front();
    msg += std::string(slotName(p.slot)) + (p.problem.file == PartFile::Mesh ? ".glb: " : ".json: ") +
           p.problem.field + ": " + p.problem.message;
    return fail(msg);
  }
  std::string text, why;
  if (!encodeAnimalFile(animal.info, measurementsJson, text, why)) return fail(why);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail("cannot create the folder (" + ec.message() + ")");
  // One output set: every part or none (io/atomic_file.h). animal.json is renamed last, so a
  // folder only becomes a (new) animal once all its parts are in place.
  OutputSet out;
  for (const auto& p : animal.parts) {
    std::string name(slotName(p->slot));
    std::string glb;
    if (!encodePartGlb(*p, glb, why)) return fail(name + ".glb: " + why);
    out.add(dir / (name + ".glb"), std::move(glb));
    out.add(dir / (name + ".json"), encodePartSidecar(*p));
  }
  out.add(dir / "animal.json", text);
  if (WriteResult r = out.commit(); !r) return r;
  // Parts the animal no longer has would otherwise be loaded with it.
  for (Slot s : allSlots()) {
    if (slots.count(s)) continue;
    std::string name(slotName(s));
    for (const char* ext : {".glb", ".gltf", ".json"}) fs::remove(dir / (name + ext), ec);
  }
  return {};
}

}  // namespace bm::io
