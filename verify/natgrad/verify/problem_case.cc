#include "natgrad/verify/problem_case.h"

#include <sstream>

#include "natgrad/io/mdp_file.h"
#include "natgrad/io/system_file.h"
#include "natgrad/math/exact_number.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"

namespace natgrad::verify {
namespace {

constexpr char kCaseFile[] = "case.json";

const char* KindName(HorizonKind kind) {
  return kind == HorizonKind::kFinite ? "finite horizon" : "infinite horizon, truncated";
}

// "<family>, N = <horizon> (<kind>): <sizes>, seed <seed>", the command, "case.json:", the file.
template <class Case>
std::ostream& Print(std::ostream& out, const Case& c, const char* family, const std::string& sizes,
                    const std::string& file) {
  return out << family << ", N = " << c.horizon << " (" << KindName(c.kind) << "): " << sizes
             << ", seed " << c.seed << "\nreferences: " << c.ReferenceCommand(kCaseFile) << "\n"
             << kCaseFile << ":\n"
             << file << "\n";
}

}  // namespace

Problem LqCase::ToProblem() const {
  return kind == HorizonKind::kFinite ? Problem::FiniteHorizonLq(system, policy, horizon)
                                      : Problem::DiscountedLq(system, policy, horizon);
}

double LqCase::Cost(const Eigen::VectorXd& theta) const {
  const GaussianLinearPolicy at = GaussianLinearPolicy::FromTheta(
      theta, policy.state_dim(), policy.action_dim(), policy.sigma_min());
  return kind == HorizonKind::kFinite ? reference::FiniteHorizonLqReference(system, at, horizon).J()
                                      : reference::DiscountedLqReference(system, at).J();
}

std::string LqCase::SystemFile() const {
  std::ostringstream out;
  WriteSystemFile(out, system, policy.sigma_min());
  return out.str();
}

std::string LqCase::ReferenceCommand(const std::string& path) const {
  std::string command = "natgrad reference lq --system ";
  command += path;
  command += " --theta ";
  const Eigen::VectorXd theta = policy.Theta();
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (i > 0) command += ",";
    command += FormatExactNumber(theta(i));
  }
  if (kind == HorizonKind::kFinite) command += " --horizon " + std::to_string(horizon);
  return command;
}

Problem MdpCase::ToProblem() const {
  return kind == HorizonKind::kFinite ? Problem::EpisodicMdp(mdp, policy, horizon)
                                      : Problem::DiscountedMdp(mdp, policy, horizon);
}

double MdpCase::Cost(const Eigen::VectorXd& theta) const {
  const GibbsPolicy at = policy.WithTheta(theta);
  return kind == HorizonKind::kFinite ? reference::EpisodicMdpReference(mdp, at, horizon).J()
                                      : reference::FiniteMdpReference(mdp, at).J();
}

std::string MdpCase::ModelFile() const {
  std::ostringstream out;
  WriteMdpFile(out, mdp, policy);
  return out.str();
}

std::string MdpCase::ReferenceCommand(const std::string& path) const {
  std::string command = "natgrad reference mdp --model ";
  return command += path;
}

std::ostream& operator<<(std::ostream& out, const LqCase& c) {
  const std::string sizes = "n = " + std::to_string(c.system.state_dim()) +
                            ", m = " + std::to_string(c.system.action_dim());
  return Print(out, c, "LQ", sizes, c.SystemFile());
}

std::ostream& operator<<(std::ostream& out, const MdpCase& c) {
  std::string sizes = "S = " + std::to_string(c.mdp.state_count());
  sizes += ", A = " + std::to_string(c.mdp.action_count());
  sizes += ", k = " + std::to_string(c.policy.ParameterCount());
  return Print(out, c, "finite MDP", sizes, c.ModelFile());
}

}  // namespace natgrad::verify
