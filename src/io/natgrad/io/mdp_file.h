// Reads and writes a finite-MDP file (docs/mdp-file.md): a JSON object with "states" S, "actions"
// A, "gamma", "transitions" (an array of [s, a, s', P(s'|s, a)] quadruples; repeated entries add
// up), "costs" (S rows of A numbers), "start" (S numbers), "features" (S·A rows of k numbers,
// row s·A + a is φ(s, a)), optionally "theta" (k numbers, default 0) and "terminal" (the indices
// of the terminal states, default none). No other key.
#ifndef NATGRAD_IO_MDP_FILE_H_
#define NATGRAD_IO_MDP_FILE_H_

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "natgrad/model/finite_mdp.h"

namespace natgrad {

// The largest MDP file read (/dev/zero or an endless pipe is refused at it): 8 GiB. natgrad's
// gridworld files take ≈ 630 bytes a state (9·10⁴ states: 56.9 MB), so the 4·10⁶ states that
// the exact references solve in 24 GB are ≈ 2.8 GB.
inline constexpr std::size_t kMaxMdpFileBytes = std::size_t{8} << 30;

struct MdpFile {
  FiniteMdp mdp;
  GibbsPolicy policy;
};

// @throws std::invalid_argument "<source>: <field>: <rule>" for malformed JSON, a missing or
//   unknown key, an index out of range, more than kMaxMdpFileBytes, or any rule of FiniteMdp
//   and GibbsPolicy.
MdpFile ParseMdpFile(std::istream& in, const std::string& source);
MdpFile ReadMdpFile(const std::string& path);

// The file ParseMdpFile reads back to the same MDP and policy, bit for bit (the stored non-zero
// transition probabilities, every number in its shortest exact form, θ included).
// @throws std::invalid_argument naming both counts unless the policy fits the MDP.
void WriteMdpFile(std::ostream& out, const FiniteMdp& mdp, const GibbsPolicy& policy);

}  // namespace natgrad

#endif  // NATGRAD_IO_MDP_FILE_H_
