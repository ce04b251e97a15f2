// `wbp view`: writes one self-contained HTML page that plays a plan (or shows postures) in 3D
// with plots beside it (viewer/, docs/view.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"
#include "core/model/urdf_visuals.h"
#include "planning/plan_check.h"
#include "planning/plan_io.h"
#include "planning/plan_model.h"
#include "tools/wbp/commands.h"
#include "viewer/view_data.h"
#include "viewer/view_page.h"

namespace wbp::cli {
namespace {

namespace fs = std::filesystem;

struct ViewArguments {
  std::string input_path;
  std::string output_path;
  std::string model_path;
  std::vector<std::string> package_path;
  std::string three_dir = viewer::DefaultThreeJsDir();
  std::string title;
  int max_triangles = 120000;
  int samples_per_interval = 8;
  bool cones = false;
  bool no_check = false;
};

std::string ReadText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot read the file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string Megabytes(std::size_t bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << bytes / 1e6 << " MB";
  return s.str();
}

void Run(const ViewArguments& arguments) {
  const std::string text = ReadText(arguments.input_path);
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(arguments.input_path + ": not JSON: " + e.what());
  }
  viewer::ViewDataOptions options;
  options.title = arguments.title.empty() ? fs::path(arguments.input_path).filename().string()
                                          : arguments.title;
  options.max_triangles = arguments.max_triangles;
  options.samples_per_interval = arguments.samples_per_interval;
  options.friction_cones = arguments.cones;
  std::vector<std::string> warnings;
  viewer::RobotGeometryStatistics statistics;
  nlohmann::json data;
  std::string what;
  if (document.is_object() && document.value("format", "") == "wbp-plan") {
    const Plan plan = ReadPlanFile(arguments.input_path);
    const LoadedPlanModel loaded =
        LoadPlanModel(plan, arguments.input_path, arguments.model_path, arguments.package_path);
    const VisualModel visuals =
        LoadUrdfVisualModel(loaded.model, loaded.urdf_path, arguments.package_path, &warnings);
    PlanCheckReport report;
    bool checked = false;
    if (!arguments.no_check) {
      try {
        report = CheckPlan(plan, loaded.model);
        checked = true;
      } catch (const std::exception& e) {
        warnings.push_back(std::string("wbp check failed, no residual plot: ") + e.what());
      }
    }
    data = viewer::PlanViewData(loaded.model, visuals, plan, checked ? &report : nullptr, options,
                                &statistics, warnings);
    what = "plan of " + std::to_string(plan.num_knots()) + " knots, " +
           std::to_string(plan.contacts.size()) + " contacts";
  } else {
    if (arguments.model_path.empty()) {
      throw std::runtime_error(arguments.input_path +
                               ": not a plan file (no \"format\": \"wbp-plan\"); a posture "
                               "needs --model URDF");
    }
    std::vector<nlohmann::json> states;
    if (document.is_object() && document.contains("states") && document["states"].is_array()) {
      for (const nlohmann::json& s : document["states"]) states.push_back(s);
    } else {
      states.push_back(document);
    }
    if (states.empty()) throw std::runtime_error(arguments.input_path + ": no states");
    UrdfLoadOptions load;
    load.package_path = arguments.package_path;
    load.floating_base =
        !(states.front().is_object() && states.front().value("fixed_base", false) == true);
    const Model model = LoadUrdfModel(arguments.model_path, load, &warnings);
    const VisualModel visuals =
        LoadUrdfVisualModel(model, arguments.model_path, arguments.package_path, &warnings);
    std::vector<Eigen::VectorXd> postures;
    for (std::size_t i = 0; i < states.size(); ++i) {
      postures.push_back(
          ParseRobotStateJson(
              model, states[i].dump(),
              arguments.input_path +
                  (states.size() > 1 ? " states[" + std::to_string(i) + "]" : std::string()))
              .q);
    }
    data = viewer::PostureViewData(model, visuals, postures, options, &statistics, warnings);
    what = std::to_string(postures.size()) + " posture" + (postures.size() > 1 ? "s" : "");
  }
  for (const std::string& w : warnings) std::cerr << "wbp: warning: " << w << "\n";
  const std::string page = viewer::ViewPageHtml(data, arguments.three_dir);
  const std::string temporary = arguments.output_path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << page;
    if (!out.flush()) throw std::runtime_error(arguments.output_path + ": cannot write");
  }
  fs::rename(temporary, arguments.output_path);
  std::cout << "wrote " << arguments.output_path << " (" << Megabytes(page.size()) << "): " << what
            << "; robot from its " << (statistics.visual ? "visual" : "collision") << " geometry, "
            << statistics.shapes << " shapes, " << statistics.meshes << " mesh files, "
            << statistics.triangles_kept << " triangles kept of " << statistics.triangles_read
            << " read (" << Megabytes(statistics.bytes) << " of mesh data)\n";
}

}  // namespace

void AddViewCommand(CLI::App& app) {
  auto arguments = std::make_shared<ViewArguments>();
  CLI::App* command = app.add_subcommand(
      "view",
      "write one self-contained HTML page that plays a plan (or shows postures) in 3D, with "
      "plots (docs/view.md)");
  command
      ->add_option("input", arguments->input_path,
                   "plan file (docs/plan_format.md) or posture / state JSON (wbp ik -o)")
      ->required();
  command->add_option("-o,--output", arguments->output_path, "the HTML page to write")->required();
  command->add_option("--model", arguments->model_path,
                      "URDF: required for a posture; for a plan, instead of the plan's model");
  command
      ->add_option("--package-path", arguments->package_path,
                   "root folder for package:// URIs (repeatable)")
      ->expected(1)
      ->take_all();
  command
      ->add_option("--max-triangles", arguments->max_triangles,
                   "mesh triangles embedded for the whole robot (meshes are decimated to it)")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  command
      ->add_option("--samples-per-interval", arguments->samples_per_interval,
                   "poses sampled per knot interval (playback is interpolated between them)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  command->add_flag("--cones", arguments->cones, "show friction cones when the page opens");
  command->add_flag("--no-check", arguments->no_check,
                    "do not run the plan checker (no residual plot)");
  command->add_option("--title", arguments->title, "page title (default: the input file name)");
  command
      ->add_option("--three-dir", arguments->three_dir,
                   "libjs-three's folder (three.min.js, examples/js/controls/)")
      ->capture_default_str();
  command->callback([arguments]() { Run(*arguments); });
}

}  // namespace wbp::cli
