// Kinematics timings on the bundled models (models/quadruped, models/humanoid) and the shared
// robot models, where present. Every timed call except FrameJacobian starts from q, so forward
// kinematics is included (as in Pinocchio's q -> result algorithms). Results: docs/benchmarks.md.
//   bench_kinematics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"
#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

struct BenchModel {
  std::string label;
  Model model;
};

struct Fixture {
  explicit Fixture(const Model& m)
      : model(m),
        data(m),
        q(RandomConfiguration(m, 2014)),
        v(Eigen::VectorXd::LinSpaced(m.nv, -1.0, 1.0)),
        J(6, m.nv) {}
  const Model& model;
  KinematicsData data;
  Eigen::VectorXd q, v;
  Matrix6Xd J;
};

void BenchForwardKinematics(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(f.data.X_WF.data());
    benchmark::ClobberMemory();
  }
}

void BenchCenterOfMassJacobian(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CenterOfMass(f.model, f.data);
    benchmark::DoNotOptimize(f.data.J_com.data());
    benchmark::ClobberMemory();
  }
}

void BenchCentroidalMomentumMatrix(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CentroidalMomentumMatrix(f.model, f.data);
    benchmark::DoNotOptimize(f.data.A.data());
    benchmark::ClobberMemory();
  }
}

// A(q) alone, forward kinematics done once outside the loop: the marginal cost.
void BenchCentroidalMomentumMatrixAfterFk(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  ForwardKinematics(f.model, f.data, f.q);
  for (auto _ : state) {
    CentroidalMomentumMatrix(f.model, f.data);
    benchmark::DoNotOptimize(f.data.A.data());
    benchmark::ClobberMemory();
  }
}

void BenchCentroidalMomentumDerivatives(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CentroidalMomentumDerivatives(f.model, f.data, f.v);
    benchmark::DoNotOptimize(f.data.dh_dq.data());
    benchmark::ClobberMemory();
  }
}

// The exact q-q and q-v Hessians of lambda . A(q) v, after FK and dh/dq (outside the loop).
void BenchCentroidalMomentumHessians(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  ForwardKinematics(f.model, f.data, f.q);
  CentroidalMomentumDerivatives(f.model, f.data, f.v);
  const Vector6d weights = Vector6d::Constant(0.5);
  Eigen::MatrixXd H_qq(f.model.nv, f.model.nv), H_qv(f.model.nv, f.model.nv);
  for (auto _ : state) {
    CentroidalMomentumHessians(f.model, f.data, weights, H_qq, H_qv);
    benchmark::DoNotOptimize(H_qq.data());
    benchmark::DoNotOptimize(H_qv.data());
    benchmark::ClobberMemory();
  }
}

void BenchFrameJacobian(benchmark::State& state, const Model* model) {
  Fixture f(*model);
  ForwardKinematics(f.model, f.data, f.q);
  const int frame = f.model.num_frames() - 1;  // a leaf-side frame (foot, hand or flange)
  for (auto _ : state) {
    FrameJacobian(f.model, f.data, frame, JacobianFrame::kWorld, f.J);
    benchmark::DoNotOptimize(f.J.data());
    benchmark::ClobberMemory();
  }
}

std::vector<std::unique_ptr<BenchModel>> LoadModels() {
  struct Source {
    std::string label, path;
    bool floating;
  };
  const std::string source = WBP_SOURCE_DIR, shared = WBP_SHARED_DIR;
  const std::vector<Source> sources = {
      {"quadruped", source + "/models/quadruped/quadruped.urdf", true},
      {"humanoid", source + "/models/humanoid/humanoid.urdf", true},
      {"solo12", shared + "/models/solo12/robots/solo12.urdf", true},
      {"hyq", shared + "/models/hyq/robots/hyq_no_sensors.urdf", true},
      {"panda", shared + "/models/panda/urdf/panda.urdf", false},
  };
  std::vector<std::unique_ptr<BenchModel>> models;
  for (const Source& s : sources) {
    if (!std::filesystem::exists(s.path)) {
      std::fprintf(stderr, "bench_kinematics: skipping %s (%s not found)\n", s.label.c_str(),
                   s.path.c_str());
      continue;
    }
    UrdfLoadOptions options;
    options.floating_base = s.floating;
    std::vector<std::string> warnings;
    auto m = std::make_unique<BenchModel>();
    m->model = LoadUrdfModel(s.path, options, &warnings);
    m->label = s.label + "/nv" + std::to_string(m->model.nv);
    models.push_back(std::move(m));
  }
  return models;
}

}  // namespace
}  // namespace wbp

int main(int argc, char** argv) {
  const auto models = wbp::LoadModels();
  for (const auto& m : models) {
    const wbp::Model* model = &m->model;
    benchmark::RegisterBenchmark(("ForwardKinematics/" + m->label).c_str(),
                                 wbp::BenchForwardKinematics, model);
    benchmark::RegisterBenchmark(("CenterOfMassJacobian/" + m->label).c_str(),
                                 wbp::BenchCenterOfMassJacobian, model);
    benchmark::RegisterBenchmark(("CentroidalMomentumMatrix/" + m->label).c_str(),
                                 wbp::BenchCentroidalMomentumMatrix, model);
    benchmark::RegisterBenchmark(("CentroidalMomentumMatrixAfterFk/" + m->label).c_str(),
                                 wbp::BenchCentroidalMomentumMatrixAfterFk, model);
    benchmark::RegisterBenchmark(("CentroidalMomentumDerivatives/" + m->label).c_str(),
                                 wbp::BenchCentroidalMomentumDerivatives, model);
    benchmark::RegisterBenchmark(("CentroidalMomentumHessians/" + m->label).c_str(),
                                 wbp::BenchCentroidalMomentumHessians, model);
    benchmark::RegisterBenchmark(("FrameJacobian/" + m->label).c_str(), wbp::BenchFrameJacobian,
                                 model);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
