// The report's output directory, replaced whole or not at all. A report is built in a staging
// directory beside the target (".<name>.staging-XXXXXX", from mkdtemp) and swapped in by one
// renameat2(RENAME_EXCHANGE): at every instant the target is the old report or the new one.
// Every report carries the marker file kReportMarker; a target that exists is replaced only if
// it is an empty directory, carries the marker, or is a report of an earlier natgrad (its
// index.html, summary.json and fig1_cost.csv), so `--out` never deletes a user's files.
// The staging directory is registered for removal on interrupt (io/interrupt_cleanup.h); one
// left by a killed run (SIGKILL) is recognised by its unlocked marker and removed by the next
// run into the same target.
#ifndef NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_
#define NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_

#include <filesystem>
#include <optional>

#include "natgrad/io/interrupt_cleanup.h"

namespace natgrad::app::report {

// The marker file in every report directory; it is also the staging directory's lock.
inline constexpr char kReportMarker[] = ".natgrad-report";

class StagedReportDirectory {
 public:
  // @throws std::invalid_argument naming `target` if it exists and is neither an empty
  //   directory nor a report, or if the staging directory cannot be created.
  explicit StagedReportDirectory(const std::filesystem::path& target);
  // Removes the staging directory: the unfinished report, or after Commit() the old one.
  ~StagedReportDirectory();
  StagedReportDirectory(const StagedReportDirectory&) = delete;
  StagedReportDirectory& operator=(const StagedReportDirectory&) = delete;

  // The target as an absolute, normal path without a trailing separator.
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Puts the staged report in the target's place in one step.
  // @throws std::invalid_argument naming the target if the swap fails (the old report stays).
  void Commit();

 private:
  std::filesystem::path target_, staging_;
  int lock_fd_ = -1;
  std::optional<ScopedCleanupPath> cleanup_;
};

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_
