// The trajectory planner end to end on the bundled quadruped (planning/trajectory_planner.h):
// a ballistic flight is planned and passes the independent check; an infeasible request is
// reported unsolved with the violated rows named; a warm start from the solved plan re-solves
// (without an IK guess, from its multipliers when the structure matches, else primal only);
// the phase timings add up; self-collision pairs within their clearance at the nominal posture,
// and a mirror the model lacks, are named in a warning before the solve.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "planning/plan_check.h"
#include "planning/trajectory_planner.h"
#include "planning/trajectory_problem.h"
#include "planning/trajectory_spec.h"

namespace wbp {
namespace {

const std::string kModels = WBP_SOURCE_DIR "/models/quadruped";

std::string FlightSpec(const std::string& extra = "") {
  return "model: " + kModels + "/quadruped.urdf\nnominal: " + kModels +
         "/nominal_state.json\nknots: 6\nduration: 0.2\nvelocity: [0.4, 0, 0]\n" +
         "solver: {name: ceres+ipopt, max_seconds: 30}\n" + extra;
}

ConstraintRegistry Registry() {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  return registry;
}

TEST(TrajectoryPlanner, PlansABallisticFlight) {
  const TrajectorySpec spec = ParseTrajectorySpec(FlightSpec(), "flight.yaml", ".");
  const PlanResult result = PlanTrajectory(spec, Registry());
  ASSERT_TRUE(result.solved) << result.failure;
  EXPECT_TRUE(result.check.ok());
  ASSERT_EQ(result.plan.num_knots(), 6);
  EXPECT_NEAR(result.plan.duration(), 0.2, 1e-9);
  // No contact: the CoM falls freely (r'' = g) and the angular momentum is conserved.
  const Eigen::Vector3d g = spec.model->gravity_W;
  for (const PlanKnot& knot : result.plan.knots) {
    EXPECT_LT((knot.com_acceleration - g).norm(), 1e-5) << "knot at t = " << knot.t;
    EXPECT_LT((knot.angular_momentum - result.plan.knots[0].angular_momentum).norm(), 1e-5);
  }
  EXPECT_TRUE(result.plan.solver.solved);
  EXPECT_GT(result.total_iterations, 0);
  // Where the time went: every phase measured, together within the total.
  const PlanTimings& t = result.timings;
  EXPECT_GT(t.guess, 0.0);
  EXPECT_GT(t.solve, 0.0);
  EXPECT_LE(t.guess + t.build + t.solve + t.report + t.check, result.total_seconds);
  EXPECT_EQ(result.plan.solver.time_seconds, result.total_seconds);

  // Re-planning from the solved plan (same and different knot counts) converges again.
  PlannerOptions warm;
  warm.warm_start = &result.plan;
  const PlanResult again = PlanTrajectory(spec, Registry(), warm);
  EXPECT_TRUE(again.solved) << again.failure;
  // A warm start computes no IK guess. The plan stores IPOPT's multipliers for this problem's
  // structure, so IPOPT starts from the whole primal-dual point; the Ceres stage is skipped.
  EXPECT_EQ(again.timings.guess, 0.0);
  ASSERT_FALSE(result.plan.multipliers.empty());
  EXPECT_EQ(result.plan.multipliers.constraints.size(), result.num_constraints);
  EXPECT_EQ(result.plan.multipliers.lower_bounds.size(), result.num_variables);
  EXPECT_TRUE(again.dual_warm_start);
  EXPECT_NE(again.solve.message.find("primal-dual warm start"), std::string::npos)
      << again.solve.message;
  EXPECT_NE(again.solve.message.find("stage 1 (ceres) skipped"), std::string::npos)
      << again.solve.message;
  EXPECT_EQ(again.plan.multipliers.structure, result.plan.multipliers.structure);
  // Without multipliers (a version 1 plan) the start is primal only, with a small mu_init.
  Plan primal_only = result.plan;
  primal_only.multipliers = PlanMultipliers{};
  warm.warm_start = &primal_only;
  const PlanResult primal = PlanTrajectory(spec, Registry(), warm);
  EXPECT_TRUE(primal.solved) << primal.failure;
  EXPECT_FALSE(primal.dual_warm_start);
  EXPECT_NE(primal.solve.message.find("from a primal warm start"), std::string::npos)
      << primal.solve.message;
  // Another knot count is another structure: resampled primal start, the multipliers unused.
  warm.warm_start = &result.plan;
  const TrajectorySpec finer = ParseTrajectorySpec(
      FlightSpec().replace(FlightSpec().find("knots: 6"), 8, "knots: 9"), "flight9.yaml", ".");
  const PlanResult resampled = PlanTrajectory(finer, Registry(), warm);
  EXPECT_TRUE(resampled.solved) << resampled.failure;
  EXPECT_FALSE(resampled.dual_warm_start);
  EXPECT_NE(resampled.solve.message.find("from a primal warm start"), std::string::npos)
      << resampled.solve.message;
  EXPECT_EQ(resampled.plan.num_knots(), 9);
  EXPECT_NE(resampled.plan.multipliers.structure, result.plan.multipliers.structure);
}

// A spec's own `periodic` entry under `constraints` is recorded in the plan with its name and
// knots, and the independent check measures, at the initial guess (which is not periodic),
// what the planner's own rows of that entry measure.
TEST(TrajectoryPlanner, PlansRecordTheSpecsOwnPeriodicEntries) {
  const TrajectorySpec spec = ParseTrajectorySpec(
      FlightSpec("constraints:\n  - {type: periodic, name: loop, knots: [1, 4], "
                 "stride: [0.05, 0, 0]}\n"),
      "loop.yaml", ".");
  TrajectoryProblem problem(spec, Registry());
  problem.problem().Finalize();
  const Eigen::VectorXd& x = problem.problem().x_initial();
  const Plan plan = problem.ToPlan(x);
  ASSERT_EQ(plan.periodic_constraints.size(), 1u);
  const PlanPeriodicity& entry = plan.periodic_constraints[0];
  EXPECT_EQ(entry.name, "loop");
  EXPECT_EQ(entry.first_knot, 1);
  EXPECT_EQ(entry.last_knot, 4);
  EXPECT_EQ(entry.stride, Eigen::Vector3d(0.05, 0, 0));
  EXPECT_FALSE(entry.mirror);
  EXPECT_FALSE(plan.periodicity.enabled);  // the spec has no `periodic` section
  const PlanCheckReport report = CheckPlan(plan, *spec.model);
  // The planner's rows of the entry, largest |g| per quantity (all are equalities to 0).
  Eigen::VectorXd g(problem.problem().num_constraints());
  problem.problem().EvaluateConstraints(x, g);
  double worst_q = 0.0, worst_v = 0.0, worst_L = 0.0;
  int rows = 0;
  for (int i = 0; i < g.size(); ++i) {
    const std::string name = problem.problem().constraint_row_name(i);
    if (name.rfind("loop.", 0) != 0) continue;
    ++rows;
    const double value = std::abs(g[i]);
    if (name.find(".v[") != std::string::npos || name.find("com_velocity") != std::string::npos) {
      worst_v = std::max(worst_v, value);
    } else if (name.find("angular_momentum") != std::string::npos) {
      worst_L = std::max(worst_L, value);
    } else {
      worst_q = std::max(worst_q, value);
    }
  }
  EXPECT_EQ(rows, report.at("periodic_q").rows + report.at("periodic_v").rows +
                      report.at("periodic_L").rows);
  EXPECT_GT(report.at("periodic_q").worst, 1e-3);  // the guess moves on; the entry says 0.05 m
  EXPECT_NEAR(report.at("periodic_q").worst, worst_q, 1e-12);
  EXPECT_NEAR(report.at("periodic_v").worst, worst_v, 1e-12);
  EXPECT_NEAR(report.at("periodic_L").worst, worst_L, 1e-12);
  EXPECT_EQ(report.at("periodic_q").knot, 4);
  EXPECT_EQ(report.at("periodic_q").detail.rfind("loop: ", 0), 0u)
      << report.at("periodic_q").detail;
}

// The structure hash names what the multipliers are indexed by: a new goal (velocity) keeps
// it, another knot count changes it; DualsFromPlan takes multipliers only for a matching hash.
TEST(TrajectoryPlanner, StructureHashTellsWhichMultipliersFit) {
  const TrajectorySpec spec = ParseTrajectorySpec(FlightSpec(), "flight.yaml", ".");
  std::string faster_yaml = FlightSpec();
  faster_yaml.replace(faster_yaml.find("velocity: [0.4"), 14, "velocity: [0.5");
  const TrajectorySpec faster = ParseTrajectorySpec(faster_yaml, "faster.yaml", ".");
  std::string finer_yaml = FlightSpec();
  finer_yaml.replace(finer_yaml.find("knots: 6"), 8, "knots: 7");
  const TrajectorySpec finer = ParseTrajectorySpec(finer_yaml, "finer.yaml", ".");
  TrajectoryProblemOptions no_ik;
  no_ik.ik_guess = false;
  TrajectoryProblem a(spec, Registry(), no_ik), b(faster, Registry(), no_ik),
      c(finer, Registry(), no_ik);
  EXPECT_THROW(a.StructureHash(), std::logic_error);  // before Finalize
  for (TrajectoryProblem* p : {&a, &b, &c}) p->problem().Finalize();
  EXPECT_EQ(a.StructureHash().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(a.StructureHash().size(), 24u);
  EXPECT_EQ(a.StructureHash(), b.StructureHash());
  EXPECT_NE(a.StructureHash(), c.StructureHash());

  Plan plan = a.ToPlan(a.problem().x_initial());
  WarmStart start;
  EXPECT_FALSE(a.DualsFromPlan(plan, &start));  // no multipliers
  SolveResult solved;
  solved.multiplier_source = MultiplierSource::kSolver;
  solved.constraint_multipliers = Eigen::VectorXd::LinSpaced(a.problem().num_constraints(), -1, 1);
  solved.quaternion_multipliers = Eigen::VectorXd::Constant(
      static_cast<int>(a.problem().unit_quaternion_offsets().size()), 0.5);
  solved.lower_bound_multipliers = Eigen::VectorXd::Constant(a.problem().num_variables(), 1e-3);
  solved.upper_bound_multipliers = Eigen::VectorXd::Constant(a.problem().num_variables(), 2e-3);
  plan.multipliers = a.MultipliersOf(solved);
  ASSERT_FALSE(plan.multipliers.empty());
  EXPECT_TRUE(b.DualsFromPlan(plan, &start));
  EXPECT_EQ(start.constraint_multipliers, solved.constraint_multipliers);
  EXPECT_EQ(start.upper_bound_multipliers, solved.upper_bound_multipliers);
  WarmStart other;
  EXPECT_FALSE(c.DualsFromPlan(plan, &other));
  EXPECT_FALSE(other.has_multipliers());
  plan.multipliers.structure = "fnv1a64:0000000000000000";  // same sizes, another structure
  EXPECT_FALSE(b.DualsFromPlan(plan, &other));
  // A result without multipliers gives none.
  EXPECT_TRUE(a.MultipliersOf(SolveResult{}).empty());
}

// The force-like blocks get the weight m |g| as their typical magnitude (docs/trajectory.md
// "Row scaling"); every other block keeps 1; `solver.variable_scaling: false` leaves all at 1.
TEST(TrajectoryPlanner, ForceLikeVariablesAreScaledByTheWeight) {
  const std::string contact =
      "contacts:\n  - {name: fl, frame: front_left_foot_contact, surface: {type: plane},\n"
      "     schedule: [[0, 2]]}\n";
  for (const bool scaled : {true, false}) {
    TrajectorySpec spec = ParseTrajectorySpec(FlightSpec(contact), "scales.yaml", ".");
    spec.variable_scaling = scaled;
    TrajectoryProblemOptions options;
    options.ik_guess = false;
    TrajectoryProblem trajectory(spec, Registry(), options);
    Problem& problem = trajectory.problem();
    problem.Finalize();
    const double weight = spec.model->total_mass * spec.model->gravity_W.norm();
    int scaled_entries = 0;
    for (int i = 0; i < problem.num_variables(); ++i) {
      const std::string name = problem.variable_name(i);
      const bool force_like =
          name.rfind("contact/fl/force@", 0) == 0 || name.rfind("angular_momentum", 0) == 0;
      const double expected = scaled && force_like ? weight : 1.0;
      EXPECT_EQ(problem.x_scale()[i], expected) << name;
      if (problem.x_scale()[i] != 1.0) ++scaled_entries;
    }
    // Forces at knots 0-2 (3 x 3) and L, L' at 6 knots (6 x 6).
    EXPECT_EQ(scaled_entries, scaled ? 9 + 36 : 0);
  }
}

TEST(TrajectoryPlanner, AnInfeasibleRequestIsReportedWithItsRows) {
  // A flight of 0.2 s that starts and ends at the same height cannot rise 10 m.
  const TrajectorySpec spec = ParseTrajectorySpec(
      FlightSpec("constraints:\n"
                 "  - {type: com, name: start, knots: [0, 0], lower: [null, null, 0.1], "
                 "upper: [null, null, 0.2]}\n"
                 "  - {type: com, name: end, knots: [5, 5], lower: [null, null, 0.1], "
                 "upper: [null, null, 0.2]}\n"
                 "  - {type: com, name: high, knots: [2, 2], lower: [null, null, 10]}\n"),
      "high.yaml", ".");
  PlannerOptions options;
  options.max_seconds = 10;
  const PlanResult result = PlanTrajectory(spec, Registry(), options);
  EXPECT_FALSE(result.solved);
  EXPECT_FALSE(result.plan.solver.solved);
  EXPECT_FALSE(result.failure.empty());
  EXPECT_FALSE(result.violations.feasible());
  EXPECT_NE(result.failure.find("worst rows"), std::string::npos) << result.failure;
}

// Free schedules: the contact sequence is decided by complementarity, through the homotopy of
// warm-started solves over eps (the spec's default 1e-2, 1e-4, 1e-6 N m).
TEST(TrajectoryPlanner, FreeSchedulesThroughTheComplementarityHomotopy) {
  std::string contacts = "contacts:\n";
  for (const char* foot : {"front_left", "front_right", "hind_left", "hind_right"}) {
    contacts += std::string("  - {name: ") + foot + ", frame: " + foot +
                "_foot_contact, surface: {type: plane}, friction: {cone: linear}, "
                "schedule: free}\n";
  }
  const std::string yaml = "model: " + kModels + "/quadruped.urdf\nnominal: " + kModels +
                           "/nominal_state.json\nknots: 5\nduration: 0.2\n" + contacts +
                           "solver: {name: ipopt, max_seconds: 60}\n";
  const TrajectorySpec spec = ParseTrajectorySpec(yaml, "free.yaml", ".");
  ASSERT_EQ(spec.complementarity_eps.size(), 3u);
  const PlanResult result = PlanTrajectory(spec, Registry());
  ASSERT_TRUE(result.solved) << result.failure;
  EXPECT_GT(result.check.at("complementarity").rows, 0);
  EXPECT_TRUE(result.check.ok());
  // Standing: the loaded feet carry the weight (m (r''_z - g_z) = sum F_z at every knot).
  const double m = spec.model->total_mass;
  for (const PlanKnot& knot : result.plan.knots) {
    double fz = 0.0;
    for (const PlanContactState& c : knot.contacts) fz += c.force_W.z();
    EXPECT_NEAR(fz, m * (knot.com_acceleration.z() - spec.model->gravity_W.z()), 1e-4);
  }
}

// The bundled humanoid's self-collision pairs that no joint moves apart: each hip's lower glute
// 1.5 cm under the pelvis box and each forearm 3 cm from its wrist, below (or at) a 3 cm
// clearance. The planner names them in a warning before it solves, and not once excluded.
std::string HumanoidCollisionSpec(const std::string& exclude) {
  const std::string models = WBP_SOURCE_DIR "/models/humanoid";
  return "model: " + models + "/humanoid.urdf\nnominal: " + models +
         "/nominal_state.json\nknots: 3\nduration: 0.1\n"
         "constraints:\n  - {type: collision_avoidance, name: self_collision, "
         "min_distance: 0.03, influence_distance: 0.08" +
         exclude + "}\nsolver: {name: ipopt, max_iterations: 1, max_seconds: 30}\n";
}

TEST(TrajectoryPlanner, WarnsBeforeSolvingAboutPairsWithinTheirClearanceAtTheNominal) {
  const TrajectorySpec spec =
      ParseTrajectorySpec(HumanoidCollisionSpec(""), "self_collision.yaml", ".");
  std::vector<std::string> events;
  PlannerOptions options;
  options.warning = [&events](const std::string& w) { events.push_back("warning: " + w); };
  options.progress = [&events](const PlanProgress&) {
    events.push_back("iteration");
    return true;
  };
  const PlanResult result = PlanTrajectory(spec, Registry(), options);
  ASSERT_EQ(result.warnings.size(), 1u);
  const std::string& warning = result.warnings[0];
  for (const char* pair : {"pelvis_collision / l_lglut_collision 0.015 m (min_distance 0.03)",
                           "pelvis_collision / r_lglut_collision 0.015 m",
                           "l_ufarm_collision / l_wrist_collision 0.03 m",
                           "r_ufarm_collision / r_wrist_collision 0.03 m"}) {
    EXPECT_NE(warning.find(pair), std::string::npos) << pair << " in " << warning;
  }
  EXPECT_EQ(warning.rfind("4 robot collision pairs are within their clearance at the nominal "
                          "posture: ",
                          0),
            0u)
      << warning;
  EXPECT_NE(warning.find("list its bodies under the entry's `exclude`"), std::string::npos);
  // Said before the first iteration, once.
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0], "warning: " + warning);
  EXPECT_EQ(events[1], "iteration");

  const TrajectorySpec excluded =
      ParseTrajectorySpec(HumanoidCollisionSpec(", exclude: [[pelvis, l_lglut], [pelvis, r_lglut], "
                                                "[l_ufarm, l_wrist], [r_ufarm, r_wrist]]"),
                          "self_collision.yaml", ".");
  EXPECT_TRUE(PlanTrajectory(excluded, Registry()).warnings.empty());
}

// A mirror under which the model is not symmetric (here a map with one pair of the quadruped's
// knees only, the other joints left to themselves): said before the first iteration, and not
// said for the full map, under which the bundled quadruped is symmetric.
TEST(TrajectoryPlanner, WarnsBeforeSolvingAboutAMirrorTheModelLacks) {
  auto warnings_of = [](const std::string& joints) {
    const TrajectorySpec spec = ParseTrajectorySpec(
        FlightSpec("periodic: {stride: [0.08, 0, 0], mirror: {joints: " + joints + "}}\n"),
        "mirror.yaml", ".");
    std::vector<std::string> events;
    PlannerOptions options;
    options.warning = [&events](const std::string& w) { events.push_back("warning: " + w); };
    options.progress = [&events](const PlanProgress&) {
      events.push_back("iteration");
      return false;  // stop: only what comes before the solve matters here
    };
    PlanTrajectory(spec, Registry(), options);
    return events;
  };
  const std::vector<std::string> partial = warnings_of("[[front_left_knee, front_right_knee, 1]]");
  ASSERT_GE(partial.size(), 2u);
  EXPECT_EQ(partial[0].rfind("warning: periodic: model 'wbp_quadruped' is not mirror symmetric "
                             "under mirror.joints (mirrored states: CoM off by up to ",
                             0),
            0u)
      << partial[0];
  EXPECT_NE(partial[0].find("a pair missing from mirror.joints or a wrong sign"),
            std::string::npos);
  EXPECT_EQ(partial[1], "iteration");

  const std::vector<std::string> full = warnings_of(
      "[[front_left_hip_roll, front_right_hip_roll, -1], [front_left_hip_pitch, "
      "front_right_hip_pitch, 1], [front_left_knee, front_right_knee, 1], [hind_left_hip_roll, "
      "hind_right_hip_roll, -1], [hind_left_hip_pitch, hind_right_hip_pitch, 1], "
      "[hind_left_knee, hind_right_knee, 1]]");
  ASSERT_FALSE(full.empty());
  EXPECT_EQ(full[0], "iteration");
}

// The re-planning case of issue 9: the walking trot example, its goal moved by +10 % (velocity
// and stride), re-planned from the first plan. The primal-dual start goes to the Newton re-solve
// (solvers/ipopt/active_set_newton.h), which converges with IPOPT not run; the plan passes the
// independent check and is the one IPOPT reaches from the same start with the Newton step off.
TEST(TrajectoryPlanner, ReplansAMovedTrotWithNewtonsMethod) {
  const std::string path = WBP_SOURCE_DIR "/examples/plans/quadruped_walking_trot.yaml";
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  const std::string original = text.str();
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  std::string moved_text = replace(original, "velocity: [0.4, 0, 0]", "velocity: [0.44, 0, 0]");
  moved_text = replace(moved_text, "stride: [0.125, 0, 0]", "stride: [0.1375, 0, 0]");
  const std::string directory = WBP_SOURCE_DIR "/examples/plans";
  const TrajectorySpec first = ParseTrajectorySpec(original, path, directory);
  TrajectorySpec moved = ParseTrajectorySpec(moved_text, "moved.yaml", directory);
  moved.solver_name = "ipopt";

  const PlanResult plan = PlanTrajectory(first, Registry(), PlannerOptions{});
  ASSERT_TRUE(plan.solved) << plan.failure;
  PlannerOptions warm;
  warm.warm_start = &plan.plan;
  const PlanResult newton = PlanTrajectory(moved, Registry(), warm);
  ASSERT_TRUE(newton.solved) << newton.failure;
  EXPECT_TRUE(newton.dual_warm_start);
  EXPECT_TRUE(newton.check.ok());
  EXPECT_NE(newton.solve.message.find("active-set Newton from the primal-dual warm start "
                                      "converged"),
            std::string::npos)
      << newton.solve.message;
  EXPECT_NE(newton.solve.message.find("IPOPT not run"), std::string::npos) << newton.solve.message;
  EXPECT_LE(newton.total_iterations, 10);

  // IPOPT alone (the Newton step off), from the same start: more iterations; and from the
  // Newton plan: IPOPT stays at its cost, a local optimum by IPOPT's own test too. (From the
  // first plan IPOPT alone may end at another local optimum: here 0.205944 against Newton's
  // 0.206113; docs/benchmarks.md.)
  moved.solver_options.warm_start_newton_iterations = 0;
  const PlanResult ipopt = PlanTrajectory(moved, Registry(), warm);
  ASSERT_TRUE(ipopt.solved) << ipopt.failure;
  EXPECT_EQ(ipopt.solve.message.find("Newton"), std::string::npos) << ipopt.solve.message;
  EXPECT_GT(ipopt.total_iterations, newton.total_iterations);
  warm.warm_start = &newton.plan;
  const PlanResult confirmed = PlanTrajectory(moved, Registry(), warm);
  ASSERT_TRUE(confirmed.solved) << confirmed.failure;
  EXPECT_NEAR(confirmed.solve.cost, newton.solve.cost, 1e-6 * newton.solve.cost);
}

}  // namespace
}  // namespace wbp
