#include "reset_uio/core/common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <random>
#include <system_error>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

constexpr int kNameAttempts = 100;  // unique names tried before giving up (each 36^8 to one)

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string why(int err, const std::string& path) {
  const std::string dir = directoryOf(path);
  switch (err) {
    case ENOENT: return "directory '" + dir + "' does not exist";
    case ENOTDIR: return "'" + dir + "' is not a directory";
    case EACCES: return "no permission to write in '" + dir + "'";
    default: return std::generic_category().message(err);
  }
}

struct Temporary {
  int fd;
  std::string name;
};

Temporary createTemporary(const std::string& path) {
  struct stat st {};
  if (path.empty() || path.back() == '/' || (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)))
    throw Error(ErrorKind::kIo, path, "cannot write the file: not a file name (a directory?)");
  static std::atomic<unsigned> counter{0};
  std::mt19937_64 rng(static_cast<unsigned long>(::getpid()) * 1000003u + ++counter +
                      static_cast<unsigned long>(std::chrono::steady_clock::now().time_since_epoch().count()));
  const char* chars = "abcdefghijklmnopqrstuvwxyz0123456789";
  for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
    std::string name = path + ".tmp.";
    for (int i = 0; i < 8; ++i) name += chars[rng() % 36];
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return {fd, name};
    if (errno != EEXIST) throw Error(ErrorKind::kIo, path, "cannot write the file: " + why(errno, path));
  }
  throw Error(ErrorKind::kIo, path, "cannot write the file: no unique temporary name in " +
                                        std::to_string(kNameAttempts) + " attempts");
}

}  // namespace

void requireWritable(const std::string& path) {
  const Temporary tmp = createTemporary(path);
  ::close(tmp.fd);
  ::unlink(tmp.name.c_str());
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  Temporary tmp = createTemporary(path);
  const auto fail = [&](const std::string& what) {
    const std::string reason = what + ": " + std::generic_category().message(errno);
    if (tmp.fd >= 0) ::close(tmp.fd);
    ::unlink(tmp.name.c_str());
    throw Error(ErrorKind::kIo, path, reason);
  };
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(tmp.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write failed");
    done += static_cast<size_t>(n);
  }
  if (::fsync(tmp.fd) != 0) fail("write failed (fsync)");  // the data is on disk before the rename
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) fail("write failed (close)");
  if (::rename(tmp.name.c_str(), path.c_str()) != 0) fail("cannot replace the file");
}

}  // namespace reset_uio
