// Test systems derived from the paper's cart-pole: the same dynamics with the transition
// noise Σ_T scaled (0 makes the transitions deterministic, the case where LSTD-Q is exact).
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_NOISE_FREE_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_NOISE_FREE_H_

#include "natgrad/model/cart_pole.h"

namespace natgrad::testing {

inline LinearQuadraticSystem CartPoleWithTransitionNoise(double gamma, double noise_scale) {
  const LinearQuadraticSystem s = CartPole(gamma);
  return s.WithTransitionNoise(noise_scale * s.SigmaT());
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_NOISE_FREE_H_
