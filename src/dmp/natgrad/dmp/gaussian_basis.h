// Gaussian basis functions of the DMP's first-order canonical phase x ∈ (0, 1], in the form of
// Ijspeert, Nakanishi, Hoffmann, Pastor & Schaal (Neural Computation 25, 2013), the later
// version of the paper's refs. [16, 17]:
//
//   ψ_i(x) = exp(−h_i (x − c_i)²),   i = 0 … n−1,
//   φ_i(x) = ψ_i(x) x / Σ_j ψ_j(x),  so that the forcing term is f(x) = (g − y_0) Σ_i φ_i(x) w_i.
//
// EvenlyTimed places c_i = exp(−α_x i/(n−1)): the phase x(t) = exp(−α_x t/τ) passes c_i at
// t = iτ/(n−1), so the centres are evenly spaced in time over the movement, and sets
// h_i = overlap/(c_{i+1} − c_i)² (the last width repeats the one before it). Kernel i is then
// sized to the gap on its later side, so neighbours cross at ψ = exp(−overlap/(1 + r)²) with
// r = (c_{i+1} − c_{i+2})/(c_i − c_{i+1}) = exp(−α_x/(n − 1)): 0.599 for the first n − 2 pairs
// of the experiments' basis (n = 10, α_x = 25/3), and exp(−overlap/4) = 0.779 only for the last
// pair, whose widths are equal. Immutable.
#ifndef NATGRAD_DMP_GAUSSIAN_BASIS_H_
#define NATGRAD_DMP_GAUSSIAN_BASIS_H_

#include <Eigen/Core>

namespace natgrad {

class GaussianBasis {
 public:
  // @throws std::invalid_argument if the sizes differ or are 0, or a centre is not in (0, 1]
  //   or a width not finite and > 0.
  GaussianBasis(Eigen::VectorXd centres, Eigen::VectorXd widths);

  // @throws std::invalid_argument if count < 2, α_x ≤ 0 or overlap ≤ 0.
  static GaussianBasis EvenlyTimed(int count, double alpha_x, double overlap = 1.0);

  Eigen::Index size() const { return centres_.size(); }
  const Eigen::VectorXd& centres() const { return centres_; }
  const Eigen::VectorXd& widths() const { return widths_; }

  // φ(x) as above (without the amplitude g − y_0). @throws std::invalid_argument unless
  //   x ∈ (0, 1].
  Eigen::VectorXd Features(double x) const;

  // φ(x) for any scalar type (Ceres Jets when τ or the widths h are fitted).
  template <typename T>
  static void Features(const T& x, const Eigen::VectorXd& centres, const T* h, T* out);

 private:
  Eigen::VectorXd centres_, widths_;
};

template <typename T>
void GaussianBasis::Features(const T& x, const Eigen::VectorXd& centres, const T* h, T* out) {
  using std::exp;
  T total(0.0);
  for (Eigen::Index i = 0; i < centres.size(); ++i) {
    const T d = x - centres(i);
    out[i] = exp(-h[i] * (d * d));
    total += out[i];
  }
  for (Eigen::Index i = 0; i < centres.size(); ++i) out[i] = out[i] * x / total;
}

}  // namespace natgrad

#endif  // NATGRAD_DMP_GAUSSIAN_BASIS_H_
