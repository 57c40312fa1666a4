#include "natgrad/model/baxter_three_state.h"

#include <utility>
#include <vector>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

FiniteMdp BaxterThreeStateMdp() {
  Eigen::Matrix3d a1, a2;
  a1 << 0.2, 0.8, 0.0, 0.8, 0.0, 0.2, 0.2, 0.8, 0.0;
  a2 << 0.8, 0.2, 0.0, 0.2, 0.0, 0.8, 0.8, 0.2, 0.0;
  std::vector<FiniteMdp::Transitions> P;
  Eigen::MatrixXd costs(3, 2);
  for (const Eigen::Matrix3d* rows : {&a1, &a2}) {
    costs.col(static_cast<Eigen::Index>(P.size())) = -(*rows * BaxterThreeStateRewards());
    P.push_back(rows->sparseView());
  }
  return FiniteMdp(std::move(P), costs, Eigen::VectorXd::Constant(3, 1.0 / 3.0), 0.95);
}

Eigen::Vector3d BaxterThreeStateRewards() { return {1.0, -1.0, 8.0}; }

GibbsPolicy BaxterThreeStatePolicy(const Eigen::VectorXd& theta) {
  RequireShape("Baxter three-state theta", theta, 2, 1);
  Eigen::MatrixXd features = Eigen::MatrixXd::Zero(6, 2);  // row s·2 + a; a2's features are 0
  features.row(0) << 12.0 / 18.0, 6.0 / 18.0;
  features.row(2) << 6.0 / 18.0, 12.0 / 18.0;
  features.row(4) << 5.0 / 18.0, 5.0 / 18.0;
  return GibbsPolicy(3, 2, features, theta);
}

}  // namespace natgrad
