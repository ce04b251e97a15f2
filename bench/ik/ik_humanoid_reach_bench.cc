// Humanoid reach IK benchmark (a CLI timing run; results in docs/benchmarks.md).
//
// Feet fixed flat on the ground (6 independent sole-corner coordinates per foot, the other
// corners and the foot orientation as guards), the right hand's grasp point at a target, the
// head camera gazing at the target within 30 degrees, the CoM inside the support polygon
// shrunk by 0.9, with and without self-collision avoidance. Targets: forward kinematics of
// seeded random postures that keep the legs and base at the nominal posture (so the feet stay
// fixed) with random back (half range), neck and right-arm joints, kept when the posture itself
// meets every constraint (so each target is reachable). Each solve starts from the nominal posture.
// Success: the backend reports success AND the independent check (planning/ik_check.h) finds
// every constraint within 1e-4 and the quaternion norm within 1e-4 of 1.
//
// Usage: ik_humanoid_reach_bench [--targets N] [--backends slsqp,ipopt,ceres+slsqp]
//                                [--collision on|off|both] [--formulation sum|per_pair]
//                                [--restarts N (default 8)] [--verbose on]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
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

// The constraint entries of one reach target (YAML).
bool g_verbose = false;
int g_restarts = 8;                 // --restarts (the spec default)
std::string g_formulation = "sum";  // collision_avoidance formulation (--formulation)

std::string Entries(const KinematicsData& nominal, const Model& model, const Eigen::Vector3d& t,
                    bool collision) {
  std::ostringstream y;
  y.precision(17);
  for (const char* side : {"l", "r"}) {
    auto p = [&](const char* corner) -> Eigen::Vector3d {
      return FramePose(model, nominal, model.GetFrame(std::string(side) + "_foot_" + corner))
          .translation();
    };
    const Eigen::Vector3d tl = p("toe_left"), hl = p("heel_left");
    y << "- {type: position, name: " << side << "_toe_left, frame: " << side
      << "_foot_toe_left, lower: [" << tl.x() << ", " << tl.y() << ", 0], upper: [" << tl.x()
      << ", " << tl.y() << ", 0]}\n";
    y << "- {type: position, name: " << side << "_heel_left, frame: " << side
      << "_foot_heel_left, lower: [null, " << hl.y() << ", 0], upper: [null, " << hl.y()
      << ", 0]}\n";
    y << "- {type: position, name: " << side << "_toe_right, frame: " << side
      << "_foot_toe_right, lower: [null, null, 0], upper: [null, null, 0]}\n";
    y << "- {type: position, name: " << side << "_heel_right, frame: " << side
      << "_foot_heel_right, lower: [null, null, -0.001], upper: [null, null, 0.001]}\n";
    y << "- {type: orientation, name: " << side << "_foot_flat, frame: " << side
      << "_foot_sole, tolerance_deg: 0.5}\n";
  }
  y << "- {type: position, name: reach, frame: r_hand_grasp, lower: [" << t.x() << ", " << t.y()
    << ", " << t.z() << "], upper: [" << t.x() << ", " << t.y() << ", " << t.z() << "]}\n";
  y << "- {type: gaze_target, name: look, frame: head_camera, target: [" << t.x() << ", " << t.y()
    << ", " << t.z() << "], half_angle_deg: 30}\n";
  y << "- {type: quasi_static, name: balance, shrink_factor: 0.9, contacts: [l_foot_toe_left, "
       "l_foot_toe_right, l_foot_heel_left, l_foot_heel_right, r_foot_toe_left, "
       "r_foot_toe_right, r_foot_heel_left, r_foot_heel_right]}\n";
  if (collision) {
    y << "- {type: collision_avoidance, name: no_self_collision, min_distance: 0.01, "
         "influence_distance: 0.05, formulation: "
      << g_formulation << "}\n";
  }
  return y.str();
}

struct Run {
  std::string backend;
  bool collision = false;
  int solved = 0;          // backend reported success
  int verified = 0;        // and the independent check passed
  std::vector<double> ms;  // solve wall time of every case
  std::vector<int> iterations;
};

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
  std::vector<std::string> backends = {"slsqp", "ipopt", "ceres+slsqp"};
  std::vector<bool> collisions = {false, true};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--targets") {
      num_targets = std::stoi(value);
    } else if (flag == "--backends") {
      backends.clear();
      std::stringstream list(value);
      for (std::string b; std::getline(list, b, ',');) backends.push_back(b);
    } else if (flag == "--restarts") {
      g_restarts = std::stoi(value);
    } else if (flag == "--verbose") {
      g_verbose = value == "on";
    } else if (flag == "--formulation") {
      g_formulation = value;
    } else if (flag == "--collision") {
      collisions = value == "on" ? std::vector<bool>{true}
                                 : (value == "off" ? std::vector<bool>{false}
                                                   : std::vector<bool>{false, true});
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

  // Targets: random back, neck and right-arm joints on the nominal posture, kept if the posture
  // itself meets every constraint of the with-collision problem.
  std::vector<Eigen::Vector3d> targets;
  ReachPostureSampler sampler(*model, q_nominal, "head_camera", 2, 2014);
  int tried = 0;
  while (static_cast<int>(targets.size()) < num_targets && tried < 100 * num_targets) {
    ++tried;
    Eigen::Vector3d t;
    double best_angle = 0.0;
    const Eigen::VectorXd q = sampler.Next(&t, &best_angle);
    if (best_angle > 30.0 * M_PI / 180.0) continue;
    IkSpec spec;
    spec.file = "<bench>";
    spec.model = model;
    spec.constraints = YAML::Load(Entries(nominal, *model, t, true));
    spec.samples = {0.0};
    if (CheckIkPosture(spec, q).ok(1e-9)) targets.push_back(t);
  }
  std::printf("humanoid reach: %d targets (%d random postures tried), nq = %d\n",
              static_cast<int>(targets.size()), tried, model->nq);

  std::vector<Run> runs;
  for (const std::string& backend : backends) {
    for (bool collision : collisions) {
      Run run;
      run.backend = backend;
      run.collision = collision;
      CommonSolverOptions options;
      options.max_iterations = 500;
      options.max_seconds = 5.0;
      options.feasibility_tolerance = 1e-6;
      auto solver = MakeSolver(backend, options);
      for (const Eigen::Vector3d& t : targets) {
        IkSpec spec;
        spec.file = "<bench>";
        spec.model = model;
        spec.constraints = YAML::Load(Entries(nominal, *model, t, collision));
        spec.samples = {0.0};
        IkProblemOptions ik;
        ik.cost.q_nominal = q_nominal;
        ik.cost.weights = IkCost::UniformWeights(*model, 10.0, 10.0, 1.0);
        IkProblem problem(model, ik);
        problem.AddConstraints(registry, spec.constraints, spec.context());
        problem.problem().Finalize();
        IkRestartOptions restarts;
        restarts.max_restarts = g_restarts;
        const IkSolution solution =
            SolveIk(problem, *solver, options.feasibility_tolerance, restarts);
        const SolveResult& result = solution.result;
        run.ms.push_back(1e3 * result.wall_seconds);
        run.iterations.push_back(result.iterations);
        if (!solution.ok) {
          if (g_verbose) std::printf("  failed: %s\n", result.message.substr(0, 400).c_str());
          continue;
        }
        ++run.solved;
        const Eigen::VectorXd q_raw =
            result.x.segment(problem.problem().block_offset(problem.q_block()), model->nq);
        const PostureCheck check = CheckIkPosture(spec, q_raw);
        if (check.ok(kCheckTolerance)) {
          ++run.verified;
        } else if (g_verbose) {
          std::printf("  unverified: worst %.3g\n", check.worst());
        }
      }
      std::vector<double> iterations(run.iterations.begin(), run.iterations.end());
      std::printf(
          "%-12s collision %-3s: solved %3d, verified %3d / %zu, median %7.2f ms, "
          "p90 %7.2f ms, max %7.2f ms, median iterations %.0f\n",
          backend.c_str(), collision ? "on" : "off", run.solved, run.verified, targets.size(),
          Percentile(run.ms, 0.5), Percentile(run.ms, 0.9), Percentile(run.ms, 1.0),
          Percentile(iterations, 0.5));
      std::fflush(stdout);
      runs.push_back(run);
    }
  }
  return 0;
}

}  // namespace
}  // namespace wbp

int main(int argc, char** argv) { return wbp::Main(argc, argv); }
