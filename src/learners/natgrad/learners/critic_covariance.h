// The information limit of NAC's critic: the distribution of the LSTD-Q(0) solution at a
// frozen policy after n transitions, predicted from one long independent stream.
//
// LSTD-Q solves Â_n θ̂ = b̂_n with Â_n = Σ φ̂_t d_tᵀ, d_t = φ̂_t − γφ̃_t, b̂_n = Σ φ̂_t c_t
// (eq. 29, λ = 0). The exact critic θ* = [v*; w*] (V^π = φᵀv*, w* = (1 − γ)F⁻¹∇J) satisfies the
// Bellman equation (28) in expectation, so its TD errors δ_t = c_t − d_tᵀθ* have
// E[δ_t | x_t, u_t] = 0, and the critic's error is exactly
//
//   θ̂ − θ* = Â_n⁻¹ ĝ_n,   ĝ_n = b̂_n − Â_nθ* = Σ φ̂_t δ_t.
//
// Two predictions follow:
// - Gaussian (asymptotic): φ̂_tδ_t is a martingale difference, so √n(θ̂ − θ*) tends to
//   N(0, Ā⁻¹SĀ⁻ᵀ) with Ā = E[φ̂dᵀ], S = E[δ²φ̂φ̂ᵀ] (the sandwich of an instrumental-variable
//   regression; no autocorrelation terms, because λ = 0 and θ* is exact for an LQ system).
// - Resampled (finite n): (Â_n, ĝ_n) of one stream is the sum of its start, the first s
//   transitions from x_0 ~ p(x_0), and of consecutive blocks of b transitions; a replicate
//   draws one start from independent starts and (n − s)/b blocks with replacement from one
//   long stream (a block bootstrap, Künsch 1989), and solves Â⁻¹ĝ. It keeps what the Gaussian
//   leaves out: the randomness of Â_n, the heavy tails of δ²φ̂φ̂ᵀ, and the start's transient.
#ifndef NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_
#define NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/rollout/transition_stream.h"

namespace natgrad {

struct CriticCovariance {
  Eigen::VectorXd exact_w;       // w* = (1 − γ)F⁻¹∇J
  Eigen::MatrixXd fisher;        // F(θ) of eq. 18, the metric of the angle
  Eigen::MatrixXd w_covariance;  // Σ_w, the w block of Ā⁻¹SĀ⁻ᵀ: Cov(ŵ_n) ≈ Σ_w/n
  double td_error_sd = 0.0;      // √E[δ²], the TD noise of the exact critic
};

// Ā and S from one stream of `transitions`, θ* from DiscountedLqReference.
// @throws std::invalid_argument if J(θ) does not exist, transitions < 1, or the estimate of Ā
//   is singular (as with deterministic transitions too few to span the features).
CriticCovariance EstimateCriticCovariance(const LinearQuadraticSystem& system,
                                          const GaussianLinearPolicy& policy,
                                          TransitionStream::Region inside, long long transitions,
                                          RandomSeed seed);

// The median over `draws` Gaussian draws ŵ ~ N(w*, Σ_w/n) of the angle (radians) between ŵ
// and w* in the Fisher metric. @throws std::invalid_argument if n < 1 or draws < 1.
double PredictedMedianAngle(const CriticCovariance& covariance, long long n, int draws,
                            RandomSeed seed);

struct CriticResamplingOptions {
  int starts = 200;                   // independent starts from x_0 ~ p(x_0)
  long long start_length = 1000;      // s
  long long block_length = 500;       // b
  long long stream_length = 1000000;  // the long stream the blocks are cut from

  // @throws std::invalid_argument naming the field: each ≥ 1, stream_length ≥ block_length.
  void Validate() const;
};

class CriticResampler {
 public:
  // Runs the starts and the long stream at the frozen policy (seed's streams 0 … starts − 1
  // for the starts, `starts` for the long stream). @throws std::invalid_argument as
  // EstimateCriticCovariance (on the long stream) or CriticResamplingOptions::Validate.
  CriticResampler(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                  TransitionStream::Region inside, CriticResamplingOptions options,
                  RandomSeed seed);

  // One replicate of the critic's w after n transitions (n − s rounded to whole blocks); w = 0
  // where the replicate's Â is singular, as the critic reports it.
  // @throws std::invalid_argument if n < s.
  Eigen::VectorXd DrawW(long long n, RandomEngine& engine) const;

  // The Gaussian prediction's inputs, from the long stream.
  const CriticCovariance& covariance() const { return covariance_; }

 private:
  struct Sums {  // Σφ̂dᵀ and Σφ̂δ over a piece of a stream
    Eigen::MatrixXd A;
    Eigen::VectorXd g;
  };
  CriticResamplingOptions options_;
  CriticCovariance covariance_;
  std::vector<Sums> starts_, blocks_;
};

// The median over `draws` replicates of the angle (radians) between the replicate's w and w*
// in the Fisher metric. @throws std::invalid_argument if draws < 1, or as DrawW.
double ResampledMedianAngle(const CriticResampler& resampler, long long n, int draws,
                            RandomSeed seed);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_
