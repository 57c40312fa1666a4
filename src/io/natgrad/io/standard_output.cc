#include "natgrad/io/standard_output.h"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

namespace natgrad {

void WriteStandardOutput(std::string_view text) {
  errno = 0;
  std::cout << text;
  std::cout.flush();
  if (!std::cout) {
    // The stream keeps no reason; the failed write(2) under it left errno.
    const int error = errno;
    std::cout.clear();
    throw std::invalid_argument(std::string("standard output: cannot write: ") +
                                (error != 0 ? std::strerror(error) : "the stream failed"));
  }
}

}  // namespace natgrad
