#include "app/editor/model/import_session.h"

#include <algorithm>
#include <cctype>

#include "io/animal_file.h"
#include "io/import_gltf.h"

namespace bm::app {
namespace fs = std::filesystem;

std::string newAnimalIdProblem(const std::string& id, const Library& lib, const fs::path& libraryDir,
                               const std::vector<fs::path>& otherDirs) {
  if (id.empty()) return "give the animal an id (lower-case letters, digits, '_' and '-')";
  if (!io::isValidAnimalId(id)) return "'" + id + "' is not an id: use lower-case letters, digits, '_' and '-'";
  if (const Animal* a = lib.find(id)) return "'" + id + "' is already an animal (" + a->info.name + "): choose another id";
  std::error_code ec;
  if (!libraryDir.empty() && fs::exists(libraryDir / id, ec))
    return "'" + id + "': " + (libraryDir / id).string() + " already exists: choose another id";
  for (const fs::path& d : otherDirs)
    if (fs::exists(d / id / "animal.json", ec))
      return "'" + id + "': " + (d / id).string() + " is already an animal: choose another id";
  return {};
}

std::string idFromFileName(const fs::path& file) {
  std::string stem = file.stem().string(), id;
  for (char c : stem) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) id += static_cast<char>(std::tolower(u));
    else if (!id.empty() && id.back() != '_') id += '_';
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  return id.empty() ? "imported" : id;
}

ImportSession::ImportSession(fs::path model, std::function<void()> wake) : file_(std::move(model)), wake_(std::move(wake)) {
  id = idFromFileName(file_);
  start();
}

ImportSession::~ImportSession() {
  if (worker_ && worker_->thread.joinable()) worker_->thread.join();
}

void ImportSession::assign(const std::string& joint, Slot s) {
  auto it = std::find_if(options_.map.begin(), options_.map.end(), [&](const auto& e) { return e.first == joint; });
  const std::string slot(slotName(s));
  if (it == options_.map.end()) options_.map.emplace_back(joint, slot);
  else it->second = slot;
}

void ImportSession::setJointSlot(const std::string& joint, Slot s) {
  assign(joint, s);
  // The same joint of the other side goes to the mirror slot (a centre slot: the same), as an
  // artist fixing one leg means both.
  if (const auto other = import::mirrorJointName(joint); other && model_)
    for (const import::ModelJoint& j : model_->joints)
      if (j.name == *other) assign(*other, mirrorSlot(s));
  ++revision_;
}

void ImportSession::setCutShift(Slot s, int loops) {
  const Slot key = slotSide(s) == Side::Right ? mirrorSlot(s) : s;
  auto it = std::find_if(options_.cuts.begin(), options_.cuts.end(), [&](const auto& e) { return e.first == slotName(key); });
  if (it == options_.cuts.end()) {
    if (loops != 0) options_.cuts.emplace_back(std::string(slotName(key)), loops);
  } else if (loops != 0) it->second = loops;
  else options_.cuts.erase(it);
  ++revision_;
}

int ImportSession::cutShift(Slot s) const {
  const Slot key = slotSide(s) == Side::Right ? mirrorSlot(s) : s;
  for (const auto& [name, loops] : options_.cuts)
    if (name == slotName(key)) return loops;
  return 0;
}

import::ImportOptions ImportSession::options() const {
  import::ImportOptions o = options_;
  o.id = id;
  o.name = name;
  return o;
}

void ImportSession::start() {
  auto w = std::make_unique<Worker>();
  import::ImportOptions o = options();
  // An id that is no id yet still previews: the parts carry a stand-in until it is one.
  if (!io::isValidAnimalId(o.id)) o.id = "imported";
  o.progress = [this](float done) { progress_.store(done); };
  progress_.store(0);
  runRevision_ = revision_;
  Worker* raw = w.get();
  std::shared_ptr<const import::SkinnedModel> model = model_;
  w->thread = std::thread([this, raw, model, o, file = file_] {
    raw->model = model;
    if (!raw->model) {
      io::ModelReadResult read = io::readSkinnedModel(file);
      raw->readError = read.error;
      if (read.model) raw->model = std::make_shared<const import::SkinnedModel>(std::move(*read.model));
    }
    if (raw->model) raw->result = import::importAnimal(*raw->model, o);
    raw->done.store(true);
    if (wake_) wake_();
  });
  worker_ = std::move(w);
}

bool ImportSession::write(const fs::path& libraryDir, std::vector<fs::path> rescanDirs) {
  if (!resultIsCurrent() || !result_->animal) return false;
  auto w = std::make_unique<Worker>();
  Worker* raw = w.get();
  w->model = model_;
  w->result = result_;
  progress_.store(0);
  writing_ = true;
  w->thread = std::thread([this, raw, libraryDir, dirs = std::move(rescanDirs)] {
    Written out;
    const io::WriteResult r = io::writeNewAnimal(*raw->result->animal, libraryDir);
    out.error = r.error;
    out.dir = libraryDir / raw->result->animal->info.id;
    if (r) {
      progress_.store(0.5f);
      out.library = io::loadLibrary(dirs);
    }
    raw->written = std::move(out);
    raw->done.store(true);
    if (wake_) wake_();
  });
  worker_ = std::move(w);
  return true;
}

bool ImportSession::poll() {
  bool news = false;
  if (worker_ && worker_->done.load()) {
    worker_->thread.join();
    writing_ = false;
    if (worker_->written) written_ = std::move(worker_->written);
    else {
      model_ = worker_->model;
      readError_ = worker_->readError;
      result_ = std::move(worker_->result);
      resultRevision_ = runRevision_;
    }
    worker_.reset();
    news = true;
  }
  // A model that cannot be read is not read again; a written animal ends the session.
  if (!worker_ && model_ && !written_ && resultRevision_ != revision_) start();
  return news;
}

}  // namespace bm::app
