// The processes a command runs on: this one alone, or, when natgrad was built with MPI and
// started by an MPI launcher (mpirun, mpiexec, srun: detected from the variables they set), the
// ranks of that MPI job. Every rank runs the same command on the same input; `natgrad check`
// spreads its batches over the ranks, `learn cartpole` and `report` their policies' runs (both
// through natgrad/mpi/mpi_work_sharing.h), `reference mdp` its PETSc solves. Rank 0 alone writes
// output, files and errors (docs/distributed.md).
#ifndef NATGRAD_APP_CLI_JOB_H_
#define NATGRAD_APP_CLI_JOB_H_

#include <memory>
#include <stdexcept>
#include <string>

#include "natgrad/math/work_sharing.h"

namespace natgrad::app::cli {

class Job {
 public:
  // Initialises MPI when launched by an MPI launcher.
  Job();
  // Finalises MPI.
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool writes_output() const { return rank_ == 0; }
  // Where a check's batches and an experiment's runs are computed: null in a job of one
  // process.
  const WorkSharing* work_sharing() const { return sharing_.get(); }

  // @throws std::invalid_argument "<what>: runs in one process, not on K MPI ranks (<hint>)"
  //   in a job of more than one process.
  void RequireOneProcess(const std::string& what, const std::string& hint) const {
    if (size_ > 1) {
      throw std::invalid_argument(what + ": runs in one process, not on " + std::to_string(size_) +
                                  " MPI ranks (" + hint + ")");
    }
  }

  // Ends every rank of the job at once with `code` (for an error this rank alone may have met:
  // the others might wait for it forever); in a job of one process, returns.
  void AbortOthers(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  std::unique_ptr<WorkSharing> sharing_;
};

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_JOB_H_
