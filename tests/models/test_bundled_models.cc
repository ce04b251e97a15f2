// Tests of wbp's bundled robot models (models/quadruped, models/humanoid): they load without a
// single warning, have the documented sizes, masses, frames and physically valid inertias, and
// their nominal postures stand on z = 0 with the centre of mass over the support polygon.
#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"
#include "core/model/robot_state.h"
#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

/// What the documentation (models/README.md, docs/models.md) promises about one model.
struct BundledModelSpec {
  std::string name;
  std::string urdf;   ///< Relative to the source root.
  std::string state;  ///< Nominal state JSON, relative to the source root.
  int nq;
  int nv;
  int num_bodies;
  double min_mass;                         ///< kg
  double max_mass;                         ///< kg
  std::vector<std::string> frames;         ///< Frames that must exist.
  std::vector<std::string> ground_frames;  ///< Frames on z = 0 in the nominal state.
};

/// Names the parameter in gtest's messages (instead of a byte dump).
void PrintTo(const BundledModelSpec& spec, std::ostream* os) { *os << spec.name; }

std::vector<std::string> QuadrupedLegs() {
  return {"front_left", "front_right", "hind_left", "hind_right"};
}

BundledModelSpec QuadrupedSpec() {
  BundledModelSpec spec{"quadruped",
                        "models/quadruped/quadruped.urdf",
                        "models/quadruped/nominal_state.json",
                        7 + 12,
                        6 + 12,
                        1 + 12,
                        2.3,
                        2.7,
                        {},
                        {}};
  for (const std::string& leg : QuadrupedLegs()) {
    for (const char* suffix : {"_hip", "_upper_leg", "_lower_leg", "_foot"}) {
      spec.frames.push_back(leg + suffix);
    }
    spec.frames.push_back(leg + "_foot_contact");
    spec.ground_frames.push_back(leg + "_foot_contact");
  }
  spec.frames.push_back("body");
  return spec;
}

BundledModelSpec HumanoidSpec() {
  BundledModelSpec spec{"humanoid",
                        "models/humanoid/humanoid.urdf",
                        "models/humanoid/nominal_state.json",
                        7 + 30,
                        6 + 30,
                        1 + 30,
                        140.0,
                        160.0,
                        {"pelvis", "utorso", "head", "head_camera", "l_hand", "r_hand",
                         "l_hand_grasp", "r_hand_grasp", "l_foot_sole", "r_foot_sole"},
                        {}};
  for (const char* side : {"l", "r"}) {
    for (const char* corner : {"toe_left", "toe_right", "heel_left", "heel_right"}) {
      const std::string name = std::string(side) + "_foot_" + corner;
      spec.frames.push_back(name);
      spec.ground_frames.push_back(name);
    }
    spec.ground_frames.push_back(std::string(side) + "_foot_sole");
  }
  return spec;
}

std::string SourcePath(const std::string& relative) {
  return std::string(WBP_SOURCE_DIR) + "/" + relative;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Convex hull (counter-clockwise) of 2D points, Andrew's monotone chain.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

/// Signed distance (m) from p to the boundary of a counter-clockwise convex polygon, positive
/// inside.
double DistanceInside(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  double distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i];
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - a;
    const Eigen::Vector2d inward(-edge.y(), edge.x());
    distance = std::min(distance, inward.normalized().dot(p - a));
  }
  return distance;
}

/// Lowest world z (m) of a collision primitive placed at X_WG (boxes, spheres, cylinders).
double LowestPointZ(const CollisionGeometry& geometry, const Eigen::Isometry3d& X_WG) {
  const double center_z = X_WG.translation().z();
  const Eigen::Vector3d z_G = X_WG.linear().row(2).transpose();  // world z in G's axes
  switch (geometry.type) {
    case CollisionGeometry::Type::kBox:
      return center_z - 0.5 * geometry.box_size.cwiseProduct(z_G.cwiseAbs()).sum();
    case CollisionGeometry::Type::kSphere:
      return center_z - geometry.radius;
    case CollisionGeometry::Type::kCylinder:
      return center_z - 0.5 * geometry.length * std::abs(z_G.z()) -
             geometry.radius * std::sqrt(std::max(0.0, 1.0 - z_G.z() * z_G.z()));
    default:
      ADD_FAILURE() << geometry.name << ": unexpected shape type";
      return 0.0;
  }
}

/// The primitive as an FCL collision object at X_WG.
std::unique_ptr<fcl::CollisionObjectd> MakeFclObject(const CollisionGeometry& geometry,
                                                     const Eigen::Isometry3d& X_WG) {
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  switch (geometry.type) {
    case CollisionGeometry::Type::kBox:
      shape = std::make_shared<fcl::Boxd>(geometry.box_size);
      break;
    case CollisionGeometry::Type::kSphere:
      shape = std::make_shared<fcl::Sphered>(geometry.radius);
      break;
    case CollisionGeometry::Type::kCylinder:
      shape = std::make_shared<fcl::Cylinderd>(geometry.radius, geometry.length);
      break;
    default:
      return nullptr;
  }
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = X_WG.linear();
  X.translation() = X_WG.translation();
  return std::make_unique<fcl::CollisionObjectd>(shape, X);
}

class BundledModelTest : public ::testing::TestWithParam<BundledModelSpec> {
 protected:
  void SetUp() override {
    const BundledModelSpec& spec = GetParam();
    model_ = LoadUrdfModel(SourcePath(spec.urdf), UrdfLoadOptions{}, &warnings_);
    state_ = ParseRobotStateJson(model_, ReadFile(SourcePath(spec.state)), spec.state);
  }
  Model model_;
  std::vector<std::string> warnings_;
  RobotState state_;
};

TEST_P(BundledModelTest, LoadsWithoutWarnings) {
  for (const std::string& warning : warnings_) ADD_FAILURE() << "warning: " << warning;
  EXPECT_TRUE(warnings_.empty());
}

TEST_P(BundledModelTest, HasDocumentedSizesAndMass) {
  const BundledModelSpec& spec = GetParam();
  EXPECT_TRUE(model_.floating_base);
  EXPECT_EQ(model_.nq, spec.nq);
  EXPECT_EQ(model_.nv, spec.nv);
  EXPECT_EQ(model_.num_bodies(), spec.num_bodies);
  EXPECT_GE(model_.total_mass, spec.min_mass);
  EXPECT_LE(model_.total_mass, spec.max_mass);
  double sum = 0.0;
  for (const Body& body : model_.bodies) sum += body.inertia.mass;
  EXPECT_NEAR(sum, model_.total_mass, 1e-9);
}

TEST_P(BundledModelTest, EveryBodyHasPrimitiveCollisionGeometry) {
  for (const Body& body : model_.bodies) {
    EXPECT_FALSE(body.collisions.empty()) << body.name << " has no collision geometry";
    for (const CollisionGeometry& geometry : body.collisions) {
      EXPECT_NE(geometry.type, CollisionGeometry::Type::kMesh) << geometry.name;
    }
  }
}

TEST_P(BundledModelTest, EveryDocumentedFrameExists) {
  for (const std::string& name : GetParam().frames) {
    EXPECT_TRUE(model_.FindFrame(name).has_value()) << "missing frame " << name;
  }
  for (const std::string& name : GetParam().ground_frames) {
    const std::optional<int> index = model_.FindFrame(name);
    ASSERT_TRUE(index.has_value()) << "missing frame " << name;
    EXPECT_EQ(model_.frames[*index].kind, Frame::Kind::kUser) << name;
  }
}

TEST_P(BundledModelTest, InertiasArePositiveDefiniteWithTriangleInequality) {
  for (const Body& body : model_.bodies) {
    const Eigen::Matrix3d& I = body.inertia.I_Bcm;
    EXPECT_GT(body.inertia.mass, 0.0) << body.name;
    EXPECT_LT((I - I.transpose()).norm(), 1e-15) << body.name;
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    EXPECT_GT(moments.minCoeff(), 0.0) << body.name << " moments " << moments.transpose();
    // Eigenvalues are sorted ascending: the binding inequality is I0 + I1 >= I2.
    EXPECT_GE(moments[0] + moments[1], moments[2])
        << body.name << " moments " << moments.transpose();
  }
}

TEST_P(BundledModelTest, JointsHaveFiniteLimits) {
  for (const Body& body : model_.bodies) {
    if (body.joint_type != JointType::kRevolute) continue;
    const JointLimits& limits = body.limits;
    EXPECT_TRUE(std::isfinite(limits.lower) && std::isfinite(limits.upper)) << body.joint_name;
    EXPECT_LT(limits.lower, limits.upper) << body.joint_name;
    EXPECT_GT(limits.velocity, 0.0) << body.joint_name;
    EXPECT_TRUE(std::isfinite(limits.velocity)) << body.joint_name;
    EXPECT_GT(limits.effort, 0.0) << body.joint_name;
    EXPECT_TRUE(std::isfinite(limits.effort)) << body.joint_name;
  }
}

TEST_P(BundledModelTest, NominalStateIsWithinJointLimits) {
  ASSERT_EQ(state_.q.size(), model_.nq);
  for (const Body& body : model_.bodies) {
    if (body.idx_q < 0 || body.joint_type != JointType::kRevolute) continue;
    EXPECT_GE(state_.q[body.idx_q], body.limits.lower) << body.joint_name;
    EXPECT_LE(state_.q[body.idx_q], body.limits.upper) << body.joint_name;
  }
}

TEST_P(BundledModelTest, NominalStateStandsOnTheGroundWithCenterOfMassOverSupport) {
  KinematicsData data(model_);
  ForwardKinematics(model_, data, state_.q);
  CenterOfMass(model_, data);
  std::vector<Eigen::Vector2d> support;
  for (const std::string& name : GetParam().ground_frames) {
    const Eigen::Vector3d p_WF = FramePose(model_, data, model_.GetFrame(name)).translation();
    EXPECT_NEAR(p_WF.z(), 0.0, 1e-6) << name;
    support.push_back(p_WF.head<2>());
  }
  const std::vector<Eigen::Vector2d> hull = ConvexHull(support);
  ASSERT_GE(hull.size(), 3u);
  // At least 1 cm inside the support polygon: a physical margin, not a numerical one.
  EXPECT_GT(DistanceInside(hull, data.p_WCm.head<2>()), 0.01) << "CoM " << data.p_WCm.transpose();
  // Left-right symmetric models in a symmetric posture: the CoM is on the sagittal plane.
  EXPECT_NEAR(data.p_WCm.y(), 0.0, 1e-9);
  EXPECT_GT(data.p_WCm.z(), 0.0);
}

TEST_P(BundledModelTest, NominalStateIsAboveGroundAndFreeOfSelfCollision) {
  KinematicsData data(model_);
  ForwardKinematics(model_, data, state_.q);
  struct Placed {
    int body;
    std::string name;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  std::vector<Placed> placed;
  for (int b = 0; b < model_.num_bodies(); ++b) {
    for (const CollisionGeometry& geometry : model_.bodies[b].collisions) {
      const Eigen::Isometry3d X_WG = data.X_WB[b] * geometry.X_BG;
      // Nothing below the ground; only the feet touch it.
      EXPECT_GT(LowestPointZ(geometry, X_WG), -1e-9) << geometry.name;
      placed.push_back({b, geometry.name, MakeFclObject(geometry, X_WG)});
      ASSERT_NE(placed.back().object, nullptr) << geometry.name;
    }
  }
  // Shapes of bodies that are not parent and child (adjacent bodies overlap at their joint by
  // design) keep at least 2 mm apart.
  for (size_t i = 0; i < placed.size(); ++i) {
    for (size_t j = i + 1; j < placed.size(); ++j) {
      const int a = placed[i].body;
      const int b = placed[j].body;
      if (a == b || model_.bodies[a].parent == b || model_.bodies[b].parent == a) continue;
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(placed[i].object.get(), placed[j].object.get(), request, result);
      EXPECT_GT(result.min_distance, 0.002) << placed[i].name << " vs " << placed[j].name;
    }
  }
}

// wbp's loader + forward kinematics + CoM against the independent forward kinematics of
// models/tools/generate_models.py (pure Python, straight from the URDF tables), for the nominal
// state and three random states with random base orientations.
TEST_P(BundledModelTest, MatchesGeneratorKinematicsReference) {
  const std::string reference_path =
      SourcePath("tests/models/" + GetParam().name + "_kinematics_reference.json");
  const nlohmann::json reference = nlohmann::json::parse(ReadFile(reference_path));
  ASSERT_EQ(reference.at("model").get<std::string>(), model_.name);
  KinematicsData data(model_);
  int cases = 0;
  for (const nlohmann::json& test_case : reference.at("cases")) {
    const std::string name = test_case.at("name").get<std::string>();
    const RobotState state =
        ParseRobotStateJson(model_, test_case.at("state").dump(), reference_path + ": " + name);
    ForwardKinematics(model_, data, state.q);
    CenterOfMass(model_, data);
    const std::vector<double> com = test_case.at("com").get<std::vector<double>>();
    EXPECT_LT((data.p_WCm - Eigen::Vector3d(com[0], com[1], com[2])).norm(), 1e-12) << name;
    int frames = 0;
    for (const auto& [frame_name, pose] : test_case.at("frames").items()) {
      const int frame = model_.GetFrame(frame_name);
      const std::vector<double> p = pose.at("position").get<std::vector<double>>();
      const std::vector<std::vector<double>> R =
          pose.at("rotation").get<std::vector<std::vector<double>>>();
      Eigen::Matrix3d R_WF;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) R_WF(i, j) = R[i][j];
      }
      EXPECT_LT(
          (FramePose(model_, data, frame).translation() - Eigen::Vector3d(p[0], p[1], p[2])).norm(),
          1e-12)
          << name << ": " << frame_name;
      EXPECT_LT((FramePose(model_, data, frame).linear() - R_WF).norm(), 1e-12)
          << name << ": " << frame_name;
      ++frames;
    }
    // Every frame of the model is in the reference (bodies, merged links, frames YAML).
    EXPECT_EQ(frames, model_.num_frames()) << name;
    ++cases;
  }
  EXPECT_EQ(cases, 4);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModelTest,
                         ::testing::Values(QuadrupedSpec(), HumanoidSpec()),
                         [](const ::testing::TestParamInfo<BundledModelSpec>& param_info) {
                           return param_info.param.name;
                         });

TEST(BundledHumanoid, SolesAreFlatAndCameraLooksForwardInNominalState) {
  const BundledModelSpec spec = HumanoidSpec();
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModel(SourcePath(spec.urdf), UrdfLoadOptions{}, &warnings);
  const RobotState state = ParseRobotStateJson(model, ReadFile(SourcePath(spec.state)), spec.state);
  KinematicsData data(model);
  ForwardKinematics(model, data, state.q);
  for (const char* sole : {"l_foot_sole", "r_foot_sole"}) {
    const Eigen::Matrix3d R_WS = FramePose(model, data, model.GetFrame(sole)).linear();
    EXPECT_LT((R_WS - Eigen::Matrix3d::Identity()).norm(), 1e-9) << sole;
  }
  // The camera is an optical frame: z forward, x right, y down (see docs/models.md).
  const Eigen::Matrix3d R_WC = FramePose(model, data, model.GetFrame("head_camera")).linear();
  EXPECT_LT((R_WC.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((R_WC.col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-9);
  EXPECT_LT((R_WC.col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  // The sole centre is the middle of its four corners.
  for (const char* side : {"l", "r"}) {
    const std::string foot = std::string(side) + "_foot_";
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const char* corner : {"toe_left", "toe_right", "heel_left", "heel_right"}) {
      mean += 0.25 * FramePose(model, data, model.GetFrame(foot + corner)).translation();
    }
    EXPECT_LT((mean - FramePose(model, data, model.GetFrame(foot + "sole")).translation()).norm(),
              1e-9);
  }
}

TEST(BundledHumanoid, HasAtlasJointNames) {
  const Model model = LoadUrdfModel(SourcePath(HumanoidSpec().urdf), UrdfLoadOptions{}, nullptr);
  std::vector<std::string> joints = {"back_bkz", "back_bky", "back_bkx", "neck_ry"};
  for (const char* side : {"l", "r"}) {
    for (const char* j :
         {"leg_hpz", "leg_hpx", "leg_hpy", "leg_kny", "leg_aky", "leg_akx", "arm_shz", "arm_shx",
          "arm_ely", "arm_elx", "arm_wry", "arm_wrx", "arm_wry2"}) {
      joints.push_back(std::string(side) + "_" + j);
    }
  }
  EXPECT_EQ(joints.size(), 30u);
  for (const std::string& joint : joints) {
    EXPECT_TRUE(model.FindJoint(joint).has_value()) << "missing joint " << joint;
  }
}

TEST(BundledQuadruped, FeetAreSpheresAndContactsAtTheirBottom) {
  const Model model = LoadUrdfModel(SourcePath(QuadrupedSpec().urdf), UrdfLoadOptions{}, nullptr);
  for (const std::string& leg : QuadrupedLegs()) {
    const Frame& foot = model.frames[model.GetFrame(leg + "_foot")];
    const Frame& contact = model.frames[model.GetFrame(leg + "_foot_contact")];
    ASSERT_EQ(foot.body, contact.body);
    const Body& lower_leg = model.bodies[foot.body];
    EXPECT_EQ(lower_leg.name, leg + "_lower_leg");
    bool found_sphere = false;
    for (const CollisionGeometry& geometry : lower_leg.collisions) {
      if (geometry.type != CollisionGeometry::Type::kSphere) continue;
      found_sphere = true;
      // The contact point is on the sphere's surface, straight below its centre (foot axes).
      const Eigen::Vector3d p_GC = geometry.X_BG.inverse() * contact.X_BF.translation();
      EXPECT_NEAR(p_GC.norm(), geometry.radius, 1e-12) << leg;
      EXPECT_LT((foot.X_BF.translation() - geometry.X_BG.translation()).norm(), 1e-12) << leg;
    }
    EXPECT_TRUE(found_sphere) << leg;
  }
}

}  // namespace
}  // namespace wbp
