// The report's output directory, replaced whole or not at all. A report is built in a staging
// directory beside the target (".<name>.staging-XXXXXX", from mkdtemp) and swapped in by one
// renameat2(RENAME_EXCHANGE): at every instant the target is the old report or the new one.
// Every report carries the marker file kReportMarker, which lists the report's files. A target
// that exists is replaced only if it is an empty directory or a report holding nothing but the
// files its marker lists; a report of an earlier natgrad (an empty marker, or none beside its
// index.html, summary.json and fig1_cost.csv) only if it holds nothing but files that the new
// report writes too. So `--out` never deletes a file that natgrad did not write.
// The staging directory is registered for removal on interrupt (io/interrupt_cleanup.h); one
// left by a killed run (SIGKILL) is recognised by its unlocked marker and removed by the next
// run into the same target.
#ifndef NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_
#define NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_

#include <filesystem>
#include <optional>
#include <string>

#include "natgrad/io/interrupt_cleanup.h"

namespace natgrad::app::report {

// The marker file in every report directory; it is also the staging directory's lock.
inline constexpr char kReportMarker[] = ".natgrad-report";

// Writes one file of the report (in the staging directory).
// @throws std::invalid_argument "<path>: cannot write: <reason>" if any of it fails.
void WriteReportFile(const std::filesystem::path& path, const std::string& text);

class StagedReportDirectory {
 public:
  // @throws std::invalid_argument naming `target` if it exists and is neither an empty
  //   directory nor a report, if it holds an entry its marker does not list, or if the staging
  //   directory cannot be created.
  explicit StagedReportDirectory(const std::filesystem::path& target);
  // Removes the staging directory: the unfinished report, or after Commit() the old one.
  ~StagedReportDirectory();
  StagedReportDirectory(const StagedReportDirectory&) = delete;
  StagedReportDirectory& operator=(const StagedReportDirectory&) = delete;

  // The target as an absolute, normal path without a trailing separator.
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Lists the staged files in the marker and puts the staged report in the target's place in
  // one step. @throws std::invalid_argument naming the target and the entry if the target
  //   holds one that is not its report's (see above), or if the swap fails; the old report
  //   stays.
  void Commit();

 private:
  std::filesystem::path target_, staging_;
  int lock_fd_ = -1;
  std::optional<ScopedCleanupPath> cleanup_;
};

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_REPORT_DIRECTORY_H_
