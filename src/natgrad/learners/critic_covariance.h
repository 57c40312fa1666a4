// The information limit of NAC's critic: the asymptotic covariance of the LSTD-Q(0) solution
// at a frozen policy, and the critic angle it predicts after n transitions.
//
// LSTD-Q solves Â_n θ̂ = b̂_n with Â_n = (1/n)Σ φ̂_t d_tᵀ, d_t = φ̂_t − γφ̃_t, b̂_n = (1/n)Σ φ̂_t c_t
// (eq. 29, λ = 0). The exact critic θ* = [v*; w*] (V^π = φᵀv*, w* = (1 − γ)F⁻¹∇J) satisfies the
// Bellman equation (28) in expectation, so its TD errors δ_t = c_t − d_tᵀθ* have
// E[δ_t | x_t, u_t] = 0: φ̂_tδ_t is a martingale difference, and √n(θ̂ − θ*) = Â_n⁻¹(1/√n)Σφ̂_tδ_t
// tends to N(0, Ā⁻¹SĀ⁻ᵀ) with Ā = E[φ̂dᵀ], S = E[δ²φ̂φ̂ᵀ] (the sandwich of an instrumental-variable
// regression; no autocorrelation terms, because λ = 0 and θ* is exact for an LQ system). Ā and
// S are estimated from one long stream with θ* from DiscountedLqReference. The prediction is
// for the regime where Â_n is close to Ā: it says nothing about the first few hundred
// transitions.
#ifndef NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_
#define NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_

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

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_CRITIC_COVARIANCE_H_
