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
#include "tools/wbp/commands.h"
#include "tools/wbp/model_arguments.h"

namespace wbp::cli {
namespace {

struct KinematicsArguments {
  ModelArguments model;
  std::string state_path;
};

std::string ReadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file.is_open()) throw std::runtime_error(path + ": cannot open the state file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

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
  for (const std::string& warning : warnings) std::cerr << "wbp: warning: " << warning << "\n";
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
