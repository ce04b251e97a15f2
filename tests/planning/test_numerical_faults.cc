// Numerical faults end with a clear status and nothing written as solved (issue 13): NaN/Inf
// from an evaluation (tests/planning/numerical_fault_plugin.cc, at the seed or once the solver
// moves a joint), and singular configurations (a straight knee, a base orientation target a
// half turn from the seed). `wbp ik` exits 0 and writes its posture only when solved and
// independently checked; `wbp plan` writes a failed plan only marked unsolved and exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/cli_test.h"

namespace {

namespace fs = std::filesystem;
using Result = wbp::testing::CliResult;

const std::string kSource = WBP_SOURCE_DIR;
const std::string kArm = kSource + "/examples/ik/arm/arm6.urdf";
const std::string kPlugin = WBP_FAULT_PLUGIN;

class NumericalFaults : public wbp::testing::CliTest {
 protected:
  std::string WriteFile(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string ArmSpec(const std::string& constraints, const std::string& solver) {
    return WriteFile("spec_" + solver + ".yaml",
                     "model: " + kArm +
                         "\nfixed_base: true\ncost: {joints: 1}\n"
                         "nominal:\n  joints: {shoulder_pitch: 0.3, elbow: 1.2, wrist_pitch: 0.8}\n"
                         "constraints:\n  - {type: position, name: reach, frame: tool, "
                         "lower: [0.3, 0.3, 0.6], upper: [0.3, 0.3, 0.6]}\n" +
                         constraints + "solver: {name: " + solver +
                         ", feasibility_tolerance: 1.0e-6, max_seconds: 20}\n");
  }
  // `wbp ik` must fail cleanly: exit 2, the report names a status, no posture written.
  void ExpectIkFailsCleanly(const std::string& spec, const std::string& solver,
                            const std::string& expected_status) {
    const fs::path out = dir_ / ("posture_" + solver + ".json");
    const Result r = Run("ik '" + spec + "' --plugin '" + kPlugin + "' -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << solver << "\n" << r.out << r.err;
    EXPECT_FALSE(fs::exists(out)) << solver << ": a failed posture was written";
    EXPECT_NE(r.out.find(expected_status), std::string::npos)
        << solver << ": no '" << expected_status << "' in\n"
        << r.out;
    EXPECT_EQ(r.err, "wbp: error: IK failed: constraints remain violated (see the report)\n")
        << solver;
  }
};

const std::vector<std::string> kSolvers = {"ceres", "slsqp", "ipopt"};

TEST_F(NumericalFaults, NanAtTheSeed) {
  for (const std::string& solver : kSolvers) {
    const std::string spec = ArmSpec(
        "  - {type: numerical_fault, joint: elbow, lower: 1, upper: 0, value: nan}\n", solver);
    ExpectIkFailsCleanly(spec, solver, "numerical error");
  }
}

// Singular configurations: the answer is either solved and confirmed by the independent check
// (exit 0, posture written) or a failure with a status (exit 2, nothing written); never
// "solved" against the check, and never a crash.
void ExpectSolvedOnlyIfChecked(const Result& r, const fs::path& out, const std::string& what) {
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 2) << what << "\n" << r.out << r.err;
  const bool check_passed =
      r.out.find(": passed") != std::string::npos && r.out.find(": FAILED") == std::string::npos;
  EXPECT_EQ(r.exit_code == 0, check_passed) << what << "\n" << r.out;
  EXPECT_EQ(fs::exists(out), r.exit_code == 0) << what;
}

// Inf wherever the elbow leaves a narrow band around its seed: a backend may fault (a clear
// status, nothing written) or find a posture inside the band (solved and checked), never a
// posture reported solved at a faulting point.
TEST_F(NumericalFaults, InfOnceTheSolverMovesTheJoint) {
  for (const std::string& solver : kSolvers) {
    const std::string spec =
        ArmSpec("  - {type: numerical_fault, joint: elbow, lower: 1.19, upper: 1.21, value: inf}\n",
                solver);
    const fs::path out = dir_ / ("inf_" + solver + ".json");
    const Result r = Run("ik '" + spec + "' --plugin '" + kPlugin + "' -o '" + out.string() + "'");
    ExpectSolvedOnlyIfChecked(r, out, "inf band, " + solver);
    if (r.exit_code == 2) {
      EXPECT_NE(r.out.find("status '"), std::string::npos) << r.out;
    } else {
      std::ifstream in(out);
      const nlohmann::json posture = nlohmann::json::parse(in);
      const double elbow = posture["joints"]["elbow"]["position"].get<double>();
      EXPECT_GE(elbow, 1.19) << solver;
      EXPECT_LE(elbow, 1.21) << solver;
    }
  }
}

TEST_F(NumericalFaults, StraightKneeTarget) {
  // The humanoid's foot at full leg length below the hip: the knee straight, where the leg's
  // Jacobian loses rank.
  const std::string humanoid = kSource + "/models/humanoid/humanoid.urdf";
  for (const std::string& solver : kSolvers) {
    const std::string spec =
        WriteFile("knee_" + solver + ".yaml",
                  "model: " + humanoid +
                      "\nfixed_base: true\ncost: {joints: 1}\n"
                      "constraints:\n  - {type: position, name: far, frame: l_foot_sole, "
                      "lower: [0, 0.1, -5], upper: [0, 0.1, -5]}\n"
                      "solver: {name: " +
                      solver + ", feasibility_tolerance: 1.0e-6, max_seconds: 20}\n");
    const fs::path out = dir_ / ("knee_" + solver + ".json");
    const Result r = Run("ik '" + spec + "' -o '" + out.string() + "'");
    ExpectSolvedOnlyIfChecked(r, out, "straight knee, " + solver);
    EXPECT_EQ(r.exit_code, 2) << "an unreachable foot cannot be solved (" << solver << ")";
  }
}

TEST_F(NumericalFaults, BaseOrientationHalfATurnFromTheSeed) {
  const std::string humanoid = kSource + "/models/humanoid/humanoid.urdf";
  for (const std::string& solver : kSolvers) {
    const std::string spec =
        WriteFile("turn_" + solver + ".yaml",
                  "model: " + humanoid +
                      "\ncost: {joints: 1}\n"
                      "constraints:\n  - {type: orientation, name: turn, frame: " +
                      "pelvis, quaternion_wxyz: [0, 0, 0, 1], tolerance_deg: 0}\n"
                      "solver: {name: " +
                      solver + ", feasibility_tolerance: 1.0e-6, max_seconds: 20}\n");
    const fs::path out = dir_ / ("turn_" + solver + ".json");
    const Result r = Run("ik '" + spec + "' -o '" + out.string() + "'");
    ExpectSolvedOnlyIfChecked(r, out, "half turn, " + solver);
  }
}

TEST_F(NumericalFaults, PlanWithNanIsWrittenOnlyMarkedUnsolved) {
  const std::string spec_text = [] {
    std::ifstream in(kSource + "/examples/plans/quadruped_walking_trot.yaml");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }();
  std::string spec = spec_text;
  // Absolute model paths, the fault plugin, and a NaN at the seed.
  const std::string plans = kSource + "/examples/plans/";
  for (const std::string key : {"model: ", "nominal: "}) {
    const std::size_t at = spec.find("\n" + key) + 1 + key.size();
    spec.insert(at, plans);
  }
  spec += "plugins: ['" + kPlugin +
          "']\nconstraints:\n  - {type: numerical_fault, joint: front_left_knee, lower: 1, "
          "upper: 0, value: nan}\n";
  const std::string path = WriteFile("trot.yaml", spec);
  const fs::path out = dir_ / "trot_plan.json";
  const Result r = Run("plan '" + path + "' -o '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("not solved"), std::string::npos) << r.out;
  if (fs::exists(out)) {
    std::ifstream in(out);
    const nlohmann::json plan = nlohmann::json::parse(in);
    EXPECT_FALSE(plan["solver"]["solved"].get<bool>());
  }
}

}  // namespace
