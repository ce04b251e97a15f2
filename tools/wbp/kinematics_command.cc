// `wbp kinematics`: evaluates a robot state and prints CoM, centroidal momentum and frame poses.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/robot_state.h"
#include "core/util/file_io.h"
#include "core/util/text.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/model_arguments.h"

namespace wbp::cli {
namespace {

struct KinematicsArguments {
  ModelArguments model;
  std::string state_path;
};

std::string ReadFile(const std::string& path) { return ReadInputFile(path, "state file (JSON)"); }

// True if the state asks for a fixed base ("fixed_base": true); other problems with the file are
// reported by ParseRobotStateJson.
bool StateWantsFixedBase(const std::string& json_text) {
  const nlohmann::json document = nlohmann::json::parse(json_text, nullptr, false);
  if (document.is_discarded() || !document.is_object() || !document.contains("fixed_base")) {
    return false;
  }
  const nlohmann::json& fixed = document["fixed_base"];
  return fixed.is_boolean() && fixed.get<bool>();
}

nlohmann::ordered_json Vector(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }

nlohmann::ordered_json Rows(const Eigen::Matrix3d& R) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({R(i, 0), R(i, 1), R(i, 2)});
  return rows;
}

void Run(const KinematicsArguments& arguments) {
  const std::string state_text = ReadFile(arguments.state_path);
  std::vector<std::string> warnings;
  const Model model =
      LoadUrdfModel(arguments.model.urdf_path,
                    ToLoadOptions(arguments.model, StateWantsFixedBase(state_text)), &warnings);
  const RobotState state = ParseRobotStateJson(model, state_text, arguments.state_path);

  KinematicsData data(model);
  ForwardKinematics(model, data, state.q);
  CentroidalMomentumDerivatives(model, data, state.v);
  const Eigen::Vector3d com_velocity = data.J_com * state.v;

  // A state whose scale overflows (positions near 1e100 with a heavy model) must not print
  // null CoM or momentum as if it were an answer: name what overflowed.
  const auto require_finite = [&](const auto& value, const std::string& what) {
    if (!value.allFinite()) {
      throw std::runtime_error(arguments.state_path + ": the " + what +
                               " overflows to infinity or NaN for this state; expected positions "
                               "and velocities of a physical scale (m, rad, m/s, rad/s)");
    }
  };
  require_finite(Eigen::Matrix<double, 1, 1>(model.total_mass), "total mass of the model");
  require_finite(data.p_WCm, "centre of mass");
  require_finite(com_velocity, "centre-of-mass velocity");
  require_finite(data.h, "centroidal momentum");
  for (int i = 0; i < model.num_frames(); ++i) {
    const Eigen::Isometry3d X_WF = FramePose(model, data, i);
    require_finite(X_WF.matrix(), "pose of frame '" + model.frames[i].name + "'");
  }
  nlohmann::ordered_json out;
  out["model"] = model.name;
  out["mass"] = model.total_mass;
  out["com_world"] = Vector(data.p_WCm);
  out["com_velocity_world"] = Vector(com_velocity);
  out["centroidal_momentum"] = {{"linear_world", Vector(data.h.head<3>())},
                                {"angular_about_com_world", Vector(data.h.tail<3>())}};
  nlohmann::ordered_json frames = nlohmann::ordered_json::object();
  for (int i = 0; i < model.num_frames(); ++i) {
    const Frame& frame = model.frames[i];
    frames[frame.name] = {{"body", model.bodies[frame.body].name},
                          {"position_world", Vector(FramePose(model, data, i).translation())},
                          {"rotation_world", Rows(FramePose(model, data, i).linear())}};
  }
  out["frames"] = frames;
  std::cout << out.dump(2) << "\n";
  // Only after success: a failing command prints nothing but its one error line.
  for (const std::string& warning : warnings)
    std::cerr << "wbp: warning: " << OneLine(warning) << "\n";
}

}  // namespace

void AddKinematicsCommand(CLI::App& app) {
  auto arguments = std::make_shared<KinematicsArguments>();
  CLI::App* command = app.add_subcommand(
      "kinematics",
      "Evaluate a robot state: print mass, CoM and its velocity, centroidal momentum and the "
      "world pose of every body and frame, as JSON");
  AddModelArguments(*command, arguments->model);
  command->add_option("STATE", arguments->state_path, "Robot state (JSON, see docs/cli.md)")
      ->required();
  command->callback([arguments]() { Run(*arguments); });
}

}  // namespace wbp::cli
