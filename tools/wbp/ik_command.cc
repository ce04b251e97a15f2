// `wbp ik`: solves the inverse-kinematics problem(s) of a spec file, prints a report (status,
// time, iterations, each constraint's violation) and writes the posture(s) as state JSON.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/model/robot_state.h"
#include "core/util/file_io.h"
#include "planning/close_collision_pairs.h"
#include "planning/ik_check.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "solvers/solver.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/model_arguments.h"

namespace wbp::cli {
namespace {

struct IkArguments {
  std::string spec_path;
  std::string output_path;
  std::string solver;
  std::vector<std::string> plugins;
  bool progress = false;
  bool strict_inertia = false;
};

// Prints one line per solver iteration on stderr (iteration, cost, worst violation, time).
bool PrintProgress(const IterationInfo& info) {
  std::fprintf(stderr, "  iteration %5d  cost %-13.6g  worst violation %-10.3e  %8.3f s\n",
               info.iteration, info.cost, info.max_violation, info.elapsed_seconds);
  return true;
}

void PrintSolution(std::ostream& out, const IkSolution& s) {
  const SolveResult& r = s.result;
  out << "posture " << s.knot << " (t = " << s.time << " s): " << (s.ok ? "solved" : "FAILED")
      << " by " << r.solver << ", status '" << ToString(r.status) << "', " << std::setprecision(3)
      << std::fixed << 1e3 * r.wall_seconds << " ms, " << r.iterations << " iterations, cost "
      << std::setprecision(6) << std::defaultfloat << r.cost << "\n";
  if (!r.message.empty()) out << "  solver: " << r.message << "\n";
  std::size_t width = 10;
  for (const ConstraintViolation& v : s.violations) width = std::max(width, v.name.size());
  out << "  " << std::left << std::setw(static_cast<int>(width)) << "constraint"
      << "  rows"
      << "   violation  worst row\n";
  for (const ConstraintViolation& v : s.violations) {
    out << "  " << std::left << std::setw(static_cast<int>(width)) << v.name << "  " << std::right
        << std::setw(4) << v.num_rows << "  " << std::setw(10) << std::setprecision(3)
        << std::scientific << v.max_violation << std::defaultfloat;
    if (v.max_violation > s.tolerance) out << "  " << v.worst_row << "  VIOLATED";
    out << "\n";
  }
}

void WriteOutput(const IkSpec& spec, const std::vector<IkSolution>& solutions,
                 const std::string& path) {
  const Model& model = *spec.model;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  std::string text;
  if (spec.samples.size() == 1) {
    text = RobotStateToJson(model, solutions.front().q, v);
  } else {
    nlohmann::ordered_json document;
    document["times"] = nlohmann::ordered_json::array();
    document["states"] = nlohmann::ordered_json::array();
    for (const IkSolution& s : solutions) {
      document["times"].push_back(s.time);
      document["states"].push_back(nlohmann::ordered_json::parse(RobotStateToJson(model, s.q, v)));
    }
    text = document.dump(2) + "\n";
  }
  WriteFileAtomically(path, text, "posture file");
}

void Run(const IkArguments& arguments) {
  IkSpec spec = LoadIkSpec(arguments.spec_path);
  if (arguments.strict_inertia) {
    // The spec loads its model with the default (warning) inertia checks; load it once more
    // strictly so that an invalid inertia stops here with the loader's message.
    UrdfLoadOptions strict;
    strict.floating_base = spec.model->floating_base;
    strict.load_frames_file = false;
    strict.strict_inertia = true;
    std::vector<std::string> repeated_warnings;
    LoadUrdfModel(spec.model_path, strict, &repeated_warnings);
  }
  if (!arguments.solver.empty()) {
    MakeSolver(arguments.solver);  // throws for an unknown name, listing the known ones
    spec.solver_name = arguments.solver;
  }
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string& plugin : spec.plugins) registry.LoadPlugin(plugin);
  for (const std::string& plugin : arguments.plugins) registry.LoadPlugin(plugin);
  if (arguments.progress) spec.solver_options.callback = PrintProgress;
  std::unique_ptr<Solver> solver = MakeSolver(spec.solver_name, spec.solver_options);

  // Robot collision pairs already within their clearance at the nominal posture are named
  // before the first solve (planning/close_collision_pairs.h).
  const std::vector<IkSolution> solutions =
      SolveIkSequence(spec, registry, *solver, [&](const std::string& warning) {
        std::cerr << "wbp: warning: " << arguments.spec_path << ": " << warning << "\n";
      });
  std::ostringstream report;
  report << "wbp ik: " << arguments.spec_path << ": model '" << spec.model->name << "' ("
         << spec.model->nq << " coordinates), " << spec.samples.size() << " posture(s), solver "
         << spec.solver_name << ", tolerance " << spec.solver_options.feasibility_tolerance << "\n";
  bool ok = solutions.size() == spec.samples.size();
  for (const IkSolution& s : solutions) {
    PrintSolution(report, s);
    ok = ok && s.ok;
    // The independent re-check (planning/ik_check.h), in each entry's natural unit; a
    // posture counts as solved only if it passes at the spec's tolerance.
    const PostureCheck& check = s.check;
    const double tolerance = spec.solver_options.feasibility_tolerance;
    std::string unchecked;
    for (const EntryCheck& e : check.entries) {
      if (!e.checked) unchecked += (unchecked.empty() ? "" : ", ") + e.name;
    }
    const bool passed = check.worst() <= tolerance;
    report << "  independent check: worst " << std::scientific << std::setprecision(3)
           << check.worst() << " (m or rad), tolerance " << tolerance << std::defaultfloat
           << (passed ? ": passed" : ": FAILED")
           << (unchecked.empty() ? "" : "; not re-checked: " + unchecked) << "\n";
    if (!passed) {
      for (const EntryCheck& e : check.entries) {
        if (!e.checked || e.violation <= tolerance) continue;
        report << "    " << e.name << " (" << e.type << ") violated by " << std::scientific
               << std::setprecision(3) << e.violation << std::defaultfloat << " (" << e.detail
               << ")\n";
      }
      if (check.joint_limit_violation > tolerance) {
        report << "    joint limits violated by " << check.joint_limit_violation << "\n";
      }
      if (check.quaternion_norm_error > tolerance) {
        report << "    base quaternion norm off by " << check.quaternion_norm_error << "\n";
      }
    }
  }
  if (!ok && solutions.size() < spec.samples.size()) {
    report << "stopped after posture " << solutions.back().knot << " of " << spec.samples.size()
           << "\n";
  }
  std::cout << report.str();
  if (!arguments.output_path.empty() && ok) {
    WriteOutput(spec, solutions, arguments.output_path);
    std::cout << "wrote " << arguments.output_path << "\n";
  }
  if (!ok) {
    std::cout.flush();
    std::cerr << "wbp: error: IK failed: constraints remain violated (see the report)\n";
    std::exit(2);
  }
}

}  // namespace

void AddIkCommand(CLI::App& app) {
  auto arguments = std::make_shared<IkArguments>();
  CLI::App* command = app.add_subcommand(
      "ik", "solve the inverse kinematics of a spec file (docs/ik.md); exit 2 if it fails");
  command->add_option("spec", arguments->spec_path, "IK spec file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", arguments->output_path,
                      "write the posture (state JSON; a sequence: {times, states})");
  command->add_option("--solver", arguments->solver,
                      "solver backend (overrides the spec's solver.name)");
  command->add_option("--plugin", arguments->plugins,
                      "constraint plugin library to load (repeatable)");
  command->add_flag(
      "--progress", arguments->progress,
      "print each solver iteration (iteration, cost, worst violation, time) on stderr");
  AddStrictInertiaFlag(*command, arguments->strict_inertia);
  command->callback([arguments]() { Run(*arguments); });
}

}  // namespace wbp::cli
