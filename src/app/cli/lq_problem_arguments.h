// The LQ system and Gaussian policy that --system, --gamma and --theta name: a system file
// (K = 0, η = 0 by default) or the paper's cart-pole with its centre policy. Shared by the
// commands that take an LQ problem (reference lq, check).
#ifndef NATGRAD_APP_CLI_LQ_PROBLEM_ARGUMENTS_H_
#define NATGRAD_APP_CLI_LQ_PROBLEM_ARGUMENTS_H_

#include <string>

#include <Eigen/Core>

#include "arguments.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad::app::cli {

struct LqProblemArguments {
  std::string name;  // the system file's path, or "cartpole"
  LinearQuadraticSystem system;
  double sigma_min;
  Eigen::VectorXd theta;  // --theta, or the default of the system

  GaussianLinearPolicy Policy() const {
    return GaussianLinearPolicy::FromTheta(theta, system.state_dim(), system.action_dim(),
                                           sigma_min);
  }
};

// @throws std::invalid_argument for an unreadable system file or a bad --gamma or --theta.
LqProblemArguments ReadLqProblemArguments(const Arguments& arguments);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_LQ_PROBLEM_ARGUMENTS_H_
