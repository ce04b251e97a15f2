// Kinematics timings on the bundled models (models/quadruped, models/humanoid) and the shared
// robot models, where present, plus "hyq78": hyq with user frames added up to 78 frames (a
// URDF with cameras, sensors and merged links). Every timed call except FrameJacobian and
// CentroidalMomentumMatrixAfterFk starts from q, so forward kinematics is included (as in
// Pinocchio's q -> result algorithms). Results: docs/benchmarks.md.
//   bench_kinematics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// --write_configurations=DIR (before the benchmark flags) writes, per model, the URDF, the timed
// q and v with their coordinate names, the Jacobian frame and the user frames to
// DIR/<model>.txt, so that bench/pinocchio times Pinocchio on the same inputs.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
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
  std::string urdf_path;
  Model model;
  int jacobian_frame = 0;  // a leaf-side frame (foot, hand or flange) of the URDF
};

// The timed inputs, the same for every benchmark of a model (and for bench/pinocchio).
Eigen::VectorXd BenchConfiguration(const Model& model) { return RandomConfiguration(model, 2014); }
Eigen::VectorXd BenchVelocity(const Model& model) {
  return Eigen::VectorXd::LinSpaced(model.nv, -1.0, 1.0);
}

struct Fixture {
  explicit Fixture(const BenchModel& m)
      : model(m.model),
        data(m.model),
        q(BenchConfiguration(m.model)),
        v(BenchVelocity(m.model)),
        J(6, m.model.nv),
        jacobian_frame(m.jacobian_frame) {}
  const Model& model;
  KinematicsData data;
  Eigen::VectorXd q, v;
  Matrix6Xd J;
  int jacobian_frame;
};

void BenchForwardKinematics(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(f.data.X_WB.data());
    benchmark::ClobberMemory();
  }
}

// Forward kinematics and then the pose of every frame, stored (as Pinocchio's
// framesForwardKinematics stores data.oMf): what a caller pays who reads all frames.
void BenchForwardKinematicsAllFrames(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> X_WF(
      f.model.num_frames());
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    for (int i = 0; i < f.model.num_frames(); ++i) X_WF[i] = FramePose(f.model, f.data, i);
    benchmark::DoNotOptimize(X_WF.data());
    benchmark::ClobberMemory();
  }
}

void BenchCenterOfMassJacobian(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CenterOfMass(f.model, f.data);
    benchmark::DoNotOptimize(f.data.J_com.data());
    benchmark::ClobberMemory();
  }
}

void BenchCentroidalMomentumMatrix(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CentroidalMomentumMatrix(f.model, f.data);
    benchmark::DoNotOptimize(f.data.A.data());
    benchmark::ClobberMemory();
  }
}

// A(q) alone, forward kinematics done once outside the loop: the marginal cost.
void BenchCentroidalMomentumMatrixAfterFk(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  ForwardKinematics(f.model, f.data, f.q);
  for (auto _ : state) {
    CentroidalMomentumMatrix(f.model, f.data);
    benchmark::DoNotOptimize(f.data.A.data());
    benchmark::ClobberMemory();
  }
}

void BenchCentroidalMomentumDerivatives(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  for (auto _ : state) {
    ForwardKinematics(f.model, f.data, f.q);
    CentroidalMomentumDerivatives(f.model, f.data, f.v);
    benchmark::DoNotOptimize(f.data.dh_dq.data());
    benchmark::ClobberMemory();
  }
}

// The exact q-q and q-v Hessians of lambda . A(q) v, after FK and dh/dq (outside the loop).
void BenchCentroidalMomentumHessians(benchmark::State& state, const BenchModel* model) {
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

void BenchFrameJacobian(benchmark::State& state, const BenchModel* model) {
  Fixture f(*model);
  ForwardKinematics(f.model, f.data, f.q);
  for (auto _ : state) {
    FrameJacobian(f.model, f.data, f.jacobian_frame, JacobianFrame::kWorld, f.J);
    benchmark::DoNotOptimize(f.J.data());
    benchmark::ClobberMemory();
  }
}

// Adds user frames on pseudo-random bodies at pseudo-random placements until the model has
// `num_frames` frames.
void AddFramesUpTo(Model& model, int num_frames) {
  std::mt19937 random(78);
  std::uniform_int_distribution<int> body(0, model.num_bodies() - 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; model.num_frames() < num_frames; ++i) {
    Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
    X_BF.linear() = Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random) + 2.0)
                        .normalized()
                        .toRotationMatrix();
    X_BF.translation() = 0.1 * Eigen::Vector3d(unit(random), unit(random), unit(random));
    model.AddFrame("extra_frame_" + std::to_string(i), body(random), X_BF);
  }
}

// Writes what bench/pinocchio needs to time the same computations (format in its README).
void WriteConfiguration(const BenchModel& m, const std::string& directory) {
  std::string name = m.label.substr(0, m.label.find('/'));
  std::ofstream out(directory + "/" + name + ".txt");
  out.precision(17);
  const Model& model = m.model;
  const Frame& jacobian_frame = model.frames[m.jacobian_frame];
  out << "label " << m.label << "\nurdf " << m.urdf_path << "\nfloating " << model.floating_base
      << "\njacobian_frame " << jacobian_frame.name << "\n";
  int user_frames = 0;
  for (const Frame& frame : model.frames) {
    user_frames += frame.kind == Frame::Kind::kUser || frame.kind == Frame::Kind::kUrdfFrame;
  }
  // A user frame: name, the URDF link of its body, X_BF as p (3) and R row by row (9).
  out << "user_frames " << user_frames << "\n";
  for (const Frame& frame : model.frames) {
    if (frame.kind != Frame::Kind::kUser && frame.kind != Frame::Kind::kUrdfFrame) continue;
    out << frame.name << " " << model.bodies[frame.body].name;
    for (int i = 0; i < 3; ++i) out << " " << frame.X_BF.translation()[i];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out << " " << frame.X_BF.linear()(r, c);
    }
    out << "\n";
  }
  const Eigen::VectorXd q = BenchConfiguration(model), v = BenchVelocity(model);
  out << "q " << model.nq << "\n";
  for (int i = 0; i < model.nq; ++i) out << model.q_names[i] << " " << q[i] << "\n";
  out << "v " << model.nv << "\n";
  for (int i = 0; i < model.nv; ++i) out << model.v_names[i] << " " << v[i] << "\n";
}

std::vector<std::unique_ptr<BenchModel>> LoadModels() {
  struct Source {
    std::string label, path;
    bool floating;
    int num_frames = 0;  // > 0: add user frames up to this count
  };
  const std::string source = WBP_SOURCE_DIR, shared = WBP_SHARED_DIR;
  const std::vector<Source> sources = {
      {"quadruped", source + "/models/quadruped/quadruped.urdf", true},
      {"humanoid", source + "/models/humanoid/humanoid.urdf", true},
      {"solo12", shared + "/models/solo12/robots/solo12.urdf", true},
      {"hyq", shared + "/models/hyq/robots/hyq_no_sensors.urdf", true},
      {"panda", shared + "/models/panda/urdf/panda.urdf", false},
      {"hyq78", shared + "/models/hyq/robots/hyq_no_sensors.urdf", true, 78},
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
    m->urdf_path = s.path;
    m->jacobian_frame = m->model.num_frames() - 1;
    if (s.num_frames > 0) AddFramesUpTo(m->model, s.num_frames);
    m->label = s.label + "/nv" + std::to_string(m->model.nv);
    std::fprintf(stderr, "bench_kinematics: %s has %d bodies, %d frames\n", s.label.c_str(),
                 m->model.num_bodies(), m->model.num_frames());
    models.push_back(std::move(m));
  }
  return models;
}

}  // namespace
}  // namespace wbp

int main(int argc, char** argv) {
  const auto models = wbp::LoadModels();
  const char* kWrite = "--write_configurations=";
  if (argc > 1 && std::strncmp(argv[1], kWrite, std::strlen(kWrite)) == 0) {
    for (const auto& m : models) wbp::WriteConfiguration(*m, argv[1] + std::strlen(kWrite));
    argv[1] = argv[0];  // drop the flag, keep the program name
    --argc;
    ++argv;
  }
  for (const auto& m : models) {
    const wbp::BenchModel* model = m.get();
    benchmark::RegisterBenchmark(("ForwardKinematics/" + m->label).c_str(),
                                 wbp::BenchForwardKinematics, model);
    benchmark::RegisterBenchmark(("ForwardKinematicsAllFrames/" + m->label).c_str(),
                                 wbp::BenchForwardKinematicsAllFrames, model);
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
