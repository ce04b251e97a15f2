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

}  // namespace wbp::testing
