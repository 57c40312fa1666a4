// Writes a whole file or nothing: the text goes to FILE.tmp.<pid>, which is then renamed over
// FILE, so an interrupted run never leaves a half-written FILE.
#ifndef NATGRAD_CLI_ATOMIC_FILE_H_
#define NATGRAD_CLI_ATOMIC_FILE_H_

#include <string>

namespace natgrad::cli {

// @throws std::invalid_argument naming the path if it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace natgrad::cli

#endif  // NATGRAD_CLI_ATOMIC_FILE_H_
