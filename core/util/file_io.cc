#include "core/util/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/util/text.h"

namespace wbp {
namespace {

std::runtime_error FileError(const std::string& path, const std::string& problem,
                             const std::string& what) {
  return std::runtime_error(OneLine(path) + ": " + problem + "; expected a " + what);
}

// What kind of non-regular file `mode` is, for the error message.
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

void CheckStat(const std::string& path, const struct stat& info, const std::string& what,
               std::size_t max_bytes) {
  if (!S_ISREG(info.st_mode)) {
    throw FileError(path, "is " + KindOf(info.st_mode) + ", not a regular file", what);
  }
  if (static_cast<std::size_t>(info.st_size) > max_bytes) {
    throw FileError(path,
                    "is " + std::to_string(info.st_size) + " bytes, over the limit of " +
                        std::to_string(max_bytes) + " bytes",
                    "smaller " + what);
  }
}

}  // namespace

void RequireRegularFile(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw FileError(path, errno == ENOENT ? "no such file" : std::strerror(errno), what);
  }
  if (!S_ISREG(info.st_mode)) {
    throw FileError(path, "is " + KindOf(info.st_mode) + ", not a regular file", what);
  }
}

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO with no writer must not wait; the type is checked on the open
  // descriptor (no race between a check and the open).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    throw FileError(path, errno == ENOENT ? "no such file" : std::strerror(errno), what);
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) throw FileError(path, std::strerror(errno), what);
  CheckStat(path, info, what, max_bytes);
  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(path, std::string("read error: ") + std::strerror(errno), what);
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {  // grew while being read
      throw FileError(path, "is over the limit of " + std::to_string(max_bytes) + " bytes",
                      "smaller " + what);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

void WriteFileAtomically(const std::string& path, const std::string& text,
                         const std::string& what) {
  static std::atomic<unsigned> counter{0};
  const std::string temporary =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(OneLine(path) + ": cannot write the " + what + " (temporary file " +
                             OneLine(temporary) + ": " + std::strerror(errno) + ")");
  }
  const auto fail = [&](const std::string& problem) {
    ::close(fd);
    std::remove(temporary.c_str());
    return std::runtime_error(OneLine(path) + ": error while writing the " + what + ": " + problem);
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail(std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) throw fail(std::strerror(errno));
  if (::close(fd) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(OneLine(path) + ": error while writing the " + what + ": " +
                             std::strerror(errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error(OneLine(path) + ": cannot move the written " + what +
                             " into place: " + reason);
  }
}

}  // namespace wbp
