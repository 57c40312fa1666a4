#include "natgrad/verify/random_mdp.h"

#include <cstddef>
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
  const Eigen::Index first_terminal = o.states - o.terminal;
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < o.actions; ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index s = 0; s < o.states; ++s) {
      std::vector<double> weights(o.branching);
      double total = 0.0;
      for (double& w : weights) total += (w = 0.1 + uniform(engine));
      for (double w : weights) {
        const Eigen::Index next = successor(engine);
        if (s < first_terminal) entries.emplace_back(s, next, w / total);
      }
      if (s >= first_terminal) entries.emplace_back(s, s, 1.0);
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
  costs.bottomRows(o.terminal).setZero();
  std::vector<Eigen::Index> terminal(static_cast<std::size_t>(o.terminal));
  for (Eigen::Index k = 0; k < o.terminal; ++k)
    terminal[static_cast<std::size_t>(k)] = first_terminal + k;
  FiniteMdp mdp(std::move(P), costs, start, o.gamma, std::move(terminal));
  GibbsPolicy policy(o.states, o.actions,
                     StandardNormalVector(o.states * o.actions * o.features, engine)
                         .reshaped(o.states * o.actions, o.features),
                     StandardNormalVector(o.features, engine));
  return {std::move(mdp), std::move(policy)};
}

}  // namespace natgrad::verify
