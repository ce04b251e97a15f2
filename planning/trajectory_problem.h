#pragma once
/// @file
/// The trajectory NLP of a spec (docs/trajectory.md): the per-knot blocks
/// (constraints/trajectory/trajectory_knots.h), the built-in trajectory constraint types
/// composed from the spec's sections through the registry (as a user's spec entry would be),
/// the user's own entries, the running cost, variable bounds, and the initial guess.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/nlp/problem.h"
#include "planning/plan.h"
#include "planning/trajectory_spec.h"
#include "solvers/solver.h"

namespace wbp {

/// Options of one build.
struct TrajectoryProblemOptions {
  /// eps (N m) of the complementarity rows of free-schedule contacts (a homotopy stage).
  double complementarity_eps = 1e-2;
  /// Compute the IK postures of the initial guess (planning/trajectory_guess.h); false: the
  /// nominal posture moved along the path (a later homotopy stage, or a warm start).
  bool ik_guess = true;
};

/// The registry entries the planner composes from a spec (one YAML map each, in build order):
/// centroidal_dynamics, momentum, integration, duration, and per contact: contact,
/// friction_cone or grasp_limits, complementarity (free schedules); periodic if the spec has
/// it. `wbp plan --print-entries` prints them: a user can copy them into their own problems.
std::vector<YAML::Node> PlannerEntries(const TrajectorySpec& spec,
                                       const TrajectoryProblemOptions& options);

/// One trajectory problem, built and ready for a solver.
class TrajectoryProblem {
 public:
  /// @throws SpecError for a bad user entry (naming file, line, field), std::invalid_argument
  /// for an inconsistent spec.
  TrajectoryProblem(const TrajectorySpec& spec, const ConstraintRegistry& registry,
                    const TrajectoryProblemOptions& options = {});

  Problem& problem() { return problem_; }
  const Problem& problem() const { return problem_; }
  const TrajectoryBlocks& blocks() const { return blocks_; }
  const TrajectorySpec& spec() const { return *spec_; }

  /// The initial guess (docs/plan_spec.md "Initial guess"): per knot the IK posture with the
  /// contacts on their footholds (or the nominal posture moved along the commanded path),
  /// h = T / (N - 1), v the backward difference of the postures, r = com(q), r' its
  /// backward difference, L = A_ang(q) v, contact points at their frames, each knot's weight
  /// split over its active contacts along their normals.
  Eigen::VectorXd InitialGuess() const;
  /// x from an earlier plan: with the same knot count the plan's own point (its unequal time
  /// steps included, so a re-plan starts on the rows the plan satisfied); otherwise resampled
  /// at the same normalised knot positions, every knot quantity interpolated linearly (the base
  /// orientation normalised) and the time steps taken as differences of the plan's interpolated
  /// knot times (the duration kept), clamped to the spec's time-step bounds. With the same knot
  /// count the NLP's other blocks (Plan::other_blocks, e.g. a sole's normal force shares) are
  /// taken from the plan too, by name and size.
  /// @throws std::invalid_argument if its coordinates do not match the model.
  Eigen::VectorXd GuessFromPlan(const Plan& plan) const;

  /// "fnv1a64:<16 hex digits>" of the NLP's structure: every variable block's name and size,
  /// every constraint row's name and the number of unit quaternions, in order. Builds with the
  /// same hash index x, the rows and hence the multipliers alike (the same N, contacts,
  /// schedules and entries; bounds and targets may differ, e.g. a new stride).
  /// @throws std::logic_error before problem().Finalize() (the rows are not numbered yet).
  std::string StructureHash() const;
  /// The solver's multipliers in `result` as a plan's (PlanMultipliers), tagged with
  /// StructureHash; empty if the result has none or their sizes do not match this problem.
  PlanMultipliers MultipliersOf(const SolveResult& result) const;
  /// Fills the dual part of `start` from `plan`'s multipliers and returns true if the plan has
  /// them for this structure (same StructureHash and sizes); else leaves `start` as it is and
  /// returns false (a primal-only start). @pre problem().Finalize() was called (as for
  /// MultipliersOf).
  bool DualsFromPlan(const Plan& plan, WarmStart* start) const;

  /// Wall time (s) the constructor spent on the IK postures of the initial guess (0 without
  /// options.ik_guess).
  double guess_seconds() const { return guess_seconds_; }

  /// The plan of point x (knot times from the h blocks, t[0] = 0), with the values of every
  /// block that is not a knot quantity in Plan::other_blocks.
  Plan ToPlan(const Eigen::VectorXd& x) const;
  /// The robot-robot pairs of the problem's collision_avoidance entries (at the knots) and
  /// collision_avoidance_between_knots entries (with their fractions), as a plan records them.
  std::vector<PlanCollisionPair> collision_pairs() const;
  /// The spec's periodicity (if any) and its own `periodic` entries, as a plan records them.
  std::vector<PlanPeriodicity> periodicities() const;

 private:
  /// True for the blocks a plan's knots hold (q, v, h, CoM, momentum, contact points, forces,
  /// torques), indexed by BlockId.
  std::vector<bool> KnotQuantityBlocks() const;
  void ScaleForceVariables();
  /// Records a spec's own `periodic` entry (built already) for the plan and its check.
  void RecordPeriodicEntry(const YAML::Node& entry, const SpecContext& context);
  void AddBounds();
  void AddCosts();

  std::shared_ptr<const TrajectorySpec> spec_;
  Problem problem_;
  TrajectoryBlocks blocks_;
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> guess_postures_;
  double guess_seconds_ = 0.0;
  std::vector<PlanPeriodicity> periodic_entries_;
};

}  // namespace wbp
