// GPOMDP on one continuing stream (Baxter & Bartlett 2001), the estimator of the paper's
// footnote 2: an eligibility trace of the scores, discounted by β ∈ [0, 1),
//
//   z_t = β z_{t−1} + ∇log π(a_t|s_t),   Δ_T = (1/T) Σ_{t<T} c_t z_t,
//
// where c_t is the cost of step t: c(s_t, a_t), or any realisation whose mean given (s_t, a_t)
// is c(s_t, a_t) (Baxter's reward of the state the step arrives at). Δ_T does not converge to
// the average-cost gradient ∇η but to its biased form ∇_βη
// (AverageCostMdpReference::DiscountedTraceGradient), with an O(1/T) bias from the start
// distribution and the trace's warm-up; the bias ∇_βη − ∇η is O(1 − β), the variance
// O(1/(T(1 − β))).
#ifndef NATGRAD_ESTIMATORS_GPOMDP_STREAM_H_
#define NATGRAD_ESTIMATORS_GPOMDP_STREAM_H_

#include <Eigen/Core>

namespace natgrad {

class GpomdpStream {
 public:
  // @throws std::invalid_argument if parameter_count < 1 or β ∉ [0, 1).
  GpomdpStream(Eigen::Index parameter_count, double beta);

  // Step t: its score ∇log π(a_t|s_t) and cost c_t.
  // @throws std::invalid_argument if the score has another size or either is not finite.
  void Update(const Eigen::VectorXd& score, double cost);

  // Δ_T. @throws std::invalid_argument before the first step.
  Eigen::VectorXd Gradient() const;
  long long steps() const { return steps_; }

 private:
  double beta_;
  Eigen::VectorXd trace_, sum_;
  long long steps_ = 0;
};

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_GPOMDP_STREAM_H_
