// Exact raw-q Hessians of the posture constraints: sum_i lambda_i d2 g_i / dq2 with respect to
// the raw coordinates of q (base position, the 4 quaternion coefficients, joints) against
// central differences of the raw-q Jacobian J(q)' lambda, along every raw coordinate, at random
// postures with a quaternion of norm 1.3 (so the chart curvature of the quaternion and its
// 1/|q| scaling are exercised), and at zero error (the removable singularity of the log map,
// the zero-width gaze cone) where the rows' derivatives must stay finite and correct.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iomanip>
#include <random>
#include <sstream>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::Humanoid;
using testing::TestContext;

// One constraint built from `entry` on one posture, evaluated directly at raw q.
class RawEvaluator {
 public:
  explicit RawEvaluator(const std::string& entry) : model_(Humanoid()) {
    postures_ = AddPostures(problem_, model_, {model_->NeutralConfiguration()});
    ConstraintRegistry registry;
    RegisterBuiltinConstraints(registry);
    registry.Build(YAML::Load(entry), TestContext(model_), postures_, problem_);
    constraint_ = problem_.constraints().at(0).constraint;
    data_ = constraint_->CreateData();
    shared_[0] = postures_.kinematics[0].get();
  }
  // The evaluation context of the constraint's one binding (its posture kinematics, updated
  // by the caller, and a workspace of its own).
  TermContext Context(const BlockValues& x) const {
    return TermContext(x, shared_, 1, data_.get(), DerivativeLevel::kSecond);
  }
  const ConstraintBlock& constraint() const { return *constraint_; }
  int nq() const { return model_->nq; }

  // Dense raw Jacobian (rows x nq) and g at q.
  Eigen::MatrixXd Jacobian(const Eigen::VectorXd& q, Eigen::VectorXd* g = nullptr) {
    postures_.kinematics[0]->UpdateFromConfiguration(q);
    const SparsityPattern pattern = constraint_->jacobian_structure()[0];
    Eigen::VectorXd values(pattern.nnz()), g_local(constraint_->num_rows());
    const int offsets[1] = {0}, sizes[1] = {nq()};
    const int out_offsets[1] = {0}, out_sizes[1] = {pattern.nnz()};
    const BlockValues x(q.data(), offsets, sizes, 1);
    const BlockOutputs jacobian(values.data(), out_offsets, out_sizes, 1);
    constraint_->Evaluate(Context(x), g_local, &jacobian);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(constraint_->num_rows(), nq());
    for (int k = 0; k < pattern.nnz(); ++k) J(pattern.rows[k], pattern.cols[k]) = values[k];
    if (g) *g = g_local;
    return J;
  }
  // Dense symmetric raw Hessian of lambda . g at q.
  Eigen::MatrixXd Hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda) {
    postures_.kinematics[0]->UpdateFromConfiguration(q);
    const SparsityPattern pattern = constraint_->hessian_structure().at(0).pattern;
    Eigen::VectorXd values(pattern.nnz());
    const int offsets[1] = {0}, sizes[1] = {nq()};
    const int out_offsets[1] = {0}, out_sizes[1] = {pattern.nnz()};
    const BlockValues x(q.data(), offsets, sizes, 1);
    const BlockOutputs hessian(values.data(), out_offsets, out_sizes, 1);
    constraint_->EvaluateHessian(Context(x), lambda, hessian);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nq(), nq());
    for (int k = 0; k < pattern.nnz(); ++k) {
      EXPECT_GE(pattern.rows[k], pattern.cols[k]) << "upper-triangle entry declared";
      H(pattern.rows[k], pattern.cols[k]) = values[k];
      H(pattern.cols[k], pattern.rows[k]) = values[k];
    }
    return H;
  }

 private:
  std::shared_ptr<const Model> model_;
  Problem problem_;
  testing::TestPostures postures_;
  std::shared_ptr<const ConstraintBlock> constraint_;
  std::unique_ptr<TermData> data_;
  const SharedComputation* shared_[1] = {nullptr};
};

// Largest |H - numeric| / (1e-6 (1 + |H| + |numeric|)) over entries, with numeric from central
// differences of J(q)' lambda along every raw coordinate (step 1e-6); <= 1 passes.
double WorstHessianError(RawEvaluator& evaluator, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& lambda, std::string* where) {
  const Eigen::MatrixXd H = evaluator.Hessian(q, lambda);
  EXPECT_TRUE(H.allFinite());
  const double h = 1e-6;
  double worst = 0.0;
  for (int j = 0; j < evaluator.nq(); ++j) {
    Eigen::VectorXd plus = q, minus = q;
    plus[j] += h;
    minus[j] -= h;
    const Eigen::VectorXd numeric = (evaluator.Jacobian(plus).transpose() * lambda -
                                     evaluator.Jacobian(minus).transpose() * lambda) /
                                    (2 * h);
    for (int i = 0; i < evaluator.nq(); ++i) {
      const double error = std::abs(H(i, j) - numeric[i]) /
                           (1e-6 * (1.0 + std::abs(H(i, j)) + std::abs(numeric[i])));
      if (error > worst) {
        worst = error;
        std::ostringstream out;
        out << "H(" << i << ", " << j << ") = " << H(i, j) << ", numeric " << numeric[i];
        *where = out.str();
      }
    }
  }
  return worst;
}

// A random posture with the raw quaternion scaled to norm 1.3.
Eigen::VectorXd RawPosture(const Model& model, unsigned seed) {
  Eigen::VectorXd q = RandomConfiguration(model, seed);
  q.segment<4>(3) *= 1.3;
  return q;
}

Eigen::VectorXd RandomMultipliers(int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd lambda(rows);
  for (int i = 0; i < rows; ++i) lambda[i] = uniform(rng);
  return lambda;
}

const char* kEntries[] = {
    "{type: position, frame: r_hand_grasp, points: [[0.1, 0, 0.05]]}",
    "{type: position, frame: l_hand_grasp, relative_to: r_foot_sole, points: [[0.1, 0, 0], [0, "
    "0.05, 0.02]]}",
    "{type: orientation, frame: l_foot_sole, rpy_deg: [10, 20, 30], tolerance_deg: 2}",
    "{type: orientation, frame: l_foot_sole, rpy_deg: [10, 20, 30], tolerance_deg: 0}",
    "{type: orientation, frame: l_hand_grasp, relative_to: head_camera, rpy_deg: [10, 20, 30], "
    "tolerance_deg: 0}",
    "{type: orientation, frame: l_hand_grasp, relative_to: head_camera, rpy_deg: [10, 20, 30], "
    "tolerance_deg: 5}",
    "{type: gaze_direction, frame: head_camera, axis: [0.3, -1, 0.2], target_direction: [1, 0, "
    "-1], half_angle_deg: 20}",
    "{type: gaze_direction, frame: head_camera, axis: [1, 0, 0], target_direction: [1, 0.2, "
    "-1], half_angle_deg: 0}",
    "{type: gaze_target, frame: head_camera, origin: [0.05, 0.02, 0.1], axis: [0.1, 0.2, 1], "
    "target: [0.5, 0.5, 1], half_angle_deg: 30}",
    "{type: gaze_target, frame: head_camera, origin: [0.05, 0.02, 0.1], axis: [1, 0, 0], "
    "target: [0.5, 0.5, 1], half_angle_deg: 0}",
    "{type: com, lower: [0, 0, 0]}",
    "{type: point_distance, frame_a: l_hand_grasp, point_a: [0.1, 0, 0], frame_b: head_camera, "
    "lower: 0.1}",
    "{type: point_distance, frame_a: l_hand_grasp, frame_b: r_hand_grasp, upper: 0}",
    "{type: frame_pose, frame: l_foot_sole, position: [0, 0.1, 0], rpy_deg: [0, 0, 5]}",
    "{type: frame_pose, frame: l_foot_sole, position: [0, 0.1, 0], rpy_deg: [0, 0, 5], "
    "position_tolerance: 0.01, orientation_tolerance_deg: 3}",
    "{type: frame_pose, frame: r_hand_grasp, relative_to: head_camera, point: [0.02, 0, 0], "
    "position: [0.3, -0.2, 0.1], rpy_deg: [40, -20, 100]}",
    "{type: posture, joints: {r_arm_elx: [0, 1]}}",
};

TEST(ConstraintHessian, RawHessiansMatchDifferencesOfTheRawJacobian) {
  if (!Humanoid()) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  for (const char* entry : kEntries) {
    SCOPED_TRACE(entry);
    RawEvaluator evaluator(entry);
    ASSERT_TRUE(evaluator.constraint().has_hessian());
    for (unsigned seed : {11u, 12u}) {
      const Eigen::VectorXd q = RawPosture(*Humanoid(), seed);
      const Eigen::VectorXd lambda = RandomMultipliers(evaluator.constraint().num_rows(), seed);
      std::string where;
      EXPECT_LE(WorstHessianError(evaluator, q, lambda, &where), 1.0)
          << "seed " << seed << ": " << where;
    }
  }
}

std::string Quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream out;
  out << std::setprecision(17) << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
      << "]";
  return out.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(17) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

// At zero error (and 1e-9 rad from it) the zero-tolerance rows have finite, exact first and
// second derivatives: the log map's angle / sin(angle) and the zero-width cone.
TEST(ConstraintHessian, ZeroToleranceRowsAtZeroError) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  const Eigen::VectorXd q = RawPosture(*model, 21);
  Eigen::VectorXd q_unit = q;
  q_unit.segment<4>(3).normalize();
  KinematicsData data(*model);
  ForwardKinematics(*model, data, q_unit);
  const Eigen::Isometry3d X_WF = FramePose(*model, data, model->GetFrame("l_foot_sole"));
  const Eigen::Isometry3d X_WC = FramePose(*model, data, model->GetFrame("head_camera"));
  for (double offset : {0.0, 1e-9}) {
    const Eigen::Matrix3d R_WT =
        X_WF.linear() * Eigen::AngleAxisd(offset, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d d =
        Eigen::AngleAxisd(offset, X_WC.linear() * Eigen::Vector3d::UnitY()).toRotationMatrix() *
        (X_WC.linear() * Eigen::Vector3d::UnitX());
    for (const std::string& entry :
         {"{type: orientation, frame: l_foot_sole, tolerance_deg: 0, quaternion_wxyz: " +
              Quaternion(R_WT) + "}",
          "{type: frame_pose, frame: l_foot_sole, position: " + Vec(X_WF.translation()) +
              ", quaternion_wxyz: " + Quaternion(R_WT) + "}",
          "{type: gaze_direction, frame: head_camera, axis: [1, 0, 0], half_angle_deg: 0, "
          "target_direction: " +
              Vec(d) + "}",
          "{type: gaze_target, frame: head_camera, axis: [1, 0, 0], half_angle_deg: 0, target: " +
              Vec(X_WC.translation() + 0.8 * d) + "}"}) {
      SCOPED_TRACE(entry);
      RawEvaluator evaluator(entry);
      Eigen::VectorXd g;
      const Eigen::MatrixXd J = evaluator.Jacobian(q, &g);
      EXPECT_LE(g.cwiseAbs().maxCoeff(), offset + 1e-12);
      ASSERT_TRUE(J.allFinite());
      // Full row rank at zero error: the rows are well posed there.
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
      EXPECT_GT(svd.singularValues().minCoeff(), 1e-3);
      // Jacobian against central differences along every raw coordinate.
      for (int j = 0; j < model->nq; ++j) {
        Eigen::VectorXd plus = q, minus = q, g_plus, g_minus;
        plus[j] += 1e-6;
        minus[j] -= 1e-6;
        evaluator.Jacobian(plus, &g_plus);
        evaluator.Jacobian(minus, &g_minus);
        const Eigen::VectorXd numeric = (g_plus - g_minus) / 2e-6;
        EXPECT_LE((J.col(j) - numeric).cwiseAbs().maxCoeff(), 1e-6) << "column " << j;
      }
      const Eigen::VectorXd lambda = RandomMultipliers(evaluator.constraint().num_rows(), 5);
      std::string where;
      EXPECT_LE(WorstHessianError(evaluator, q, lambda, &where), 1.0) << where;
    }
  }
}

// The cone rows of small tolerances are smooth on the cone's axis: exact Hessians at and near
// angle 0 (where the angle itself has a kink).
TEST(ConstraintHessian, ConeRowsOnTheAxis) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  const Eigen::VectorXd q = RawPosture(*model, 23);
  Eigen::VectorXd q_unit = q;
  q_unit.segment<4>(3).normalize();
  KinematicsData data(*model);
  ForwardKinematics(*model, data, q_unit);
  const Eigen::Isometry3d X_WF = FramePose(*model, data, model->GetFrame("l_foot_sole"));
  const Eigen::Isometry3d X_WC = FramePose(*model, data, model->GetFrame("head_camera"));
  for (double offset : {0.0, 1e-9}) {
    const Eigen::Matrix3d R_WT =
        X_WF.linear() * Eigen::AngleAxisd(offset, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d d =
        Eigen::AngleAxisd(offset, X_WC.linear() * Eigen::Vector3d::UnitY()).toRotationMatrix() *
        (X_WC.linear() * Eigen::Vector3d::UnitX());
    for (const std::string& entry :
         {"{type: orientation, frame: l_foot_sole, tolerance_deg: 0.0573, quaternion_wxyz: " +
              Quaternion(R_WT) + "}",
          "{type: frame_pose, frame: l_foot_sole, position: " + Vec(X_WF.translation()) +
              ", quaternion_wxyz: " + Quaternion(R_WT) + ", orientation_tolerance_deg: 0.0573}",
          "{type: gaze_direction, frame: head_camera, axis: [1, 0, 0], half_angle_deg: 0.0573, "
          "target_direction: " +
              Vec(d) + "}",
          "{type: gaze_target, frame: head_camera, axis: [1, 0, 0], half_angle_deg: 30, target: " +
              Vec(X_WC.translation() + 0.8 * d) + "}"}) {
      SCOPED_TRACE(entry + " offset " + std::to_string(offset));
      RawEvaluator evaluator(entry);
      const Eigen::VectorXd lambda = RandomMultipliers(evaluator.constraint().num_rows(), 6);
      std::string where;
      EXPECT_LE(WorstHessianError(evaluator, q, lambda, &where), 1.0) << where;
    }
  }
}

// Every registered type with an exact Hessian, built from its example on the trajectory test
// set (AddTrajectoryTestKnots): the problem's Lagrangian Hessian (raw coordinates of every
// block, quaternions included) against central differences of J(x)' lambda along every
// variable, at random points whose raw quaternions have norm 1.3 (the normalisation inside the
// trajectory rows and the quaternion chart curvature are exercised).
TEST(ConstraintHessian, TrajectoryKnotsRawHessiansMatchDifferencesOfTheJacobian) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  int checked = 0;
  for (const std::string& type : registry.type_names()) {
    SCOPED_TRACE("constraint type '" + type + "'");
    Problem problem;
    const TrajectoryBlocks blocks = testing::AddTrajectoryTestKnots(problem, model);
    registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), blocks.knots,
                   problem);
    problem.Finalize();
    if (!problem.has_exact_hessian()) continue;
    ++checked;
    const int n = problem.num_variables();
    const int rows = problem.num_constraints();
    for (unsigned seed : {41u, 42u}) {
      Eigen::VectorXd x = testing::RandomTrajectoryPoint(problem, *model, blocks, seed);
      for (const Knot& knot : blocks.knots.knots) {
        x.segment<4>(problem.block_offset(knot.q()) + 3) *= 1.3;
      }
      const Eigen::VectorXd lambda = RandomMultipliers(rows, seed);
      Eigen::VectorXd values(problem.hessian_rows().size());
      problem.EvaluateHessian(x, 0.0, lambda, values);
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
      for (Eigen::Index k = 0; k < values.size(); ++k) {
        H(problem.hessian_rows()[k], problem.hessian_cols()[k]) += values[k];
        if (problem.hessian_rows()[k] != problem.hessian_cols()[k]) {
          H(problem.hessian_cols()[k], problem.hessian_rows()[k]) += values[k];
        }
      }
      ASSERT_TRUE(H.allFinite());
      Eigen::VectorXd jacobian(problem.jacobian_rows().size());
      const auto gradient = [&](const Eigen::VectorXd& at) {
        problem.EvaluateJacobian(at, jacobian);
        Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
        for (Eigen::Index k = 0; k < jacobian.size(); ++k) {
          out[problem.jacobian_cols()[k]] += lambda[problem.jacobian_rows()[k]] * jacobian[k];
        }
        return out;
      };
      const double h = 1e-6;
      double worst = 0.0;
      std::string where;
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd plus = x, minus = x;
        plus[j] += h;
        minus[j] -= h;
        const Eigen::VectorXd numeric = (gradient(plus) - gradient(minus)) / (2 * h);
        for (int i = 0; i < n; ++i) {
          const double error = std::abs(H(i, j) - numeric[i]) /
                               (1e-6 * (1.0 + std::abs(H(i, j)) + std::abs(numeric[i])));
          if (error > worst) {
            worst = error;
            std::ostringstream out;
            out << "H(" << problem.variable_name(i) << ", " << problem.variable_name(j)
                << ") = " << H(i, j) << ", numeric " << numeric[i];
            where = out.str();
          }
        }
      }
      EXPECT_LE(worst, 1.0) << "seed " << seed << ": " << where;
    }
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace wbp
