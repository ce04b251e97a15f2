// libFuzzer target: robot-state JSON (`wbp kinematics`, spec postures) on the quadruped, and
// the kinematics of every accepted state must be finite.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"

namespace {
const wbp::Model& Quadruped() {
  static const wbp::Model model = [] {
    std::vector<std::string> warnings;
    return wbp::LoadUrdfModel(std::string(WBP_SOURCE_DIR) + "/models/quadruped/quadruped.urdf", {},
                              &warnings);
  }();
  return model;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const wbp::Model& model = Quadruped();
  wbp::RobotState state;
  try {
    state = wbp::ParseRobotStateJson(model, std::string(reinterpret_cast<const char*>(data), size),
                                     "fuzz.json");
  } catch (const std::exception&) {
    return 0;
  }
  wbp::KinematicsData kinematics(model);
  wbp::ForwardKinematics(model, kinematics, state.q);
  // Accepted positions are below 1e100 and the model's masses are ordinary: never inf/NaN.
  if (!kinematics.p_WCm.allFinite()) std::abort();
  return 0;
}
