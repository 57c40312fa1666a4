// The Job of a natgrad built without MPI: this process alone.
#include "job.h"

namespace natgrad::app::cli {

Job::Job() = default;
Job::~Job() = default;
void Job::AbortOthers(int) const {}

}  // namespace natgrad::app::cli
