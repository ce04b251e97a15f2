// Loading a constraint plugin (examples/plugin, type `frame_height`): it registers its type,
// builds from YAML, and a solve honours it; a missing file, a file that is not a library and a
// library without the registration symbol give errors naming the file.

#include <gtest/gtest.h>

#include <fstream>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddIkTerms;
using testing::AddPostures;
using testing::Humanoid;
using testing::HumanoidNominal;
using testing::PostureConfiguration;
using testing::SolveSlsqp;
using testing::TestContext;

std::string ErrorOf(ConstraintRegistry& registry, const std::string& path) {
  try {
    registry.LoadPlugin(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ConstraintPlugin, LoadsBuildsAndSolves) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  ASSERT_FALSE(registry.Has("frame_height"));
  registry.LoadPlugin(WBP_FRAME_HEIGHT_PLUGIN);
  ASSERT_TRUE(registry.Has("frame_height"));
  EXPECT_FALSE(registry.Get("frame_height").example_yaml.empty());
  // Loading twice registers the name twice: a clear error, not a crash.
  EXPECT_THROW(registry.LoadPlugin(WBP_FRAME_HEIGHT_PLUGIN), std::invalid_argument);

  const Eigen::VectorXd q_nominal = HumanoidNominal(*model);
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model, {q_nominal});
  AddIkTerms(problem, *model, postures, q_nominal);
  registry.Build(YAML::Load("{type: frame_height, name: raise_hand, frame: l_hand_grasp, "
                            "height: 1.5}"),
                 TestContext(model), postures, problem);
  problem.Finalize();
  EXPECT_EQ(problem.constraint_row_name(0), "raise_hand.p_W[z]");
  DerivativeCheckOptions check;
  check.check_hessian = false;
  Eigen::VectorXd x_random = problem.x_initial();
  x_random.segment(problem.block_offset(postures.q_blocks[0]), model->nq) =
      RandomConfiguration(*model, 3);
  const DerivativeCheckResult derivatives = CheckProblemDerivatives(problem, x_random, check);
  EXPECT_TRUE(derivatives.passed) << derivatives.Report();
  const SolveResult result = SolveSlsqp(problem);
  ASSERT_TRUE(result.ok()) << result.message;
  const Eigen::VectorXd q = PostureConfiguration(problem, *model, postures, 0, result.x);
  KinematicsData data(*model);
  ForwardKinematics(*model, data, q);
  EXPECT_NEAR(FramePose(*model, data, model->GetFrame("l_hand_grasp")).translation().z(), 1.5,
              1e-6);
  // The plugin's factory reports spec errors like the built-ins.
  EXPECT_THROW(registry.Build(YAML::Load("{type: frame_height, frame: l_hand_grasp}"),
                              TestContext(model), postures, problem),
               SpecError);
}

TEST(ConstraintPlugin, ErrorsNameTheFile) {
  ConstraintRegistry registry;
  const std::string missing = "/nonexistent/libnothing.so";
  std::string error = ErrorOf(registry, missing);
  EXPECT_NE(error.find("constraint plugin '" + missing + "': file not found"), std::string::npos)
      << error;

  const std::string not_a_library = std::string(WBP_TEST_TMP_DIR) + "/not_a_library.so";
  std::ofstream(not_a_library) << "this is not an ELF file\n";
  error = ErrorOf(registry, not_a_library);
  EXPECT_NE(error.find("constraint plugin '" + not_a_library + "': cannot load: "),
            std::string::npos)
      << error;

  error = ErrorOf(registry, WBP_PLUGIN_WITHOUT_SYMBOL);
  EXPECT_NE(error.find(std::string("constraint plugin '") + WBP_PLUGIN_WITHOUT_SYMBOL +
                       "': does not export 'wbp_register_constraints'"),
            std::string::npos)
      << error;
  error = ErrorOf(registry, WBP_PLUGIN_WITHOUT_ABI);
  EXPECT_NE(error.find(std::string("constraint plugin '") + WBP_PLUGIN_WITHOUT_ABI +
                       "': exports no 'wbp_plugin_abi' record"),
            std::string::npos)
      << error;
  error = ErrorOf(registry, WBP_PLUGIN_OTHER_ABI);
  const PluginAbi current = PluginAbi::Current();
  PluginAbi other = current;
  other.interface_version += 1;
  EXPECT_NE(error.find("built for " + other.ToString() + ", this wbp has " + current.ToString()),
            std::string::npos)
      << error;
  EXPECT_TRUE(registry.type_names().empty());
}

TEST(ConstraintPlugin, OneEvaluatorBoundAtEveryKnotOfItsSpan) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  registry.LoadPlugin(WBP_FRAME_HEIGHT_PLUGIN);
  const Eigen::VectorXd q_nominal = HumanoidNominal(*model);
  Problem problem;
  testing::TestPostures postures = AddPostures(problem, model, {q_nominal, q_nominal, q_nominal});
  registry.Build(YAML::Load("{type: frame_height, name: raise_hand, frame: l_hand_grasp, "
                            "height: 1.5}"),
                 TestContext(model), postures, problem);
  problem.Finalize();
  ASSERT_EQ(problem.constraints().size(), 3u);
  EXPECT_EQ(problem.constraints()[0].constraint, problem.constraints()[2].constraint);
  // Row names say which posture each binding constrains.
  EXPECT_EQ(problem.constraint_row_name(2), "raise_hand.p_W[z] @q@2");
  // Each binding reads its own knot's kinematics: move knot 1 only.
  Eigen::VectorXd x = problem.x_initial();
  x.segment(problem.block_offset(postures.q_blocks[1]), model->nq) = RandomConfiguration(*model, 7);
  Eigen::VectorXd g(3);
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(g[0], g[2]);
  EXPECT_NE(g[0], g[1]);
  DerivativeCheckOptions check;
  check.check_hessian = false;
  const DerivativeCheckResult derivatives = CheckProblemDerivatives(problem, x, check);
  EXPECT_TRUE(derivatives.passed) << derivatives.Report();
}

TEST(ConstraintRegistry, RegisterRejectsEmptyDuplicateAndFactoryless) {
  ConstraintRegistry registry;
  ConstraintType type;
  type.name = "mine";
  EXPECT_THROW(registry.Register(type), std::invalid_argument);  // no factory
  type.factory = [](const YAML::Node&, const SpecContext&, const KnotSet&, Problem&) {};
  registry.Register(type);
  EXPECT_THROW(registry.Register(type), std::invalid_argument);
  type.name = "";
  EXPECT_THROW(registry.Register(type), std::invalid_argument);
  EXPECT_TRUE(registry.Has("mine"));
  EXPECT_THROW(registry.Get("other"), std::invalid_argument);
  EXPECT_EQ(registry.type_names(), std::vector<std::string>{"mine"});
}

}  // namespace
}  // namespace wbp
