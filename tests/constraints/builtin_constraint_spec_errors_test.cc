// Bad YAML for each field of the built-in constraints gives a SpecError naming the file, the
// line and the field, with a message saying what was expected.

#include <gtest/gtest.h>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "core/model/urdf_loader.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::TestContext;

// A model with frames "base", "link" and "tip" and the joint "elbow" (limits [-2, 2]).
std::shared_ptr<const Model> ArmModel() {
  static const std::shared_ptr<const Model> model = [] {
    const char* urdf = R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"
    ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"
    ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="elbow" type="revolute"><parent link="base"/><child link="link"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_fixed" type="fixed"><parent link="link"/><child link="tip"/>
    <origin xyz="1 0 0"/></joint>
</robot>)";
    std::vector<std::string> warnings;
    return std::make_shared<const Model>(
        LoadUrdfModelFromString(urdf, "arm.urdf", ".", {}, &warnings));
  }();
  return model;
}

// Builds `yaml` on `num_postures` postures and returns the SpecError (fails if none).
SpecError BuildError(const std::string& yaml, int num_postures = 1) {
  auto model = ArmModel();
  Problem problem;
  testing::TestPostures postures = AddPostures(
      problem, model, std::vector<Eigen::VectorXd>(num_postures, model->NeutralConfiguration()));
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  try {
    registry.Build(YAML::Load(yaml), TestContext(model), postures, problem);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no SpecError for:\n" << yaml;
  return SpecError("", 0, "", "");
}

// Expects "test.yaml:<line>: <field>: ...<text>...".
void ExpectError(const std::string& yaml, int line, const std::string& field,
                 const std::string& text, int num_postures = 1) {
  SCOPED_TRACE(yaml);
  const SpecError e = BuildError(yaml, num_postures);
  const std::string what = e.what();
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_EQ(e.field(), field) << what;
  EXPECT_EQ(what.rfind("test.yaml:" + std::to_string(line) + ": " + field + ": ", 0), 0u) << what;
  EXPECT_NE(what.find(text), std::string::npos) << "'" << text << "' not in: " << what;
}

TEST(BuiltinConstraintSpecErrors, TypeAndEntry) {
  ExpectError("name: x\ntype: positon\nframe: tip\n", 2, "type",
              "unknown constraint type 'positon'; known types: ");
  ExpectError("name: x\nframe: tip\n", 1, "type", "missing; known types:");
  const SpecError not_map = BuildError("[1, 2]");
  EXPECT_NE(std::string(not_map.what()).find("must be a map"), std::string::npos);
  ExpectError("type: com\nname: [a]\n", 2, "name", "expected a non-empty string");
}

TEST(BuiltinConstraintSpecErrors, UnknownFieldsAreRejected) {
  ExpectError("type: position\nframe: tip\nlowr: [0, 0, 0]\n", 3, "lowr",
              "unknown field for type 'position'; accepted fields:");
  ExpectError("type: orientation\nframe: tip\ntolerance: 5\n", 3, "tolerance_deg",
              "required number is missing (found 'tolerance': angles are in degrees: write "
              "'tolerance_deg')");
  ExpectError("type: position\nfrmae: tip\n", 2, "frame",
              "required frame name is missing (found 'frmae': did you mean 'frame'?)");
  // An optional angle without its unit suffix is an unknown field with the same hint.
  ExpectError("type: orientation\nframe: tip\ntolerance_deg: 1\nrpy: [0, 0, 1]\n", 4, "rpy",
              "unknown field for type 'orientation' (angles are in degrees: write 'rpy_deg')");
  ExpectError("type: joint_limits\nframe: tip\n", 2, "frame", "unknown field");
}

TEST(BuiltinConstraintSpecErrors, FrameNames) {
  ExpectError("type: position\nframe: tipp\n", 2, "frame",
              "model 'arm' has no frame or body named 'tipp'; closest names: 'tip'");
  ExpectError("type: position\n", 1, "frame", "required frame name is missing");
  ExpectError("type: position\nframe: tip\nrelative_to: lnk\n", 3, "relative_to",
              "no frame or body named 'lnk'");
  ExpectError("type: position\nframe: [tip]\n", 2, "frame", "expected a frame name");
}

TEST(BuiltinConstraintSpecErrors, NumbersVectorsAndBounds) {
  ExpectError("type: position\nframe: tip\nlower: [0, 1]\n", 3, "lower",
              "expected a list of 3 numbers or nulls (null = unbounded), got a list of 2");
  ExpectError("type: position\nframe: tip\nupper:\n  - 1\n  - b\n  - 2\n", 5, "upper[1]",
              "expected a number, got 'b'");
  ExpectError("type: com\nupper: [.nan, 0, 0]\n", 2, "upper[0]", "expected a finite number");
  ExpectError("type: com\nlower: [0, 2, 0]\nupper: [1, 1, 1]\n", 3, "upper",
              "lower[1] = 2 exceeds upper[1] = 1");
  ExpectError("type: position\nframe: tip\npoints: [[0, 0]]\n", 3, "points[0]",
              "expected a list of 3 numbers [x, y, z], got a list of 2");
  ExpectError("type: position\nframe: tip\npoints: []\n", 3, "points", "non-empty list");
  ExpectError("type: point_distance\nframe_a: tip\nframe_b: base\nlower: -1\n", 4, "lower",
              "expected a number >= 0");
  ExpectError("type: point_distance\nframe_a: tip\nframe_b: base\nlower: 2\nupper: 1\n", 5, "upper",
              "lower = 2 m exceeds upper = 1 m");
}

TEST(BuiltinConstraintSpecErrors, AnglesAndDirections) {
  ExpectError("type: orientation\nframe: tip\ntolerance_deg: 200\n", 3, "tolerance_deg",
              "angle 200 deg outside [0, 180] deg");
  ExpectError("type: orientation\nframe: tip\n", 1, "tolerance_deg", "required number is missing");
  ExpectError(
      "type: orientation\nframe: tip\nrpy_deg: [0, 0, 1]\nquaternion_wxyz: [1, 0, 0, 0]\n"
      "tolerance_deg: 1\n",
      4, "quaternion_wxyz", "either rpy_deg or quaternion_wxyz");
  ExpectError("type: orientation\nframe: tip\nquaternion_wxyz: [0, 0, 0, 0]\ntolerance_deg: 1\n", 3,
              "quaternion_wxyz", "must not be zero");
  ExpectError("type: gaze_direction\nframe: tip\ntarget_direction: [0, 0, 0]\nhalf_angle_deg: 5\n",
              3, "target_direction", "non-zero direction");
  ExpectError("type: gaze_target\nframe: tip\nhalf_angle_deg: 5\n", 1, "target",
              "required list of 3 numbers [x, y, z] is missing");
}

TEST(BuiltinConstraintSpecErrors, PostureFields) {
  ExpectError("type: posture\njoints:\n  elbw: [0, 1]\n", 3, "joints.elbw",
              "model 'arm' has no revolute or prismatic joint 'elbw'; joints: elbow");
  ExpectError("type: posture\njoints:\n  elbow: [3, 4]\n", 3, "joints.elbow",
              "empty after intersection with the URDF limits [-2, 2]");
  ExpectError("type: posture\njoints:\n  elbow: 1\n", 3, "joints.elbow", "expected [lower, upper]");
  ExpectError("type: posture\n", 1, "joints", "give at least one joint");
  ExpectError("type: posture\njoints_dg: {elbow: [0, 1]}\n", 2, "joints_dg",
              "unknown field for type 'posture'; accepted fields:");
  ExpectError("type: posture\njoints: {elbow: [0, 1]}\njoints_deg: {elbow: [0, 1]}\n", 3,
              "joints_deg.elbow", "joint given twice");
}

TEST(BuiltinConstraintSpecErrors, QuasiStaticFields) {
  ExpectError("type: quasi_static\n", 1, "contacts", "required list of contact frames");
  ExpectError("type: quasi_static\ncontacts: [tip, bse]\n", 2, "contacts[1]",
              "no frame or body named 'bse'");
  ExpectError("type: quasi_static\ncontacts:\n  - {frame: tip, pts: [[0, 0, 0]]}\n", 3,
              "contacts[0].pts", "unknown field; accepted fields: frame points");
  ExpectError("type: quasi_static\ncontacts: [tip]\nshrink_factor: 1.5\n", 3, "shrink_factor",
              "expected a number in (0, 1], got 1.5");
}

TEST(BuiltinConstraintSpecErrors, TimeSpans) {
  ExpectError("type: com\nknots: [0, 1]\ntime: [0, 1]\n", 3, "time",
              "give either 'knots' or 'time', not both");
  ExpectError("type: com\nknots: [5, 6]\n", 2, "knots", "no posture in the span [5, 6]", 3);
  ExpectError("type: com\nknots: [2, 1]\n", 2, "knots", "first must not exceed last", 3);
  ExpectError("type: com\nknots: [0.5, 1]\n", 2, "knots", "integers", 3);
  ExpectError("type: com\ntime: [0]\n", 2, "time", "expected [t0, t1] in seconds", 3);
  ExpectError("type: fixed_position\nframe: tip\n", 1, "knots",
              "needs at least 2 postures in it, got 1");
  ExpectError("type: fixed_orientation\nframe: tip\nknots: [1, 1]\n", 1, "knots",
              "needs at least 2 postures in it, got 1", 3);
}

TEST(BuiltinConstraintSpecErrors, ProblemErrorsNameTheEntry) {
  auto model = ArmModel();
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model, {model->NeutralConfiguration()});
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  const SpecContext context = TestContext(model);
  registry.Build(YAML::Load("{type: quasi_static, name: qs, contacts: [tip]}"), context, postures,
                 problem);
  // The same name again: its weight block name is taken.
  try {
    registry.Build(YAML::Load("\n{type: quasi_static, name: qs, contacts: [tip]}"), context,
                   postures, problem);
    FAIL() << "no error for a duplicate weight block";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "qs");
    EXPECT_NE(std::string(e.what()).find("qs.weights"), std::string::npos) << e.what();
  }
}

TEST(BuiltinConstraintSpecErrors, SpansSelectPostures) {
  auto model = ArmModel();
  Problem problem;
  testing::TestPostures postures =
      AddPostures(problem, model, std::vector<Eigen::VectorXd>(4, model->NeutralConfiguration()));
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  registry.Build(YAML::Load("{type: com, knots: [1, 2]}"), TestContext(model), postures, problem);
  registry.Build(YAML::Load("{type: com, name: late, time: [0.25, 0.3]}"), TestContext(model),
                 postures, problem);
  ASSERT_EQ(problem.constraints().size(), 3u);
  EXPECT_EQ(problem.constraints()[0].constraint->name(), "com@1");
  EXPECT_EQ(problem.constraints()[0].blocks, std::vector<BlockId>{postures.q_blocks[1]});
  EXPECT_EQ(problem.constraints()[1].constraint->name(), "com@2");
  // time 0.3 s is knot 3 (times are 0.1 k); a single posture keeps the plain name.
  EXPECT_EQ(problem.constraints()[2].constraint->name(), "late");
  EXPECT_EQ(problem.constraints()[2].blocks, std::vector<BlockId>{postures.q_blocks[3]});
}

}  // namespace
}  // namespace wbp
