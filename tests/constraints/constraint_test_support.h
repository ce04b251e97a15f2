#pragma once
/// @file
/// Shared helpers of the constraint tests: the bundled humanoid, problems with posture blocks,
/// and a configuration cost for small IK solves.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_kinematics.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/model/model.h"
#include "core/nlp/problem.h"
#include "solvers/solver.h"

namespace wbp::testing {

/// models/humanoid/humanoid.urdf with its frames (loaded once), or null if absent.
std::shared_ptr<const Model> Humanoid();
/// The humanoid's models/humanoid/nominal_state.json configuration.
Eigen::VectorXd HumanoidNominal(const Model& model);

/// A SpecContext for `model` whose file is "test.yaml".
SpecContext TestContext(std::shared_ptr<const Model> model);

/// Posture blocks added to a test problem: the knots (for the registry), and each knot's q
/// block and PostureKinematics.
struct TestPostures {
  KnotSet knots;
  std::vector<BlockId> q_blocks;
  std::vector<std::shared_ptr<PostureKinematics>> kinematics;
  int size() const { return knots.size(); }
  operator const KnotSet&() const { return knots; }  // NOLINT: passed to the registry as is
};

/// Adds one free q block "q@<k>" per configuration (unit quaternion marked, initial = that
/// configuration) with its PostureKinematics (knot k, time 0.1 k).
TestPostures AddPostures(Problem& problem, std::shared_ptr<const Model> model,
                         const std::vector<Eigen::VectorXd>& configurations);

/// sum_i weight_i (q_i - q_nominal_i)^2 on one q block.
class ConfigurationCost : public CostTerm {
 public:
  ConfigurationCost(Eigen::VectorXd q_nominal, Eigen::VectorXd weights);
  std::vector<int> block_sizes() const override { return {static_cast<int>(q_nominal_.size())}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override;

 private:
  Eigen::VectorXd q_nominal_;
  Eigen::VectorXd weights_;
};

/// Adds ConfigurationCost (weights 1, base position `base_position_weight`) to each posture of
/// `postures`, with nominal `q_nominal` (SLSQP adds |quaternion| = 1 itself).
void AddIkTerms(Problem& problem, const Model& model, const TestPostures& postures,
                const Eigen::VectorXd& q_nominal, double base_position_weight = 0.1);

/// Solves with SLSQP (MakeSolver("slsqp")).
SolveResult SolveSlsqp(Problem& problem);

/// The configuration of posture i in x, with a normalised quaternion.
Eigen::VectorXd PostureConfiguration(const Problem& problem, const Model& model,
                                     const TestPostures& postures, int i, const Eigen::VectorXd& x);

/// The positions (m) of the l_foot_sole corners (frames l_foot_toe_left, l_foot_toe_right,
/// l_foot_heel_left, l_foot_heel_right) in the l_foot_sole frame.
std::vector<Eigen::Vector3d> LeftFootSoleCorners(const Model& model);

/// The trajectory test set of the registry-wide tests: AddTrajectoryBlocks with the model (the
/// bundled humanoid), 3 knots at t = 0, 0.1, 0.2 and two contacts: `left_foot` (4 points, the
/// LeftFootSoleCorners; torque; force at every knot) and `right_hand` (1 point, no torque,
/// force at knots 1 and 2 only).
TrajectoryBlocks AddTrajectoryTestKnots(Problem& problem, std::shared_ptr<const Model> model);

/// A random point of a problem holding trajectory blocks (seeded): q[0] a random configuration
/// (base turned by at most 0.8 rad), q[k] random perturbations of it (up to 0.5 rad or m per
/// velocity coordinate), v in [-1, 1] (rad/s, m/s), h in [0.05, 0.15] s, com in [-1, 1] m,
/// com_velocity / com_acceleration in [-1, 1] m/s, m/s^2, angular momentum and its rate in
/// [-5, 5], contact points in [-1, 1] m, forces with x, y in [-0.3, 0.3] W_g and z in
/// [0.1, 0.5] W_g, torques in [-20, 20] N m; other variables at their initial values.
Eigen::VectorXd RandomTrajectoryPoint(const Problem& problem, const Model& model,
                                      const TrajectoryBlocks& blocks, unsigned seed);

}  // namespace wbp::testing
