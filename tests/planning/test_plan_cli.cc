// `wbp check` and `wbp export` end to end: exit codes (0 pass, 1 bad input, 2 residuals above
// the tolerance, 3 model changed), the report on stdout and the one error line on stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planning/plan_io.h"
#include "planning/plan_model.h"
#include "tests/common/cli_test.h"
#include "tests/planning/synthetic_plans.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

class PlanCli : public testing::CliTest {
 protected:
  std::string Write(const Plan& plan, const std::string& name) {
    const std::string path = (dir_ / name).string();
    WritePlanFile(plan, path);
    return path;
  }

  static void ExpectOneErrorLine(const Result& r, const std::string& part) {
    EXPECT_EQ(r.err.rfind("wbp: error: ", 0), 0u) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in " << r.err;
  }
};

TEST_F(PlanCli, ValidPlanPasses) {
  const std::string plan = Write(testing::StandingQuadruped().plan, "standing.json");
  const Result r = Run("check '" + plan + "' --tolerance 1e-9");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("model 'wbp_quadruped'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solver: synthetic, status 'exact by construction', solved"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n  newton "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  friction_cone "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not checked: collision distances: the plan lists no"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\nPASS: worst "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("VIOLATED"), std::string::npos) << r.out;
}

TEST_F(PlanCli, JsonReport) {
  const std::string plan = Write(testing::FlyingHumanoid().plan, "flight.json");
  const Result r = Run("check '" + plan + "' --json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_TRUE(doc["ok"].get<bool>());
  EXPECT_TRUE(doc["model_hash_matches"].get<bool>());
  EXPECT_EQ(doc["solver"]["backend"], "synthetic");
  EXPECT_EQ(doc["knots"], 6);
  EXPECT_EQ(doc["tolerance"], 1e-6);
  bool found = false;
  for (const auto& c : doc["categories"]) {
    if (c["name"] == "clearance") {
      found = true;
      EXPECT_EQ(c["rows"], 48);
      EXPECT_EQ(c["unit"], "m");
    }
    if (c["name"] == "friction_cone") {
      EXPECT_TRUE(c["knot"].is_null());  // no active contact: no rows
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(PlanCli, ViolatedPlanExits2) {
  testing::SyntheticPlan s = testing::StandingQuadruped();
  s.plan.knots[2].contacts[0].force_W.z() += 0.5;  // front_left: Newton is off by 0.5 N
  const std::string plan = Write(s.plan, "bad.json");
  const Result r = Run("check '" + plan + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("VIOLATED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nFAIL: worst newton"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5.000e-01 N"), std::string::npos) << r.out;
  ExpectOneErrorLine(r,
                     "residual categories above the tolerance 1e-06: newton 5.000e-01 N at knot 2");
  // A looser tolerance accepts it: 0.5 N is 2 % of the 24.5 N weight.
  EXPECT_EQ(Run("check '" + plan + "' --tolerance 0.05").exit_code, 0);
}

TEST_F(PlanCli, BadInputExits1) {
  const std::string text = PlanToJson(testing::StandingQuadruped().plan);
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text);
  doc["knots"][3]["q"].erase(0);
  const fs::path path = dir_ / "short.json";
  std::ofstream(path) << doc.dump();
  Result r = Run("check '" + path.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "short.json: knots[3].q: expected 19 numbers, got 18");
  r = Run("check '" + (dir_ / "none.json").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "none.json: no such file");
  // The plan is for the quadruped: the humanoid does not fit.
  const std::string plan = Write(testing::StandingQuadruped().plan, "standing.json");
  r = Run("check '" + plan + "' --model '" + testing::HumanoidUrdf() + "'");
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "q_names[7]: the plan has");
  // A model that is nowhere to be found.
  testing::SyntheticPlan s = testing::StandingQuadruped();
  s.plan.model.path = "gone/robot.urdf";
  s.plan.model.resolved_path = (dir_ / "gone" / "robot.urdf").string();
  r = Run("check '" + Write(s.plan, "gone.json") + "'");
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "model.path: the plan's model was not found");
  // A re-plan of the humanoid from the quadruped's plan: refused before solving, naming the
  // file, the option and the first coordinate that differs.
  r = Run("plan '" + std::string(WBP_SOURCE_DIR) + "/examples/plans/humanoid_walk.yaml' -o '" +
          (dir_ / "walk.json").string() + "' --warm-start '" + plan + "'");
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "standing.json: --warm-start: q_names[7]: the plan has");
  EXPECT_NE(r.err.find("the plan is for another model"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "walk.json"));
}

TEST_F(PlanCli, ChangedModelExits3) {
  fs::copy_file(testing::QuadrupedUrdf(), dir_ / "robot.urdf");
  fs::copy_file(fs::path(testing::QuadrupedUrdf()).replace_filename("quadruped.frames.yaml"),
                dir_ / "robot.frames.yaml");
  testing::SyntheticPlan s = testing::StandingQuadruped();
  s.plan.model =
      DescribeModelFiles((dir_ / "robot.urdf").string(), (dir_ / "robot.frames.yaml").string());
  const std::string plan = Write(s.plan, "plan.json");
  EXPECT_EQ(Run("check '" + plan + "'").exit_code, 0);
  std::ofstream(dir_ / "robot.urdf", std::ios::app) << "<!-- edited -->\n";
  const Result r = Run("check '" + plan + "'");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  ExpectOneErrorLine(r, "the model changed since the plan was made");
}

TEST_F(PlanCli, RelativeModelPathIsTakenFromThePlanFolder) {
  fs::create_directories(dir_ / "plans" / "robot");
  fs::copy_file(testing::QuadrupedUrdf(), dir_ / "plans" / "robot" / "quadruped.urdf");
  fs::copy_file(fs::path(testing::QuadrupedUrdf()).replace_filename("quadruped.frames.yaml"),
                dir_ / "plans" / "robot" / "quadruped.frames.yaml");
  testing::SyntheticPlan s = testing::StandingQuadruped();
  s.plan.model.path = "robot/quadruped.urdf";
  s.plan.model.resolved_path = (dir_ / "elsewhere" / "quadruped.urdf").string();  // moved away
  s.plan.model.frames_path.clear();
  s.plan.model.frames_hash.clear();
  const std::string plan = Write(s.plan, "plans/plan.json");
  const Result r = Run("check '" + plan + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("plans/robot/quadruped.urdf"), std::string::npos) << r.out;
  // --model with an identical copy passes; with a different file it reports the change.
  EXPECT_EQ(Run("check '" + plan + "' --model '" + testing::QuadrupedUrdf() + "'").exit_code, 0);
  std::ofstream(dir_ / "plans" / "robot" / "quadruped.urdf", std::ios::app) << "<!-- x -->\n";
  const Result edited = Run("check '" + plan + "' --model '" +
                            (dir_ / "plans" / "robot" / "quadruped.urdf").string() + "'");
  EXPECT_EQ(edited.exit_code, 3) << edited.out << edited.err;
}

TEST_F(PlanCli, ExportWritesCsvFiles) {
  const std::string plan = Write(testing::FlyingHumanoid().plan, "flight.json");
  const Result r = Run("export '" + plan + "' --csv '" + (dir_ / "csv").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"q.csv", "v.csv", "time.csv", "com.csv", "momentum.csv",
                           "contact_l_sole.csv", "contact_r_sole.csv", "contact_r_hand_bar.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "csv" / name)) << name;
    EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace wbp
