#include "planning/ik_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "constraints/spec_error.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"
#include "planning/ik_problem.h"
#include "planning/spec_fields.h"

namespace wbp {

namespace fs = std::filesystem;

SpecContext IkSpec::context() const {
  SpecContext ctx;
  ctx.model = model;
  ctx.file = file;
  ctx.directory = directory;
  return ctx;
}

IkSpec LoadIkSpec(const std::string& path) {
  const SpecFileText file = ReadSpecFile(path, "IK spec");
  return ParseIkSpec(file.text, path, file.directory);
}

IkSpec ParseIkSpec(const std::string& yaml_text, const std::string& file,
                   const std::string& directory, const SpecModelLoader& load_model) {
  const SpecFields f(file, directory);
  YAML::Node root = ParseSpecRoot(yaml_text, file, "an IK spec");
  f.CheckKeys(root,
              {"model", "frames", "fixed_base", "plugins", "nominal", "seed", "cost",
               "joint_limits", "constraints", "solver", "samples"},
              "");
  IkSpec spec;
  spec.file = file;
  spec.directory = directory;

  if (!root["model"]) throw SpecError(file, 1, "model", "missing (path of the URDF)");
  spec.model_path = f.Path(root["model"], "model");
  UrdfLoadOptions load;
  if (root["fixed_base"]) load.floating_base = !f.Bool(root["fixed_base"], "fixed_base");
  if (root["frames"]) load.frames_file = f.Path(root["frames"], "frames");
  try {
    spec.model = LoadSpecModel(load_model, spec.model_path, load);
  } catch (const std::exception& e) {
    throw f.Error(root["model"], "model", e.what());
  }
  const Model& model = *spec.model;

  if (root["plugins"]) spec.plugins = f.Plugins(root["plugins"]);

  spec.q_nominal = root["nominal"] ? f.Posture(root["nominal"], "nominal", model, nullptr)
                                   : model.NeutralConfiguration();
  spec.q_seed =
      root["seed"] ? f.Posture(root["seed"], "seed", model, &spec.q_nominal) : spec.q_nominal;

  double base_position = 10.0, base_orientation = 10.0, joints = 1.0;
  const YAML::Node cost = root["cost"];
  if (cost) {
    if (!cost.IsMap()) throw f.Error(cost, "cost", "expected a map of weights");
    f.CheckKeys(cost, {"base_position", "base_orientation", "joints", "joint_weights"}, "cost");
    if (cost["base_position"])
      base_position = f.NonNegative(cost["base_position"], "cost.base_position");
    if (cost["base_orientation"]) {
      base_orientation = f.NonNegative(cost["base_orientation"], "cost.base_orientation");
    }
    if (cost["joints"]) joints = f.NonNegative(cost["joints"], "cost.joints");
  }
  spec.cost_weights = IkCost::UniformWeights(model, base_position, base_orientation, joints);
  if (cost && cost["joint_weights"]) {
    const YAML::Node weights = cost["joint_weights"];
    if (!weights.IsMap()) {
      throw f.Error(weights, "cost.joint_weights", "expected {joint: weight}");
    }
    for (const auto& item : weights) {
      const std::string name = item.first.Scalar();
      const auto body = model.FindJoint(name);
      if (!body) {
        const std::string mimic = model.MimicJointMessage(name);
        throw f.Error(
            item.first, "cost.joint_weights." + name,
            !mimic.empty() ? mimic : "model '" + model.name + "' has no joint of that name");
      }
      spec.cost_weights[model.bodies[*body].idx_q] =
          f.NonNegative(item.second, "cost.joint_weights." + name);
    }
  }
  if (root["joint_limits"]) spec.joint_limits = f.Bool(root["joint_limits"], "joint_limits");

  spec.constraints = root["constraints"];
  if (spec.constraints && !spec.constraints.IsSequence() && !spec.constraints.IsNull()) {
    throw f.Error(spec.constraints, "constraints", "expected a list of constraint entries");
  }

  spec.solver_name = kDefaultIkSolver;
  spec.solver_options.max_iterations = 500;
  spec.solver_options.max_seconds = 10.0;
  spec.restarts.max_restarts = 8;
  if (const YAML::Node solver = root["solver"]) {
    if (solver.IsScalar()) {
      spec.solver_name = f.String(solver, "solver");
    } else {
      if (!solver.IsMap()) throw f.Error(solver, "solver", "expected a name or {name: ..., ...}");
      f.CheckKeys(solver,
                  {"name", "max_iterations", "max_seconds", "feasibility_tolerance",
                   "optimality_tolerance", "restarts", "random_seed"},
                  "solver");
      if (solver["name"]) spec.solver_name = f.String(solver["name"], "solver.name");
      CommonSolverOptions& o = spec.solver_options;
      if (solver["max_iterations"]) {
        o.max_iterations = f.PositiveInt(solver["max_iterations"], "solver.max_iterations");
      }
      if (solver["max_seconds"])
        o.max_seconds = f.Double(solver["max_seconds"], "solver.max_seconds");
      if (solver["feasibility_tolerance"]) {
        o.feasibility_tolerance =
            f.Double(solver["feasibility_tolerance"], "solver.feasibility_tolerance");
      }
      if (solver["optimality_tolerance"]) {
        o.optimality_tolerance =
            f.Double(solver["optimality_tolerance"], "solver.optimality_tolerance");
      }
      if (solver["restarts"]) {
        const double r = f.Double(solver["restarts"], "solver.restarts");
        if (r != std::floor(r) || r < 0 || r > 1000) {
          throw f.Error(solver["restarts"], "solver.restarts", "expected an integer in [0, 1000]");
        }
        spec.restarts.max_restarts = static_cast<int>(r);
      }
      if (solver["random_seed"]) {
        spec.restarts.random_seed =
            static_cast<unsigned>(f.PositiveInt(solver["random_seed"], "solver.random_seed"));
      }
      std::string error;
      if (!o.Validate(&error)) throw f.Error(solver, "solver", error);
    }
    f.CheckSolverName(solver, spec.solver_name);
  }

  if (const YAML::Node samples = root["samples"]) {
    if (!samples.IsSequence() || samples.size() == 0) {
      throw f.Error(samples, "samples", "expected a non-empty list of times in seconds");
    }
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double t = f.Double(samples[i], "samples[" + std::to_string(i) + "]");
      if (!spec.samples.empty() && !(t > spec.samples.back())) {
        throw f.Error(samples[i], "samples[" + std::to_string(i) + "]",
                      "times must increase strictly");
      }
      spec.samples.push_back(t);
    }
  }
  if (spec.samples.empty()) spec.samples.push_back(0.0);
  return spec;
}

}  // namespace wbp
