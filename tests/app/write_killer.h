// Kills a process with SIGKILL at an exact point of its write phase (issue 11: "a kill -9 at any
// moment during assemble or Save leaves either all old or all new outputs"). The child runs
// under ptrace, stopping at every system call of its main thread (where io::OutputSet::commit
// runs); the write phase starts at the first open that creates one of our temporaries (a hidden
// `.NAME.<tag>.tmp`, io/atomic_file.h) and each stop from there (a call's entry or its return)
// is one kill point. Nothing in the program under test changes for this: no hook, no timing.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/syscall.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

#include <catch2/catch.hpp>

namespace bm::killtest {

struct TracedRun {
  int writeStops = 0;   // stops from the first temporary's creation on, up to the kill or the end
  bool killed = false;  // killed at the requested stop (else it ran to its end)
  int exitCode = -1;    // when it ran to its end
};

// The string at `addr` in process `pid` (at most PATH_MAX bytes).
inline std::string remoteString(pid_t pid, unsigned long long addr) {
  char buf[4096] = {};
  iovec local{buf, sizeof buf - 1}, remote{reinterpret_cast<void*>(addr), sizeof buf - 1};
  if (::process_vm_readv(pid, &local, 1, &remote, 1, 0) <= 0) return {};
  return buf;
}

// Whether this system call entry creates one of our temporaries: openat(..., O_CREAT | O_EXCL)
// of a name that starts with '.' and ends with ".tmp".
inline bool createsTemporary(pid_t pid, const __ptrace_syscall_info& info) {
  if (info.op != PTRACE_SYSCALL_INFO_ENTRY || info.entry.nr != SYS_openat) return false;
  const int flags = int(info.entry.args[2]);
  if ((flags & (O_CREAT | O_EXCL)) != (O_CREAT | O_EXCL)) return false;
  std::string path = remoteString(pid, info.entry.args[1]);
  std::string name = path.substr(path.rfind('/') + 1);
  return name.size() > 5 && name[0] == '.' && name.compare(name.size() - 4, 4, ".tmp") == 0;
}

// Calls whose number varies from run to run with the machine's load and the worker threads'
// timing (waits, memory): not kill points, so that stop k is the same point of every run.
inline bool countsAsWriteStop(unsigned long long nr) {
  switch (nr) {
    case SYS_futex: case SYS_sched_yield: case SYS_nanosleep: case SYS_clock_nanosleep: case SYS_madvise:
    case SYS_mmap: case SYS_munmap: case SYS_mprotect: case SYS_brk: case SYS_mremap:
      return false;
    default:
      return true;
  }
}

// Starts `child` (run in a forked process, which it must not return from) under ptrace and
// kills it at write stop `killAt` (< 0: never). Returns once the child is gone and reaped.
inline TracedRun traceAndKill(const std::function<void()>& child, int killAt) {
  pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
    ::raise(SIGSTOP);  // the parent sets its options first
    child();
    ::_exit(127);
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSTOPPED(status));
  REQUIRE(::ptrace(PTRACE_SETOPTIONS, pid, nullptr, PTRACE_O_TRACESYSGOOD | PTRACE_O_EXITKILL) == 0);
  TracedRun run;
  bool writing = false;
  unsigned long long lastCall = 0;  // the call whose entry or exit this stop is
  int signal = 0;
  for (;;) {
    REQUIRE(::ptrace(PTRACE_SYSCALL, pid, nullptr, reinterpret_cast<void*>(long(signal))) == 0);
    signal = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    if (WIFEXITED(status) || WIFSIGNALED(status)) {
      run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return run;
    }
    if (WSTOPSIG(status) != (SIGTRAP | 0x80)) {
      if (WSTOPSIG(status) != SIGTRAP) signal = WSTOPSIG(status);  // deliver it (SIGTRAP: the exec)
      continue;
    }
    __ptrace_syscall_info info{};
    REQUIRE(::ptrace(PTRACE_GET_SYSCALL_INFO, pid, reinterpret_cast<void*>(sizeof info), &info) > 0);
    writing = writing || createsTemporary(pid, info);
    if (info.op == PTRACE_SYSCALL_INFO_ENTRY) lastCall = info.entry.nr;
    if (!writing || !countsAsWriteStop(lastCall)) continue;
    if (run.writeStops++ == killAt) {
      ::kill(pid, SIGKILL);
      REQUIRE(::waitpid(pid, &status, 0) == pid);
      REQUIRE((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));
      run.killed = true;
      return run;
    }
  }
}

}  // namespace bm::killtest
