#include "natgrad/io/mdp_file.h"

#include <stdexcept>
#include <vector>

#include "natgrad/io/json_reader.h"
#include "natgrad/io/json_writer.h"

namespace natgrad {
namespace {

// The largest state or action count a file may declare; the counts are also checked against
// the sizes of "costs" and "features" before anything is allocated for them.
constexpr long long kMaxCount = 100'000'000;

Eigen::Index ParseCount(const JsonValue& value) {
  const long long count = value.Index(kMaxCount + 1);
  if (count < 1) value.Fail("must be >= 1, got 0");
  return static_cast<Eigen::Index>(count);
}

// The data's size must match the declared counts: a small file cannot make natgrad allocate
// for a large MDP.
void RequireRows(const JsonValue& value, Eigen::Index rows, const std::string& rule) {
  const std::size_t got = value.ArraySize();
  if (static_cast<Eigen::Index>(got) != rows) {
    value.Fail("must have " + std::to_string(rows) + " rows (" + rule + "), got " +
               std::to_string(got));
  }
}

std::vector<FiniteMdp::Transitions> ParseTransitions(const JsonValue& transitions, Eigen::Index S,
                                                     Eigen::Index A) {
  std::vector<std::vector<Eigen::Triplet<double>>> entries(static_cast<std::size_t>(A));
  transitions.ForEachEntry([&](const JsonValue& quad) {
    if (quad.ArraySize() != 4) {
      quad.Fail("must be [s, a, s', p], got " + std::to_string(quad.ArraySize()) + " entries");
    }
    Eigen::Index s = 0, a = 0, next = 0;
    double p = 0.0;
    int position = 0;
    quad.ForEachEntry([&](const JsonValue& v) {
      switch (position++) {
        case 0: s = v.Index(S); break;
        case 1: a = v.Index(A); break;
        case 2: next = v.Index(S); break;
        default: p = v.Number();
      }
    });
    entries[static_cast<std::size_t>(a)].emplace_back(s, next, p);
  });
  std::vector<FiniteMdp::Transitions> P;
  for (const auto& action_entries : entries) {
    FiniteMdp::Transitions M(S, S);
    M.setFromTriplets(action_entries.begin(), action_entries.end());
    P.push_back(std::move(M));
  }
  return P;
}

MdpFile MdpFileFromJson(const JsonValue& document) {
  const JsonObject root = document.Object({"states", "actions", "gamma", "transitions", "costs",
                                           "start", "features", "theta", "terminal"});
  const Eigen::Index S = ParseCount(root.Require("states"));
  const Eigen::Index A = ParseCount(root.Require("actions"));
  const JsonValue costs = root.Require("costs"), features = root.Require("features");
  RequireRows(costs, S, "one per state");
  RequireRows(features, S * A, "S·A, one per state-action pair");

  std::vector<FiniteMdp::Transitions> P = ParseTransitions(root.Require("transitions"), S, A);
  const std::vector<double> start = root.Require("start").Numbers();
  Eigen::MatrixXd cost_matrix = costs.Matrix();
  if (cost_matrix.cols() != A) {
    costs.Fail("rows must have A = " + std::to_string(A) + " entries (one per action), got " +
               std::to_string(cost_matrix.cols()));
  }
  std::vector<Eigen::Index> terminal;
  if (const auto given = root.Find("terminal")) {
    given->ForEachEntry([&](const JsonValue& v) { terminal.push_back(v.Index(S)); });
  }
  FiniteMdp mdp(std::move(P), std::move(cost_matrix),
                Eigen::Map<const Eigen::VectorXd>(start.data(), start.size()),
                root.Require("gamma").Number(), std::move(terminal));
  Eigen::MatrixXd phi = features.Matrix();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(phi.cols());
  if (const auto given = root.Find("theta")) {
    const std::vector<double> t = given->Numbers();
    theta = Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
  }
  GibbsPolicy policy(S, A, std::move(phi), std::move(theta));
  return {std::move(mdp), std::move(policy)};
}

}  // namespace

MdpFile ParseMdpFile(std::istream& in, const std::string& source) {
  return ParseJson(ReadWholeStream(in, source, {"MDP file", kMaxMdpFileBytes}), source,
                   MdpFileFromJson);
}

MdpFile ReadMdpFile(const std::string& path) {
  return ParseJson(ReadWholeFile(path, {"MDP file", kMaxMdpFileBytes}), path, MdpFileFromJson);
}

void WriteMdpFile(std::ostream& out, const FiniteMdp& mdp, const GibbsPolicy& policy) {
  RequirePolicyFits(mdp, policy);
  JsonWriter json(out);
  json.BeginObject();
  json.Key("states").Value(static_cast<long long>(mdp.state_count()));
  json.Key("actions").Value(static_cast<long long>(mdp.action_count()));
  json.Key("gamma").Value(mdp.gamma());
  json.Key("transitions").BeginArray();
  Eigen::VectorXd quadruple(4);  // [s, a, s', P(s'|s, a)]
  for (Eigen::Index a = 0; a < mdp.action_count(); ++a) {
    const FiniteMdp::Transitions& P = mdp.P(a);
    for (Eigen::Index s = 0; s < P.outerSize(); ++s) {
      for (FiniteMdp::Transitions::InnerIterator it(P, s); it; ++it) {
        quadruple << static_cast<double>(s), static_cast<double>(a), static_cast<double>(it.col()),
            it.value();
        json.Value(quadruple);
      }
    }
  }
  json.EndArray();
  json.Key("costs").Value(mdp.costs()).Key("start").Value(mdp.start());
  json.Key("features").Value(policy.features()).Key("theta").Value(policy.theta());
  if (!mdp.terminal_states().empty()) {
    json.Key("terminal").BeginArray();
    for (const Eigen::Index s : mdp.terminal_states()) json.Value(static_cast<long long>(s));
    json.EndArray();
  }
  json.EndObject();
}

}  // namespace natgrad
