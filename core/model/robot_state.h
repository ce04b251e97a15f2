#pragma once
/// @file
/// The robot-state JSON format: a configuration and velocity written by joint name.
/// ```
/// {"base": {"position": [x, y, z], "quaternion_wxyz": [w, x, y, z],
///           "linear_velocity_world": [..], "angular_velocity_world": [..]},
///  "joints": {"<joint>": {"position": p, "velocity": v}},
///  "fixed_base": false}
/// ```
/// Base linear velocity is the velocity of the base frame origin in world axes (m/s), angular
/// velocity in world axes (rad/s); they are converted to the body-frame v of core/model/model.h.
/// Velocities are optional (default 0). Joint positions in rad or m.

#include <Eigen/Core>
#include <string>

#include "core/model/model.h"

namespace wbp {

/// A configuration q (size nq) and velocity v (size nv) in the conventions of model.h.
struct RobotState {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
};

/// Parses the state JSON format above for this model.
/// @throws std::runtime_error naming source_name and the field (unknown joint, missing joint,
/// wrong type, NaN, non-unit quaternion, "fixed_base" disagreeing with the model).
RobotState ParseRobotStateJson(const Model& model, const std::string& json_text,
                               const std::string& source_name);

/// Writes q, v in the same format (pretty JSON, 2-space indent).
std::string RobotStateToJson(const Model& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v);

}  // namespace wbp
