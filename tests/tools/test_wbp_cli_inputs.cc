// Hostile inputs to the `wbp` binary (WBP_EXE), each found by a probe of mutated files (issue
// 13): every one ends at once with exit 1 and exactly one stderr line naming the file and what
// was expected; none blocks, grows memory, prints a wrong answer or exits with another code.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/common/cli_test.h"

namespace {

namespace fs = std::filesystem;
using Result = wbp::testing::CliResult;

const std::string kSource = WBP_SOURCE_DIR;
const std::string kUrdf = kSource + "/tests/model/data/merged_links.urdf";
const std::string kArm = kSource + "/examples/ik/arm/arm6.urdf";
const std::string kState =
    R"({"base": {"position": [1, 2, 3], "quaternion_wxyz": [1, 0, 0, 0]}, "joints": {)"
    R"("shoulder": {"position": 0}, "wrist": {"position": 0}, "slider": {"position": 0}}})";

class WbpCliInputs : public wbp::testing::CliTest {
 protected:
  std::string WriteFile(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  std::string MakeFifo(const std::string& name) {
    const fs::path path = dir_ / name;
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
    return path.string();
  }
  // Runs under `timeout 20` so that a regression (blocking on a FIFO) fails instead of hanging.
  Result RunBounded(const std::string& arguments, double* seconds = nullptr) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string command = std::string("timeout 20 '") + WBP_EXE + "' " + arguments + " > '" +
                                out.string() + "' 2> '" + err.string() + "'";
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    if (seconds) {
      *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    Result result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = ReadAll(out);
    result.err = ReadAll(err);
    return result;
  }
  void ExpectOneLineError(const Result& result, const std::vector<std::string>& parts) {
    EXPECT_EQ(result.exit_code, 1) << result.err;
    EXPECT_EQ(result.err.rfind("wbp: error: ", 0), 0u) << result.err;
    ASSERT_FALSE(result.err.empty());
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << "more than one line: " << result.err;
    for (const std::string& part : parts) {
      EXPECT_NE(result.err.find(part), std::string::npos)
          << "'" << part << "' not in " << result.err;
    }
  }
  std::string ArmSpec(const std::string& constraints, const std::string& solver = "ceres") {
    return WriteFile("spec.yaml", "model: " + kArm +
                                      "\nfixed_base: true\ncost: {joints: 1}\n"
                                      "nominal:\n  joints: {shoulder_pitch: 0.3, elbow: 1.2, "
                                      "wrist_pitch: 0.8}\nconstraints:\n" +
                                      constraints + "solver: {name: " + solver +
                                      ", feasibility_tolerance: 1.0e-6}\n");
  }
};

TEST_F(WbpCliInputs, FifoAsStateFailsAtOnce) {
  const std::string fifo = MakeFifo("state.json");
  double seconds = 0.0;
  const Result result = RunBounded("kinematics '" + kUrdf + "' '" + fifo + "'", &seconds);
  ExpectOneLineError(
      result, {"state.json: is a FIFO (named pipe), not a regular file", "expected a state file"});
  EXPECT_LT(seconds, 5.0);
}

TEST_F(WbpCliInputs, FifoAsFramesOrUrdfFailsAtOnce) {
  const std::string state = WriteFile("state.json", kState);
  const std::string fifo = MakeFifo("robot.frames.yaml");
  double seconds = 0.0;
  ExpectOneLineError(
      RunBounded("kinematics --frames '" + fifo + "' '" + kUrdf + "' '" + state + "'", &seconds),
      {"robot.frames.yaml: is a FIFO", "expected a frames file"});
  EXPECT_LT(seconds, 5.0);
  ExpectOneLineError(RunBounded("model-info '" + fifo + "'", &seconds),
                     {"is a FIFO", "expected a URDF file"});
  EXPECT_LT(seconds, 5.0);
}

TEST_F(WbpCliInputs, DevZeroIsRefusedWithoutReading) {
  ExpectOneLineError(RunBounded("kinematics '" + kUrdf + "' /dev/zero"),
                     {"/dev/zero: is a character device, not a regular file"});
  ExpectOneLineError(RunBounded("ik /dev/zero"), {"/dev/zero: is a character device"});
  ExpectOneLineError(RunBounded("model-info /dev/zero"), {"/dev/zero: is a character device"});
  // As the nominal posture of a spec.
  const std::string spec =
      WriteFile("zero.yaml", "model: " + kArm + "\nfixed_base: true\nnominal: /dev/zero\n");
  ExpectOneLineError(RunBounded("ik '" + spec + "'"), {"/dev/zero: is a character device"});
}

TEST_F(WbpCliInputs, DirectoryAsFramesOrStateIsOneLine) {
  const std::string state = WriteFile("state.json", kState);
  ExpectOneLineError(
      Run("kinematics --frames '" + dir_.string() + "' '" + kUrdf + "' '" + state + "'"),
      {"is a directory, not a regular file", "expected a frames file"});
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + dir_.string() + "'"),
                     {"is a directory, not a regular file", "expected a state file"});
}

TEST_F(WbpCliInputs, MissingSpecExitsOne) {
  ExpectOneLineError(Run("ik /nonexistent.yaml"), {"/nonexistent.yaml"});
  ExpectOneLineError(Run("plan /nonexistent.yaml -o x.json"), {"/nonexistent.yaml"});
}

// NaN passed CLI11's PositiveNumber and was then read as "no --tolerance given": a plan at the
// spec's tolerance, exit 0. Every positive option now refuses NaN, infinity and words.
TEST_F(WbpCliInputs, NonFiniteNumbersAreRefused) {
  const std::string trot = kSource + "/examples/plans/quadruped_walking_trot.yaml";
  for (const char* value : {"nan", "inf", "-1", "0"}) {
    ExpectOneLineError(Run("plan '" + trot + "' -o x.json --tolerance " + value),
                       {"--tolerance", "not a finite number greater than 0"});
    ExpectOneLineError(Run("plan '" + trot + "' -o x.json --max-seconds " + value),
                       {"--max-seconds", "not a finite number greater than 0"});
  }
  ExpectOneLineError(Run("plan '" + trot + "' -o x.json --tolerance abc"),
                     {"--tolerance", "could not be converted"});
  ExpectOneLineError(Run("check x.json --tolerance nan"),
                     {"--tolerance", "not a finite number greater than 0"});
}

TEST_F(WbpCliInputs, NewlinesInNamesAreEscaped) {
  // A joint whose parent link name holds a newline (&#10;) and a tab.
  const std::string urdf = WriteFile(
      "nl.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"x&#10;y&#9;z\"/><child link=\"b\"/>"
      "</joint></robot>");
  ExpectOneLineError(Run("model-info '" + urdf + "'"), {"x\\ny\\tz", "does not exist"});
}

TEST_F(WbpCliInputs, DoctypeInternalSubsetIsRejectedByUs) {
  const std::string urdf = WriteFile("dtd.urdf",
                                     "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n"
                                     "  <!ENTITY name \"x\">\n]>\n"
                                     "<robot name=\"r\"><link name=\"a\"/></robot>\n");
  const Result result = Run("model-info '" + urdf + "'");
  ExpectOneLineError(result, {"dtd.urdf: line 2", "internal subset"});
  EXPECT_EQ(result.err.find("please report"), std::string::npos) << result.err;
}

TEST_F(WbpCliInputs, InvalidUtf8NamesAreRejected) {
  const std::string urdf =
      WriteFile("utf.urdf", "<robot name=\"r\"><link name=\"a\xff\xfe\"/></robot>");
  ExpectOneLineError(Run("model-info '" + urdf + "'"), {"utf.urdf", "not valid UTF-8"});
}

TEST_F(WbpCliInputs, HugeStatePositionIsRejectedNamingTheField) {
  const std::string state = WriteFile(
      "big.json",
      R"({"base": {"position": [1e308, 0, 0], "quaternion_wxyz": [1, 0, 0, 0]}, "joints": {)"
      R"("shoulder": {"position": 0}, "wrist": {"position": 0}, "slider": {"position": 0}}})");
  ExpectOneLineError(Run("kinematics '" + kUrdf + "' '" + state + "'"),
                     {"big.json: base.position[0]", "1e100"});
}

TEST_F(WbpCliInputs, OverflowingKinematicsIsAnErrorNotNull) {
  // A 1e300 kg body moving at 1e50 m/s, 1e50 m away: m v (and m p) overflow although every
  // input is finite and accepted.
  const std::string urdf =
      WriteFile("heavy.urdf",
                "<robot name=\"heavy\"><link name=\"base\"><inertial><mass value=\"1e300\"/>"
                "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"
                "</link></robot>");
  const std::string state = WriteFile(
      "far.json", R"({"base": {"position": [1e50, 0, 0], "quaternion_wxyz": [1, 0, 0, 0], )"
                  R"("linear_velocity_world": [1e50, 0, 0]}})");
  const Result result = Run("kinematics '" + urdf + "' '" + state + "'");
  ExpectOneLineError(result, {"far.json", "overflows"});
  EXPECT_EQ(result.out.find("null"), std::string::npos) << result.out;
}

TEST_F(WbpCliInputs, LongUnknownNameIsFastAndTheMessageBounded) {
  const std::string state = WriteFile("state.json", kState);
  const std::string frames =
      WriteFile("f.yaml", "frames:\n  - {name: extra, parent: " + std::string(30000, 'q') + "}\n");
  double seconds = 0.0;
  const Result result =
      RunBounded("kinematics --frames '" + frames + "' '" + kUrdf + "' '" + state + "'", &seconds);
  ExpectOneLineError(result, {"f.yaml", "closest names", "(30000 characters)"});
  EXPECT_LT(seconds, 5.0);  // the hint's own cost is bounded in tests/util/test_edit_distance
  EXPECT_LT(result.err.size(), 1200u);
}

TEST_F(WbpCliInputs, HugeEnvironmentBoxIsRejected) {
  const std::string spec = ArmSpec(
      "  - type: collision_avoidance\n    name: c\n    min_distance: 0.01\n"
      "    environment:\n      - {name: wall, box: [1, 1, 1e18], xyz: [2, 0, 0]}\n");
  ExpectOneLineError(Run("ik '" + spec + "'"), {"spec.yaml", "box", "at most 1000 m"});
}

// half_angle_deg: 0 is an exact gaze: whatever the backend, exit 0 (and a written posture)
// only when the independent check passes too; never "solved" with a failed check.
TEST_F(WbpCliInputs, ZeroHalfAngleGazeIsSolvedOnlyIfTheCheckAgrees) {
  for (const std::string solver : {"ceres", "slsqp", "ipopt"}) {
    const std::string spec = ArmSpec(
        "  - {type: position, name: p, frame: tool, lower: [0.5, 0.2, 0.35], "
        "upper: [0.5, 0.2, 0.35]}\n"
        "  - {type: gaze_direction, name: g, frame: tool, axis: [0, 0, 1], "
        "target_direction: [0.3, 0.1, -1], half_angle_deg: 0}\n",
        solver);
    const fs::path output = dir_ / ("posture_" + solver + ".json");
    const Result result = Run("ik '" + spec + "' -o '" + output.string() + "'");
    if (result.out.find("solver " + solver) == std::string::npos &&
        result.err.find("unknown solver") != std::string::npos) {
      continue;  // backend not built
    }
    const bool passed = result.out.find("independent check: worst") != std::string::npos &&
                        result.out.find(": FAILED") == std::string::npos;
    EXPECT_EQ(result.exit_code == 0, passed) << solver << "\n" << result.out << result.err;
    EXPECT_EQ(fs::exists(output), result.exit_code == 0) << solver;
    EXPECT_EQ(result.exit_code, 0) << solver << ": the exact gaze should solve\n"
                                   << result.out << result.err;
  }
}

}  // namespace
