// A problem of the harness held as its data, so that it can be printed, stored and replayed
// outside the program that made it: the LQ and finite-MDP families (problem.h) as a system or
// MDP, a policy, a horizon and whether the targets are the finite or the infinite horizon.
// Printing a case gives its family and sizes, the documented file (docs/system-file.md,
// docs/mdp-file.md) and the natgrad call that computes its references from that file: what a
// failing property reports about the problem it shrank to.
#ifndef NATGRAD_VERIFY_PROBLEM_CASE_H_
#define NATGRAD_VERIFY_PROBLEM_CASE_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/verify/problem.h"

namespace natgrad::verify {

// kFinite: targets of J_N = E[Σ_{t=0}^{N} γ^t c_t]; kDiscounted: the same episodes judged
// against the infinite horizon J (the truncation's exact shift in targets().truncation_bias).
enum class HorizonKind { kFinite, kDiscounted };

struct LqCase {
  LinearQuadraticSystem system;
  GaussianLinearPolicy policy;
  int horizon = 0;  // N
  HorizonKind kind = HorizonKind::kFinite;
  std::uint64_t seed = 1;  // for the Monte Carlo of a check on this case

  // Problem::FiniteHorizonLq or Problem::DiscountedLq. @throws as they do.
  [[nodiscard]] Problem ToProblem() const;
  // The exact cost the targets differentiate, at parameters θ (J_N, or J for kDiscounted).
  [[nodiscard]] double Cost(const Eigen::VectorXd& theta) const;
  // The system file of `system` and the policy's σ_min.
  [[nodiscard]] std::string SystemFile() const;
  // "natgrad reference lq --system <path> --theta … [--horizon N]": the references of this case.
  [[nodiscard]] std::string ReferenceCommand(const std::string& path) const;
};

struct MdpCase {
  FiniteMdp mdp;
  GibbsPolicy policy;
  int horizon = 0;
  HorizonKind kind = HorizonKind::kFinite;
  std::uint64_t seed = 1;

  // Problem::EpisodicMdp or Problem::DiscountedMdp. @throws as they do.
  [[nodiscard]] Problem ToProblem() const;
  [[nodiscard]] double Cost(const Eigen::VectorXd& theta) const;  // as LqCase::Cost
  // The MDP file of `mdp` with the policy's features and θ.
  [[nodiscard]] std::string ModelFile() const;
  // "natgrad reference mdp --model <path>": its infinite-horizon references.
  [[nodiscard]] std::string ReferenceCommand(const std::string& path) const;
};

// "LQ, N = 2 (finite horizon): n = 1, m = 1, seed 7", the reference command, and the file,
// after a line "case.json:" (the path the command names).
std::ostream& operator<<(std::ostream& out, const LqCase& c);
std::ostream& operator<<(std::ostream& out, const MdpCase& c);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_PROBLEM_CASE_H_
