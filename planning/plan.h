#pragma once
/// @file
/// A trajectory plan in memory: the model it was made for, the spec, the contacts and, per
/// knot, the planner's every variable (docs/trajectory.md for the formulation, docs/plan_format.md
/// for the file). Read and written by planning/plan_io.h; verified by planning/plan_check.h.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "planning/contact_model.h"

namespace wbp {

/// The plan file's format name and the version this code writes. It reads this version and
/// every earlier one (version 1: no `multipliers`).
inline constexpr const char* kPlanFormatName = "wbp-plan";
inline constexpr int kPlanFormatVersion = 6;

/// Which robot model a plan was made for: the URDF path as the spec gave it, the absolute path
/// it resolved to, and FNV-1a 64 hashes of the URDF and frames-file bytes (planning/file_hash.h)
/// so a checker can tell that the model changed. `frames_path` is "" if no frames file was read.
struct PlanModelInfo {
  std::string path;
  std::string resolved_path;
  std::string hash;  ///< "fnv1a64:<16 hex digits>"
  std::string frames_path;
  std::string frames_hash;  ///< "" when there is no frames file
};

/// The time-step and duration bounds (s) the plan was solved under.
struct PlanTimeBounds {
  double h_min = 0.0;
  double h_max = std::numeric_limits<double>::infinity();
  double duration_min = 0.0;
  double duration_max = std::numeric_limits<double>::infinity();
};

/// The solver's tolerances (in the scaled units of docs/trajectory.md, "Row scaling").
struct PlanTolerances {
  double feasibility = 1e-6;
};

/// What the solver reported. `worst_violation` is the solver's own measure (scaled units).
struct SolverStatistics {
  std::string backend;
  std::string status;
  bool solved = false;
  int iterations = 0;
  double time_seconds = 0.0;
  double worst_violation = 0.0;
};

/// One contact's state at one knot: world positions of its points (m, in the order of
/// ContactModel::points_on_frame), force (N, world) and torque (N m, world axes, about the mean
/// of the points), and whether it is active (for a free schedule: loaded, as the solver saw it).
struct PlanContactState {
  std::vector<Eigen::Vector3d> points_W;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();
  bool active = false;
};

/// The variables of one knot. `h` is t[k] - t[k-1] (s) for k >= 1 and 0 (unused) at k = 0.
/// q, v follow core/model/model.h; com r (m), com_velocity r' (m/s), com_acceleration r''
/// (m/s^2), angular_momentum L about the CoM (kg m^2/s), angular_momentum_rate L' (N m), all in
/// world axes. `contacts` is indexed like Plan::contacts.
struct PlanKnot {
  double t = 0.0;
  double h = 0.0;
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum_rate = Eigen::Vector3d::Zero();
  std::vector<PlanContactState> contacts;
};

/// Two collision geometries of the model (CollisionGeometry::name) that must stay at least
/// `min_distance` (m) apart at every knot and, for each fraction alpha in `between_knots`
/// (each in (0, 1)), at the posture q[k-1] (+) alpha h[k] v[k] of every step k >= 1.
struct PlanCollisionPair {
  std::string geometry_a;
  std::string geometry_b;
  double min_distance = 0.0;
  std::vector<double> between_knots;
};

/// The periodicity of a gait (the spec's `periodic` section, docs/trajectory.md "Periodicity
/// and mirror symmetry"): the last knot is the first shifted by `stride` (m, world) or, with
/// `mirror`, its mirror image through the sagittal x-z plane with the joints of `joint_pairs`
/// swapped (q_last[b] = sign q_first[a], q_last[a] = sign q_first[b]; unlisted joints map to
/// themselves). Absent (`enabled` false) for plans without one and for version 1-2 files
/// (format version 3 records it).
struct PlanPeriodicity {
  struct JointPair {
    std::string a;
    std::string b;
    double sign = 1.0;
  };
  bool enabled = false;
  /// The entry's name ("" for the spec's `periodic` section).
  std::string name;
  /// The two knots the rows tie (`last_knot` against `first_knot`); -1: the plan's first and
  /// last knots (the spec's section).
  int first_knot = -1;
  int last_knot = -1;
  Eigen::Vector3d stride = Eigen::Vector3d::Zero();
  bool mirror = false;
  std::vector<JointPair> joint_pairs;
};

/// The solver's multipliers at the plan's point, so that a re-plan of a problem with the same
/// structure can start IPOPT from the whole primal-dual point (docs/plan_format.md,
/// "multipliers"). They are indexed like the planner's NLP, which `structure` identifies: a
/// hash of its variable and row names in order (TrajectoryProblem::StructureHash). Sign
/// convention and units as SolveResult's (solvers/solver.h): per row of the scaled units of
/// docs/trajectory.md "Row scaling", per variable of the cost's units per variable unit.
/// Empty (`structure` "") if the plan has none (version 1 files, backends without them).
struct PlanMultipliers {
  std::string structure;         ///< "fnv1a64:<16 hex digits>", or "" for none
  Eigen::VectorXd constraints;   ///< lambda, one per NLP row
  Eigen::VectorXd quaternions;   ///< mu, one per unit-quaternion row |q|^2 = 1
  Eigen::VectorXd lower_bounds;  ///< z_L >= 0, one per NLP variable
  Eigen::VectorXd upper_bounds;  ///< z_U >= 0, one per NLP variable
  bool empty() const { return structure.empty(); }
};

/// The values of one variable block of the planner's NLP that the per-knot quantities do not
/// hold (format version 6), e.g. a sole's normal force shares (`friction_cone` with a center of
/// pressure) or a user plugin's own block: what a warm start needs to start at the plan's point.
struct PlanBlockValues {
  std::string
      name;  ///< the block's name in the NLP, e.g. "friction_left_foot/normal_force_shares@3"
  Eigen::VectorXd values;
};

/// A whole plan (docs/plan_format.md).
struct Plan {
  int version = kPlanFormatVersion;
  PlanModelInfo model;
  std::string spec_yaml;  ///< the spec the plan was made from, verbatim ("" if none)
  std::vector<std::string> q_names;
  std::vector<std::string> v_names;
  PlanTimeBounds time_bounds;
  PlanTolerances tolerances;
  std::vector<ContactModel> contacts;
  std::vector<PlanCollisionPair> collision_pairs;
  PlanPeriodicity periodicity;
  /// The spec's own `periodic` entries under `constraints` (format version 4 records them), each
  /// with its name and knots.
  std::vector<PlanPeriodicity> periodic_constraints;
  std::vector<PlanKnot> knots;
  SolverStatistics solver;
  PlanMultipliers multipliers;
  /// Version 6: the NLP's other variable blocks (PlanBlockValues), in the NLP's order.
  std::vector<PlanBlockValues> other_blocks;

  int num_knots() const { return static_cast<int>(knots.size()); }
  /// t[N-1] - t[0] (s); 0 for fewer than two knots.
  double duration() const { return knots.size() < 2 ? 0.0 : knots.back().t - knots.front().t; }
};

}  // namespace wbp
