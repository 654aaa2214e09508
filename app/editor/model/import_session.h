// File > Import animal's headless side (issue 16 item 6; README "Importing an animal"): the model
// read once, what the artist set (id, name, joint slots, cut positions: the same ImportOptions
// the command line's --map gives), and the import run off the UI thread, again after each change,
// the newest settings winning. Writing the animal and rescanning the library run off it too. No
// GLFW, ImGui or GL: the window (import_window.cpp) draws it, tests drive it directly.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/import/import_animal.h"
#include "engine/part.h"
#include "io/library.h"

namespace bm::app {

// The id's problem for a new animal ("" when it is free): empty, not [a-z0-9_-]+, an animal of
// `lib` already, a folder in `libraryDir` (where it is to be written) already, or an animal folder
// (with an animal.json) in one of `otherDirs`, loaded or not: as `beastmaster import` checks.
std::string newAnimalIdProblem(const std::string& id, const Library& lib, const std::filesystem::path& libraryDir,
                               const std::vector<std::filesystem::path>& otherDirs = {});

// An id from a model's file name: "Dog Rig.glb" -> "dog_rig".
std::string idFromFileName(const std::filesystem::path& file);

class ImportSession {
 public:
  // Reads `model` and imports it with no overrides, in the background. `wake` (may be empty) is
  // called from the worker when a run ends, so an idle window draws its result.
  ImportSession(std::filesystem::path model, std::function<void()> wake);
  ~ImportSession();  // waits for a run in progress
  ImportSession(const ImportSession&) = delete;
  ImportSession& operator=(const ImportSession&) = delete;

  const std::filesystem::path& modelFile() const { return file_; }

  // What the artist set; each change starts a new run once the current one ends.
  std::string id, name;
  // A combo: the joint goes to `s`, and its mirror joint (thigh.L's thigh.R) to the mirror slot.
  void setJointSlot(const std::string& joint, Slot s);
  void setCutShift(Slot s, int loops);                   // a slider: both sides of a limb
  int cutShift(Slot s) const;
  const import::JointMapEntries& jointOverrides() const { return options_.map; }
  import::ImportOptions options() const;  // as the next run gets them (the id as given)
  void changed() { ++revision_; }         // id or name edited

  // Once a frame: collects a finished run and starts the next when the settings changed. True
  // when something new is to be shown.
  bool poll();
  bool busy() const { return worker_ != nullptr; }
  bool writing() const { return worker_ && writing_; }  // Write in progress: it cannot be called off
  float progress() const { return progress_.load(); }  // of the run in progress, 0..1

  // The model as read (null until read, or when it cannot be: readError says why).
  const import::SkinnedModel* model() const { return model_.get(); }
  const std::string& readError() const { return readError_; }
  // The newest finished run, and whether it is of the settings as they are now.
  const std::optional<import::ImportResult>& result() const { return result_; }
  bool resultIsCurrent() const { return result_ && resultRevision_ == revision_ && !worker_; }

  // Writes the current result into `libraryDir` (io::writeNewAnimal: all or nothing) and then
  // loads `rescanDirs` again, in the background; false (and nothing started) unless the current
  // result has an animal. written() then holds the outcome.
  bool write(const std::filesystem::path& libraryDir, std::vector<std::filesystem::path> rescanDirs);
  struct Written {
    std::string error;           // empty when written
    std::filesystem::path dir;   // the animal's folder
    io::LoadedLibrary library;   // the library scanned again
  };
  std::optional<Written>& written() { return written_; }

 private:
  void assign(const std::string& joint, Slot s);
  void start();
  std::filesystem::path file_;
  std::function<void()> wake_;
  import::ImportOptions options_;
  std::shared_ptr<const import::SkinnedModel> model_;
  std::string readError_;
  std::uint64_t revision_ = 1, resultRevision_ = 0, runRevision_ = 0;
  bool writing_ = false;
  std::optional<import::ImportResult> result_;
  std::optional<Written> written_;
  std::atomic<float> progress_{0};
  struct Worker {
    std::thread thread;
    std::atomic<bool> done{false};
    // Filled by the thread before `done`.
    std::shared_ptr<const import::SkinnedModel> model;
    std::string readError;
    std::optional<import::ImportResult> result;
    std::optional<Written> written;
  };
  std::unique_ptr<Worker> worker_;
};

}  // namespace bm::app
