// Writes a whole file or nothing. The text goes into an unnamed file in FILE's directory
// (O_TMPFILE), which gets a fresh, unguessable name only once it is complete (linkat, which
// never follows or replaces an existing entry) and is then renamed over FILE. An interrupted
// or killed run therefore leaves FILE as it was, and no planted symlink can redirect the
// write. On file systems without O_TMPFILE the temporary is created with O_EXCL|O_NOFOLLOW
// under a random name and removed on interrupt (natgrad/io/interrupt_cleanup.h).
// A FILE that exists keeps what it is: a regular file its permissions; a FIFO, a terminal or a
// character device (or a link to one: /dev/stdout, /proc/self/fd/1) is written in place. A
// symlink to a regular file is replaced, never written through (a link planted at the path
// cannot redirect the CSV into another file); a block device is refused.
#ifndef NATGRAD_APP_CLI_ATOMIC_FILE_H_
#define NATGRAD_APP_CLI_ATOMIC_FILE_H_

#include <string>

namespace natgrad::app::cli {

// @throws std::invalid_argument "<path>: cannot write the output file: <reason>" (a directory
//   among them).
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_ATOMIC_FILE_H_
