// The sagittal mirror of states and the measured mirror-symmetry defect: zero (rounding) for the
// bundled models under their gaits' joint maps, and the size of the asymmetry for a model whose
// left and right links differ (one inertial origin moved, as in real URDFs such as Solo 12's).
#include "core/kinematics/mirror_symmetry.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kSource = WBP_SOURCE_DIR;

using Pairs = std::vector<std::pair<std::string, std::pair<std::string, double>>>;

SagittalMirror MirrorOf(const Model& model, const Pairs& pairs) {
  SagittalMirror mirror;
  for (const auto& [a, b_sign] : pairs) {
    const int body_a = *model.FindJoint(a), body_b = *model.FindJoint(b_sign.first);
    mirror.partner[body_a] = {body_b, b_sign.second};
    mirror.partner[body_b] = {body_a, b_sign.second};
  }
  return mirror;
}

// The bundled quadruped's map (examples/plans/quadruped_walking_trot.yaml).
const Pairs kQuadrupedPairs = {{"front_left_hip_roll", {"front_right_hip_roll", -1}},
                               {"front_left_hip_pitch", {"front_right_hip_pitch", 1}},
                               {"front_left_knee", {"front_right_knee", 1}},
                               {"hind_left_hip_roll", {"hind_right_hip_roll", -1}},
                               {"hind_left_hip_pitch", {"hind_right_hip_pitch", 1}},
                               {"hind_left_knee", {"hind_right_knee", 1}}};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MirrorSymmetry, MirrorStateIsAnInvolutionAndReflectsTheBase) {
  const Model model = LoadUrdfModel(kSource + "/models/quadruped/quadruped.urdf");
  const SagittalMirror mirror = MirrorOf(model, kQuadrupedPairs);
  Eigen::VectorXd q = model.NeutralConfiguration(), v = Eigen::VectorXd::LinSpaced(model.nv, -1, 1);
  q.head<3>() << 0.3, -0.2, 0.25;
  q.segment<4>(3) = Eigen::Vector4d(0.9, 0.1, -0.2, 0.3).normalized();
  for (int i = 7; i < model.nq; ++i) q[i] = 0.05 * i;
  Eigen::VectorXd q_m, v_m, q_mm, v_mm;
  MirrorState(model, mirror, q, v, &q_m, &v_m);
  EXPECT_EQ(q_m.head<7>(),
            (Eigen::VectorXd(7) << 0.3, 0.2, 0.25, q[3], -q[4], q[5], -q[6]).finished());
  EXPECT_EQ(v_m.head<6>(),
            (Eigen::VectorXd(6) << -v[0], v[1], -v[2], v[3], -v[4], v[5]).finished());
  const Body& fl_roll = model.bodies[*model.FindJoint("front_left_hip_roll")];
  const Body& fr_roll = model.bodies[*model.FindJoint("front_right_hip_roll")];
  EXPECT_EQ(q_m[fl_roll.idx_q], -q[fr_roll.idx_q]);
  EXPECT_EQ(v_m[fr_roll.idx_v], -v[fl_roll.idx_v]);
  MirrorState(model, mirror, q_m, v_m, &q_mm, &v_mm);
  EXPECT_EQ(q_mm, q);
  EXPECT_EQ(v_mm, v);
}

TEST(MirrorSymmetry, BundledModelsAreSymmetricUnderTheirGaitsMaps) {
  const Model quadruped = LoadUrdfModel(kSource + "/models/quadruped/quadruped.urdf");
  MirrorSymmetryDefect defect =
      MeasureMirrorSymmetryDefect(quadruped, MirrorOf(quadruped, kQuadrupedPairs));
  EXPECT_TRUE(defect.symmetric());
  EXPECT_LT(defect.com, 1e-14);
  EXPECT_GT(defect.angular_momentum_scale, 1e-3);  // the states move the model
  EXPECT_LT(defect.angular_momentum, 1e-12 * defect.angular_momentum_scale);

  // The humanoid's map (examples/plans/humanoid_run.yaml).
  const Model humanoid = LoadUrdfModel(kSource + "/models/humanoid/humanoid.urdf");
  const Pairs humanoid_pairs = {{"l_leg_hpz", {"r_leg_hpz", -1}},  {"l_leg_hpx", {"r_leg_hpx", -1}},
                                {"l_leg_hpy", {"r_leg_hpy", 1}},   {"l_leg_kny", {"r_leg_kny", 1}},
                                {"l_leg_aky", {"r_leg_aky", 1}},   {"l_leg_akx", {"r_leg_akx", -1}},
                                {"l_arm_shz", {"r_arm_shz", -1}},  {"l_arm_shx", {"r_arm_shx", -1}},
                                {"l_arm_ely", {"r_arm_ely", 1}},   {"l_arm_elx", {"r_arm_elx", -1}},
                                {"l_arm_wry", {"r_arm_wry", 1}},   {"l_arm_wrx", {"r_arm_wrx", -1}},
                                {"l_arm_wry2", {"r_arm_wry2", 1}}, {"back_bkz", {"back_bkz", -1}},
                                {"back_bkx", {"back_bkx", -1}}};
  defect = MeasureMirrorSymmetryDefect(humanoid, MirrorOf(humanoid, humanoid_pairs));
  EXPECT_TRUE(defect.symmetric()) << defect.com << " m, " << defect.angular_momentum;
  EXPECT_LT(defect.com, 1e-14);
}

TEST(MirrorSymmetry, AWrongMapIsNotASymmetry) {
  const Model model = LoadUrdfModel(kSource + "/models/quadruped/quadruped.urdf");
  Pairs pairs = kQuadrupedPairs;
  pairs.pop_back();  // the hind knees left to themselves
  const MirrorSymmetryDefect defect = MeasureMirrorSymmetryDefect(model, MirrorOf(model, pairs));
  EXPECT_FALSE(defect.symmetric());
  EXPECT_GT(defect.com, 1e-4);
}

// One upper leg's inertial origin 10 um forward of its partner's mirror image (Solo 12's URDF
// has +-1.377e-5 m where a mirror needs equal values): a defect of the CoM well above rounding
// and below the offset itself (the leg is a small part of the mass).
TEST(MirrorSymmetry, OneLinkOffByTenMicrometresIsMeasured) {
  std::string urdf = ReadFile(kSource + "/models/quadruped/quadruped.urdf");
  const std::string link = "<link name=\"front_left_upper_leg\">";
  const std::string origin = "<origin xyz=\"0 0 -0.04\" rpy=\"0 0 0\"/>";
  const std::size_t at = urdf.find(origin, urdf.find(link));
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, origin.size(), "<origin xyz=\"1e-5 0 -0.04\" rpy=\"0 0 0\"/>");
  const Model model = LoadUrdfModelFromString(urdf, "off.urdf", kSource + "/models/quadruped");
  const MirrorSymmetryDefect defect =
      MeasureMirrorSymmetryDefect(model, MirrorOf(model, kQuadrupedPairs));
  EXPECT_FALSE(defect.symmetric());
  // The leg's 0.12 kg moved by d = 1e-5 m (in its own axes) moves the CoM by e = d 0.12 / mass.
  // The defect is that leg's offset in the mirrored posture minus the mirror of its offset in
  // the original one, (0.12 / mass) (R' d - M R d): at most 2 e whatever the rotations, and far
  // from 0 unless the two rotations agree (7.6e-7 m measured, e = 4.8e-7 m).
  const double e = 1e-5 * 0.12 / model.total_mass;
  EXPECT_GT(defect.com, 0.5 * e);
  EXPECT_LE(defect.com, 2.0 * e * (1.0 + 1e-9));
  EXPECT_GT(defect.angular_momentum, 1e-9 * defect.angular_momentum_scale);
}

}  // namespace
}  // namespace wbp
