// A program's results on standard output, written and checked: output to a full disk, a closed
// pipe's reader or /dev/full is an error that names the output, never a silent exit 0.
#ifndef NATGRAD_IO_STANDARD_OUTPUT_H_
#define NATGRAD_IO_STANDARD_OUTPUT_H_

#include <string_view>

namespace natgrad {

// Writes `text` to std::cout and flushes it.
// @throws std::invalid_argument "standard output: cannot write: <reason>" if either fails.
void WriteStandardOutput(std::string_view text);

}  // namespace natgrad

#endif  // NATGRAD_IO_STANDARD_OUTPUT_H_
