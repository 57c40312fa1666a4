#include "reference_lq_command.h"

#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>

#include "arguments.h"
#include "fields_output.h"
#include "lq_problem_arguments.h"
#include "natgrad/math/stein_equation.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"

namespace natgrad::app::cli {

const char kReferenceLqUsage[] =
    "usage: natgrad reference lq [--system FILE.json] [--theta v1,v2,...] [--gamma G]\n"
    "                            [--horizon N] [--fields K1,K2,...] [--json]\n"
    "Closed-form J, grad J, Fisher F, natural gradient, compatible w, P and the optimal gain\n"
    "of a Gaussian linear policy u ~ N(Kx, diag(sigma^2)), sigma = sigma_min + 1/(1+exp(eta)),\n"
    "theta = [K row-major; eta], on an LQ system. Default: the paper's cart-pole with\n"
    "gamma = 0.95 and theta = 10,15,-90,-25,0; for a system file, K = 0 and eta = 0.\n"
    "--horizon N gives the finite-horizon J_N = E[sum_{t=0}^N gamma^t c_t] instead.\n"
    "--fields prints only the named output keys (e.g. J,grad): large systems' matrices\n"
    "are most of the output.\n"
    "See docs/cli.md for every output key.\n";

namespace {

using reference::DiscountedLqReference;
using reference::FiniteHorizonLqReference;
using reference::RiccatiSolution;

void AddOptimalGain(const LinearQuadraticSystem& system, double sigma_min, LazyFields& fields) {
  if (!(system.gamma() < 1.0)) {
    fields.emplace_back("K_opt", [] { return nullptr; });
    fields.emplace_back("J_opt", [] { return nullptr; });
    return;
  }
  const auto riccati = std::make_shared<Once<RiccatiSolution>>(
      [&system] { return reference::SolveDiscountedRiccati(system); });
  fields.emplace_back("K_opt", [riccati] { return (*riccati)->K; });
  // The cost of K* at the smallest exploration the policy allows, σ = σ_min (η → ∞).
  fields.emplace_back("J_opt", [riccati, &system, sigma_min] {
    return reference::DiscountedCost(system, (*riccati)->K,
                                     Eigen::VectorXd::Constant(system.action_dim(), sigma_min));
  });
  fields.emplace_back("riccati_residual", [riccati] { return (*riccati)->relative_residual; });
}

void AddInfiniteHorizon(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                        LazyFields& fields) {
  const auto ref = std::make_shared<Once<DiscountedLqReference>>(
      [&system, &policy] { return DiscountedLqReference(system, policy); });
  AddGradientFields(ref, fields);
  fields.emplace_back("compatible_w", [ref] { return (*ref)->CompatibleWeights(); });
  fields.emplace_back("P", [ref] { return (*ref)->P(); });
  fields.emplace_back("value_constant", [ref] { return (*ref)->value_constant(); });
  fields.emplace_back("lyapunov_residual", [ref] {
    return std::max((*ref)->value_residual(), (*ref)->moment_residual());
  });
}

void AddFiniteHorizon(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                      long long horizon, LazyFields& fields) {
  if (horizon < 0 || horizon > FiniteHorizonLqReference::kMostHorizon) {
    throw std::invalid_argument("--horizon: must be an integer in [0, 10000000], got " +
                                std::to_string(horizon));
  }
  const auto ref = std::make_shared<Once<FiniteHorizonLqReference>>([&system, &policy, horizon] {
    return FiniteHorizonLqReference(system, policy, static_cast<int>(horizon));
  });
  AddGradientFields(ref, fields);
  fields.emplace_back("P", [ref] { return (*ref)->P0(); });
  fields.emplace_back("value_constant", [ref] { return (*ref)->value_constant0(); });
}

}  // namespace

void RunReferenceLq(const std::vector<std::string>& args, std::ostream& out) {
  const Arguments arguments(args, {"--system", "--theta", "--gamma", "--horizon", "--fields"},
                            {"--json"});
  const LqProblemArguments problem = ReadLqProblemArguments(arguments);
  const LinearQuadraticSystem& system = problem.system;
  const Eigen::VectorXd& theta = problem.theta;
  const GaussianLinearPolicy policy = problem.Policy();
  const std::optional<long long> horizon = arguments.Integer("--horizon");

  const double rho = SpectralRadius(system.A() + system.B() * policy.K());
  LazyFields fields = {{"system", Known(problem.name)},
                       {"gamma", Known(system.gamma())},
                       {"sigma_min", Known(problem.sigma_min)},
                       {"theta", Known(theta)},
                       {"K", Known(policy.K())},
                       {"sigma", Known(policy.Sigma())},
                       {"horizon", Known(horizon ? Field(*horizon) : Field(nullptr))},
                       {"spectral_radius", Known(rho)},
                       {"discounted_radius", Known(std::sqrt(system.gamma()) * rho)}};
  if (horizon) {
    AddFiniteHorizon(system, policy, *horizon, fields);
  } else {
    AddInfiniteHorizon(system, policy, fields);
  }
  AddOptimalGain(system, problem.sigma_min, fields);

  WriteFields(ComputeFields(fields, arguments.Text("--fields")), arguments.Has("--json"), out);
}

}  // namespace natgrad::app::cli
