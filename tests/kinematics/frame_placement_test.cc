// Frames are placed on demand (FramePose), not by ForwardKinematics. These tests read every
// frame of the programmatic, bundled and shared models after a sequence of configurations on one
// KinematicsData, and compare against a placement computed independently here from the URDF
// joint transforms, so a frame read stale (from an earlier q) or never placed fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/model/urdf_loader.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

// Body poses composed from the model's joint data with Eigen's own transforms, independently of
// ForwardKinematics.
std::vector<Eigen::Isometry3d> IndependentBodyPoses(const Model& model, const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> X_WB(model.num_bodies());
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[b];
    Eigen::Isometry3d X_PB = body.X_PB0;
    switch (body.joint_type) {
      case JointType::kFloating:
        X_PB = Eigen::Translation3d(q.segment<3>(body.idx_q)) *
               Eigen::Quaterniond(q[body.idx_q + 3], q[body.idx_q + 4], q[body.idx_q + 5],
                                  q[body.idx_q + 6])
                   .normalized();
        break;
      case JointType::kRevolute:  // JointPosition: a mimic joint follows its source
        X_PB.rotate(Eigen::AngleAxisd(model.JointPosition(b, q), body.axis_B));
        break;
      case JointType::kPrismatic:
        X_PB.translate(body.axis_B * model.JointPosition(b, q));
        break;
      case JointType::kFixed:
        break;
    }
    X_WB[b] = body.parent >= 0 ? X_WB[body.parent] * X_PB : X_PB;
  }
  return X_WB;
}

// Runs ForwardKinematics at several random configurations on one data object and checks, after
// each, every frame pose and one frame Jacobian per frame against independent values.
void ExpectFramesPlacedOnDemand(const Model& model, const std::string& label) {
  ASSERT_GT(model.num_frames(), model.num_bodies()) << label << ": no frames beyond the bodies";
  KinematicsData data(model);
  Matrix6Xd J(6, model.nv), J_fresh(6, model.nv);
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Eigen::VectorXd q = RandomConfiguration(model, seed);
    ForwardKinematics(model, data, q);
    const std::vector<Eigen::Isometry3d> X_WB = IndependentBodyPoses(model, q);
    double worst = 0.0;
    for (int f = 0; f < model.num_frames(); ++f) {
      const Frame& frame = model.frames[f];
      const Eigen::Isometry3d expected = X_WB[frame.body] * frame.X_BF;
      const double error = (FramePose(model, data, f).matrix() - expected.matrix()).norm();
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-12) << label << ": frame " << frame.name << " at seed " << seed;
    }
    // A frame Jacobian on the reused data equals one on data that only ever saw this q.
    KinematicsData fresh(model);
    ForwardKinematics(model, fresh, q);
    for (int f = 0; f < model.num_frames(); ++f) {
      FrameJacobian(model, data, f, JacobianFrame::kLocal, J);
      FrameJacobian(model, fresh, f, JacobianFrame::kLocal, J_fresh);
      EXPECT_EQ((J - J_fresh).cwiseAbs().maxCoeff(), 0.0) << label << ": " << model.frames[f].name;
    }
    ::testing::Test::RecordProperty(label + "_worst_seed_" + std::to_string(seed),
                                    std::to_string(worst));
  }
}

TEST(FramePlacement, ProgrammaticModels) {
  ExpectFramesPlacedOnDemand(testing::MakeFloatingTree(), "floating_tree");
  ExpectFramesPlacedOnDemand(testing::MakeFixedChain(), "fixed_chain");
}

TEST(FramePlacement, BundledModels) {
  const std::string source = WBP_SOURCE_DIR;
  for (const char* name : {"humanoid", "quadruped"}) {
    std::vector<std::string> warnings;
    const Model model = LoadUrdfModel(source + "/models/" + name + "/" + name + ".urdf",
                                      UrdfLoadOptions(), &warnings);
    ExpectFramesPlacedOnDemand(model, name);
  }
}

TEST(FramePlacement, SharedModels) {
  const std::string shared = WBP_SHARED_DIR;
  struct Source {
    const char* label;
    const char* urdf;
    bool floating;
  };
  const Source sources[] = {{"solo12", "solo12/robots/solo12.urdf", true},
                            {"hyq", "hyq/robots/hyq_no_sensors.urdf", true},
                            {"panda", "panda/urdf/panda.urdf", false}};
  if (!std::filesystem::exists(shared + "/models")) {
    GTEST_SKIP() << "shared models not found at " << shared << "/models (WBP_SHARED_DIR)";
  }
  for (const Source& s : sources) {
    UrdfLoadOptions options;
    options.floating_base = s.floating;
    std::vector<std::string> warnings;  // unresolved package:// meshes are fine here
    const Model model = LoadUrdfModel(shared + "/models/" + s.urdf, options, &warnings);
    ExpectFramesPlacedOnDemand(model, s.label);
  }
}

TEST(FramePlacement, ManyUserFrames) {
  // Frames beyond the URDF's (cameras, sensors): each is placed where it is read.
  Model model = testing::MakeFloatingTree();
  for (int i = 0; i < 60; ++i) {
    Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
    X_BF.rotate(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1.0, 0.5 * i, -0.3).normalized()));
    X_BF.translation() << 0.01 * i, -0.02, 0.03 * (i % 7);
    model.AddFrame("extra_" + std::to_string(i), i % model.num_bodies(), X_BF);
  }
  ExpectFramesPlacedOnDemand(model, "floating_tree_with_60_frames");
}

TEST(FramePlacement, RejectsAnOutOfRangeFrame) {
  const Model model = testing::MakeFixedChain();
  KinematicsData data(model);
  ForwardKinematics(model, data, RandomConfiguration(model, 3));
  EXPECT_THROW(FramePose(model, data, model.num_frames()), std::invalid_argument);
  EXPECT_THROW(FramePose(model, data, -1), std::invalid_argument);
}

}  // namespace
}  // namespace wbp
