#pragma once
/// @file
/// The data a `wbp view` page shows, as one JSON document: the robot's geometry
/// (viewer/robot_geometry.h), body poses sampled along the motion, and for a plan the scene
/// (its contact surfaces), the contacts with their schedules, per-knot quantities for the plots
/// and the worst `wbp check` residual per knot. docs/view.md lists every field.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/visual_model.h"
#include "planning/plan.h"
#include "planning/plan_check.h"
#include "viewer/robot_geometry.h"

namespace wbp::viewer {

/// Options of the view data.
struct ViewDataOptions {
  std::string title;
  int max_triangles = 120000;    ///< robot mesh budget for the page (viewer/robot_geometry.h)
  int samples_per_interval = 8;  ///< poses per knot interval (>= 1), knot poses exact
  bool friction_cones = false;   ///< cones shown when the page opens (a toggle on the page)
};

/// A plan's view data. Poses at t[k-1] + j/S h[k] (S = samples_per_interval) use the plan's
/// playback (planning/plan_playback.h), so sample k S is knot k exactly; each sample holds every
/// body's position (m, world) and quaternion (x, y, z, w) and the CoM (m, world), base64 float32.
/// `check` (may be null) gives the per-knot residual plot and the verdict line.
/// @throws std::invalid_argument if the plan has no knots or does not fit the model.
nlohmann::json PlanViewData(const Model& model, const VisualModel& visual_model, const Plan& plan,
                            const PlanCheckReport* check, const ViewDataOptions& options,
                            RobotGeometryStatistics* statistics,
                            std::vector<std::string>& warnings);

/// The view data of one or more postures (configurations of size nq), shown one second apart
/// and held: no scene (the page draws a ground grid at z = 0), no contacts.
/// @throws std::invalid_argument if `postures` is empty or a size differs from nq.
nlohmann::json PostureViewData(const Model& model, const VisualModel& visual_model,
                               const std::vector<Eigen::VectorXd>& postures,
                               const ViewDataOptions& options, RobotGeometryStatistics* statistics,
                               std::vector<std::string>& warnings);

}  // namespace wbp::viewer
