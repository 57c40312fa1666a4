// A LearnerSummary as a string of bytes and back, bit for bit (every double's bits, the
// message's characters): how a run computed on another MPI rank comes home
// (natgrad/math/work_sharing.h). The bytes are for the same build on the same machine type:
// native byte order and sizes, no version.
#ifndef NATGRAD_LEARNERS_SUMMARY_BYTES_H_
#define NATGRAD_LEARNERS_SUMMARY_BYTES_H_

#include <string>
#include <string_view>

#include "natgrad/learners/trace.h"

namespace natgrad {

std::string SummaryBytes(const LearnerSummary& summary);

// @throws std::invalid_argument if `bytes` is not what SummaryBytes writes (too short, too
//   long, an unknown termination, a count negative or beyond the bytes left).
LearnerSummary SummaryFromBytes(std::string_view bytes);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_SUMMARY_BYTES_H_
