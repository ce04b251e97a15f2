// Robot-state JSON: parsing into q, v (body-frame base velocities), writing, and errors.
#include <gtest/gtest.h>

#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kUrdf = std::string(WBP_SOURCE_DIR) + "/tests/model/data/merged_links.urdf";

Model LoadModel(bool floating_base) {
  UrdfLoadOptions options;
  options.floating_base = floating_base;
  std::vector<std::string> warnings;
  return LoadUrdfModel(kUrdf, options, &warnings);
}

const std::string kState = R"({
  "base": {"position": [1, 2, 3], "quaternion_wxyz": [0.7071067811865476, 0, 0, 0.7071067811865476],
           "linear_velocity_world": [1, 0, 0], "angular_velocity_world": [0, 1, 0]},
  "joints": {"shoulder": {"position": 0.5, "velocity": -1},
             "wrist": {"position": 0.1},
             "slider": {"position": 0.05, "velocity": 0.2}},
  "fixed_base": false
})";

TEST(RobotState, ParsesFloatingBase) {
  const Model model = LoadModel(true);
  const RobotState state = ParseRobotStateJson(model, kState, "state.json");
  ASSERT_EQ(state.q.size(), model.nq);
  ASSERT_EQ(state.v.size(), model.nv);
  EXPECT_TRUE(state.q.head<3>().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(state.q[3], 0.7071067811865476, 1e-15);
  EXPECT_NEAR(state.q[6], 0.7071067811865476, 1e-15);
  // Yaw of 90 deg: world x is body -y, world y is body x.
  EXPECT_TRUE(state.v.segment<3>(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));   // w_B
  EXPECT_TRUE(state.v.segment<3>(3).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));  // v_B
  const Body& shoulder = model.bodies[*model.FindJoint("shoulder")];
  EXPECT_EQ(state.q[shoulder.idx_q], 0.5);
  EXPECT_EQ(state.v[shoulder.idx_v], -1.0);
  const Body& wrist = model.bodies[*model.FindJoint("wrist")];
  EXPECT_EQ(state.v[wrist.idx_v], 0.0);  // velocity defaults to 0
}

TEST(RobotState, RoundTrip) {
  const Model model = LoadModel(true);
  const RobotState state = ParseRobotStateJson(model, kState, "state.json");
  const std::string text = RobotStateToJson(model, state.q, state.v);
  const RobotState again = ParseRobotStateJson(model, text, "written.json");
  EXPECT_TRUE(again.q.isApprox(state.q, 1e-15));
  EXPECT_TRUE(again.v.isApprox(state.v, 1e-15));
}

TEST(RobotState, NearlyUnitQuaternionIsNormalised) {
  const Model model = LoadModel(true);
  const RobotState state = ParseRobotStateJson(
      model,
      R"({"base": {"position": [0, 0, 0], "quaternion_wxyz": [1.0000005, 0, 0, 0]},
          "joints": {"shoulder": {"position": 0}, "wrist": {"position": 0},
                     "slider": {"position": 0}}})",
      "state.json");
  EXPECT_EQ(state.q[3], 1.0);
}

TEST(RobotState, FixedBase) {
  const Model model = LoadModel(false);
  const RobotState state =
      ParseRobotStateJson(model,
                          R"({"joints": {"shoulder": {"position": 1}, "wrist": {"position": 2},
                     "slider": {"position": 0.1}}, "fixed_base": true})",
                          "state.json");
  EXPECT_EQ(state.q.size(), 3);
  const std::string text = RobotStateToJson(model, state.q, state.v);
  EXPECT_EQ(text.find("\"base\""), std::string::npos);
  EXPECT_NE(text.find("\"fixed_base\": true"), std::string::npos);
}

void ExpectError(const Model& model, const std::string& json, const std::string& field,
                 const std::string& what) {
  try {
    ParseRobotStateJson(model, json, "s.json");
    FAIL() << "no exception for " << json;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("s.json: " + field, 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(RobotState, Errors) {
  const Model model = LoadModel(true);
  const std::string base = R"("base": {"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0]})";
  const std::string joints =
      R"("shoulder": {"position": 0}, "wrist": {"position": 0}, "slider": {"position": 0})";
  ExpectError(model, "{" + base + R"(, "joints": {)" + joints + R"(, "elbow": {"position": 0}}})",
              "joints.elbow", "no moving joint");
  ExpectError(
      model, "{" + base + R"(, "joints": {"shoulder": {"position": 0}, "wrist": {"position": 0}}})",
      "joints.slider", "missing");
  ExpectError(model, "{" + base + R"(, "joints": {)" + joints + "}", "malformed JSON", "");
  ExpectError(model, "{" + base + R"(, "joints": {"shoulder": {"position": NaN}}})",
              "malformed JSON", "");
  ExpectError(
      model,
      "{" + base +
          R"(, "joints": {"shoulder": {"position": "0.1"}, "wrist": {"position": 0}, "slider": {"position": 0}}})",
      "joints.shoulder.position", "expected a number");
  ExpectError(model,
              R"({"base": {"position": [0, 0], "quaternion_wxyz": [1, 0, 0, 0]}, "joints": {)" +
                  joints + "}}",
              "base.position", "array of 3");
  ExpectError(
      model,
      R"({"base": {"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0.1]}, "joints": {)" +
          joints + "}}",
      "base.quaternion_wxyz", "unit quaternion");
  ExpectError(model, "{" + base + R"(, "joints": {)" + joints + R"(}, "fixed_base": true})",
              "fixed_base", "floating base");
  ExpectError(model, R"({"joints": {)" + joints + "}}", "base", "missing");
  ExpectError(model, "{" + base + R"(, "joints": {)" + joints + R"(}, "velocity": 1})", "velocity",
              "unknown field");
  // A number that overflows a double: nlohmann's own error, with the file and the field.
  ExpectError(model, "{" + base + R"(, "joints": {"shoulder": {"position": 1e999}}})",
              "joints.shoulder.position", "out of range of a double");
  ExpectError(model, R"({"base": {"position": [0, -1e999, 0], "quaternion_wxyz": [1, 0, 0, 0]}})",
              "base.position[1]", "finite number");
  ExpectError(LoadModel(false), "{" + base + R"(, "joints": {)" + joints + "}}", "base",
              "fixed base");
}

}  // namespace
}  // namespace wbp
