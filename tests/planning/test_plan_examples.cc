// `wbp plan` end to end on the bundled example specs (examples/plans/): every plan it writes as
// solved passes `wbp check`; a bad spec exits 1 with one error line naming file, line and
// field; an infeasible spec exits 2, prints the violated rows and writes a plan marked unsolved
// that `wbp check` rejects. The gaits run by default are the small ones (a few seconds each);
// the bound and the gallop, and the robots of ../shared/models, are the tests labelled `long`
// (tests/planning/CMakeLists.txt), which skip with a message where ../shared/models is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/cli_test.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

const fs::path kSource = WBP_SOURCE_DIR;

class PlanExamples : public testing::CliTest {
 protected:
  // Plans `spec` (relative to the source folder) into the scratch folder; expects exit 0, a
  // plan marked solved, and `wbp check` on it exiting 0. Nothing on stderr, except, with
  // `loader_warnings`, lines that are all "wbp: warning: ..." (the third-party URDFs of
  // ../shared/models have tiny masses and mesh paths the loader reports).
  void ExpectSolvedAndChecked(const fs::path& spec, const std::string& extra = "",
                              bool loader_warnings = false) {
    const fs::path plan = dir_ / (spec.stem().string() + ".json");
    const Result r = Run("plan '" + spec.string() + "' -o '" + plan.string() + "'" + extra);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("independent check (tolerance 1e-06): passed"), std::string::npos)
        << r.out;
    if (loader_warnings) {
      std::istringstream lines(r.err);
      for (std::string line; std::getline(lines, line);) {
        EXPECT_EQ(line.rfind("wbp: warning: ", 0), 0u) << line;
      }
    } else {
      EXPECT_TRUE(r.err.empty()) << r.err;
    }
    ASSERT_TRUE(fs::is_regular_file(plan));
    std::ifstream file(plan);
    const nlohmann::json doc = nlohmann::json::parse(file);
    EXPECT_TRUE(doc["solver"]["solved"].get<bool>());
    const Result check = Run("check '" + plan.string() + "'");
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    EXPECT_NE(check.out.find("\nPASS: worst "), std::string::npos) << check.out;
  }

  static fs::path Example(const std::string& name) {
    return kSource / "examples" / "plans" / (name + ".yaml");
  }

  // The shared robot models (../shared/models beside the source folder), or "" when absent.
  static fs::path SharedModels() {
    const fs::path models = kSource.parent_path() / "shared" / "models";
    return fs::is_directory(models) ? models : fs::path();
  }
};

TEST_F(PlanExamples, WalkingTrot) { ExpectSolvedAndChecked(Example("quadruped_walking_trot")); }

// MUMPS inside IPOPT instead of wbp's LDL^T (the default), chosen on the command line
// (docs/solvers.md "IPOPT's linear solver").
TEST_F(PlanExamples, WalkingTrotWithMumps) {
  ExpectSolvedAndChecked(Example("quadruped_walking_trot"),
                         " --solver ipopt --linear-solver mumps");
  const Result bad =
      Run("plan '" + Example("quadruped_walking_trot").string() + "' --linear-solver qr");
  EXPECT_EQ(bad.exit_code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("--linear-solver"), std::string::npos) << bad.err;
}

TEST_F(PlanExamples, RunningTrot) { ExpectSolvedAndChecked(Example("quadruped_running_trot")); }

TEST_F(PlanExamples, JumpOntoAStep) { ExpectSolvedAndChecked(Example("quadruped_jump_step")); }

// The bundled humanoid (150 kg, 37 coordinates, 8 sole-corner contacts): the two-step walk and
// the jump (issue 10). Labelled `long`: 14 s CPU for the walk, but 45-50 s wall on the shared
// machine (docs/benchmarks.md "Humanoid motions").
TEST_F(PlanExamples, LongHumanoidWalk) { ExpectSolvedAndChecked(Example("humanoid_walk")); }

TEST_F(PlanExamples, LongHumanoidJump) { ExpectSolvedAndChecked(Example("humanoid_jump")); }

// The run: half a stride at 2 m/s with two flight phases, mirror symmetry, gaze within 15
// degrees and 3 cm self-collision clearance at and between the knots (ceres+ipopt, about 115
// iterations, 11 s CPU; docs/benchmarks.md). No warning: the spec excludes the model's pairs
// that no joint moves apart.
TEST_F(PlanExamples, LongHumanoidRun) { ExpectSolvedAndChecked(Example("humanoid_run")); }

// The same walk on a second humanoid with another tree, written for the tests
// (tests/data/mini_biped: waist base, legs first, other hip order and knee axis, smaller feet,
// no head camera, 39.6 kg), by changing only the spec: nothing robot-specific in the planner.
TEST_F(PlanExamples, SecondHumanoidWalk) {
  ExpectSolvedAndChecked(kSource / "tests" / "data" / "mini_biped" / "walk.yaml");
}

TEST_F(PlanExamples, BadSpecExits1WithOneErrorLine) {
  const fs::path spec = kSource / "tests" / "planning" / "specs" / "plan_bad_field.yaml";
  const Result r = Run("plan '" + spec.string() + "' -o '" + (dir_ / "bad.json").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(r.err.rfind("wbp: error: ", 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
  EXPECT_NE(r.err.find("plan_bad_field.yaml:7: cost.velocty: unknown field"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
}

TEST_F(PlanExamples, InfeasibleSpecExits2WithAnUnsolvedPlanThatCheckRejects) {
  const fs::path spec = kSource / "tests" / "planning" / "specs" / "plan_infeasible.yaml";
  const fs::path plan = dir_ / "infeasible.json";
  const Result r = Run("plan '" + spec.string() + "' -o '" + plan.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("not solved: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst rows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("too_high"), std::string::npos) << "the violated row is named: " << r.out;
  EXPECT_NE(r.out.find("(marked unsolved)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("wbp: error: planning failed"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::is_regular_file(plan));
  std::ifstream file(plan);
  const nlohmann::json doc = nlohmann::json::parse(file);
  EXPECT_FALSE(doc["solver"]["solved"].get<bool>());
  const Result check = Run("check '" + plan.string() + "'");
  // Its residuals pass (the body is simply not as high as asked): the violated row is one of
  // the spec's constraints entries, which the checker does not evaluate; the plan is rejected
  // because it is marked unsolved.
  EXPECT_EQ(check.exit_code, 2) << check.out << check.err;
  EXPECT_NE(check.out.find("\nREJECTED: the plan is marked unsolved"), std::string::npos)
      << check.out;
  EXPECT_NE(check.err.find("residuals pass, but the plan is marked unsolved"), std::string::npos)
      << check.err;
}

// Labelled `long` (run by `ctest -L long`, excluded by `-LE long`).
TEST_F(PlanExamples, LongBound) { ExpectSolvedAndChecked(Example("quadruped_bound")); }

TEST_F(PlanExamples, LongRotaryGallop) {
  ExpectSolvedAndChecked(Example("quadruped_rotary_gallop"));
}

// The robots of ../shared/models (docs/plan_spec.md "Other robots"); they skip where that folder
// is absent (e.g. in a git worktree elsewhere).
// The bundled humanoid swinging from bar to bar (grasp contacts on bar axes, grasp force and
// torque limits; 11 s CPU, 87 s wall on a loaded machine).
// Contact-implicit (issue 10): the landing onto uneven ground finds its own touch-downs; the
// plan must record a schedule in which every foot is in the air at the start and loaded at
// the end, the front feet (on the ledge, 4 cm higher) touching down first.
TEST_F(PlanExamples, LongContactImplicitLanding) {
  ExpectSolvedAndChecked(Example("quadruped_landing_uneven"));
  if (HasFatalFailure()) return;
  std::ifstream file(dir_ / "quadruped_landing_uneven.json");
  const nlohmann::json plan = nlohmann::json::parse(file);
  const nlohmann::json& contacts = plan["contacts"];
  const nlohmann::json& knots = plan["knots"];
  ASSERT_EQ(contacts.size(), 4u);
  std::vector<std::size_t> touch_down;
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    const std::string name = contacts[j]["name"].get<std::string>();
    EXPECT_EQ(contacts[j]["schedule"], "free") << name;
    EXPECT_FALSE(knots.front()["contacts"][j]["active"].get<bool>()) << name;
    EXPECT_TRUE(knots.back()["contacts"][j]["active"].get<bool>()) << name;
    std::size_t k = 0;
    while (k < knots.size() && !knots[k]["contacts"][j]["active"].get<bool>()) ++k;
    touch_down.push_back(k);
  }
  EXPECT_LT(std::max(touch_down[0], touch_down[1]), std::min(touch_down[2], touch_down[3]));
}

TEST_F(PlanExamples, LongHumanoidMonkeyBars) {
  ExpectSolvedAndChecked(Example("humanoid_monkey_bars"));
}

TEST_F(PlanExamples, LongSolo12WalkingTrot) {
  if (SharedModels().empty()) {
    GTEST_SKIP() << "../shared/models (the Solo 12 URDF) is not beside the source folder "
                 << kSource;
  }
  ExpectSolvedAndChecked(Example("solo12_walking_trot"), "", /*loader_warnings=*/true);
}

TEST_F(PlanExamples, LongHyqWalkingTrot) {
  if (SharedModels().empty()) {
    GTEST_SKIP() << "../shared/models (the HyQ URDF) is not beside the source folder " << kSource;
  }
  ExpectSolvedAndChecked(Example("hyq_walking_trot"), "", /*loader_warnings=*/true);
}

// Ctrl-C (SIGINT) during a solve: the solve stops at the next iteration, the best point is
// written marked unsolved, and the exit code is 2 with one error line saying so.
TEST_F(PlanExamples, InterruptWritesTheBestPointMarkedUnsolved) {
  const fs::path plan = dir_ / "interrupted.json";
  const fs::path out = dir_ / "out", err = dir_ / "err", script = dir_ / "interrupt.sh";
  {
    std::ofstream sh(script);
    sh << "'" << WBP_EXE << "' plan '" << Example("quadruped_bound").string() << "' -o '"
       << plan.string() << "' --solver ipopt --progress > '" << out.string() << "' 2> '"
       << err.string() << "' &\n"
       << "pid=$!\n"
       << "for i in $(seq 1 1200); do grep -q ' iteration ' '" << err.string()
       << "' 2>/dev/null && break; sleep 0.05; done\n"
       << "kill -INT $pid\n"
       << "wait $pid\n";
  }
  const int status = std::system(("sh '" + script.string() + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << ReadAll(out) << ReadAll(err);
  EXPECT_NE(ReadAll(err).find("wbp: error: planning failed (interrupted)"), std::string::npos)
      << ReadAll(err);
  EXPECT_NE(ReadAll(out).find("(marked unsolved)"), std::string::npos) << ReadAll(out);
  ASSERT_TRUE(fs::is_regular_file(plan));
  std::ifstream file(plan);
  const nlohmann::json doc = nlohmann::json::parse(file);
  EXPECT_FALSE(doc["solver"]["solved"].get<bool>());
  EXPECT_EQ(doc["knots"].size(), 41u);
}

}  // namespace
}  // namespace wbp
