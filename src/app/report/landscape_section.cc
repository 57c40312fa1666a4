#include "app/report/landscape_section.h"

#include <cmath>

#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"

namespace natgrad::app::report {
namespace {

constexpr double kSigmaMin = 0.1;
constexpr double kLowK = -1.9, kHighK = -0.1, kLowSigma = 0.12, kHighSigma = 1.05;
// Room below the grid for the cross at (k*, kLowSigma), which the frame would cut in half
// (drawn in black, so that it shows on the grid and on the white strip below it).
constexpr double kCrossMargin = 0.04;

LinearQuadraticSystem ScalarSystem() {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  return LinearQuadraticSystem(one, one, one, one, one, 0.01 * one, Eigen::VectorXd::Zero(1), 0.9);
}

GaussianLinearPolicy Policy(double k, double sigma) {
  // σ = σ_min + 1/(1 + e^η)  ⇔  η = log(1/(σ − σ_min) − 1).
  return GaussianLinearPolicy(
      Eigen::MatrixXd::Constant(1, 1, k),
      Eigen::VectorXd::Constant(1, std::log(1.0 / (sigma - kSigmaMin) - 1.0)), kSigmaMin);
}

// A direction (dk, dσ) scaled to a fixed length in axis-relative units.
std::vector<double> Arrow(double k, double sigma, double dk, double dsigma, double length) {
  const double u = dk / (kHighK - kLowK), v = dsigma / (kHighSigma - kLowSigma);
  const double norm = std::hypot(u, v);
  return {k, sigma, length * u / norm * (kHighK - kLowK),
          length * v / norm * (kHighSigma - kLowSigma)};
}

}  // namespace

ReportSection LandscapeSection(const ReportOptions& options) {
  const LinearQuadraticSystem system = ScalarSystem();
  const int grid = options.quick ? 20 : 60, arrows = options.quick ? 8 : 14;
  DataTable cost{"fig1_cost", {"k", "sigma", "J"}, {}, static_cast<std::size_t>(grid)};
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      const double k = kLowK + (kHighK - kLowK) * i / (grid - 1.0);
      const double sigma = kLowSigma + (kHighSigma - kLowSigma) * j / (grid - 1.0);
      cost.rows.push_back(
          {k, sigma, reference::DiscountedLqReference(system, Policy(k, sigma)).J()});
    }
  }
  DataTable vanilla{"fig1_vanilla", {"k", "sigma", "dk", "dsigma"}, {}, 0};
  DataTable natural{"fig1_natural", {"k", "sigma", "dk", "dsigma"}, {}, 0};
  const double length = 0.45 / arrows;
  for (int i = 0; i < arrows; ++i) {
    for (int j = 0; j < arrows; ++j) {
      const double k = kLowK + (kHighK - kLowK) * (i + 0.5) / arrows;
      const double sigma = kLowSigma + (kHighSigma - kLowSigma) * (j + 0.5) / arrows;
      const GaussianLinearPolicy policy = Policy(k, sigma);
      const reference::DiscountedLqReference ref(system, policy);
      const double ds_deta = policy.SigmaDerivative()(0);
      // ∂J/∂σ = (∂J/∂η)/(dσ/dη); the natural direction maps back by dσ = σ'(η)dη.
      vanilla.rows.push_back(
          Arrow(k, sigma, -ref.Gradient()(0), -ref.Gradient()(1) / ds_deta, length));
      const Eigen::VectorXd n = ref.NaturalGradient();
      natural.rows.push_back(Arrow(k, sigma, -n(0), -n(1) * ds_deta, length));
    }
  }
  const double k_star = reference::SolveDiscountedRiccati(system).K(0, 0);
  ReportSection s;
  s.id = "landscape";
  s.title = "Figure 1: vanilla and natural gradient on a cost landscape";
  s.text =
      "<p>The expected cost J(k, &sigma;) of the scalar problem x' = x + u + w, c = x&sup2; + "
      "u&sup2;, &gamma; = 0.9, with the policy u ~ N(kx, &sigma;&sup2;), and the directions "
      "of steepest descent (arrows of equal length). The optimum is k* = " +
      std::to_string(k_star) +
      " at the smallest &sigma;. The vanilla gradient's arrows point mostly along &sigma; "
      "towards the low-exploration edge, where its steps in k become small; the natural "
      "gradient's point towards k* at every &sigma;.</p>";
  const std::string frame =
      "set datafile separator ','\nset key off\nset xlabel 'gain k'\nset ylabel 'sigma'\n"
      "set xrange [" +
      std::to_string(kLowK) + ":" + std::to_string(kHighK) + "]\nset yrange [" +
      std::to_string(kLowSigma - kCrossMargin * (kHighSigma - kLowSigma)) + ":" +
      std::to_string(kHighSigma) +
      "]\n"
      "set view map\nset pm3d map\nset palette rgb 33,13,10\nset logscale cb\n"
      "set cblabel 'J(k, sigma)'\n";
  for (const auto& [name, label] :
       {std::pair{"fig1_vanilla", "vanilla gradient"}, {"fig1_natural", "natural gradient"}}) {
    s.figures.push_back({name,
                         std::string("Descent directions of the ") + label +
                             " over J(k, &sigma;); "
                             "the cross marks k*.",
                         frame + "set title '" + label +
                             "'\nsplot 'fig1_cost.csv' skip 1 using 1:2:3 with pm3d, "
                             "'" +
                             name +
                             ".csv' skip 1 using 1:2:(0):3:4:(0) with vectors head filled "
                             "lc rgb 'black', '+' using (" +
                             std::to_string(k_star) + "):(" + std::to_string(kLowSigma) +
                             "):(0) with points pt 2 ps 3 lw 2 lc rgb 'black'\n"});
  }
  s.data = {std::move(cost), std::move(vanilla), std::move(natural)};
  s.headline["k_star"] = k_star;
  return s;
}

}  // namespace natgrad::app::report
