#include "app/platform/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace bm::platform {
namespace {

// How long a child asked to end (SIGTERM) gets before it is killed: a dialog program closes
// its window at once; this only bounds a stuck one.
constexpr auto kTermGrace = std::chrono::milliseconds(300);
constexpr auto kTermPollStep = std::chrono::milliseconds(5);

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Appends what `fd` has now; closes it at end of file.
void readAvailable(int& fd, std::string& into) {
  char buf[4096];
  while (fd >= 0) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) into.append(buf, std::size_t(n));
    else if (n == 0) closeFd(fd);
    else if (errno == EINTR) continue;
    else {
      if (errno != EAGAIN && errno != EWOULDBLOCK) closeFd(fd);
      return;
    }
  }
}

}  // namespace

std::unique_ptr<ChildProcess> ChildProcess::start(const std::vector<std::string>& argv, std::string& error) {
  if (argv.empty()) {
    error = "no program to run";
    return nullptr;
  }
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    error = std::string("cannot make a pipe: ") + std::strerror(errno);
    return nullptr;
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    error = std::string("cannot make a pipe: ") + std::strerror(errno);
    ::close(out[0]);
    ::close(out[1]);
    return nullptr;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  int rc = ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (rc != 0) {
    error = "cannot run " + argv[0] + ": " + std::strerror(rc);
    ::close(out[0]);
    ::close(err[0]);
    return nullptr;
  }
  std::unique_ptr<ChildProcess> p(new ChildProcess);
  p->pid_ = pid;
  p->outFd_ = out[0];
  p->errFd_ = err[0];
  ::fcntl(p->outFd_, F_SETFL, ::fcntl(p->outFd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(p->errFd_, F_SETFL, ::fcntl(p->errFd_, F_GETFL) | O_NONBLOCK);
  return p;
}

void ChildProcess::drain() {
  readAvailable(outFd_, out_);
  readAvailable(errFd_, err_);
}

bool ChildProcess::poll() {
  drain();
  if (!exited_) {
    int status = 0;
    pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exited_ = true;
      exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    } else if (r < 0 && errno != EINTR) {
      exited_ = true;  // someone else reaped it; nothing more will come
      exitCode_ = -1;
    }
  }
  if (exited_) drain();  // what it wrote just before exiting
  // Done once it exited and both pipes reached end of file (a grandchild holding a pipe open
  // does not keep the dialog pending: after exit, what is there is all there is).
  if (exited_) {
    closeFd(outFd_);
    closeFd(errFd_);
  }
  return exited_;
}

ChildProcess::~ChildProcess() {
  if (!exited_ && pid_ > 0) {
    ::kill(pid_, SIGTERM);
    auto until = std::chrono::steady_clock::now() + kTermGrace;
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(kTermPollStep);
    }
  }
  closeFd(outFd_);
  closeFd(errFd_);
}

}  // namespace bm::platform
