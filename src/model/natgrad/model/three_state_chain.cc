#include "natgrad/model/three_state_chain.h"

#include <algorithm>
#include <vector>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

FiniteMdp ThreeStateChain(double gamma) {
  constexpr int kStates = 3;
  std::vector<FiniteMdp::Transitions> P;
  for (int direction : {+1, -1}) {  // action 0: right, action 1: left
    FiniteMdp::Transitions T(kStates, kStates);
    for (int s = 0; s < kStates; ++s) {
      const int next = std::clamp(s + direction, 0, kStates - 1);
      T.coeffRef(s, next) += next == s ? 1.0 : 0.8;
      if (next != s) T.coeffRef(s, s) += 0.2;
    }
    T.makeCompressed();
    P.push_back(T);
  }
  Eigen::MatrixXd costs(kStates, 2);
  costs << 1, 1, 1, 1, 0, 0;
  return FiniteMdp(std::move(P), costs, Eigen::VectorXd::Constant(kStates, 1.0 / kStates), gamma);
}

GibbsPolicy ThreeStateChainPolicy(const Eigen::VectorXd& theta) {
  RequireShape("three-state chain theta", theta, 3, 1);
  Eigen::MatrixXd features = Eigen::MatrixXd::Zero(6, 3);  // row s·2 + a
  for (int s = 0; s < 3; ++s) features(2 * s, s) = 1.0;
  return GibbsPolicy(3, 2, features, theta);
}

}  // namespace natgrad
