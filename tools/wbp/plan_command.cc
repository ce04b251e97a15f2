// `wbp plan`: plans a trajectory from a spec file (docs/plan_spec.md), prints the solve and the
// independent check, and writes the plan (docs/plan_format.md). Exit 0 only for a plan the
// solver converged on and `wbp check` accepts; 2 when planning failed (the best point is still
// written, marked unsolved); 1 for bad input.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "planning/plan_csv.h"
#include "planning/plan_io.h"
#include "planning/plan_model.h"
#include "planning/trajectory_planner.h"
#include "planning/trajectory_problem.h"
#include "planning/trajectory_spec.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/finite_positive_number.h"

namespace wbp::cli {
namespace {

struct PlanArguments {
  std::string spec_path;
  std::string output_path;
  std::string solver;
  std::string ipopt_linear_solver;
  std::string warm_start_path;
  std::string csv_directory;
  std::vector<std::string> plugins;
  double tolerance = 0.0;
  double max_seconds = 0.0;
  bool progress = false;
  bool print_entries = false;
};

// The knots where contact j of the plan is active, as spans with their times, e.g.
// "knots 6-15 (t 0.141-0.400 s)"; "never" if none.
std::string ActiveKnots(const Plan& plan, std::size_t j) {
  std::ostringstream out;
  const int n = plan.num_knots();
  for (int k = 0; k < n; ++k) {
    if (!plan.knots[k].contacts[j].active) continue;
    int last = k;
    while (last + 1 < n && plan.knots[last + 1].contacts[j].active) ++last;
    if (out.tellp() > 0) out << ", ";
    out << (last > k ? "knots " : "knot ") << k;
    if (last > k) out << "-" << last;
    out << " (t " << std::fixed << std::setprecision(3) << plan.knots[k].t;
    if (last > k) out << "-" << plan.knots[last].t;
    out << " s)" << std::defaultfloat;
    k = last;
  }
  return out.tellp() > 0 ? out.str() : "never";
}

std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted = true; }

void Run(const PlanArguments& arguments) {
  const TrajectorySpec spec = LoadTrajectorySpec(arguments.spec_path);
  if (!arguments.solver.empty()) MakeSolver(arguments.solver);  // throws for an unknown name
  if (arguments.print_entries) {
    for (const YAML::Node& entry : PlannerEntries(spec, {})) {
      YAML::Emitter out;
      out << YAML::BeginSeq << entry << YAML::EndSeq;
      std::cout << out.c_str() << "\n";
    }
    return;
  }
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string& plugin : spec.plugins) registry.LoadPlugin(plugin);
  for (const std::string& plugin : arguments.plugins) registry.LoadPlugin(plugin);

  PlannerOptions options;
  options.solver = arguments.solver;
  options.tolerance = arguments.tolerance;
  options.max_seconds = arguments.max_seconds;
  options.ipopt_linear_solver = arguments.ipopt_linear_solver;
  Plan warm;
  if (!arguments.warm_start_path.empty()) {
    warm = ReadPlanFile(arguments.warm_start_path);
    const std::string mismatch = PlanCoordinatesMismatch(warm, *spec.model);
    if (!mismatch.empty()) {
      throw std::runtime_error(arguments.warm_start_path + ": --warm-start: " + mismatch);
    }
    options.warm_start = &warm;
  }
  const bool progress = arguments.progress;
  options.progress = [progress](const PlanProgress& p) {
    if (progress) {
      std::fprintf(
          stderr, "  [%s] iteration %5d  cost %-13.6g  worst violation %-10.3e  %8.3f s%s%s\n",
          p.stage.c_str(), p.iteration.iteration, p.iteration.cost, p.iteration.max_violation,
          p.iteration.elapsed_seconds, p.worst_row.empty() ? "" : "  ", p.worst_row.c_str());
    }
    return !g_interrupted.load();
  };
  options.name_worst_row = progress;
  options.warning = [&arguments](const std::string& warning) {
    std::cerr << "wbp: warning: " << arguments.spec_path << ": " << warning << "\n";
  };
  g_interrupted = false;
  auto previous = std::signal(SIGINT, OnInterrupt);
  PlanResult result = PlanTrajectory(spec, registry, options);
  std::signal(SIGINT, previous);

  std::ostringstream report;
  report << "wbp plan: " << arguments.spec_path << ": model '" << spec.model->name << "', "
         << spec.num_knots << " knots, " << spec.contacts.size() << " contacts; "
         << result.num_variables << " variables, " << result.num_constraints << " rows\n";
  report << "  solver " << result.plan.solver.backend << ": " << ToString(result.solve.status)
         << " after " << result.total_iterations << " iterations, " << std::fixed
         << std::setprecision(3) << result.total_seconds << " s, cost " << std::defaultfloat
         << std::setprecision(6) << result.solve.cost << ", worst row " << std::scientific
         << std::setprecision(2) << result.violations.max_violation << std::defaultfloat << "\n";
  if (!result.solve.message.empty()) report << "  " << result.solve.message << "\n";
  const PlanTimings& t = result.timings;
  report << "  time (s): IK guess " << std::fixed << std::setprecision(3) << t.guess << ", build "
         << t.build << ", solve " << t.solve << ", report " << t.report << ", check " << t.check
         << std::defaultfloat << "\n";
  const ResidualCategory* worst = result.check.worst();
  report << "  independent check (tolerance " << result.check.tolerance
         << "): " << (result.check.ok() ? "passed" : "FAILED");
  if (worst) {
    report << ", worst " << worst->name << " " << std::scientific << std::setprecision(3)
           << worst->scaled() << " " << worst->scaled_unit << std::defaultfloat << " at knot "
           << worst->knot;
    if (!worst->contact.empty()) report << ", " << worst->contact;
    if (!worst->detail.empty()) report << ", " << worst->detail;
  }
  report << "\n";
  if (!result.solved) report << "  not solved: " << result.failure << "\n";
  report << "  duration " << result.plan.duration() << " s\n";
  for (std::size_t j = 0; j < result.plan.contacts.size(); ++j) {
    if (!result.plan.contacts[j].free_schedule) continue;
    report << "  schedule found for " << result.plan.contacts[j].name << ": "
           << ActiveKnots(result.plan, j) << "\n";
  }
  std::cout << report.str();
  if (!arguments.output_path.empty()) {
    WritePlanFile(result.plan, arguments.output_path);
    std::cout << "wrote " << arguments.output_path << (result.solved ? "" : " (marked unsolved)")
              << "\n";
  }
  if (!arguments.csv_directory.empty()) {
    const std::vector<std::string> files = ExportPlanCsv(result.plan, arguments.csv_directory);
    std::cout << "wrote " << files.size() << " CSV files to " << arguments.csv_directory << "\n";
  }
  if (!result.solved) {
    std::cout.flush();
    std::cerr << "wbp: error: planning failed" << (g_interrupted ? " (interrupted)" : "")
              << ": see the report above\n";
    std::exit(2);
  }
}

}  // namespace

void AddPlanCommand(CLI::App& app) {
  auto arguments = std::make_shared<PlanArguments>();
  CLI::App* command = app.add_subcommand(
      "plan",
      "plan a trajectory from a spec file (docs/plan_spec.md); exit 0 only for a plan that "
      "passes the independent check, 2 if planning failed");
  command->add_option("spec", arguments->spec_path, "trajectory spec file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", arguments->output_path, "write the plan (JSON)");
  command->add_option("--solver", arguments->solver,
                      "solver backend (overrides the spec's solver.name)");
  command
      ->add_option("--linear-solver", arguments->ipopt_linear_solver,
                   "IPOPT's linear solver: ldl (wbp's) or mumps (overrides "
                   "solver.ipopt_linear_solver)")
      ->check(CLI::IsMember({"ldl", "mumps"}));
  command
      ->add_option("--tolerance", arguments->tolerance,
                   "feasibility tolerance in scaled units (overrides solver.tolerance)")
      ->check(FinitePositiveNumber());
  command
      ->add_option("--max-seconds", arguments->max_seconds,
                   "wall-clock budget of the whole solve (overrides solver.max_seconds)")
      ->check(FinitePositiveNumber());
  command
      ->add_option("--warm-start", arguments->warm_start_path,
                   "seed from an earlier plan (resampled in time if its knot count differs)")
      ->check(CLI::ExistingFile);
  command->add_option("--csv", arguments->csv_directory,
                      "also write one CSV file per quantity into this folder");
  command->add_option("--plugin", arguments->plugins,
                      "constraint plugin library to load (repeatable)");
  command->add_flag("--progress", arguments->progress,
                    "print each solver iteration (cost, worst violation, time) on stderr");
  command->add_flag("--print-entries", arguments->print_entries,
                    "print the registry entries the planner composes from the spec, and exit");
  command->callback([arguments]() { Run(*arguments); });
}

}  // namespace wbp::cli
