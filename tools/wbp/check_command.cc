// `wbp check`: re-checks a plan file against its model with the independent checker
// (planning/plan_check.h) and prints the worst residual of each category.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "planning/plan_check.h"
#include "planning/plan_io.h"
#include "planning/plan_model.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/finite_positive_number.h"

namespace wbp::cli {
namespace {

struct CheckArguments {
  std::string plan_path;
  double tolerance = 1e-6;
  std::string model_path;
  std::vector<std::string> package_path;
  bool json = false;
};

std::string Scientific(double x) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(3) << x;
  return s.str();
}

std::string Where(const ResidualCategory& c) {
  if (c.rows == 0) return "";
  std::string out = "knot " + std::to_string(c.knot);
  if (!c.contact.empty()) out += ", " + c.contact;
  if (!c.detail.empty()) out += ", " + c.detail;
  return out;
}

void PrintText(std::ostream& out, const CheckArguments& arguments, const Plan& plan,
               const LoadedPlanModel& loaded, const PlanCheckReport& report) {
  out << "wbp check: " << arguments.plan_path << ": model '" << loaded.model.name << "' ("
      << loaded.urdf_path << "), " << plan.num_knots() << " knots, " << plan.contacts.size()
      << " contacts, duration " << plan.duration() << " s, weight m|g| = " << report.weight
      << " N, tolerance " << report.tolerance << " (scaled units)\n";
  if (!plan.solver.backend.empty()) {
    out << "  solver: " << plan.solver.backend << ", status '" << plan.solver.status << "', "
        << (plan.solver.solved ? "solved" : "NOT solved") << ", " << plan.solver.iterations
        << " iterations, " << plan.solver.time_seconds << " s, its worst violation "
        << Scientific(plan.solver.worst_violation) << "\n";
  }
  out << "  " << std::left << std::setw(20) << "category" << std::right << std::setw(6) << "rows"
      << "  " << std::left << std::setw(22) << "worst" << std::setw(16) << "scaled"
      << "where\n";
  for (const ResidualCategory& c : report.categories) {
    out << "  " << std::left << std::setw(20) << c.name << std::right << std::setw(6) << c.rows
        << "  " << std::left;
    if (c.rows == 0) {
      out << std::setw(22) << "-" << std::setw(16) << "-"
          << "(no rows)\n";
      continue;
    }
    out << std::setw(22) << (Scientific(c.worst) + " " + c.unit) << std::setw(16)
        << (Scientific(c.scaled()) + (c.scale == 1.0 ? "" : " " + c.scaled_unit)) << Where(c);
    if (!(c.scaled() <= report.tolerance)) {
      out << "  VIOLATED (" << c.violated << " of " << c.rows << " rows)";
    }
    out << "\n";
  }
  for (const std::string& line : report.not_checked) out << "  not checked: " << line << "\n";
  if (!loaded.hash_matches) out << "  model: " << loaded.hash_message << "\n";
  const ResidualCategory* worst = report.worst();
  out << (report.ok() ? "PASS" : "FAIL");
  if (worst != nullptr) {
    out << ": worst " << worst->name << " " << Scientific(worst->scaled()) << " (" << Where(*worst)
        << ")";
  }
  out << "\n";
}

void PrintJson(std::ostream& out, const CheckArguments& arguments, const Plan& plan,
               const LoadedPlanModel& loaded, const PlanCheckReport& report) {
  nlohmann::ordered_json doc;
  doc["plan"] = arguments.plan_path;
  doc["model"] = loaded.urdf_path;
  doc["model_hash_matches"] = loaded.hash_matches;
  if (!loaded.hash_matches) doc["model_hash_message"] = loaded.hash_message;
  doc["knots"] = plan.num_knots();
  doc["solver"] = {{"backend", plan.solver.backend},
                   {"status", plan.solver.status},
                   {"solved", plan.solver.solved},
                   {"iterations", plan.solver.iterations},
                   {"time_seconds", plan.solver.time_seconds},
                   {"worst_violation", plan.solver.worst_violation}};
  doc["tolerance"] = report.tolerance;
  doc["weight"] = report.weight;
  doc["ok"] = report.ok();
  doc["categories"] = nlohmann::ordered_json::array();
  for (const ResidualCategory& c : report.categories) {
    nlohmann::ordered_json entry;
    entry["name"] = c.name;
    entry["description"] = c.description;
    entry["rows"] = c.rows;
    entry["violated"] = c.violated;
    entry["worst"] = c.worst;
    entry["unit"] = c.unit;
    entry["scaled"] = c.scaled();
    entry["scaled_unit"] = c.scaled_unit;
    entry["knot"] = c.rows == 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(c.knot);
    entry["contact"] = c.contact;
    entry["detail"] = c.detail;
    doc["categories"].push_back(entry);
  }
  doc["not_checked"] = report.not_checked;
  out << doc.dump(2) << "\n";
}

void Run(const CheckArguments& arguments) {
  const Plan plan = ReadPlanFile(arguments.plan_path);
  const LoadedPlanModel loaded =
      LoadPlanModel(plan, arguments.plan_path, arguments.model_path, arguments.package_path);
  PlanCheckOptions options;
  options.tolerance = arguments.tolerance;
  PlanCheckReport report;
  try {
    report = CheckPlan(plan, loaded.model, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(arguments.plan_path + ": " + e.what());
  }
  if (arguments.json) {
    PrintJson(std::cout, arguments, plan, loaded, report);
  } else {
    PrintText(std::cout, arguments, plan, loaded, report);
  }
  std::cout.flush();
  if (!report.ok()) {
    std::string list;
    int count = 0;
    for (const ResidualCategory& c : report.categories) {
      if (c.scaled() <= report.tolerance) continue;
      ++count;
      if (count <= 3) {
        list += (list.empty() ? "" : "; ") + c.name + " " + Scientific(c.worst) + " " + c.unit +
                " at " + Where(c);
      }
    }
    std::cerr << "wbp: error: " << arguments.plan_path << ": " << count
              << " residual categories above the tolerance " << report.tolerance << ": " << list
              << (count > 3 ? "; ..." : "") << "\n";
    std::exit(2);
  }
  // A plan its planner wrote as unsolved is rejected even when these residuals pass: the
  // spec's own `constraints:` entries (and periodicity) are not re-evaluated here.
  if (!plan.solver.backend.empty() && !plan.solver.solved) {
    if (!arguments.json) {
      std::cout << "REJECTED: the plan is marked unsolved (status '" << plan.solver.status
                << "'); its spec's constraints entries are not re-checked here\n";
    }
    std::cout.flush();
    std::cerr << "wbp: error: " << arguments.plan_path
              << ": residuals pass, but the plan is marked unsolved (solver " << plan.solver.backend
              << ", status '" << plan.solver.status << "')\n";
    std::exit(2);
  }
  if (!loaded.hash_matches) {
    std::cerr << "wbp: error: " << arguments.plan_path << ": residuals pass, but "
              << loaded.hash_message << "\n";
    std::exit(3);
  }
}

}  // namespace

void AddCheckCommand(CLI::App& app) {
  auto arguments = std::make_shared<CheckArguments>();
  CLI::App* command = app.add_subcommand(
      "check",
      "re-check every residual of a plan file against its model (docs/trajectory.md); exit 2 "
      "above the tolerance or for a plan marked unsolved, 3 if the model changed");
  command->add_option("plan", arguments->plan_path, "plan file (JSON, docs/plan_format.md)")
      ->required();
  command
      ->add_option("--tolerance", arguments->tolerance,
                   "largest residual accepted, in scaled units (forces / m|g|)")
      ->check(FinitePositiveNumber())
      ->capture_default_str();
  command->add_option("--model", arguments->model_path,
                      "check against this URDF instead of the plan's model");
  command
      ->add_option("--package-path", arguments->package_path,
                   "root folder for package:// URIs (repeatable)")
      ->expected(1)
      ->take_all();
  command->add_flag("--json", arguments->json, "print the report as JSON");
  command->callback([arguments]() { Run(*arguments); });
}

}  // namespace wbp::cli
