#include "natgrad/verify/random_mdp.h"

#include <vector>

#include <boost/random/uniform_01.hpp>
#include <boost/random/uniform_int_distribution.hpp>

#include "natgrad/math/option_checks.h"

namespace natgrad::verify {

void RandomMdpOptions::Validate() const {
  RequireOptionAtLeast("states", states, 1);
  RequireOptionAtLeast("actions", actions, 1);
  RequireOptionAtLeast("features", features, 1);
  RequireOptionAtLeast("branching", branching, 1);
  RequireOptionIn("gamma", gamma, 0.0, 1.0, Bounds::kOpen);
  RequireOptionIn("terminal", static_cast<double>(terminal), 0.0, static_cast<double>(states - 1));
}

RandomMdp DrawRandomMdp(const RandomMdpOptions& o, RandomEngine& engine) {
  o.Validate();
  boost::random::uniform_01<double> uniform;
  boost::random::uniform_int_distribution<Eigen::Index> successor(0, o.states - 1);
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < o.actions; ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index s = 0; s < o.states; ++s) {
      std::vector<double> weights(o.branching);
      double total = 0.0;
      for (double& w : weights) total += (w = 0.1 + uniform(engine));
      for (double w : weights) entries.emplace_back(s, successor(engine), w / total);
    }
    FiniteMdp::Transitions M(o.states, o.states);
    M.setFromTriplets(entries.begin(), entries.end());  // duplicates are summed
    P.push_back(M);
  }
  Eigen::MatrixXd costs =
      Eigen::MatrixXd::NullaryExpr(o.states, o.actions, [&] { return uniform(engine); });
  Eigen::VectorXd start =
      Eigen::VectorXd::NullaryExpr(o.states, [&] { return 0.1 + uniform(engine); });
  start /= start.sum();
  FiniteMdp mdp =
      WithLastStatesTerminal(FiniteMdp(std::move(P), costs, start, o.gamma), o.terminal);
  GibbsPolicy policy(o.states, o.actions,
                     StandardNormalVector(o.states * o.actions * o.features, engine)
                         .reshaped(o.states * o.actions, o.features),
                     StandardNormalVector(o.features, engine));
  return {std::move(mdp), std::move(policy)};
}

FiniteMdp WithLastStatesTerminal(const FiniteMdp& mdp, Eigen::Index count) {
  const Eigen::Index S = mdp.state_count(), first = S - count;
  RequireOptionIn("terminal state count", static_cast<double>(count), 0.0,
                  static_cast<double>(S - 1));
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < mdp.action_count(); ++a) {
    FiniteMdp::Transitions M = mdp.P(a);
    for (Eigen::Index s = first; s < S; ++s) {
      for (FiniteMdp::Transitions::InnerIterator it(M, s); it; ++it) it.valueRef() = 0.0;
      M.coeffRef(s, s) = 1.0;  // absorbing
    }
    M.prune(0.0);
    P.push_back(std::move(M));
  }
  Eigen::MatrixXd costs = mdp.costs();
  costs.bottomRows(count).setZero();
  std::vector<Eigen::Index> terminal;
  for (Eigen::Index s = first; s < S; ++s) terminal.push_back(s);
  return FiniteMdp(std::move(P), std::move(costs), mdp.start(), mdp.gamma(), std::move(terminal));
}

}  // namespace natgrad::verify
