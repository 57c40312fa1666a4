// Episodes and seconds to a verdict in three designs — fixed size without control variates (the
// earlier default), sequential without them, sequential with them (the default) — for a correct
// estimator and for realistic bugs, on the double integrator, the cart-pole and a random MDP:
// the table of docs/benchmarks.md ("Sequential verdicts"). Each row is the median over seeds
// 1, 2, 3 (the cart-pole's: seed 1 alone, a fixed-size run there draws 1.2·10⁹ steps) at the
// default options (δ = 5 %, α = 1e-4, β = 0.05, sizes 2 and 20, 4·10⁶ episodes).
//   verdict_stopping [row-filter [designs]]   prints the table in Markdown; rows whose name
//                                             contains row-filter only, the designs of the
//                                             letters in `designs` only (f fixed size,
//                                             s sequential, c with control variates; all
//                                             three by default), "—" in the others
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace {

struct Row {
  std::string name;
  const Problem* problem;
  BatchEstimator estimator;
  std::uint64_t seeds = 3;
};

struct Design {
  Stopping stopping;
  bool control_variates;
};

struct Outcome {
  std::string verdicts;  // one letter a seed: p, f, i
  double episodes = 0, seconds = 0;
};

double Median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

Outcome Measure(const Row& row, Design design) {
  Outcome outcome;
  std::vector<double> episodes, seconds;
  for (std::uint64_t seed = 1; seed <= row.seeds; ++seed) {
    VerdictOptions o;
    o.seed = seed;
    o.stopping = design.stopping;
    o.control_variates = design.control_variates;
    const auto start = std::chrono::steady_clock::now();
    const VerdictReport r = VerifyUnbiased(row.estimator, *row.problem, o);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    episodes.push_back(static_cast<double>(r.episodes));
    outcome.verdicts += VerdictName(r.verdict)[0];
  }
  outcome.episodes = Median(episodes);
  outcome.seconds = Median(seconds);
  return outcome;
}

Eigen::VectorXd Reinforce(const EpisodeBatch& b) {
  return EstimateReinforce(b.scored, Baseline::kOptimal).gradient;
}

int Main(int argc, char** argv) {
  const std::string filter = argc > 1 ? argv[1] : "";
  const std::string designs = argc > 2 ? argv[2] : "fsc";
  using testing::HandReinforce;
  const Problem integrator = testing::DoubleIntegrator();
  const Problem cart_pole = Problem::FiniteHorizonLq(CartPole(), CartPoleCentrePolicy(), 300);
  const RandomMdp random = testing::TenStateMdp();
  const Problem mdp = Problem::EpisodicMdp(random.mdp, random.policy, 10);
  const auto scaled = [](double c) {
    return [c](const EpisodeBatch& b) { return Eigen::VectorXd(c * Reinforce(b)); };
  };
  const std::vector<Row> rows = {
      {"double integrator: REINFORCE, correct", &integrator, HandReinforce{}},
      {"double integrator: undiscounted return", &integrator, HandReinforce{.discount = false}},
      {"double integrator: same-batch baseline", &integrator,
       HandReinforce{.same_sample_mean = true}},
      {"double integrator: score summed to N - 1", &integrator,
       HandReinforce{.score_to_last = false}},
      {"double integrator: 1.5 x the gradient", &integrator, scaled(1.5)},
      {"cart-pole: REINFORCE, correct", &cart_pole, &Reinforce, 1},
      {"cart-pole: 1.5 x the gradient", &cart_pole, scaled(1.5), 1},
      {"random MDP: REINFORCE, correct", &mdp, &Reinforce},
      {"random MDP: 1.5 x the gradient", &mdp, scaled(1.5)},
      {"random MDP: 1.03 x the gradient", &mdp, scaled(1.03)},
  };
  std::printf(
      "| problem: estimator | fixed size: verdicts, episodes, s | sequential | sequential with "
      "control variates | episodes, last / first |\n|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    if (row.name.find(filter) == std::string::npos) continue;
    std::printf("| %s |", row.name.c_str());
    std::vector<double> episodes;
    for (const auto& [letter, design] : {std::pair{'f', Design{Stopping::kFixedSize, false}},
                                         std::pair{'s', Design{Stopping::kSequential, false}},
                                         std::pair{'c', Design{Stopping::kSequential, true}}}) {
      if (designs.find(letter) == std::string::npos) {
        std::printf(" — |");
        continue;
      }
      const Outcome o = Measure(row, design);
      std::printf(" %s, %.3g, %.3g |", o.verdicts.c_str(), o.episodes, o.seconds);
      std::fflush(stdout);
      episodes.push_back(o.episodes);
    }
    if (designs.find('f') != std::string::npos && designs.find('c') != std::string::npos) {
      std::printf(" %.3g |\n", episodes.back() / episodes.front());
    } else {
      std::printf(" — |\n");
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace natgrad::verify

int main(int argc, char** argv) { return natgrad::verify::Main(argc, argv); }
