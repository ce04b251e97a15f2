#include "tests/constraints/constraint_test_support.h"

#include <fstream>
#include <sstream>

#include "constraints/posture_kinematics.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"

namespace wbp::testing {

std::shared_ptr<const Model> Humanoid() {
  static const std::shared_ptr<const Model> model = []() -> std::shared_ptr<const Model> {
    const std::string path = std::string(WBP_SOURCE_DIR) + "/models/humanoid/humanoid.urdf";
    if (!std::ifstream(path).good()) return nullptr;
    std::vector<std::string> warnings;
    return std::make_shared<const Model>(LoadUrdfModel(path, {}, &warnings));
  }();
  return model;
}

Eigen::VectorXd HumanoidNominal(const Model& model) {
  const std::string path = std::string(WBP_SOURCE_DIR) + "/models/humanoid/nominal_state.json";
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return ParseRobotStateJson(model, text.str(), path).q;
}

SpecContext TestContext(std::shared_ptr<const Model> model) {
  SpecContext context;
  context.model = std::move(model);
  context.file = "test.yaml";
  return context;
}

TestPostures AddPostures(Problem& problem, std::shared_ptr<const Model> model,
                         const std::vector<Eigen::VectorXd>& configurations) {
  TestPostures postures;
  for (size_t k = 0; k < configurations.size(); ++k) {
    VariableBlock block =
        VariableBlock::Free("q@" + std::to_string(k), model->nq, configurations[k]);
    if (model->floating_base) block.unit_quaternions = {3};
    const BlockId id = problem.AddVariableBlock(std::move(block));
    auto kinematics = std::make_shared<PostureKinematics>(model);
    problem.AddSharedComputation(kinematics, {id});
    postures.q_blocks.push_back(id);
    postures.kinematics.push_back(kinematics);
    Knot knot;
    knot.index = static_cast<int>(k);
    knot.time = 0.1 * static_cast<double>(k);
    knot.blocks["q"] = id;
    postures.knots.knots.push_back(knot);
    postures.knots.all_times.push_back(knot.time);
  }
  return postures;
}

ConfigurationCost::ConfigurationCost(Eigen::VectorXd q_nominal, Eigen::VectorXd weights)
    : CostTerm("configuration_cost"),
      q_nominal_(std::move(q_nominal)),
      weights_(std::move(weights)) {}

double ConfigurationCost::Evaluate(const TermContext& x, const BlockOutputs* gradient) const {
  const Eigen::Map<const Eigen::VectorXd> q = x[0];
  if (gradient) (*gradient)[0] = 2.0 * weights_.cwiseProduct(q - q_nominal_);
  return (weights_.array() * (q - q_nominal_).array().square()).sum();
}

void AddIkTerms(Problem& problem, const Model& model, const TestPostures& postures,
                const Eigen::VectorXd& q_nominal, double base_position_weight) {
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(model.nq);
  if (model.floating_base) weights.head<3>().setConstant(base_position_weight);
  for (int i = 0; i < postures.size(); ++i) {
    problem.AddCost(std::make_shared<ConfigurationCost>(q_nominal, weights),
                    {postures.q_blocks[i]});
  }
}

SolveResult SolveSlsqp(Problem& problem) {
  CommonSolverOptions options;
  options.max_iterations = 500;
  options.max_seconds = 30.0;
  return MakeSolver("slsqp", options)->Solve(problem);
}

Eigen::VectorXd PostureConfiguration(const Problem& problem, const Model& model,
                                     const TestPostures& postures, int i,
                                     const Eigen::VectorXd& x) {
  Eigen::VectorXd q = x.segment(problem.block_offset(postures.q_blocks[i]), model.nq);
  if (model.floating_base) q.segment<4>(3).normalize();
  return q;
}

}  // namespace wbp::testing
