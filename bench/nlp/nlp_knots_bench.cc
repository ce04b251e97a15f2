// Evaluation cost of a 40-knot problem on the bundled humanoid (Google Benchmark).
//
// 40 posture blocks q@k (nq = 37), each with its posture kinematics and the constraints of a
// standing trajectory's knot: both soles' positions (boxes), the pelvis orientation (30 deg),
// the CoM in a box, plus a quadratic posture cost per knot. Measures one full evaluation
// (cost + gradient, constraints, Jacobian) after every block changed and after one block
// changed, and one derivative check of the whole problem (Jacobians and gradient).

#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_kinematics.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"
#include "core/nlp/derivative_checker.h"
#include "core/nlp/problem.h"
#include "planning/posture_cost.h"

namespace wbp {
namespace {

constexpr int kKnots = 40;

const char* kEntries = R"(
- {type: position, name: left_sole, frame: l_foot_sole, lower: [-1, 0.0, -0.01], upper: [1, 0.3, 0.01]}
- {type: position, name: right_sole, frame: r_foot_sole, lower: [-1, -0.3, -0.01], upper: [1, 0.0, 0.01]}
- {type: orientation, name: pelvis_upright, frame: pelvis, tolerance_deg: 30}
- {type: com, name: com_box, lower: [-0.1, -0.1, 0.6], upper: [0.1, 0.1, 1.2]}
)";

struct KnotProblem {
  std::shared_ptr<const Model> model;
  Problem problem;
  Eigen::VectorXd x;
};

std::unique_ptr<KnotProblem> MakeKnotProblem() {
  auto out = std::make_unique<KnotProblem>();
  const std::string dir = std::string(WBP_SOURCE_DIR) + "/models/humanoid/";
  out->model = std::make_shared<const Model>(LoadUrdfModel(dir + "humanoid.urdf"));
  const Model& model = *out->model;
  std::ifstream state_file(dir + "nominal_state.json");
  std::stringstream state_text;
  state_text << state_file.rdbuf();
  const Eigen::VectorXd q_nominal =
      ParseRobotStateJson(model, state_text.str(), "nominal_state.json").q;
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  std::vector<BlockId> q_blocks;
  std::vector<double> times;
  for (int k = 0; k < kKnots; ++k) {
    VariableBlock block = VariableBlock::Free("q@" + std::to_string(k), model.nq, q_nominal);
    block.unit_quaternions = {3};
    const BlockId id = out->problem.AddVariableBlock(block);
    auto kinematics = std::make_shared<PostureKinematics>(out->model);
    out->problem.AddSharedComputation(kinematics, {id});
    q_blocks.push_back(id);
    times.push_back(0.05 * k);
    out->problem.AddCost(
        std::make_shared<QuadraticPostureCost>("posture@" + std::to_string(k), q_nominal,
                                               Eigen::VectorXd::Ones(model.nq)),
        {id});
  }
  SpecContext context;
  context.model = out->model;
  const KnotSet knots = KnotSet::Postures(q_blocks, times);
  for (const YAML::Node& entry : YAML::Load(kEntries))
    registry.Build(entry, context, knots, out->problem);
  out->problem.Finalize();
  out->x = out->problem.x_initial();
  // A non-trivial point: every joint moved a little, differently per knot.
  for (int k = 0; k < kKnots; ++k)
    for (int i = 7; i < model.nq; ++i) out->x[k * model.nq + i] += 0.01 * std::sin(k + 3.0 * i);
  return out;
}

void EvaluateAll(Problem& problem, const Eigen::VectorXd& x, Eigen::VectorXd& gradient,
                 Eigen::VectorXd& g, Eigen::VectorXd& jacobian) {
  benchmark::DoNotOptimize(problem.EvaluateCost(x, &gradient));
  problem.EvaluateConstraints(x, g);
  problem.EvaluateJacobian(x, jacobian);
}

void BM_Evaluate40Knots(benchmark::State& state) {
  const bool one_block = state.range(0) == 1;
  auto knots = MakeKnotProblem();
  Problem& problem = knots->problem;
  Eigen::VectorXd x = knots->x;
  Eigen::VectorXd gradient(problem.num_variables()), g(problem.num_constraints()),
      jacobian(problem.jacobian_rows().size());
  const int nq = knots->model->nq;
  double step = 1e-7;
  for (auto _ : state) {
    step = -step;
    if (one_block) {
      x[17 * nq + 10] += step;  // one joint of knot 17
    } else {
      for (int k = 0; k < kKnots; ++k) x[k * nq + 10] += step;
    }
    EvaluateAll(problem, x, gradient, g, jacobian);
  }
  state.counters["variables"] = problem.num_variables();
  state.counters["rows"] = problem.num_constraints();
  state.counters["kinematics_updates_per_eval"] =
      static_cast<double>(problem.num_shared_updates()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Evaluate40Knots)->Arg(0)->Arg(1)->ArgName("one_block")->Unit(benchmark::kMicrosecond);

void BM_DerivativeCheck40Knots(benchmark::State& state) {
  auto knots = MakeKnotProblem();
  DerivativeCheckOptions options;
  options.check_hessian = false;
  for (auto _ : state) {
    const DerivativeCheckResult result = CheckProblemDerivatives(knots->problem, knots->x, options);
    if (!result.passed) state.SkipWithError("derivative check failed");
  }
}
BENCHMARK(BM_DerivativeCheck40Knots)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace wbp

BENCHMARK_MAIN();
