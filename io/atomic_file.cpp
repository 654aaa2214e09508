#include "io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <unistd.h>

namespace bm::io {
namespace {

WriteResult fail(const std::filesystem::path& target, const std::string& what) {
  return {false, target.string() + ": " + what};
}

std::string tempName(const std::filesystem::path& target) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  char buf[32];
  std::snprintf(buf, sizeof buf, ".%016llx.tmp", static_cast<unsigned long long>(rng()));
  return "." + target.filename().string() + buf;
}

}  // namespace

WriteResult writeFileAtomic(const std::filesystem::path& target, std::string_view bytes) {
  if (target.empty() || target.filename().empty()) return fail(target, "no file name given");
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return fail(target, "folder '" + dir.string() + "' does not exist");
  if (std::filesystem::is_directory(target, ec)) return fail(target, "is a folder, not a file");

  std::filesystem::path tmp = dir / tempName(target);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return fail(target, std::string("cannot create a file in its folder: ") + std::strerror(errno));

  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return fail(target, "write failed (" + why + "); the previous file is unchanged");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    return fail(target, "flush to disk failed (" + why + "); the previous file is unchanged");
  }
  if (::close(fd) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return fail(target, "close failed (" + why + "); the previous file is unchanged");
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return fail(target, "rename failed (" + why + "); the previous file is unchanged");
  }
  // Make the rename itself durable.
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return {};
}

}  // namespace bm::io
