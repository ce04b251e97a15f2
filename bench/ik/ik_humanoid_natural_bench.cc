// Humanoid IK written the natural way (issue 7, "IK as a Drake user writes it"; a CLI timing
// run, results in docs/benchmarks.md).
//
// Both feet fixed: a `position` on each foot sole frame with lower = upper and an `orientation`
// with tolerance_deg 0.0573 (1e-3 rad) at the nominal pose, or (--feet frame_pose) one exact
// `frame_pose` per foot; the right hand's grasp point within a +-1 mm box of a target; the
// head's +x axis within 30 degrees of the target (`gaze_target`); the CoM's x and y in the box
// of the foot corners shrunk by 2 cm (`com`); cost |q - q_nom|^2 (all weights 1). Targets:
// forward kinematics of seeded random right-arm, back (half range) and neck postures on the
// nominal posture, kept when the posture itself meets every constraint. Each target is solved
// from q_nom (restarts as --restarts says, default 0), and each result is re-checked by the
// independent check (planning/ik_check.h) at 1e-4 m and rad.
//
// Usage: ik_humanoid_natural_bench [--targets N] [--backends ceres,ceres+slsqp,slsqp,ipopt]
//                                  [--feet natural|frame_pose|both] [--restarts N]
//                                  [--verbose on]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/ik/reach_postures.h"
#include "constraints/constraint_registry.h"
#include "core/kinematics/kinematics.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"
#include "planning/ik_check.h"
#include "planning/ik_problem.h"
#include "planning/ik_sequence.h"
#include "solvers/solver.h"

namespace wbp {
namespace {

constexpr double kCheckTolerance = 1e-4;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

std::string Quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream out;
  out.precision(17);
  out << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]";
  return out.str();
}

// The constraint entries of one target (YAML).
std::string Entries(const KinematicsData& nominal, const Model& model, const Eigen::Vector3d& t,
                    bool frame_pose) {
  std::ostringstream y;
  y.precision(17);
  double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  for (const char* side : {"l", "r"}) {
    const Eigen::Isometry3d X_WS =
        FramePose(model, nominal, model.GetFrame(std::string(side) + "_foot_sole"));
    if (frame_pose) {
      y << "- {type: frame_pose, name: " << side << "_foot, frame: " << side
        << "_foot_sole, position: " << Vec(X_WS.translation())
        << ", quaternion_wxyz: " << Quaternion(X_WS.linear()) << "}\n";
    } else {
      y << "- {type: position, name: " << side << "_foot_position, frame: " << side
        << "_foot_sole, lower: " << Vec(X_WS.translation())
        << ", upper: " << Vec(X_WS.translation()) << "}\n";
      y << "- {type: orientation, name: " << side << "_foot_orientation, frame: " << side
        << "_foot_sole, quaternion_wxyz: " << Quaternion(X_WS.linear())
        << ", tolerance_deg: 0.0573}\n";
    }
    for (const char* corner : {"toe_left", "toe_right", "heel_left", "heel_right"}) {
      const Eigen::Vector3d p =
          FramePose(model, nominal, model.GetFrame(std::string(side) + "_foot_" + corner))
              .translation();
      x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
    }
  }
  const Eigen::Vector3d mm = Eigen::Vector3d::Constant(1e-3);
  y << "- {type: position, name: reach, frame: r_hand_grasp, lower: " << Vec(t - mm)
    << ", upper: " << Vec(t + mm) << "}\n";
  y << "- {type: gaze_target, name: look, frame: head, axis: [1, 0, 0], target: " << Vec(t)
    << ", half_angle_deg: 30}\n";
  y << "- {type: com, name: balance, lower: [" << x_min + 0.02 << ", " << y_min + 0.02
    << ", null], upper: [" << x_max - 0.02 << ", " << y_max - 0.02 << ", null]}\n";
  return y.str();
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double index = p * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(index);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (index - lo) * (v[hi] - v[lo]);
}

int Main(int argc, char** argv) {
  int num_targets = 100;
  int restarts = 0;
  bool verbose = false;
  std::vector<std::string> backends = {"ceres", "ceres+slsqp", "slsqp", "ipopt"};
  std::vector<bool> feet = {false, true};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--targets") {
      num_targets = std::stoi(value);
    } else if (flag == "--backends") {
      backends.clear();
      std::stringstream list(value);
      for (std::string b; std::getline(list, b, ',');) backends.push_back(b);
    } else if (flag == "--restarts") {
      restarts = std::stoi(value);
    } else if (flag == "--verbose") {
      verbose = value == "on";
    } else if (flag == "--feet") {
      feet = value == "natural"      ? std::vector<bool>{false}
             : value == "frame_pose" ? std::vector<bool>{true}
                                     : std::vector<bool>{false, true};
    } else {
      std::cerr << "unknown flag " << flag << "\n";
      return 1;
    }
  }
  const std::string root = WBP_SOURCE_DIR;
  auto model =
      std::make_shared<const Model>(LoadUrdfModel(root + "/models/humanoid/humanoid.urdf"));
  const Eigen::VectorXd q_nominal =
      ParseRobotStateJson(*model, ReadFile(root + "/models/humanoid/nominal_state.json"),
                          "nominal_state.json")
          .q;
  KinematicsData nominal(*model);
  ForwardKinematics(*model, nominal, q_nominal);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);

  // Targets: random back, neck and right-arm joints on the nominal posture (the neck pitch
  // then aimed at the target), kept if the posture itself meets every constraint.
  std::vector<Eigen::Vector3d> targets;
  ReachPostureSampler sampler(*model, q_nominal, "head", 0, 2014);
  int tried = 0;
  while (static_cast<int>(targets.size()) < num_targets && tried < 100 * num_targets) {
    ++tried;
    Eigen::Vector3d t;
    double best_angle = 0.0;
    const Eigen::VectorXd q = sampler.Next(&t, &best_angle);
    IkSpec spec;
    spec.file = "<bench>";
    spec.model = model;
    spec.constraints = YAML::Load(Entries(nominal, *model, t, false));
    spec.samples = {0.0};
    if (CheckIkPosture(spec, q).ok(1e-9)) targets.push_back(t);
  }
  std::printf("humanoid natural IK: %d targets (%d random postures tried), nq = %d\n",
              static_cast<int>(targets.size()), tried, model->nq);

  for (bool frame_pose : feet) {
    for (const std::string& backend : backends) {
      CommonSolverOptions options;
      options.max_iterations = 500;
      options.max_seconds = 5.0;
      options.feasibility_tolerance = 1e-6;
      auto solver = MakeSolver(backend, options);
      int solved = 0, verified = 0;
      std::vector<double> ms, iterations;
      for (const Eigen::Vector3d& t : targets) {
        IkSpec spec;
        spec.file = "<bench>";
        spec.model = model;
        spec.constraints = YAML::Load(Entries(nominal, *model, t, frame_pose));
        spec.samples = {0.0};
        IkProblemOptions ik;
        ik.cost.q_nominal = q_nominal;
        ik.cost.weights = IkCost::UniformWeights(*model, 1.0, 1.0, 1.0);
        IkProblem problem(model, ik);
        problem.AddConstraints(registry, spec.constraints, spec.context());
        problem.problem().Finalize();
        IkRestartOptions restart_options;
        restart_options.max_restarts = restarts;
        const IkSolution solution =
            SolveIk(problem, *solver, options.feasibility_tolerance, restart_options);
        const SolveResult& result = solution.result;
        ms.push_back(1e3 * result.wall_seconds);
        iterations.push_back(result.iterations);
        if (!solution.ok) {
          if (verbose) std::printf("  failed: %s\n", result.message.substr(0, 300).c_str());
          continue;
        }
        ++solved;
        const Eigen::VectorXd q_raw =
            result.x.segment(problem.problem().block_offset(problem.q_block()), model->nq);
        const PostureCheck check = CheckIkPosture(spec, q_raw);
        if (check.ok(kCheckTolerance)) {
          ++verified;
        } else if (verbose) {
          std::printf("  unverified: worst %.3g\n", check.worst());
        }
      }
      std::printf(
          "feet %-10s %-12s: solved %3d, verified %3d / %zu, median %7.2f ms, p90 %7.2f ms, "
          "max %7.2f ms, iterations median %.0f p90 %.0f\n",
          frame_pose ? "frame_pose" : "natural", backend.c_str(), solved, verified, targets.size(),
          Percentile(ms, 0.5), Percentile(ms, 0.9), Percentile(ms, 1.0),
          Percentile(iterations, 0.5), Percentile(iterations, 0.9));
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace
}  // namespace wbp

int main(int argc, char** argv) { return wbp::Main(argc, argv); }
