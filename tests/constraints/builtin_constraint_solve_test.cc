// The built-in constraints take effect: small IK problems (cost |q - q_nom|^2 on the humanoid's
// nominal posture plus one constraint entry that the nominal posture violates) solved with
// SLSQP, and the solution checked by recomputing the kinematics independently.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

#include "constraints/constraint_registry.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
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

constexpr double kTol = 1e-5;  // feasibility accepted by the independent checks

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(17) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

// Fresh kinematics of one configuration (independent of the problem's shared kinematics).
struct Kinematics {
  Kinematics(const Model& model, const Eigen::VectorXd& q) : data(model) {
    ForwardKinematics(model, data, q);
    CenterOfMass(model, data);
  }
  KinematicsData data;
};

class ConstraintSolveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = Humanoid();
    if (!model_) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
    q_nominal_ = HumanoidNominal(*model_);
  }

  Eigen::Vector3d NominalPosition(const std::string& frame) const {
    return FramePose(*model_, Kinematics(*model_, q_nominal_).data, model_->GetFrame(frame))
        .translation();
  }
  Eigen::Matrix3d NominalRotation(const std::string& frame) const {
    return FramePose(*model_, Kinematics(*model_, q_nominal_).data, model_->GetFrame(frame))
        .linear();
  }

  // Solves cost + entries on one posture per nominal in q_nominals (default q_nominal_) and
  // returns the configurations (empty if the solve failed).
  std::vector<Eigen::VectorXd> Solve(const std::vector<std::string>& entries,
                                     std::vector<Eigen::VectorXd> q_nominals = {},
                                     double base_position_weight = 0.1) {
    if (q_nominals.empty()) q_nominals = {q_nominal_};
    Problem problem;
    testing::TestPostures postures = AddPostures(problem, model_, q_nominals);
    for (int k = 0; k < postures.size(); ++k) {
      testing::TestPostures one;
      one.q_blocks = {postures.q_blocks[k]};
      one.knots = KnotSet::Postures(one.q_blocks);
      AddIkTerms(problem, *model_, one, q_nominals[k], base_position_weight);
    }
    ConstraintRegistry registry;
    RegisterBuiltinConstraints(registry);
    for (const std::string& entry : entries) {
      registry.Build(YAML::Load(entry), TestContext(model_), postures, problem);
    }
    const SolveResult result = SolveSlsqp(problem);
    EXPECT_TRUE(result.ok()) << ToString(result.status) << ": " << result.message;
    std::vector<Eigen::VectorXd> qs;
    if (result.x.size() != problem.num_variables()) return qs;
    for (int k = 0; k < postures.size(); ++k) {
      qs.push_back(PostureConfiguration(problem, *model_, postures, k, result.x));
    }
    return qs;
  }

  // Solve, where `check` must fail at the nominal postures (so the constraint had something to
  // do) and hold at the solution.
  std::vector<Eigen::VectorXd> SolveAndCheck(
      const std::vector<std::string>& entries,
      const std::function<bool(const std::vector<Eigen::VectorXd>&)>& check,
      std::vector<Eigen::VectorXd> q_nominals = {}) {
    if (q_nominals.empty()) q_nominals = {q_nominal_};
    EXPECT_FALSE(check(q_nominals)) << "the nominal posture already satisfies the constraint";
    const std::vector<Eigen::VectorXd> qs = Solve(entries, q_nominals);
    if (!qs.empty()) {
      EXPECT_TRUE(check(qs)) << "the solution violates the constraint";
    }
    return qs;
  }

  std::shared_ptr<const Model> model_;
  Eigen::VectorXd q_nominal_;
};

TEST_F(ConstraintSolveTest, PositionInWorld) {
  const Eigen::Vector3d center = NominalPosition("l_hand_grasp") + Eigen::Vector3d(0.08, 0, 0.1);
  const Eigen::Vector3d half(0.01, 0.01, 0.01);
  SolveAndCheck({"{type: position, frame: l_hand_grasp, lower: " + Vec(center - half) +
                 ", upper: " + Vec(center + half) + "}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  const Eigen::Vector3d p = FramePose(*model_, Kinematics(*model_, qs[0]).data,
                                                      model_->GetFrame("l_hand_grasp"))
                                                .translation();
                  return ((p - center).cwiseAbs().array() <= half.array() + kTol).all();
                });
}

TEST_F(ConstraintSolveTest, PositionRelativeToAnotherFrame) {
  // The right hand 10 cm further from the left hand along the left hand's y axis.
  Kinematics nominal(*model_, q_nominal_);
  const int l = model_->GetFrame("l_hand_grasp"), r = model_->GetFrame("r_hand_grasp");
  const Eigen::Vector3d p_LR = FramePose(*model_, nominal.data, l).inverse() *
                               FramePose(*model_, nominal.data, r).translation();
  const Eigen::Vector3d target = p_LR + Eigen::Vector3d(0, -0.1, 0);
  SolveAndCheck({"{type: position, frame: r_hand_grasp, relative_to: l_hand_grasp, lower: " +
                 Vec(target) + ", upper: " + Vec(target) + "}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  Kinematics k(*model_, qs[0]);
                  const Eigen::Vector3d p = FramePose(*model_, k.data, l).inverse() *
                                            FramePose(*model_, k.data, r).translation();
                  return (p - target).norm() <= kTol;
                });
}

TEST_F(ConstraintSolveTest, Orientation) {
  const Eigen::Matrix3d R_target =
      NominalRotation("l_hand_grasp") * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Quaterniond quaternion(R_target);
  std::ostringstream entry;
  entry << std::setprecision(17) << "{type: orientation, frame: l_hand_grasp, tolerance_deg: 5, "
        << "quaternion_wxyz: [" << quaternion.w() << ", " << quaternion.x() << ", "
        << quaternion.y() << ", " << quaternion.z() << "]}";
  SolveAndCheck({entry.str()}, [&](const std::vector<Eigen::VectorXd>& qs) {
    const Eigen::Matrix3d R =
        FramePose(*model_, Kinematics(*model_, qs[0]).data, model_->GetFrame("l_hand_grasp"))
            .linear();
    return Eigen::AngleAxisd(R_target.transpose() * R).angle() <= 5 * M_PI / 180 + kTol;
  });
}

TEST_F(ConstraintSolveTest, GazeDirectionAndTarget) {
  const int camera = model_->GetFrame("head_camera");
  const Eigen::Vector3d axis = NominalRotation("head_camera").col(2);
  // 30 deg to the left (about world z).
  const Eigen::Vector3d direction = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * axis;
  SolveAndCheck({"{type: gaze_direction, frame: head_camera, target_direction: " + Vec(direction) +
                 ", half_angle_deg: 5}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  const Eigen::Vector3d a =
                      FramePose(*model_, Kinematics(*model_, qs[0]).data, camera).linear().col(2);
                  return a.dot(direction) >= std::cos(5 * M_PI / 180) - kTol;
                });
  const Eigen::Vector3d target = NominalPosition("head_camera") + 2.0 * direction;
  SolveAndCheck(
      {"{type: gaze_target, frame: head_camera, target: " + Vec(target) + ", half_angle_deg: 3}"},
      [&](const std::vector<Eigen::VectorXd>& qs) {
        Kinematics k(*model_, qs[0]);
        const Eigen::Vector3d d = target - FramePose(*model_, k.data, camera).translation();
        const Eigen::Vector3d a = FramePose(*model_, k.data, camera).linear().col(2);
        return a.dot(d.normalized()) >= std::cos(3 * M_PI / 180) - kTol;
      });
}

TEST_F(ConstraintSolveTest, Com) {
  const Eigen::Vector3d com = Kinematics(*model_, q_nominal_).data.p_WCm;
  const double z_max = com.z() - 0.05;
  std::ostringstream entry;
  entry << std::setprecision(17) << "{type: com, upper: [null, null, " << z_max << "]}";
  SolveAndCheck({entry.str()}, [&](const std::vector<Eigen::VectorXd>& qs) {
    return Kinematics(*model_, qs[0]).data.p_WCm.z() <= z_max + kTol;
  });
}

// Convex hull (counter-clockwise) of 2-D points, Andrew's monotone chain.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Signed distance-like margin of x inside a counter-clockwise polygon (>= 0 inside).
double InsideMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& x) {
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d edge = (b - a).normalized();
    margin = std::min(margin, edge.x() * (x - a).y() - edge.y() * (x - a).x());
  }
  return margin;
}

TEST_F(ConstraintSolveTest, QuasiStaticKeepsTheComOverTheShrunkFeet) {
  const std::vector<std::string> corners = {
      "l_foot_toe_left", "l_foot_toe_right", "l_foot_heel_left", "l_foot_heel_right",
      "r_foot_toe_left", "r_foot_toe_right", "r_foot_heel_left", "r_foot_heel_right"};
  // Feet stay where they are; the nominal posture's base is moved 20 cm forward, with a heavy
  // weight, which leans the robot and carries the CoM beyond the toes unless quasi_static holds
  // it back.
  Eigen::VectorXd q_forward = q_nominal_;
  q_forward[0] += 0.2;
  std::string contacts;
  for (const std::string& c : corners) contacts += (contacts.empty() ? "" : ", ") + c;
  const std::string quasi_static =
      "{type: quasi_static, contacts: [" + contacts + "], shrink_factor: 0.8}";
  std::vector<std::string> entries;
  for (const char* foot : {"l_foot_sole", "r_foot_sole"}) {
    const Eigen::Vector3d p = NominalPosition(foot);
    entries.push_back(std::string("{type: position, frame: ") + foot + ", lower: " + Vec(p) +
                      ", upper: " + Vec(p) + "}");
  }
  const auto check = [&](const std::vector<Eigen::VectorXd>& qs) {
    Kinematics k(*model_, qs[0]);
    std::vector<Eigen::Vector2d> points;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const std::string& name : corners) {
      points.push_back(FramePose(*model_, k.data, model_->GetFrame(name)).translation().head<2>());
      c += points.back() / corners.size();
    }
    // In the hull shrunk by 0.8 toward c  <=>  c + (com - c) / 0.8 in the hull.
    const Eigen::Vector2d unshrunk = c + (k.data.p_WCm.head<2>() - c) / 0.8;
    return InsideMargin(ConvexHull(points), unshrunk) >= -kTol;
  };
  const std::vector<Eigen::VectorXd> free = Solve(entries, {q_forward}, 100.0);
  ASSERT_FALSE(free.empty());
  EXPECT_FALSE(check(free)) << "without quasi_static the CoM should leave the support";
  entries.push_back(quasi_static);
  const std::vector<Eigen::VectorXd> balanced = Solve(entries, {q_forward}, 100.0);
  ASSERT_FALSE(balanced.empty());
  EXPECT_TRUE(check(balanced)) << "quasi_static did not keep the CoM over the shrunk support";
}

TEST_F(ConstraintSolveTest, PostureAndJointLimits) {
  SolveAndCheck({"{type: posture, joints: {l_leg_kny: [1.2, 1.3]}}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  const double knee = qs[0][model_->bodies[*model_->FindJoint("l_leg_kny")].idx_q];
                  return knee >= 1.2 - kTol && knee <= 1.3 + kTol;
                });
  // A nominal beyond the knee's URDF upper limit: joint_limits keeps the solution within.
  const Body& knee = model_->bodies[*model_->FindJoint("r_leg_kny")];
  Eigen::VectorXd q_bent = q_nominal_;
  q_bent[knee.idx_q] = knee.limits.upper + 0.3;
  SolveAndCheck({"{type: joint_limits}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  return qs[0][knee.idx_q] <= knee.limits.upper + kTol;
                },
                {q_bent});
}

TEST_F(ConstraintSolveTest, PointDistance) {
  const double d0 = (NominalPosition("l_hand_grasp") - NominalPosition("r_hand_grasp")).norm();
  std::ostringstream entry;
  entry << std::setprecision(17)
        << "{type: point_distance, frame_a: l_hand_grasp, frame_b: r_hand_grasp, lower: "
        << d0 + 0.1 << ", upper: " << d0 + 0.15 << "}";
  SolveAndCheck({entry.str()}, [&](const std::vector<Eigen::VectorXd>& qs) {
    Kinematics k(*model_, qs[0]);
    const double d = (FramePose(*model_, k.data, model_->GetFrame("l_hand_grasp")).translation() -
                      FramePose(*model_, k.data, model_->GetFrame("r_hand_grasp")).translation())
                         .norm();
    return d >= d0 + 0.1 - kTol && d <= d0 + 0.15 + kTol;
  });
}

TEST_F(ConstraintSolveTest, FixedPositionAndOrientationAcrossTwoPostures) {
  // The second posture's nominal is moved 10 cm forward and turned 0.3 rad; the left foot must
  // keep its pose between the two.
  Eigen::VectorXd q_moved = q_nominal_;
  q_moved[0] += 0.1;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  q_moved.segment<4>(3) << turn.w(), turn.x(), turn.y(), turn.z();
  const int foot = model_->GetFrame("l_foot_sole");
  SolveAndCheck({"{type: fixed_position, frame: l_foot_sole}",
                 "{type: fixed_orientation, frame: l_foot_sole}"},
                [&](const std::vector<Eigen::VectorXd>& qs) {
                  Kinematics a(*model_, qs[0]), b(*model_, qs[1]);
                  const Eigen::Isometry3d X =
                      FramePose(*model_, a.data, foot).inverse() * FramePose(*model_, b.data, foot);
                  return X.translation().norm() <= kTol &&
                         Eigen::AngleAxisd(X.linear()).angle() <= kTol;
                },
                {q_nominal_, q_moved});
}

}  // namespace
}  // namespace wbp
