// Reads and writes an LQ system file (docs/system-file.md): a JSON object with the keys
// A, B, Q, R, Sigma0, SigmaT (matrices as arrays of rows), mu0 (an array), gamma and
// sigma_min (numbers). Every key is required and no other key is allowed.
#ifndef NATGRAD_IO_SYSTEM_FILE_H_
#define NATGRAD_IO_SYSTEM_FILE_H_

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad {

// The largest system file read (/dev/zero or an endless pipe is refused at it): 256 MiB. A
// dense n-state system is about 4n² numbers of ≤ 24 characters, 88 MB at n = 1 000, where the
// references' O(n³) solves and (mn + m)² Fisher matrix are already far past their use.
inline constexpr std::size_t kMaxSystemFileBytes = std::size_t{256} << 20;

struct SystemFile {
  LinearQuadraticSystem system;
  double sigma_min;  // σ_min of the policy σ = σ_min + 1/(1 + exp(η))
};

// @throws std::invalid_argument "<source>: <field>: <rule>" for malformed JSON, a missing or
//   unknown key, a non-numeric entry, ragged rows, more than kMaxSystemFileBytes, or any rule
//   of LinearQuadraticSystem.
SystemFile ParseSystemFile(std::istream& in, const std::string& source);
SystemFile ReadSystemFile(const std::string& path);

// The file ParseSystemFile reads back to the same system and σ_min, bit for bit (every number
// in its shortest exact form).
void WriteSystemFile(std::ostream& out, const LinearQuadraticSystem& system, double sigma_min);

}  // namespace natgrad

#endif  // NATGRAD_IO_SYSTEM_FILE_H_
