// IK written the natural way on the bundled humanoid (issue 7): both feet fixed by a `position`
// (lower = upper) and an `orientation` (tolerance 1e-3 rad) on the sole frames, or by one exact
// `frame_pose` each, the right hand in a +-1 mm box, the head's +x axis within 30 degrees of the
// target, the CoM in the shrunk foot box. Every backend solves it, the stop at feasibility
// tolerance t leaves at most t of real violation (independent check, m and rad), a posture is
// reported solved only when the independent check passes, and IPOPT runs it with the exact
// Hessian.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "constraints/constraint_registry.h"
#include "core/kinematics/kinematics.h"
#include "planning/ik_check.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "solvers/solver.h"

namespace wbp {
namespace {

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(17) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

std::string Quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream out;
  out << std::setprecision(17) << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
      << "]";
  return out.str();
}

const std::string kHumanoidDir = std::string(WBP_SOURCE_DIR) + "/models/humanoid";

// The spec with the natural feet (or frame_pose feet) and a target reached by the nominal
// posture with the right elbow and shoulder moved.
IkSpec NaturalSpec(bool frame_pose, double tolerance, double reach_shift_x = 0.0) {
  IkSpec spec = ParseIkSpec(
      "model: humanoid.urdf\nnominal: nominal_state.json\n"
      "cost: {base_position: 1, base_orientation: 1, joints: 1}\n",
      "natural.yaml", kHumanoidDir);
  const Model& model = *spec.model;
  KinematicsData data(model);
  ForwardKinematics(model, data, spec.q_nominal);
  std::ostringstream y;
  y << std::setprecision(17);
  for (const char* side : {"l", "r"}) {
    const Eigen::Isometry3d X_WS =
        FramePose(model, data, model.GetFrame(std::string(side) + "_foot_sole"));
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
  }
  Eigen::VectorXd q = spec.q_nominal;
  q[model.bodies[*model.FindJoint("r_arm_elx")].idx_q] += 0.4;
  q[model.bodies[*model.FindJoint("r_arm_shz")].idx_q] += 0.3;
  ForwardKinematics(model, data, q);
  const Eigen::Vector3d t = FramePose(model, data, model.GetFrame("r_hand_grasp")).translation();
  const Eigen::Vector3d box = t + reach_shift_x * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d mm = Eigen::Vector3d::Constant(1e-3);
  y << "- {type: position, name: reach, frame: r_hand_grasp, lower: " << Vec(box - mm)
    << ", upper: " << Vec(box + mm) << "}\n";
  y << "- {type: gaze_target, name: look, frame: head, axis: [1, 0, 0], target: " << Vec(t)
    << ", half_angle_deg: 30}\n";
  // The box of the foot corners (x -0.096 .. 0.144, y -0.17 .. 0.17) shrunk by 2 cm.
  y << "- {type: com, name: balance, lower: [-0.075, -0.15, null], upper: [0.124, 0.15, null]}\n";
  spec.constraints = YAML::Load(y.str());
  spec.solver_options.feasibility_tolerance = tolerance;
  spec.solver_options.max_iterations = 500;
  return spec;
}

IkSolution Solve(const IkSpec& spec, const std::string& backend, Problem** problem_out = nullptr) {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  auto solver = MakeSolver(backend, spec.solver_options);
  IkProblem problem = BuildIkProblem(spec, registry, 0, {}, spec.q_nominal);
  problem.problem().Finalize();
  EXPECT_TRUE(problem.problem().has_exact_hessian());
  return SolveIk(problem, *solver, spec.solver_options.feasibility_tolerance, {}, &spec);
}

TEST(IkNaturalFeet, EveryBackendStopsWithinTheToleranceInMetresAndRadians) {
  if (!std::filesystem::exists(kHumanoidDir + "/humanoid.urdf")) GTEST_SKIP() << "no humanoid";
  for (bool frame_pose : {false, true}) {
    for (double tolerance : {1e-6, 1e-4}) {
      const IkSpec spec = NaturalSpec(frame_pose, tolerance);
      for (const std::string backend : {"ceres", "ceres+slsqp", "slsqp", "ipopt"}) {
        SCOPED_TRACE(backend + (frame_pose ? " frame_pose" : " natural") + " tolerance " +
                     std::to_string(tolerance));
        const IkSolution solution = Solve(spec, backend);
        ASSERT_TRUE(solution.independently_checked);
        EXPECT_TRUE(solution.ok) << solution.result.message;
        // The rows read m and rad: the real (independently checked) violation is at most
        // the worst row violation, which the stop keeps within the tolerance.
        double worst_row = 0.0;
        for (const ConstraintViolation& v : solution.violations) {
          worst_row = std::max(worst_row, v.max_violation);
        }
        EXPECT_LE(worst_row, tolerance);
        EXPECT_LE(solution.check.worst(), worst_row + 1e-12);
        for (const EntryCheck& e : solution.check.entries) EXPECT_TRUE(e.checked) << e.name;
      }
    }
  }
}

TEST(IkNaturalFeet, ASolutionFailingTheIndependentCheckIsNotSolved) {
  if (!std::filesystem::exists(kHumanoidDir + "/humanoid.urdf")) GTEST_SKIP() << "no humanoid";
  // Solve the problem, then judge it against a spec whose hand box is 5 mm away: the rows the
  // solver saw are met, the independent check is not, and the solution is not ok.
  const IkSpec spec = NaturalSpec(false, 1e-6);
  const IkSpec other = NaturalSpec(false, 1e-6, 0.005);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  auto solver = MakeSolver("ceres", spec.solver_options);
  IkProblem problem = BuildIkProblem(spec, registry, 0, {}, spec.q_nominal);
  const IkSolution solution = SolveIk(problem, *solver, 1e-6, {}, &other);
  EXPECT_TRUE(solution.result.ok());
  EXPECT_FALSE(solution.ok);
  bool reach_reported = false;
  for (const EntryCheck& e : solution.check.entries) {
    if (e.name == "reach") {
      reach_reported = true;
      EXPECT_GT(e.violation, 3e-3);
      EXPECT_LT(e.violation, 7e-3);
    }
  }
  EXPECT_TRUE(reach_reported);
}

}  // namespace
}  // namespace wbp
