#include "natgrad/model/gridworld.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr int kActions = 4;
constexpr int kDx[kActions] = {0, 1, 0, -1};  // north, east, south, west
constexpr int kDy[kActions] = {1, 0, -1, 0};

}  // namespace

FiniteMdp Gridworld(Eigen::Index W, Eigen::Index H, double slip, double gamma) {
  if (W < 1 || H < 1) {
    throw std::invalid_argument("gridworld needs width and height >= 1, got " + std::to_string(W) +
                                "x" + std::to_string(H));
  }
  RequireInClosedInterval("slip", slip, 0.0, 1.0);
  const Eigen::Index S = W * H, goal = S - 1;
  const auto move = [&](Eigen::Index s, int a) {
    const Eigen::Index x = s % W, y = s / W;
    const Eigen::Index nx = x + kDx[a], ny = y + kDy[a];
    return (nx < 0 || nx >= W || ny < 0 || ny >= H) ? s : ny * W + nx;
  };
  std::vector<FiniteMdp::Transitions> P;
  for (int a = 0; a < kActions; ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(3 * S);
    for (Eigen::Index s = 0; s < S; ++s) {
      if (s == goal) {
        entries.emplace_back(s, s, 1.0);
        continue;
      }
      entries.emplace_back(s, move(s, a), 1.0 - slip);
      entries.emplace_back(s, move(s, (a + 1) % kActions), 0.5 * slip);
      entries.emplace_back(s, move(s, (a + 3) % kActions), 0.5 * slip);
    }
    FiniteMdp::Transitions M(S, S);
    M.setFromTriplets(entries.begin(), entries.end());
    M.prune(0.0);
    P.push_back(std::move(M));
  }
  Eigen::MatrixXd costs = Eigen::MatrixXd::Ones(S, kActions);
  costs.row(goal).setZero();
  return FiniteMdp(std::move(P), std::move(costs),
                   Eigen::VectorXd::Constant(S, 1.0 / static_cast<double>(S)), gamma);
}

Eigen::MatrixXd GridworldFeatures(Eigen::Index W, Eigen::Index H) {
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(W * H * kActions, 3 * kActions);
  for (Eigen::Index s = 0; s < W * H; ++s) {
    for (int a = 0; a < kActions; ++a) {
      phi(s * kActions + a, 3 * a) = 1.0;
      phi(s * kActions + a, 3 * a + 1) = static_cast<double>(s % W) / static_cast<double>(W);
      phi(s * kActions + a, 3 * a + 2) = static_cast<double>(s / W) / static_cast<double>(H);
    }
  }
  return phi;
}

}  // namespace natgrad
