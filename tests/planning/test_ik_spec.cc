// IK spec files: a good spec's fields, and bad specs rejected with file, line and field.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>

#include "constraints/spec_error.h"
#include "core/model/robot_state.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"

namespace wbp {
namespace {

const std::string kDirectory = std::string(WBP_SOURCE_DIR) + "/examples/ik";
const std::string kModel = "model: ../../models/humanoid/humanoid.urdf\n";

TEST(IkSpec, FieldsAreRead) {
  const IkSpec spec = ParseIkSpec(kModel + R"(nominal: ../../models/humanoid/nominal_state.json
seed: {joints: {l_arm_shz: 0.3}}
cost: {base_position: 3, base_orientation: 4, joints: 0.5, joint_weights: {back_bkz: 7}}
joint_limits: false
solver: {name: ipopt, max_iterations: 77, feasibility_tolerance: 1.0e-7, restarts: 2}
samples: [0, 0.5, 1.5]
constraints:
  - {type: com, upper: [null, null, 2]}
)",
                                  "spec.yaml", kDirectory);
  const Model& model = *spec.model;
  EXPECT_EQ(model.nq, 37);
  EXPECT_TRUE(model.floating_base);
  std::ifstream state(kDirectory + "/../../models/humanoid/nominal_state.json");
  std::stringstream text;
  text << state.rdbuf();
  EXPECT_EQ(spec.q_nominal, ParseRobotStateJson(model, text.str(), "nominal_state.json").q);
  const int shz = model.bodies[*model.FindJoint("l_arm_shz")].idx_q;
  const int bkz = model.bodies[*model.FindJoint("back_bkz")].idx_q;
  EXPECT_EQ(spec.q_seed[shz], 0.3);
  EXPECT_EQ(spec.q_seed[2], 0.0);  // inline postures start from the neutral configuration
  EXPECT_EQ(spec.cost_weights[0], 3.0);
  EXPECT_EQ(spec.cost_weights[3], 4.0);
  EXPECT_EQ(spec.cost_weights[shz], 0.5);
  EXPECT_EQ(spec.cost_weights[bkz], 7.0);
  EXPECT_FALSE(spec.joint_limits);
  EXPECT_EQ(spec.solver_name, "ipopt");
  EXPECT_EQ(spec.solver_options.max_iterations, 77);
  EXPECT_EQ(spec.solver_options.feasibility_tolerance, 1e-7);
  EXPECT_EQ(spec.restarts.max_restarts, 2);
  EXPECT_EQ(spec.samples, (std::vector<double>{0, 0.5, 1.5}));
  EXPECT_EQ(spec.constraints.size(), 1u);
  const IkSpec minimal = ParseIkSpec(kModel, "spec.yaml", kDirectory);
  EXPECT_EQ(minimal.solver_name, kDefaultIkSolver);
  EXPECT_EQ(minimal.samples, std::vector<double>{0.0});
  EXPECT_EQ(minimal.q_seed, minimal.q_nominal);
  EXPECT_EQ(minimal.restarts.max_restarts, 8);
}

void ExpectSpecError(const std::string& yaml, int line, const std::string& field,
                     const std::string& fragment) {
  try {
    ParseIkSpec(yaml, "spec.yaml", kDirectory);
    FAIL() << "expected a SpecError for:\n" << yaml;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.file(), "spec.yaml") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

TEST(IkSpec, BadSpecsNameFileLineAndField) {
  ExpectSpecError("model: [unclosed\n", 2, "", "malformed YAML");
  ExpectSpecError("nominal: x.json\n", 1, "model", "missing");
  ExpectSpecError("model: no_such_robot.urdf\n", 1, "model", "does not exist");
  ExpectSpecError(kModel + "modle: x\n", 2, "modle", "unknown field");
  ExpectSpecError(kModel + "nominal: {joints: {elbow_of_doom: 1}}\n", 2,
                  "nominal.joints.elbow_of_doom", "no joint");
  ExpectSpecError(kModel + "nominal: {base: {quaternion_wxyz: [1, 1, 0, 0]}}\n", 2,
                  "nominal.base.quaternion_wxyz", "unit quaternion");
  ExpectSpecError(kModel + "seed: no_such_state.json\n", 2, "seed", "does not exist");
  ExpectSpecError(kModel + "cost: {joints: -1}\n", 2, "cost.joints", ">= 0");
  ExpectSpecError(kModel + "cost: {joint_weights: {nope: 1}}\n", 2, "cost.joint_weights.nope",
                  "no joint");
  ExpectSpecError(kModel + "cost: {speed: 1}\n", 2, "cost.speed", "unknown field");
  ExpectSpecError(kModel + "solver: {name: snopt}\n", 2, "solver.name", "unknown solver");
  ExpectSpecError(kModel + "solver: {max_iterations: 2.5}\n", 2, "solver.max_iterations",
                  "positive integer");
  ExpectSpecError(kModel + "samples: [0, 1, 1]\n", 2, "samples[2]", "increase");
  ExpectSpecError(kModel + "solver: {restarts: -1}\n", 2, "solver.restarts", "integer");
  ExpectSpecError(kModel + "constraints: {type: com}\n", 2, "constraints", "list");
  ExpectSpecError(kModel + "fixed_base: maybe\n", 2, "fixed_base", "true or false");
  ExpectSpecError(kModel + "plugins: [libnothing.so]\n", 2, "plugins[0]", "does not exist");
}

// A mimic joint has no coordinate: naming one says so and names the joint to write instead.
TEST(IkSpec, MimicJointIsNamedAsSuch) {
  const std::string gripper = "model: ../../tests/model/data/mimic_gripper.urdf\n";
  const std::string expected =
      "'right_finger_joint' is a mimic joint of 'left_finger_joint' (right_finger_joint = -1 * "
      "left_finger_joint + 0.1, rad or m): it has no coordinate of its own; give "
      "'left_finger_joint' instead";
  ExpectSpecError(gripper + "nominal: {joints: {right_finger_joint: 0.2}}\n", 2,
                  "nominal.joints.right_finger_joint", expected);
  ExpectSpecError(gripper + "cost: {joint_weights: {right_finger_joint: 2}}\n", 2,
                  "cost.joint_weights.right_finger_joint", expected);
  const IkSpec spec = ParseIkSpec(gripper + R"(constraints:
  - {type: posture, joints: {right_finger_joint: [0, 0.1]}}
)",
                                  "spec.yaml", kDirectory);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  try {
    BuildIkProblem(spec, registry, 0, {}, spec.q_seed);
    FAIL() << "expected a SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), "joints.right_finger_joint") << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(IkSpec, BadConstraintEntryIsReportedWhenTheProblemIsBuilt) {
  const IkSpec spec = ParseIkSpec(kModel + R"(constraints:
  - {type: com, upper: [null, null, 2]}
  - {type: position, frame: l_hand_grasp, lowr: [0, 0, 0]}
)",
                                  "spec.yaml", kDirectory);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  try {
    BuildIkProblem(spec, registry, 0, {}, spec.q_seed);
    FAIL() << "expected a SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.file(), "spec.yaml");
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("lowr"), std::string::npos) << e.what();
  }
}

TEST(IkSpec, MissingFileIsARuntimeError) {
  EXPECT_THROW(LoadIkSpec(kDirectory + "/no_such_spec.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace wbp

namespace wbp {
namespace {

// `solver.max_seconds` bounds a sample's first attempt and all its restarts together: an
// unreachable target with many restarts stops at the deadline, not after restarts x budget.
TEST(IkSequence, MaxSecondsBoundsAllRestartsTogether) {
  IkSpec spec = LoadIkSpec(std::string(WBP_SOURCE_DIR) + "/tests/planning/specs/unreachable.yaml");
  spec.restarts.max_restarts = 100000;  // ~25 s if each restart had its own budget
  spec.solver_options.max_seconds = 0.3;
  spec.solver_options.max_iterations = 100000;
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  const std::unique_ptr<Solver> solver = MakeSolver("slsqp", spec.solver_options);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<IkSolution> solutions = SolveIkSequence(spec, registry, *solver);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(solutions.size(), 1u);
  EXPECT_FALSE(solutions[0].ok);
  EXPECT_LT(solutions[0].attempts, 100001);
  // The property under test is a time limit: 0.3 s plus set-up and one evaluation's overrun.
  EXPECT_LT(elapsed, 0.3 + 0.5) << solutions[0].attempts << " attempts";
}

}  // namespace
}  // namespace wbp
