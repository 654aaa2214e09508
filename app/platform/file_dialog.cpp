#include "app/platform/file_dialog.h"

#include <cstdlib>

namespace bm::platform {
namespace {

// The backends in turn until one shows a dialog: see startFirstAvailable.
class ChainDialog : public FileDialog {
 public:
  ChainDialog(std::vector<std::unique_ptr<FileDialogBackend>> backends, FileDialogRequest request)
      : backends_(std::move(backends)), request_(std::move(request)) {
    next();
  }
  DialogOutcome poll() override {
    while (current_) {
      DialogOutcome o = current_->poll();
      if (o.state != DialogState::Failed) return o;
      note(current_->backend(), o.error);
      current_.reset();
      next();
    }
    DialogOutcome failed;
    failed.state = DialogState::Failed;
    failed.error = reasons_.empty() ? "no desktop file dialog to try" : reasons_;
    return failed;
  }
  std::string backend() const override { return current_ ? current_->backend() : std::string(); }

 private:
  void note(const std::string& backend, const std::string& why) {
    reasons_ += (reasons_.empty() ? "" : "; ") + (why.empty() ? backend + " failed" : why);
  }
  // Starts the next backend that can start; none left leaves current_ empty.
  void next() {
    while (!current_ && index_ < backends_.size()) {
      const FileDialogBackend& b = *backends_[index_++];
      std::string why;
      current_ = b.start(request_, why);
      if (!current_) note(b.name(), why);
    }
  }

  std::vector<std::unique_ptr<FileDialogBackend>> backends_;
  FileDialogRequest request_;
  std::size_t index_ = 0;
  std::unique_ptr<FileDialog> current_;
  std::string reasons_;
};

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

bool isKde(const std::string& currentDesktop) {
  std::size_t start = 0;
  while (start <= currentDesktop.size()) {
    std::size_t end = currentDesktop.find(':', start);
    if (end == std::string::npos) end = currentDesktop.size();
    if (currentDesktop.compare(start, end - start, "KDE") == 0) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

std::unique_ptr<FileDialog> startFirstAvailable(std::vector<std::unique_ptr<FileDialogBackend>> backends,
                                                FileDialogRequest request) {
  return std::make_unique<ChainDialog>(std::move(backends), std::move(request));
}

DesktopEnvironment desktopEnvironment() { return {env("PATH"), env("XDG_CURRENT_DESKTOP")}; }

std::vector<std::unique_ptr<FileDialogBackend>> desktopBackends(const DesktopEnvironment& e) {
  std::vector<std::unique_ptr<FileDialogBackend>> b;
  b.push_back(portalBackend());
  if (isKde(e.currentDesktop)) {
    b.push_back(kdialogBackend(e.path));
    b.push_back(zenityBackend(e.path));
  } else {
    b.push_back(zenityBackend(e.path));
    b.push_back(kdialogBackend(e.path));
  }
  return b;
}

}  // namespace bm::platform
