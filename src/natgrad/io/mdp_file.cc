#include "natgrad/io/mdp_file.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "natgrad/io/json_reader.h"

namespace natgrad {
namespace {

// A count or index: a whole number in [0, limit).
Eigen::Index ParseIndex(const JsonTree& node, const std::string& field, Eigen::Index limit) {
  const double v = ParseJsonNumber(node, field);
  if (!(v >= 0.0 && v < static_cast<double>(limit)) || v != std::floor(v)) {
    throw std::invalid_argument(field + ": must be a whole number in [0, " +
                                std::to_string(limit) + "), got " + node.data());
  }
  return static_cast<Eigen::Index>(v);
}

MdpFile FromTree(const JsonTree& root) {
  RequireKnownKeys(root, {"states", "actions", "gamma", "transitions", "costs", "start",
                          "features", "theta"});
  constexpr Eigen::Index kMaxCount = 100'000'000;
  const Eigen::Index S = ParseIndex(RequireKey(root, "states"), "states", kMaxCount) ;
  const Eigen::Index A = ParseIndex(RequireKey(root, "actions"), "actions", kMaxCount);
  if (S < 1 || A < 1) throw std::invalid_argument("states and actions must be >= 1");

  std::vector<std::vector<Eigen::Triplet<double>>> entries(A);
  int index = 0;
  for (const auto& [key, quad] : RequireKey(root, "transitions")) {
    const std::string field = "transitions[" + std::to_string(index++) + "]";
    const std::vector<double> q = ParseJsonArray(quad, field);
    if (q.size() != 4) {
      throw std::invalid_argument(field + ": must be [s, a, s', p], got " +
                                  std::to_string(q.size()) + " numbers");
    }
    auto it = quad.begin();
    const Eigen::Index s = ParseIndex((it++)->second, field + "[0]", S);
    const Eigen::Index a = ParseIndex((it++)->second, field + "[1]", A);
    const Eigen::Index next = ParseIndex((it++)->second, field + "[2]", S);
    entries[a].emplace_back(s, next, q[3]);
  }
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < A; ++a) {
    FiniteMdp::Transitions M(S, S);
    M.setFromTriplets(entries[a].begin(), entries[a].end());
    P.push_back(std::move(M));
  }
  const std::vector<double> start = ParseJsonArray(RequireKey(root, "start"), "start");
  FiniteMdp mdp(std::move(P), ParseJsonMatrix(RequireKey(root, "costs"), "costs"),
                Eigen::Map<const Eigen::VectorXd>(start.data(), start.size()),
                ParseJsonNumber(RequireKey(root, "gamma"), "gamma"));
  Eigen::MatrixXd features = ParseJsonMatrix(RequireKey(root, "features"), "features");
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(features.cols());
  if (root.find("theta") != root.not_found()) {
    const std::vector<double> t = ParseJsonArray(RequireKey(root, "theta"), "theta");
    theta = Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
  }
  GibbsPolicy policy(S, A, std::move(features), std::move(theta));
  return {std::move(mdp), std::move(policy)};
}

}  // namespace

MdpFile ParseMdpFile(std::istream& in, const std::string& source) {
  return ParseJsonDocument(in, source, FromTree);
}

MdpFile ReadMdpFile(const std::string& path) { return ReadJsonFile(path, "MDP file", FromTree); }

}  // namespace natgrad
