// Writes a whole file or nothing. The text goes into an unnamed file in FILE's directory
// (O_TMPFILE), which gets a fresh, unguessable name only once it is complete (linkat, which
// never follows or replaces an existing entry) and is then renamed over FILE. An interrupted
// or killed run therefore leaves FILE as it was, and no planted symlink can redirect the
// write. On file systems without O_TMPFILE the temporary is created with O_EXCL|O_NOFOLLOW
// under a random name and removed on interrupt (natgrad/io/interrupt_cleanup.h).
#ifndef NATGRAD_APP_CLI_ATOMIC_FILE_H_
#define NATGRAD_APP_CLI_ATOMIC_FILE_H_

#include <string>

namespace natgrad::app::cli {

// @throws std::invalid_argument "<path>: cannot write the output file: <reason>".
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_ATOMIC_FILE_H_
