// A child process whose stdout and stderr are read without blocking, for dialog programs the
// editor must not wait on. Destroying a running one ends it (SIGTERM, then SIGKILL).
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

namespace bm::platform {

class ChildProcess {
 public:
  // argv[0] is the program's path (not looked up on PATH). Null, with `error`, when it
  // cannot be started.
  static std::unique_ptr<ChildProcess> start(const std::vector<std::string>& argv, std::string& error);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads what is there and checks for exit; true once the process has exited and its output
  // is all read. Never blocks.
  bool poll();
  int exitCode() const { return exitCode_; }  // < 0: ended by a signal
  const std::string& out() const { return out_; }
  const std::string& err() const { return err_; }
  pid_t pid() const { return pid_; }

 private:
  ChildProcess() = default;
  void drain();
  pid_t pid_ = -1;
  int outFd_ = -1, errFd_ = -1;
  bool exited_ = false;
  int exitCode_ = 0;
  std::string out_, err_;
};

}  // namespace bm::platform
