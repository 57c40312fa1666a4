#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "natgrad/io/interrupt_cleanup.h"

namespace natgrad::app::cli {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& reason) {
  throw std::invalid_argument(path + ": cannot write the output file: " + reason);
}

// "<dir>/.<name>.<16 random hex digits>", from the OS's entropy: not guessable in advance.
std::string FreshName(const std::filesystem::path& target) {
  static std::random_device entropy;
  char suffix[17];
  std::snprintf(suffix, sizeof suffix, "%08x%08x", entropy(), entropy());
  std::string name(1, '.');  // built by appending: GCC 12 warns falsely on "." + string
  name += target.filename().string();
  name += '.';
  return (target.parent_path() / (name += suffix)).string();
}

// Creates an entry under a fresh name with create(name) (0 on success, else errno), trying
// again while the name is taken. @returns the name. @throws naming `path` on other errors.
template <typename Create>
std::string UnderFreshName(const std::filesystem::path& target, const std::string& path,
                           Create create) {
  for (;;) {
    const std::string name = FreshName(target);
    const int error = create(name);
    if (error == 0) return name;
    if (error != EEXIST) Fail(path, std::strerror(error));
  }
}

struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

void WriteAll(int fd, const std::string& contents, const std::string& path) {
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) Fail(path, std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
}

// A FIFO, a terminal, a device (/dev/null, /dev/stdout): written in place, as a shell's `>`
// would; replacing it would leave its reader with nothing and, as root, a device node lost.
void WriteInPlace(const std::string& path, const std::string& contents) {
  Descriptor file;
  file.fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (file.fd < 0) Fail(path, std::strerror(errno));
  WriteAll(file.fd, contents, path);
  const int fd = std::exchange(file.fd, -1);
  if (::close(fd) != 0) Fail(path, std::strerror(errno));
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  struct stat entry {
  }, named{};
  const bool exists = ::lstat(path.c_str(), &entry) == 0;
  if (exists && ::stat(path.c_str(), &named) == 0 && !S_ISREG(named.st_mode)) {
    if (S_ISDIR(named.st_mode)) Fail(path, "is a directory");
    if (S_ISBLK(named.st_mode)) Fail(path, "is a block device, not a file for a CSV");
    return WriteInPlace(path, contents);  // a FIFO, terminal, device, or a link to one
  }
  const bool regular = exists && S_ISREG(entry.st_mode);  // not a symlink
  std::error_code error;
  const std::filesystem::path target = std::filesystem::absolute(path, error);
  if (error) Fail(path, error.message());
  const std::string directory = target.parent_path().string();
  constexpr mode_t kMode = 0666;  // open() applies the umask

  Descriptor file;
  file.fd = ::open(directory.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, kMode);
  const bool unnamed = file.fd >= 0;
  std::string temporary;
  std::optional<ScopedCleanupPath> cleanup;
  if (!unnamed) {
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
      Fail(path, directory + ": " + std::strerror(errno));
    }
    temporary = UnderFreshName(target, path, [&file](const std::string& name) {
      file.fd = ::open(name.c_str(), O_CREAT | O_EXCL | O_NOFOLLOW | O_WRONLY | O_CLOEXEC, kMode);
      return file.fd >= 0 ? 0 : errno;
    });
    cleanup.emplace(temporary);
  }
  try {
    WriteAll(file.fd, contents, path);
    // The replaced file's permissions (a 0600 file stays 0600), else the umask's.
    if (regular && ::fchmod(file.fd, entry.st_mode & 07777) != 0) {
      Fail(path, std::strerror(errno));
    }
    if (::fsync(file.fd) != 0) Fail(path, std::strerror(errno));
    if (unnamed) {
      const std::string self = "/proc/self/fd/" + std::to_string(file.fd);
      temporary = UnderFreshName(target, path, [&self](const std::string& name) {
        return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0
                   ? 0
                   : errno;
      });
      cleanup.emplace(temporary);
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0) Fail(path, std::strerror(errno));
  } catch (...) {
    if (!temporary.empty()) ::unlink(temporary.c_str());
    throw;
  }
}

}  // namespace natgrad::app::cli
