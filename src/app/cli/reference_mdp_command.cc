#include "reference_mdp_command.h"

#include <memory>
#include <stdexcept>

#include "arguments.h"
#include "fields_output.h"
#include "mdp_solver.h"
#include "natgrad/io/mdp_file.h"
#include "natgrad/reference/finite_mdp_reference.h"

namespace natgrad::app::cli {

const char kReferenceMdpUsage[] =
    "usage: [mpirun -n K] natgrad reference mdp --model FILE.json [--theta v1,v2,...]\n"
    "         [--solver umfpack|petsc] [--petsc-options '...'] [--fields K1,...] [--json]\n"
    "Exact V, J, grad J, Fisher F, natural gradient and compatible w of a Gibbs policy\n"
    "pi(a|s) ~ exp(theta . phi(s, a)) on a finite MDP (docs/mdp-file.md for the format,\n"
    "docs/cli.md for the output keys). --theta overrides the file's theta; --fields prints\n"
    "only the named output keys. --solver petsc solves I - gamma P_pi by GMRES with\n"
    "BoomerAMG (relative residual 1e-13), on the ranks of an MPI job under mpirun.\n";

void RunReferenceMdp(const std::vector<std::string>& args, const Job& job, std::ostream& out) {
  const Arguments arguments(args, {"--model", "--theta", "--fields", "--solver", "--petsc-options"},
                            {"--json"});
  const MdpSolver solver(arguments, job);
  const auto path = arguments.Text("--model");
  if (!path) throw std::invalid_argument("--model: required (see --help)");
  MdpFile file = ReadMdpFile(*path);
  const GibbsPolicy policy = arguments.Has("--theta")
                                 ? file.policy.WithTheta(*arguments.NumberList("--theta"))
                                 : file.policy;
  const auto ref = std::make_shared<Once<reference::FiniteMdpReference>>(
      [&] { return reference::FiniteMdpReference(file.mdp, policy, solver.factory()); });
  LazyFields fields = {{"model", Known(*path)},
                       {"states", Known(static_cast<long long>(file.mdp.state_count()))},
                       {"actions", Known(static_cast<long long>(file.mdp.action_count()))},
                       {"gamma", Known(file.mdp.gamma())},
                       {"theta", Known(policy.theta())}};
  AddGradientFields(ref, fields);
  fields.emplace_back("compatible_w", [ref] { return (*ref)->CompatibleWeights(); });
  fields.emplace_back("V", [ref] { return (*ref)->V(); });
  fields.emplace_back("state_distribution", [ref] { return (*ref)->StateDistribution(); });
  WriteFields(ComputeFields(fields, arguments.Text("--fields")), arguments.Has("--json"), out);
}

}  // namespace natgrad::app::cli
