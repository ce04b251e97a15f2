// Runs the `wbp` binary (WBP_EXE): help, model-info, kinematics (against hand computations and
// the Pinocchio reference of the shared models), and one-line errors for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "tests/common/cli_test.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kData = std::string(WBP_SOURCE_DIR) + "/tests/model/data/";
const std::string kUrdf = kData + "merged_links.urdf";

using Result = wbp::testing::CliResult;

class WbpCli : public wbp::testing::CliTest {
 protected:
  std::string WriteFile(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // Expects a failure with exactly one stderr line "wbp: error: ..." containing `parts`.
  void ExpectOneLineError(const Result& result, const std::vector<std::string>& parts) {
    EXPECT_NE(result.exit_code, 0);
    EXPECT_EQ(result.err.rfind("wbp: error: ", 0), 0u) << result.err;
    ASSERT_FALSE(result.err.empty());
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << "more than one line: " << result.err;
    for (const std::string& part : parts) {
      EXPECT_NE(result.err.find(part), std::string::npos)
          << "'" << part << "' not in " << result.err;
    }
  }
};

Eigen::Vector3d Vec(const json& value) {
  return Eigen::Vector3d(value[0].get<double>(), value[1].get<double>(), value[2].get<double>());
}

Eigen::Matrix3d Mat(const json& rows) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) R.row(i) = Vec(rows[i]).transpose();
  return R;
}

const std::string kJointsAtZero =
    R"("shoulder": {"position": 0}, "wrist": {"position": 0}, "slider": {"position": 0})";

std::string State(const std::string& quaternion, const std::string& base_extra,
                  const std::string& joints = kJointsAtZero) {
  return R"({"base": {"position": [1, 2, 3], "quaternion_wxyz": )" + quaternion + base_extra +
         R"(}, "joints": {)" + joints + "}}";
}

TEST_F(WbpCli, Help) {
  Result top = Run("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("model-info"), std::string::npos);
  EXPECT_NE(top.out.find("kinematics"), std::string::npos);
  for (const std::string command : {"model-info", "kinematics"}) {
    Result help = Run(command + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.out.find("--fixed-base"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--package-path"), std::string::npos) << help.out;
  }
}

TEST_F(WbpCli, UsageErrorsAreOneLine) {
  ExpectOneLineError(Run(""), {"subcommand"});
  ExpectOneLineError(Run("model-info"), {"MODEL"});
  ExpectOneLineError(Run("model-info --no-such-option '" + kUrdf + "'"), {"--no-such-option"});
}

TEST_F(WbpCli, ModelInfoText) {
  const Result result = Run("model-info '" + kUrdf + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const std::string part :
       {"floating base, nq = 10, nv = 9, total mass = 4.05 kg", "shoulder  revolute -> arm",
        "limits [-1.5, 2.5], velocity 4, effort 30", "wrist  continuous -> hand",
        "limits [-inf, inf]", "slider  prismatic -> carriage", "sensor  on base (merged link)",
        "tool_tip  on arm (frames file)", "warnings (1)", "package://wbp_missing_package"}) {
    EXPECT_NE(result.out.find(part), std::string::npos) << "'" << part << "' not in\n"
                                                        << result.out;
  }
}

TEST_F(WbpCli, ModelInfoJsonAndOptions) {
  const std::string frames = WriteFile("f.yaml", "frames:\n  - name: extra\n    parent: hand\n");
  const Result result = Run("model-info --json --fixed-base --frames '" + frames + "' '" + kUrdf +
                            "' --package-path /nonexistent --package-path '" + kData + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json info = json::parse(result.out);
  EXPECT_EQ(info["floating_base"], false);
  EXPECT_EQ(info["nq"], 3);
  EXPECT_NEAR(info["total_mass"].get<double>(), 1.05, 1e-12);
  ASSERT_EQ(info["joints"].size(), 3u);
  EXPECT_EQ(info["joints"][1]["name"], "wrist");
  EXPECT_TRUE(info["joints"][1]["lower"].is_null());  // infinite
  bool extra = false, tool_tip = false;
  for (const json& frame : info["frames"]) {
    if (frame["name"] == "extra") extra = frame["body"] == "hand";
    if (frame["name"] == "tool_tip") tool_tip = true;
  }
  EXPECT_TRUE(extra);
  EXPECT_FALSE(tool_tip);  // --frames replaces the default frames file
  EXPECT_EQ(info["warnings"].size(), 1u);
}

TEST_F(WbpCli, KinematicsAtRestMatchesHandComputation) {
  const std::string state = WriteFile("s.json", State("[1, 0, 0, 0]", ""));
  const Result result = Run("kinematics '" + kUrdf + "' '" + state + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json out = json::parse(result.out);
  EXPECT_NEAR(out["mass"].get<double>(), 4.05, 1e-12);
  // Body CoMs in world: base+sensor 3 kg at (1 + 0.2/3, 2.1, 3), arm 0.5 kg at (1, 2.3, 3),
  // hand 0.25 kg at (1, 2.3, 3.4), carriage 0.3 kg at (0.8, 2, 3).
  const Eigen::Vector3d com =
      (3.0 * Eigen::Vector3d(1 + 0.2 / 3, 2.1, 3) + 0.5 * Eigen::Vector3d(1, 2.3, 3) +
       0.25 * Eigen::Vector3d(1, 2.3, 3.4) + 0.3 * Eigen::Vector3d(0.8, 2, 3)) /
      4.05;
  EXPECT_TRUE(Vec(out["com_world"]).isApprox(com, 1e-12)) << out["com_world"];
  EXPECT_TRUE(Vec(out["com_velocity_world"]).isZero(1e-15));
  EXPECT_TRUE(Vec(out["centroidal_momentum"]["linear_world"]).isZero(1e-15));
  const json& frames = out["frames"];
  EXPECT_TRUE(Vec(frames["base"]["position_world"]).isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(Vec(frames["sensor"]["position_world"]).isApprox(Eigen::Vector3d(1, 2.2, 3)));
  EXPECT_TRUE(Vec(frames["tool_tip"]["position_world"]).isApprox(Eigen::Vector3d(1, 2.3, 3.25)));
  EXPECT_EQ(frames["tool_tip"]["body"], "arm");
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(Mat(frames["arm"]["rotation_world"]).isApprox(Rz90, 1e-12));
  EXPECT_EQ(frames.size(), 4u + 2u + 3u);  // bodies, merged links, frames file
}

TEST_F(WbpCli, KinematicsVelocitiesInWorldAxes) {
  const double c = std::sqrt(0.5);
  const std::string q_yaw90 = "[" + std::to_string(c) + ", 0, 0, " + std::to_string(c) + "]";
  // Translation along world x with the base yawed: CoM moves along world x.
  std::string state =
      WriteFile("t.json", State(q_yaw90, R"(, "linear_velocity_world": [1, 0, 0])"));
  Result result = Run("kinematics '" + kUrdf + "' '" + state + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  json out = json::parse(result.out);
  EXPECT_TRUE(Vec(out["com_velocity_world"]).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(
      Vec(out["centroidal_momentum"]["linear_world"]).isApprox(Eigen::Vector3d(4.05, 0, 0), 1e-12));
  EXPECT_TRUE(Vec(out["centroidal_momentum"]["angular_about_com_world"]).isZero(1e-12));

  // Spin about world z through the base origin: CoM velocity = w x (p_com - p_base).
  state = WriteFile("w.json", State("[1, 0, 0, 0]", R"(, "angular_velocity_world": [0, 0, 1])"));
  result = Run("kinematics '" + kUrdf + "' '" + state + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  out = json::parse(result.out);
  const Eigen::Vector3d r = Vec(out["com_world"]) - Eigen::Vector3d(1, 2, 3);
  EXPECT_TRUE(Vec(out["com_velocity_world"]).isApprox(Eigen::Vector3d::UnitZ().cross(r), 1e-12));
  EXPECT_TRUE(Vec(out["centroidal_momentum"]["linear_world"])
                  .isApprox(4.05 * Eigen::Vector3d::UnitZ().cross(r), 1e-12));

  // The slider moves the 0.3 kg carriage along base y.
  state = WriteFile("j.json", State("[1, 0, 0, 0]", "",
                                    R"("shoulder": {"position": 0}, "wrist": {"position": 0},
                                       "slider": {"position": 0, "velocity": 0.2})"));
  result = Run("kinematics '" + kUrdf + "' '" + state + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  out = json::parse(result.out);
  EXPECT_TRUE(
      Vec(out["com_velocity_world"]).isApprox(Eigen::Vector3d(0, 0.3 * 0.2 / 4.05, 0), 1e-12));
}

TEST_F(WbpCli, KinematicsFixedBaseFromState) {
  const std::string state =
      WriteFile("s.json", R"({"joints": {)" + kJointsAtZero + R"(}, "fixed_base": true})");
  const Result result = Run("kinematics '" + kUrdf + "' '" + state + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json out = json::parse(result.out);
  EXPECT_NEAR(out["mass"].get<double>(), 1.05, 1e-12);
  EXPECT_TRUE(Vec(out["frames"]["base"]["position_world"]).isZero());
  // Same with --fixed-base and no "fixed_base" in the state.
  const std::string bare = WriteFile("b.json", R"({"joints": {)" + kJointsAtZero + "}}");
  EXPECT_EQ(Run("kinematics --fixed-base '" + kUrdf + "' '" + bare + "'").exit_code, 0);
}

TEST_F(WbpCli, KinematicsErrors) {
  const std::string good = WriteFile("good.json", State("[1, 0, 0, 0]", ""));
  ExpectOneLineError(Run("kinematics /nonexistent/robot.urdf '" + good + "'"),
                     {"/nonexistent/robot.urdf"});
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' /nonexistent/state.json"),
                     {"/nonexistent/state.json"});
  const std::string unknown = WriteFile(
      "unknown.json", State("[1, 0, 0, 0]", "", kJointsAtZero + R"(, "elbow": {"position": 1})"));
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + unknown + "'"),
                     {"unknown.json", "joints.elbow"});
  const std::string missing = WriteFile(
      "missing.json",
      State("[1, 0, 0, 0]", "", R"("shoulder": {"position": 0}, "wrist": {"position": 0})"));
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + missing + "'"),
                     {"missing.json", "joints.slider", "missing"});
  const std::string malformed = WriteFile("malformed.json", R"({"base": {"position": [1, 2)");
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + malformed + "'"),
                     {"malformed.json", "malformed JSON"});
  const std::string nan =
      WriteFile("nan.json", State("[1, 0, 0, 0]", "",
                                  R"("shoulder": {"position": NaN}, "wrist": {"position": 0},
                           "slider": {"position": 0})"));
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + nan + "'"), {"nan.json"});
  const std::string wrong_base = WriteFile("fixed.json", State("[1, 0, 0, 0]", "") + "");
  ExpectOneLineError(Run("kinematics --fixed-base '" + kUrdf + "' '" + wrong_base + "'"),
                     {"fixed.json", "base"});
  const std::string nan_urdf =
      WriteFile("nan.urdf",
                "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"nan\"/>"
                "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
                "</inertial></link></robot>");
  ExpectOneLineError(Run("model-info '" + nan_urdf + "'"), {"nan.urdf", "link 'a'", "mass"});
}

TEST_F(WbpCli, ModelInfoShowsMimicJoints) {
  const std::string gripper = kData + "mimic_gripper.urdf";
  const Result text = Run("model-info '" + gripper + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("nq = 9, nv = 8"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("right_finger_joint  revolute -> right_finger, mimics "
                          "left_finger_joint: q = -1 q[8] + 0.1 (no coordinate)"),
            std::string::npos)
      << text.out;
  const Result result = Run("model-info --json '" + gripper + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json out = json::parse(result.out);
  bool found = false;
  for (const json& joint : out["joints"]) {
    if (joint["name"] == "right_finger_joint") {
      found = true;
      EXPECT_EQ(joint["idx_q"], -1);
      EXPECT_EQ(joint["mimic"]["joint"], "left_finger_joint");
      EXPECT_EQ(joint["mimic"]["multiplier"], -1.0);
      EXPECT_EQ(joint["mimic"]["offset"], 0.1);
    } else {
      EXPECT_TRUE(joint["mimic"].is_null()) << joint;
    }
  }
  EXPECT_TRUE(found);
  const Result independent = Run("model-info --independent-mimic-joints '" + gripper + "'");
  ASSERT_EQ(independent.exit_code, 0) << independent.err;
  EXPECT_NE(independent.out.find("nq = 10, nv = 9"), std::string::npos) << independent.out;
}

TEST_F(WbpCli, StrictInertiaMakesAnInvalidInertiaAnError) {
  const std::string torso = kData + "inertia_negative_torso.urdf";
  const Result relaxed = Run("model-info '" + torso + "'");
  ASSERT_EQ(relaxed.exit_code, 0) << relaxed.err;
  EXPECT_NE(relaxed.out.find("link 'torso' > inertial > inertia"), std::string::npos)
      << relaxed.out;
  ExpectOneLineError(
      Run("model-info --strict-inertia '" + torso + "'"),
      {"inertia_negative_torso.urdf", "link 'torso'", "not positive semi-definite", "-0.02"});
  const std::string state = WriteFile("state.json", R"({"base": {"position": [0, 0, 0],
      "quaternion_wxyz": [1, 0, 0, 0]}, "joints": {"hip": {"position": 0.1}}})");
  ASSERT_EQ(Run("kinematics '" + torso + "' '" + state + "'").exit_code, 0);
  ExpectOneLineError(Run("kinematics --strict-inertia '" + torso + "' '" + state + "'"),
                     {"link 'torso'", "not positive semi-definite"});
  const std::string spec = WriteFile("spec.yaml", "model: " + torso +
                                                      "\nconstraints:\n"
                                                      "  - {type: position, name: p, frame: thigh, "
                                                      "lower: [-9, -9, -9], upper: [9, 9, 9]}\n");
  // The spec loads its model first (printing the inertia warning), then the strict check stops.
  const Result ik = Run("ik --strict-inertia '" + spec + "'");
  EXPECT_EQ(ik.exit_code, 1) << ik.err;
  const size_t last_line = ik.err.rfind("wbp: error: ");
  ASSERT_NE(last_line, std::string::npos) << ik.err;
  EXPECT_NE(ik.err.find("link 'torso' > inertial > inertia", last_line), std::string::npos)
      << ik.err;
  EXPECT_EQ(ik.err.find('\n', last_line), ik.err.size() - 1) << ik.err;
}

// End to end against the Pinocchio reference: state JSON from the reference q, v; CoM, frames
// and centroidal momentum to 1e-9.
TEST_F(WbpCli, SharedModelsMatchReference) {
  const fs::path shared = WBP_SHARED_DIR;
  if (!fs::is_directory(shared / "models")) {
    GTEST_SKIP() << "WBP_SHARED_DIR " << shared << " has no models/; skipped";
  }
  for (const auto& [robot, urdf, floating_base] :
       {std::tuple<std::string, std::string, bool>{"solo12", "solo12/robots/solo12.urdf", true},
        {"hyq", "hyq/robots/hyq_no_sensors.urdf", true},
        {"panda", "panda/urdf/panda.urdf", false}}) {
    SCOPED_TRACE(robot);
    std::ifstream file(shared / "reference" / (robot + "_kinematics.json"));
    const json reference = json::parse(file);
    const auto& names = reference["joint_names"];
    for (const json& configuration : reference["configurations"]) {
      const std::vector<double> q = configuration["q"].get<std::vector<double>>();
      const std::vector<double> v = configuration["v"].get<std::vector<double>>();
      json state;
      const int joint_q = floating_base ? 7 : 0;
      const int joint_v = floating_base ? 6 : 0;
      if (floating_base) {
        // Reference: quaternion x y z w; v = [v_B, w_B, joint rates].
        const Eigen::Quaterniond quaternion(q[6], q[3], q[4], q[5]);
        const Eigen::Matrix3d R_WB = quaternion.normalized().toRotationMatrix();
        const Eigen::Vector3d v_W = R_WB * Eigen::Vector3d(v[0], v[1], v[2]);
        const Eigen::Vector3d w_W = R_WB * Eigen::Vector3d(v[3], v[4], v[5]);
        state["base"] = {{"position", {q[0], q[1], q[2]}},
                         {"quaternion_wxyz", {q[6], q[3], q[4], q[5]}},
                         {"linear_velocity_world", {v_W[0], v_W[1], v_W[2]}},
                         {"angular_velocity_world", {w_W[0], w_W[1], w_W[2]}}};
      } else {
        state["fixed_base"] = true;
      }
      for (size_t i = 0; i < names.size(); ++i) {
        state["joints"][names[i].get<std::string>()] = {{"position", q[joint_q + i]},
                                                        {"velocity", v[joint_v + i]}};
      }
      const std::string path = WriteFile("state.json", state.dump(1));
      // The reference has every joint independent (Panda's second finger too).
      const Result result = Run("kinematics --independent-mimic-joints '" +
                                (shared / "models" / urdf).string() + "' '" + path + "'");
      ASSERT_EQ(result.exit_code, 0) << result.err;
      const json out = json::parse(result.out);
      EXPECT_NEAR(out["mass"].get<double>(), reference["total_mass"].get<double>(), 1e-9);
      EXPECT_LT((Vec(out["com_world"]) - Vec(configuration["com"])).norm(), 1e-9);
      const json& h = configuration["h_pinocchio"];
      const Eigen::Vector3d linear(h[0].get<double>(), h[1].get<double>(), h[2].get<double>());
      const Eigen::Vector3d angular(h[3].get<double>(), h[4].get<double>(), h[5].get<double>());
      EXPECT_LT((Vec(out["centroidal_momentum"]["linear_world"]) - linear).norm(), 1e-9);
      EXPECT_LT((Vec(out["centroidal_momentum"]["angular_about_com_world"]) - angular).norm(),
                1e-9);
      // CoM velocity = linear momentum / mass.
      EXPECT_LT((Vec(out["com_velocity_world"]) * out["mass"].get<double>() - linear).norm(), 1e-9);
      for (const auto& item : configuration["frames"].items()) {
        const json& frame = out["frames"][item.key()];
        ASSERT_TRUE(frame.is_object()) << item.key();
        EXPECT_LT((Vec(frame["position_world"]) - Vec(item.value()["p_W"])).norm(), 1e-9)
            << item.key();
        EXPECT_LT((Mat(frame["rotation_world"]) - Mat(item.value()["R_W"])).norm(), 1e-9)
            << item.key();
      }
    }
  }
}

}  // namespace
