#pragma once
/// @file
/// The trajectory spec file (YAML) of `wbp plan`: model, knots and timing, the commanded path,
/// contacts with their schedules, gait symmetry, cost weights, extra registry constraints and
/// solver settings. Format in docs/plan_spec.md:
/// ```yaml
/// model: ../../models/quadruped/quadruped.urdf   # relative to the spec
/// nominal: ../../models/quadruped/nominal_state.json
/// knots: 21
/// duration: 0.625               # T (s); or {min: .., max: ..}
/// duration_tolerance: 0.1       # relative, with a scalar duration (default 0: fixed)
/// time_step: {min: 0.015, max: 0.06}   # default [T/(2N), 2T/N]
/// velocity: [0.4, 0, 0]         # commanded base velocity (m/s, world): moves the nominal
/// contacts:
///   - name: front_left
///     frame: front_left_foot_contact
///     points: [[0, 0, 0]]       # on the frame (m); default its origin
///     kind: point               # point | surface | grasp
///     surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
///     friction: {mu: 1.0, cone: exact, edges: 4}
///     schedule: [[0, 10], [16, 20]]   # knot spans in contact; "always"; "free"
///     clearance: 0.01           # m above the surface when not in contact
/// periodic: {stride: [0.25, 0, 0], mirror: {joints: [[a, b, 1], ...]}}
/// cost: {posture: {base_position: 1, base_orientation: 1, joints: 1}, velocity: 0.01,
///        com_acceleration: 0.001, force: 0.01, torque: 0.01}
/// constraints: [ {type: ..., knots: [a, b], ...} ]   # any registry entry
/// solver: {name: ceres+ipopt, max_iterations: 1000, max_seconds: 60, tolerance: 1e-6,
///          variable_scaling: true}
/// ```

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/model/model.h"
#include "planning/contact_model.h"
#include "planning/spec_model_loader.h"
#include "solvers/solver.h"

namespace wbp {

/// Gait symmetry: the last knot equals the first shifted by `stride` (m, world), or, with a
/// mirror map, its mirror image (docs/trajectory.md "Periodicity and mirror symmetry").
struct TrajectoryPeriodicity {
  bool enabled = false;
  Eigen::Vector3d stride = Eigen::Vector3d::Zero();
  /// The `periodic.mirror` node as written (passed to the `periodic` type), or null.
  YAML::Node mirror;
};

/// Weights of the running cost sum_k h[k] (...) (docs/trajectory.md "Cost").
struct TrajectoryCostWeights {
  double base_position = 1.0;      ///< 1/m^2 on base x, y, z (about the moving nominal)
  double base_orientation = 1.0;   ///< on each quaternion coefficient (about 1/4 rad^-2)
  double joints = 1.0;             ///< 1/rad^2 (or 1/m^2) on every joint
  Eigen::VectorXd q_weights;       ///< the resulting diagonal, size nq (joint_weights applied)
  double velocity = 0.01;          ///< s^2/rad^2 or s^2/m^2 on every v coordinate
  double com_acceleration = 1e-3;  ///< s^4/m^2 on r''
  double force = 1e-2;             ///< on |F_j / W_g|^2 (per unit weight)
  double torque = 1e-2;            ///< on |tau_j / W_g|^2 (1/m^2)
};

/// A parsed trajectory spec. Paths are resolved against the spec's folder.
struct TrajectorySpec {
  std::string file;
  std::string directory;
  std::string yaml_text;  ///< the spec verbatim (stored in the plan)
  std::string model_path;
  std::string frames_path;  ///< "" when the model's default frames file applies
  std::shared_ptr<const Model> model;
  std::vector<std::string> plugins;
  Eigen::VectorXd q_nominal;  ///< at t = 0, size nq
  int num_knots = 0;
  double duration = 0.0;  ///< nominal T (s): the initial guess's time steps are T / (N - 1)
  double duration_min = 0.0;
  double duration_max = 0.0;
  double h_min = 0.0;
  double h_max = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< commanded base velocity (m/s, world)
  /// Contacts, with `schedule` of size num_knots for scheduled ones.
  std::vector<ContactModel> contacts;
  TrajectoryPeriodicity periodicity;
  TrajectoryCostWeights cost;
  YAML::Node constraints;  ///< the user's registry entries (built after plugins)
  std::string solver_name = "ceres+ipopt";
  CommonSolverOptions solver_options;
  /// `solver.variable_scaling`: give the force-like variables (contact forces and torques,
  /// angular momentum and its rate) the weight W_g = m |g| as their typical magnitude
  /// (Problem::SetVariableScales; IPOPT then works on them in units of W_g, as their rows are
  /// written: docs/trajectory.md "Row scaling"). Default true.
  bool variable_scaling = true;
  /// Complementarity homotopy (free schedules): the eps values (N m) of the successive solves.
  std::vector<double> complementarity_eps;

  /// The SpecContext of the constraint entries (model, spec file, folder).
  SpecContext context() const;
  /// The nominal posture at time t: q_nominal with the base moved by velocity * t.
  Eigen::VectorXd NominalAt(double t) const;
};

/// The default backend of `wbp plan`.
constexpr const char* kDefaultPlanSolver = "ceres+ipopt";

/// Reads a trajectory spec file (loads the model).
/// @throws SpecError "<file>:<line>: <field>: ..." for a bad field (unknown field, wrong
/// type, unknown frame or joint, inconsistent timing), std::runtime_error naming the file if
/// it cannot be read.
TrajectorySpec LoadTrajectorySpec(const std::string& path);
/// Same from YAML text; `file` names it in messages and `directory` anchors relative paths.
/// `load_model` loads the URDF (default LoadUrdfModel; `wbp serve` passes its model cache).
TrajectorySpec ParseTrajectorySpec(const std::string& yaml_text, const std::string& file,
                                   const std::string& directory,
                                   const SpecModelLoader& load_model = {});

}  // namespace wbp
