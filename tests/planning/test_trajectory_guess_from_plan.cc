// The warm start's primal point from a plan (TrajectoryProblem::GuessFromPlan): with the same
// knot count it is the plan's point itself, unequal time steps included, so a re-plan from a
// solved plan starts on that plan's rows; with another knot count every knot is resampled at
// the plan's interpolated times, which keeps the duration and the times of the knots the two
// grids share.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "planning/plan.h"
#include "planning/trajectory_problem.h"
#include "planning/trajectory_spec.h"

namespace wbp {
namespace {

const std::string kModels = WBP_SOURCE_DIR "/models/quadruped";

// A short trot-like spec: two diagonal pairs of feet in stance over different knots.
std::string TrotSpec(int knots) {
  return "model: " + kModels + "/quadruped.urdf\nnominal: " + kModels +
         "/nominal_state.json\nknots: " + std::to_string(knots) +
         "\nduration: 0.3\nvelocity: [0.4, 0, 0]\n"
         "contacts:\n"
         "  - {name: front_left, frame: front_left_foot_contact, surface: {type: plane}, schedule: "
         "[[0, 3]]}\n"
         "  - {name: hind_right, frame: hind_right_foot_contact, surface: {type: plane}, schedule: "
         "[[0, 3]]}\n"
         "  - {name: front_right, frame: front_right_foot_contact, surface: {type: plane}, "
         "schedule: [[2, 5]]}\n"
         "  - {name: hind_left, frame: hind_left_foot_contact, surface: {type: plane}, schedule: "
         "[[2, 5]]}\n";
}

ConstraintRegistry Registry() {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  return registry;
}

// The spec's problem, finalized, without the IK guess (the nominal posture moved along the path).
// `spec` must outlive it.
std::unique_ptr<TrajectoryProblem> Build(const TrajectorySpec& spec) {
  TrajectoryProblemOptions build;
  build.ik_guess = false;
  auto trajectory = std::make_unique<TrajectoryProblem>(spec, Registry(), build);
  trajectory->problem().Finalize();
  return trajectory;
}

// The initial guess with unequal time steps (h[k] = T/(N-1) (0.6 + 0.15 k)): what an optimised
// plan has, and what a uniform resampling of the steps would lose.
Eigen::VectorXd WithUnequalSteps(const TrajectoryProblem& trajectory, Eigen::VectorXd x) {
  const Problem& problem = trajectory.problem();
  const int n = trajectory.spec().num_knots;
  for (const Knot& knot : trajectory.blocks().knots.knots) {
    if (const auto h = knot.Find(trajectory_roles::kH)) {
      x[problem.block_offset(*h)] =
          trajectory.spec().duration / (n - 1) * (0.6 + 0.15 * knot.index);
    }
  }
  return x;
}

TEST(TrajectoryGuessFromPlan, TheSameKnotCountGivesThePlansOwnPoint) {
  const TrajectorySpec spec = ParseTrajectorySpec(TrotSpec(6), "trot6.yaml", ".");
  const std::unique_ptr<TrajectoryProblem> built = Build(spec);
  TrajectoryProblem& trajectory = *built;
  const Eigen::VectorXd x = WithUnequalSteps(trajectory, trajectory.problem().x_initial());
  const Plan plan = trajectory.ToPlan(x);
  const Eigen::VectorXd again = trajectory.GuessFromPlan(plan);
  ASSERT_EQ(again.size(), x.size());
  // Every block, the time steps first among them, comes back to round-off (the plan's times
  // are sums of the steps, the steps their differences).
  const Problem& problem = trajectory.problem();
  for (BlockId id = 0; id < problem.num_blocks(); ++id) {
    const int offset = problem.block_offset(id);
    const int size = problem.block(id).size();
    EXPECT_LT((again.segment(offset, size) - x.segment(offset, size)).lpNorm<Eigen::Infinity>(),
              1e-12)
        << "block " << problem.block(id).name;
  }
  // Hence the warm start stands on the same rows as the plan's point: none moved.
  Problem& mutable_problem = trajectory.problem();
  Eigen::VectorXd g_plan(problem.num_constraints()), g_again(problem.num_constraints());
  mutable_problem.EvaluateConstraints(x, g_plan);
  mutable_problem.EvaluateConstraints(again, g_again);
  EXPECT_LT((g_again - g_plan).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(TrajectoryGuessFromPlan, AnotherKnotCountResamplesThePlansTimes) {
  const TrajectorySpec coarse_spec = ParseTrajectorySpec(TrotSpec(6), "trot6.yaml", ".");
  const std::unique_ptr<TrajectoryProblem> coarse = Build(coarse_spec);
  const Plan plan = coarse->ToPlan(WithUnequalSteps(*coarse, coarse->problem().x_initial()));

  // 11 knots on the 6 of the plan: knot 2 i of the new grid is knot i of the plan.
  const TrajectorySpec fine_spec = ParseTrajectorySpec(TrotSpec(11), "trot11.yaml", ".");
  const std::unique_ptr<TrajectoryProblem> fine = Build(fine_spec);
  const Eigen::VectorXd x = fine->GuessFromPlan(plan);
  double t = 0.0;
  for (const Knot& knot : fine->blocks().knots.knots) {
    if (const auto h = knot.Find(trajectory_roles::kH)) {
      const double step = x[fine->problem().block_offset(*h)];
      EXPECT_GT(step, 0.0);
      t += step;
    }
    if (knot.index % 2 == 0) {
      EXPECT_NEAR(t, plan.knots[knot.index / 2].t, 1e-12) << "knot " << knot.index;
    }
  }
  EXPECT_NEAR(t, plan.duration(), 1e-12);
}

// Blocks that are not knot quantities (here the humanoid run's sole contacts: each stance
// knot's normal force shares, a block its friction_cone entry adds) are stored in the plan by
// name and come back with it, so that the warm start is the plan's point in every block:
// before they were, the shares restarted at 0, 3.9 N off their rows.
TEST(TrajectoryGuessFromPlan, BlocksOutsideTheKnotsComeBackByName) {
  const TrajectorySpec spec =
      LoadTrajectorySpec(WBP_SOURCE_DIR "/examples/plans/humanoid_run.yaml");
  const std::unique_ptr<TrajectoryProblem> trajectory = Build(spec);
  const Problem& problem = trajectory->problem();
  Eigen::VectorXd x = trajectory->InitialGuess();
  // Values that no guess would give, within the bounds.
  for (int i = 0; i < x.size(); ++i) {
    if (problem.x_lower()[i] == problem.x_upper()[i]) continue;
    x[i] = std::clamp(x[i] + 0.01 * ((i % 7) + 1), problem.x_lower()[i], problem.x_upper()[i]);
  }
  for (int offset : problem.unit_quaternion_offsets()) x.segment<4>(offset).normalize();
  const Plan plan = trajectory->ToPlan(x);
  int shares = 0;
  for (const PlanBlockValues& block : plan.other_blocks)
    if (block.name.find("normal_force_shares") != std::string::npos) ++shares;
  EXPECT_GT(shares, 0);
  const Eigen::VectorXd back = trajectory->GuessFromPlan(plan);
  for (BlockId id = 0; id < problem.num_blocks(); ++id) {
    const int offset = problem.block_offset(id), size = problem.block(id).size();
    EXPECT_LE((back.segment(offset, size) - x.segment(offset, size)).lpNorm<Eigen::Infinity>(),
              1e-15)
        << problem.block(id).name;
  }
  // A plan of another knot count leaves them to the guess (their names carry knot indices).
  Plan other = plan;
  other.knots.pop_back();
  const Eigen::VectorXd resampled = trajectory->GuessFromPlan(other);
  const Eigen::VectorXd guess = trajectory->InitialGuess();
  for (const PlanBlockValues& block : plan.other_blocks) {
    for (BlockId id = 0; id < problem.num_blocks(); ++id) {
      if (problem.block(id).name != block.name) continue;
      const int offset = problem.block_offset(id), size = problem.block(id).size();
      EXPECT_EQ(resampled.segment(offset, size), guess.segment(offset, size)) << block.name;
    }
  }
}

}  // namespace
}  // namespace wbp
