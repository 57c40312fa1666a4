#include "app/report/report_directory.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

namespace natgrad::app::report {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& target, const std::string& reason) {
  throw std::invalid_argument(target.string() + ": " + reason);
}

std::string StagingPrefix(const fs::path& target) {
  std::string prefix(1, '.');  // built by appending: GCC 12 warns falsely on "." + string
  prefix += target.filename().string();
  return prefix += ".staging-";
}

// A staging directory whose marker no live run holds locked belongs to a killed run.
void RemoveStaleStaging(const fs::path& target) {
  std::error_code error;
  const std::string prefix = StagingPrefix(target);
  for (const fs::directory_entry& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(error)) continue;
    const int fd = ::open((entry.path() / kReportMarker).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;  // not (yet) a staging directory: leave it
    const bool abandoned = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);
    if (abandoned) fs::remove_all(entry.path(), error);
  }
}

// The marker's first line; the names of the report's files follow, one a line.
constexpr char kManifestHeader[] = "natgrad report; the files it wrote:";

// The names of a directory's entries but the marker, sorted.
std::set<std::string> EntryNames(const fs::path& directory) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name != kReportMarker) names.insert(name);
  }
  return names;
}

// The files a report's marker lists, or nothing for a marker without the list (an earlier
// natgrad's, which wrote the marker empty).
std::optional<std::set<std::string>> ListedFiles(const fs::path& report) {
  std::ifstream marker(report / kReportMarker);
  std::string line;
  if (!std::getline(marker, line) || line != kManifestHeader) return std::nullopt;
  std::set<std::string> names;
  while (std::getline(marker, line)) names.insert(line);
  return names;
}

// `written`: the files of the report about to take the target's place, once they exist. A
// report that lists its files may be replaced if it holds no other entry; one without the list
// (an earlier natgrad's) if it holds only files that the new report writes too, which is
// judged when that report is complete (written != nullptr).
void RequireReplaceableOrThrow(const fs::path& target, const std::set<std::string>* written) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(target, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) {
    Fail(target,
         "exists and is not a directory; a report replaces only a directory that "
         "holds a natgrad report (marker " +
             std::string(kReportMarker) + ")");
  }
  if (fs::is_empty(target, error)) return;
  // A report from before the marker existed has natgrad's summary.json beside its index.html.
  const bool earlier_report = fs::exists(target / "index.html") &&
                              fs::exists(target / "summary.json") &&
                              fs::exists(target / "fig1_cost.csv");
  if (!fs::exists(target / kReportMarker) && !earlier_report) {
    Fail(target, "exists and is not a natgrad report (no " + std::string(kReportMarker) +
                     " marker): refusing to replace it; choose another directory or remove it");
  }
  std::optional<std::set<std::string>> own = ListedFiles(target);
  if (!own) {
    if (!written) return;
    own = *written;
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(target)) {
    const std::string name = entry.path().filename().string();
    if (name == kReportMarker) continue;
    if (!own->count(name) || !entry.is_regular_file(error) || entry.is_symlink(error)) {
      Fail(target, "holds " + name +
                       ", which is not a file of natgrad's report: refusing to replace the "
                       "report (and so delete it); move it away or choose another directory");
    }
  }
}

// RequireReplaceableOrThrow with a directory it may not read or search (another user's, mode
// 0700) refused by name, as filesystem_error would have ended natgrad as an internal error.
void RequireReplaceable(const fs::path& target, const std::set<std::string>* written) {
  try {
    RequireReplaceableOrThrow(target, written);
  } catch (const fs::filesystem_error& e) {
    Fail(target, "cannot be examined (" + e.code().message() +
                     "): a report replaces only a directory whose files it can read; the old "
                     "one is kept");
  }
}

}  // namespace

void WriteReportFile(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();  // the last block reaches the disk here: a full one fails now, not silently
  if (!file) Fail(path, std::string("cannot write: ") + std::strerror(errno));
}

StagedReportDirectory::StagedReportDirectory(const fs::path& target)
    : target_(fs::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  RequireReplaceable(target_, nullptr);
  RemoveStaleStaging(target_);
  std::string pattern = (target_.parent_path() / (StagingPrefix(target_) + "XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    Fail(target_, "cannot create the staging directory " + pattern + ": " + std::strerror(errno));
  }
  staging_ = pattern;
  cleanup_.emplace(staging_);
  lock_fd_ =
      ::open((staging_ / kReportMarker).c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX) != 0) {
    const std::string reason = std::strerror(errno);
    std::error_code error;
    fs::remove_all(staging_, error);
    Fail(target_, "cannot create the report's marker: " + reason);
  }
}

StagedReportDirectory::~StagedReportDirectory() {
  std::error_code error;
  fs::remove_all(staging_, error);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void StagedReportDirectory::Commit() {
  const std::set<std::string> written = EntryNames(staging_);
  std::string listing = std::string(kManifestHeader) + "\n";
  for (const std::string& name : written) listing += name + "\n";
  if (::pwrite(lock_fd_, listing.data(), listing.size(), 0) !=
      static_cast<ssize_t>(listing.size())) {
    Fail(target_, std::string("cannot write the report's marker: ") + std::strerror(errno));
  }
  RequireReplaceable(target_, &written);  // again: the target may have changed meanwhile
  const std::lock_guard lock(InterruptCleanupMutex());
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    return;  // the staging directory now holds the old report, which the destructor removes
  }
  if (errno == ENOENT) {  // no old report: the new one takes a free name
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) {
      staging_.clear();
      return;
    }
  }
  Fail(target_, std::string("cannot put the new report in place (the old one is kept): ") +
                    std::strerror(errno));
}

}  // namespace natgrad::app::report
