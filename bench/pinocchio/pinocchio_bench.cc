// Pinocchio's timings of the computations that bench/kinematics/kinematics_bench.cc times for
// wbp, on the same models, configurations, velocities and Jacobian frames (read from the files
// that `bench_kinematics --write_configurations=DIR` writes). Opt-in, not part of the CMake
// build: bench/pinocchio/compare.sh builds it against the `pin` wheel and runs both.
//   pinocchio_bench DIR/*.txt [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pinocchio/algorithm/center-of-mass.hpp"
#include "pinocchio/algorithm/centroidal-derivatives.hpp"
#include "pinocchio/algorithm/centroidal.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/multibody.hpp"
#include "pinocchio/parsers/urdf.hpp"

namespace {

struct Case {
  std::string label;
  pinocchio::Model model;
  Eigen::VectorXd q, v;
  pinocchio::FrameIndex jacobian_frame = 0;
};

[[noreturn]] void Fail(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": " + what);
}

// Reads one file of bench_kinematics --write_configurations and builds the Pinocchio model,
// with wbp's coordinates mapped to Pinocchio's by joint name: base [p; quaternion w x y z] to
// [p; x y z w], base velocity [w_B; v_B] to [v_B; w_B].
std::unique_ptr<Case> ReadCase(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open");
  auto c = std::make_unique<Case>();
  std::string key, urdf, jacobian_frame;
  bool floating = false;
  in >> key >> c->label >> key >> urdf >> key >> floating >> key >> jacobian_frame;
  if (!in) Fail(path, "header (label, urdf, floating, jacobian_frame) unreadable");
  // Mimic joints as Pinocchio's JointModelMimic (no coordinate of their own), as wbp models
  // them; Pinocchio's default would make each an independent coordinate (panda's second finger:
  // nv 9 against wbp's 8).
  const bool verbose = false, mimic = true;
  if (floating) {
    pinocchio::urdf::buildModel(urdf, pinocchio::JointModelFreeFlyer(), c->model, verbose, mimic);
  } else {
    pinocchio::urdf::buildModel(urdf, c->model, verbose, mimic);
  }
  pinocchio::Model& model = c->model;
  int user_frames = 0;
  in >> key >> user_frames;
  for (int i = 0; i < user_frames; ++i) {
    std::string name, link;
    double p[3], R[9];
    in >> name >> link;
    for (double& x : p) in >> x;
    for (double& x : R) in >> x;
    if (!model.existFrame(link, pinocchio::BODY)) Fail(path, "no link '" + link + "'");
    const pinocchio::Frame& body = model.frames[model.getFrameId(link, pinocchio::BODY)];
    Eigen::Matrix3d rotation;
    rotation << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const pinocchio::SE3 X_BF(rotation, Eigen::Vector3d(p[0], p[1], p[2]));
    model.addFrame(pinocchio::Frame(name, body.parentJoint, model.getFrameId(link, pinocchio::BODY),
                                    body.placement * X_BF, pinocchio::OP_FRAME));
  }
  c->jacobian_frame = model.existFrame(jacobian_frame, pinocchio::BODY)
                          ? model.getFrameId(jacobian_frame, pinocchio::BODY)
                          : model.getFrameId(jacobian_frame);
  if (c->jacobian_frame >= model.frames.size()) Fail(path, "no frame '" + jacobian_frame + "'");

  c->q = pinocchio::neutral(model);
  c->v = Eigen::VectorXd::Zero(model.nv);
  int nq = 0, nv = 0;
  in >> key >> nq;
  for (int i = 0; i < nq; ++i) {
    std::string name;
    double value;
    in >> name >> value;
    if (name.rfind("base_", 0) == 0) {
      const char* base[] = {"base_x",  "base_y",  "base_z", "base_qx",
                            "base_qy", "base_qz", "base_qw"};
      for (int k = 0; k < 7; ++k) {
        if (name == base[k]) c->q[k] = value;
      }
      continue;
    }
    if (!model.existJointName(name)) Fail(path, "no joint '" + name + "'");
    const pinocchio::JointIndex j = model.getJointId(name);
    if (model.nqs[j] == 2) {  // continuous joint: (cos, sin)
      c->q[model.idx_qs[j]] = std::cos(value);
      c->q[model.idx_qs[j] + 1] = std::sin(value);
    } else {
      c->q[model.idx_qs[j]] = value;
    }
  }
  in >> key >> nv;
  for (int i = 0; i < nv; ++i) {
    std::string name;
    double value;
    in >> name >> value;
    if (name.rfind("base_", 0) == 0) {
      const char* base[] = {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"};
      for (int k = 0; k < 6; ++k) {
        if (name == base[k]) c->v[k] = value;
      }
      continue;
    }
    c->v[model.idx_vs[model.getJointId(name)]] = value;
  }
  if (!in) Fail(path, "q or v unreadable");
  if (nv != model.nv) {
    Fail(path, "wbp has nv = " + std::to_string(nv) + ", Pinocchio " + std::to_string(model.nv));
  }
  return c;
}

void BenchForwardKinematics(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  for (auto _ : state) {
    pinocchio::forwardKinematics(c->model, data, c->q);
    benchmark::DoNotOptimize(data.oMi.data());
    benchmark::ClobberMemory();
  }
}

void BenchForwardKinematicsAllFrames(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  for (auto _ : state) {
    pinocchio::framesForwardKinematics(c->model, data, c->q);
    benchmark::DoNotOptimize(data.oMf.data());
    benchmark::ClobberMemory();
  }
}

void BenchCenterOfMassJacobian(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  for (auto _ : state) {
    pinocchio::jacobianCenterOfMass(c->model, data, c->q);
    benchmark::DoNotOptimize(data.Jcom.data());
    benchmark::ClobberMemory();
  }
}

void BenchCentroidalMomentumMatrix(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  for (auto _ : state) {
    pinocchio::computeCentroidalMap(c->model, data, c->q);
    benchmark::DoNotOptimize(data.Ag.data());
    benchmark::ClobberMemory();
  }
}

// Pinocchio computes h-dot's derivatives along with dh/dq (it has no dh/dq alone): not like for
// like with wbp's CentroidalMomentumDerivatives, which computes h and dh/dq only.
void BenchCentroidalMomentumDerivatives(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(c->model.nv);
  pinocchio::Data::Matrix6x dh_dq(6, c->model.nv), dhdot_dq(6, c->model.nv),
      dhdot_dv(6, c->model.nv), dhdot_da(6, c->model.nv);
  for (auto _ : state) {
    pinocchio::computeCentroidalDynamicsDerivatives(c->model, data, c->q, c->v, a, dh_dq, dhdot_dq,
                                                    dhdot_dv, dhdot_da);
    benchmark::DoNotOptimize(dh_dq.data());
    benchmark::ClobberMemory();
  }
}

// The frame Jacobian after the kinematics pass (world-aligned axes, origin velocity), as wbp's
// FrameJacobian after ForwardKinematics: the marginal cost of one more frame Jacobian.
void BenchFrameJacobian(benchmark::State& state, const Case* c) {
  pinocchio::Data data(c->model);
  pinocchio::computeJointJacobians(c->model, data, c->q);
  pinocchio::Data::Matrix6x J(6, c->model.nv);
  for (auto _ : state) {
    J.setZero();
    pinocchio::getFrameJacobian(c->model, data, c->jacobian_frame, pinocchio::LOCAL_WORLD_ALIGNED,
                                J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<Case>> cases;
  std::vector<char*> rest = {argv[0]};
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strncmp(argv[i], "--", 2) == 0) {
        rest.push_back(argv[i]);
      } else {
        cases.push_back(ReadCase(argv[i]));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinocchio_bench: %s\n", e.what());
    return 1;
  }
  for (const auto& c : cases) {
    std::fprintf(stderr, "pinocchio_bench: %s: %d joints, %zu frames, nq %d, nv %d\n",
                 c->label.c_str(), c->model.njoints, c->model.frames.size(), c->model.nq,
                 c->model.nv);
    const Case* p = c.get();
    benchmark::RegisterBenchmark(("ForwardKinematics/" + c->label).c_str(), BenchForwardKinematics,
                                 p);
    benchmark::RegisterBenchmark(("ForwardKinematicsAllFrames/" + c->label).c_str(),
                                 BenchForwardKinematicsAllFrames, p);
    benchmark::RegisterBenchmark(("CenterOfMassJacobian/" + c->label).c_str(),
                                 BenchCenterOfMassJacobian, p);
    benchmark::RegisterBenchmark(("CentroidalMomentumMatrix/" + c->label).c_str(),
                                 BenchCentroidalMomentumMatrix, p);
    benchmark::RegisterBenchmark(("CentroidalMomentumDerivatives/" + c->label).c_str(),
                                 BenchCentroidalMomentumDerivatives, p);
    benchmark::RegisterBenchmark(("FrameJacobian/" + c->label).c_str(), BenchFrameJacobian, p);
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
