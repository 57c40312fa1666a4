#include "lq_problem_arguments.h"

#include <optional>

#include "natgrad/io/system_file.h"
#include "natgrad/model/cart_pole.h"

namespace natgrad::app::cli {

LqProblemArguments ReadLqProblemArguments(const Arguments& arguments) {
  const std::optional<double> gamma = arguments.Number("--gamma");
  const std::optional<Eigen::VectorXd> theta = arguments.NumberList("--theta");
  if (const auto path = arguments.Text("--system")) {
    SystemFile file = ReadSystemFile(*path);
    const Eigen::Index n = file.system.state_dim(), m = file.system.action_dim();
    return {*path, gamma ? file.system.WithGamma(*gamma) : file.system, file.sigma_min,
            theta.value_or(Eigen::VectorXd::Zero(m * n + m))};
  }
  return {"cartpole", CartPole(gamma.value_or(kCartPoleDefaultGamma)), kPaperSigmaMin,
          theta.value_or(CartPoleCentrePolicy().Theta())};
}

}  // namespace natgrad::app::cli
