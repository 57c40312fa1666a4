#include "natgrad/estimators/episodic_direction.h"

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/math/matrix_checks.h"

namespace natgrad {

EpisodicDirection::EpisodicDirection(EpisodicMethod method, Eigen::Index parameter_count,
                                     EnacBaseline baseline, double beta)
    : method_(method), critic_(parameter_count, baseline), beta_(beta) {
  RequireInClosedInterval("forgetting factor beta", beta, 0.0, 1.0);
}

Eigen::VectorXd EpisodicDirection::Next(const std::vector<EpisodeScores>& batch, double gamma) {
  switch (method_) {
    case EpisodicMethod::kEnac: {
      for (const EpisodeScores& s : batch) critic_.Add(s, gamma);
      Eigen::VectorXd w = critic_.Solve().w;
      critic_.Forget(beta_);
      return w;
    }
    case EpisodicMethod::kReinforce: return EstimateReinforce(batch, Baseline::kOptimal).gradient;
    case EpisodicMethod::kGpomdp: return EstimateGpomdp(batch, Baseline::kOptimal).gradient;
  }
  return {};  // not reached: every method is handled above
}

}  // namespace natgrad
