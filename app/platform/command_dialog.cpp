#include "app/platform/command_dialog.h"

#include <unistd.h>

#include <sstream>
#include <system_error>

#include "app/platform/child_process.h"

namespace bm::platform {
namespace fs = std::filesystem;
namespace {

// The folder with a trailing slash, so both programs start inside it rather than on it.
std::string folderArgument(const fs::path& folder) {
  std::string f = folder.string();
  if (f.empty()) f = ".";
  if (f.back() != '/') f += '/';
  return f;
}

std::string startArgument(const FileDialogRequest& r) {
  return r.save && !r.name.empty() ? (r.folder / r.name).string() : folderArgument(r.folder);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& p : v) s += (s.empty() ? "" : " ") + p;
  return s;
}

std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  std::size_t nl = t.find_last_of('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

class CommandDialog : public FileDialog {
 public:
  CommandDialog(std::string name, std::unique_ptr<ChildProcess> child) : name_(std::move(name)), child_(std::move(child)) {}
  DialogOutcome poll() override {
    if (outcome_.state == DialogState::Pending && child_->poll()) {
      outcome_ = commandOutcome(name_, child_->exitCode(), child_->out(), child_->err());
      child_.reset();
    }
    return outcome_;
  }
  std::string backend() const override { return name_; }

 private:
  std::string name_;
  std::unique_ptr<ChildProcess> child_;
  DialogOutcome outcome_;
};

class CommandBackend : public FileDialogBackend {
 public:
  using Arguments = std::vector<std::string> (*)(const fs::path&, const FileDialogRequest&);
  CommandBackend(std::string program, std::string searchPath, Arguments args)
      : program_(std::move(program)), searchPath_(std::move(searchPath)), args_(args) {}
  std::string name() const override { return program_; }
  std::unique_ptr<FileDialog> start(const FileDialogRequest& r, std::string& why) const override {
    fs::path exe = findProgram(program_, searchPath_);
    if (exe.empty()) {
      why = program_ + " is not installed";
      return nullptr;
    }
    std::unique_ptr<ChildProcess> child = ChildProcess::start(args_(exe, r), why);
    if (!child) return nullptr;
    return std::make_unique<CommandDialog>(program_, std::move(child));
  }

 private:
  std::string program_, searchPath_;
  Arguments args_;
};

}  // namespace

fs::path findProgram(const std::string& program, const std::string& searchPath) {
  std::stringstream dirs(searchPath);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;  // an empty entry would mean the current folder: never trusted
    fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::vector<std::string> zenityArguments(const fs::path& program, const FileDialogRequest& r) {
  std::vector<std::string> a = {program.string(), "--file-selection"};
  if (r.save) {
    a.push_back("--save");
    a.push_back("--confirm-overwrite");
  }
  a.push_back("--title=" + r.title);
  a.push_back("--filename=" + startArgument(r));
  for (const FileFilter& f : r.filters) a.push_back("--file-filter=" + f.name + " | " + joined(f.patterns));
  if (r.parentWindow) {
    a.push_back("--modal");
    a.push_back("--attach=" + std::to_string(r.parentWindow));
  }
  return a;
}

std::vector<std::string> kdialogArguments(const fs::path& program, const FileDialogRequest& r) {
  std::vector<std::string> a = {program.string(), "--title", r.title};
  a.push_back(r.save ? "--getsavefilename" : "--getopenfilename");
  a.push_back(startArgument(r));
  std::string filter;
  for (const FileFilter& f : r.filters) filter += (filter.empty() ? "" : "\n") + f.name + " (" + joined(f.patterns) + ")";
  if (!filter.empty()) a.push_back(filter);
  if (r.parentWindow) {
    a.push_back("--attach");
    a.push_back(std::to_string(r.parentWindow));
  }
  return a;
}

std::optional<fs::path> parseChosenPath(const std::string& printed, std::string& error) {
  std::string line = printed.substr(0, printed.find('\n'));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.empty()) {
    error = "it printed no file name";
    return std::nullopt;
  }
  fs::path p(line);
  if (!p.is_absolute()) {
    error = "it printed a path that is not absolute: " + line;
    return std::nullopt;
  }
  return p.lexically_normal();
}

DialogOutcome commandOutcome(const std::string& program, int exitCode, const std::string& out, const std::string& err) {
  DialogOutcome o;
  if (exitCode == 1) {
    o.state = DialogState::Cancelled;
    return o;
  }
  o.state = DialogState::Failed;
  if (exitCode != 0) {
    std::string why = lastLine(err);
    o.error = program + (exitCode < 0 ? " was ended by a signal" : " exited with status " + std::to_string(exitCode)) +
              (why.empty() ? "" : ": " + why);
    return o;
  }
  std::string error;
  if (std::optional<fs::path> p = parseChosenPath(out, error)) {
    o.state = DialogState::Chosen;
    o.path = *p;
  } else {
    o.error = program + ": " + error;
  }
  return o;
}

std::unique_ptr<FileDialogBackend> zenityBackend(const std::string& searchPath) {
  return std::make_unique<CommandBackend>("zenity", searchPath, zenityArguments);
}

std::unique_ptr<FileDialogBackend> kdialogBackend(const std::string& searchPath) {
  return std::make_unique<CommandBackend>("kdialog", searchPath, kdialogArguments);
}

}  // namespace bm::platform
