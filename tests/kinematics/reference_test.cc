// Reference values from Pinocchio 4.1.0 (../shared/reference/*_kinematics.json) on real robot
// URDFs loaded by LoadUrdfModel: total mass, CoM, every listed frame pose, the centroidal
// momentum matrix A and h = A v, all to 1e-9. Also checks dh/dq by finite differences on the
// same models, and the second-order terms by second differences. Joints are mapped by name and the
// base columns permuted to our v convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"
#include "core/model/urdf_loader.h"
#include "tests/kinematics/test_models.h"

namespace wbp {
namespace {

constexpr double kTolerance = 1e-9;

Eigen::MatrixXd ToMatrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j].get<double>();
  }
  return m;
}

Eigen::VectorXd ToVector(const nlohmann::json& values) {
  Eigen::VectorXd v(values.size());
  for (size_t i = 0; i < values.size(); ++i) v[i] = values[i].get<double>();
  return v;
}

double ScaledError(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& reference) {
  return ((ours - reference).cwiseAbs().array() / reference.cwiseAbs().array().max(1.0)).maxCoeff();
}

struct Reference {
  nlohmann::json json;
  Model model;
  // For each of our v coordinates, the column of the reference's v (and A) holding it.
  std::vector<int> reference_v_index;
  std::vector<int> reference_q_index;  // same for q (the quaternion handled separately)
};

// Loads ../shared/reference/<robot>_kinematics.json and the URDF it names; returns false (and
// sets *why) if the shared folder is absent.
bool LoadReference(const std::string& robot, const std::string& urdf, bool floating, Reference* ref,
                   std::string* why) {
  const std::string shared = WBP_SHARED_DIR;
  const std::string json_path = shared + "/reference/" + robot + "_kinematics.json";
  std::ifstream in(json_path);
  if (!in) {
    *why = "reference file " + json_path + " not found (WBP_SHARED_DIR = " + shared + ")";
    return false;
  }
  in >> ref->json;
  UrdfLoadOptions options;
  options.floating_base = floating;
  // The reference files were made with every joint independent (Panda's second finger too).
  options.independent_mimic_joints = true;
  std::vector<std::string> warnings;  // unresolved package:// meshes are fine here
  ref->model = LoadUrdfModel(shared + "/models/" + urdf, options, &warnings);
  const Model& model = ref->model;
  ref->reference_v_index.assign(model.nv, -1);
  ref->reference_q_index.assign(model.nq, -1);
  const int base_q = floating ? 7 : 0, base_v = floating ? 6 : 0;
  if (floating) {
    for (int k = 0; k < 3; ++k) {
      ref->reference_q_index[k] = k;      // position
      ref->reference_v_index[k] = 3 + k;  // our w_B is their angular block
      ref->reference_v_index[3 + k] = k;  // our v_B is their linear block
    }
    ref->reference_q_index[3] = 6;  // qw (theirs is scalar last)
    for (int k = 0; k < 3; ++k) ref->reference_q_index[4 + k] = 3 + k;
  }
  const auto& names = ref->json["joint_names"];
  for (size_t k = 0; k < names.size(); ++k) {
    const auto body = model.FindJoint(names[k].get<std::string>());
    if (!body) {
      *why = "joint " + names[k].get<std::string>() + " of the reference not in the model";
      return false;
    }
    ref->reference_q_index[model.bodies[*body].idx_q] = base_q + static_cast<int>(k);
    ref->reference_v_index[model.bodies[*body].idx_v] = base_v + static_cast<int>(k);
  }
  return true;
}

void CheckAgainstPinocchio(const std::string& robot, const std::string& urdf, bool floating) {
  Reference ref;
  std::string why;
  if (!LoadReference(robot, urdf, floating, &ref, &why)) GTEST_SKIP() << why;
  const Model& model = ref.model;
  ASSERT_EQ(model.nq, ref.json["nq"].get<int>());
  ASSERT_EQ(model.nv, ref.json["nv"].get<int>());
  for (int i = 0; i < model.nq; ++i) ASSERT_GE(ref.reference_q_index[i], 0) << model.q_names[i];
  for (int i = 0; i < model.nv; ++i) ASSERT_GE(ref.reference_v_index[i], 0) << model.v_names[i];
  const double reference_mass = ref.json["total_mass"].get<double>();
  EXPECT_NEAR(model.total_mass, reference_mass, kTolerance * reference_mass) << robot;

  KinematicsData data(model);
  double worst_com = 0, worst_frame = 0, worst_A = 0, worst_h = 0;
  for (const auto& config : ref.json["configurations"]) {
    const Eigen::VectorXd q_ref = ToVector(config["q"]);
    const Eigen::VectorXd v_ref = ToVector(config["v"]);
    Eigen::VectorXd q(model.nq), v(model.nv);
    for (int i = 0; i < model.nq; ++i) q[i] = q_ref[ref.reference_q_index[i]];
    for (int i = 0; i < model.nv; ++i) v[i] = v_ref[ref.reference_v_index[i]];
    const std::string where =
        robot + " configuration " + std::to_string(config["index"].get<int>());

    ForwardKinematics(model, data, q);
    CentroidalMomentumDerivatives(model, data, v);
    worst_com = std::max(worst_com, ScaledError(data.p_WCm, ToVector(config["com"])));
    EXPECT_LT(ScaledError(data.p_WCm, ToVector(config["com"])), kTolerance) << where;
    for (const auto& [name, pose] : config["frames"].items()) {
      const auto f = model.FindFrame(name);
      ASSERT_TRUE(f.has_value()) << where << ": frame " << name << " not in the model";
      worst_frame =
          std::max({worst_frame,
                    ScaledError(FramePose(model, data, *f).translation(), ToVector(pose["p_W"])),
                    ScaledError(FramePose(model, data, *f).linear(), ToMatrix(pose["R_W"]))});
      EXPECT_LT(ScaledError(FramePose(model, data, *f).translation(), ToVector(pose["p_W"])),
                kTolerance)
          << where << " frame " << name;
      EXPECT_LT(ScaledError(FramePose(model, data, *f).linear(), ToMatrix(pose["R_W"])), kTolerance)
          << where << " frame " << name;
    }
    const Eigen::MatrixXd A_ref = ToMatrix(config["A_pinocchio"]);
    Eigen::MatrixXd A_ref_ours(6, model.nv);
    for (int i = 0; i < model.nv; ++i) A_ref_ours.col(i) = A_ref.col(ref.reference_v_index[i]);
    EXPECT_LT(ScaledError(data.A, A_ref_ours), kTolerance) << where << "\nours\n"
                                                           << data.A << "\npinocchio\n"
                                                           << A_ref_ours;
    EXPECT_LT(ScaledError(data.h, ToVector(config["h_pinocchio"])), kTolerance) << where;
    worst_A = std::max(worst_A, ScaledError(data.A, A_ref_ours));
    worst_h = std::max(worst_h, ScaledError(data.h, ToVector(config["h_pinocchio"])));

    // The analytic dh/dq on a real model, against finite differences on the manifold.
    const Eigen::MatrixXd dh_fd =
        testing::TangentFiniteDifference(model, q, [&](const Eigen::VectorXd& x) {
          KinematicsData d(model);
          ForwardKinematics(model, d, x);
          CentroidalMomentumMatrix(model, d);
          return Eigen::VectorXd(d.A * v);
        });
    EXPECT_LT(testing::RelativeError(data.dh_dq, dh_fd), 1e-6) << where;
  }
  // Second order on the real model, first configuration: the centroidal momentum Hessians and
  // the position Hessian of the last listed frame against second-order central differences.
  {
    const auto& config = ref.json["configurations"][0];
    const Eigen::VectorXd q_ref = ToVector(config["q"]);
    const Eigen::VectorXd v_ref = ToVector(config["v"]);
    Eigen::VectorXd q(model.nq), v(model.nv);
    for (int i = 0; i < model.nq; ++i) q[i] = q_ref[ref.reference_q_index[i]];
    for (int i = 0; i < model.nv; ++i) v[i] = v_ref[ref.reference_v_index[i]];
    std::string last_frame;
    for (const auto& item : config["frames"].items()) last_frame = item.key();
    const int f = model.GetFrame(last_frame);
    Vector6d weights;
    weights << 0.3, -0.6, 0.9, 1.1, -0.2, 0.5;
    const Eigen::Vector3d point_weights(0.4, 1.0, -0.7);
    ForwardKinematics(model, data, q);
    CentroidalMomentumDerivatives(model, data, v);
    Eigen::MatrixXd H_qq(model.nv, model.nv), H_qv(model.nv, model.nv), H_p(model.nv, model.nv);
    CentroidalMomentumHessians(model, data, weights, H_qq, H_qv);
    PointPositionHessian(model, data, f, Eigen::Vector3d::Zero(), point_weights, H_p);
    const auto values_at = [&](const Eigen::VectorXd& delta) {
      Eigen::VectorXd x(model.nq);
      Integrate(model, q, delta, 1.0, x);
      KinematicsData d(model);
      ForwardKinematics(model, d, x);
      CentroidalMomentumMatrix(model, d);
      return Eigen::Vector2d(weights.dot(d.A * v),
                             point_weights.dot(FramePose(model, d, f).translation()));
    };
    const double step = 1e-4;
    Eigen::MatrixXd H_qq_fd(model.nv, model.nv), H_p_fd(model.nv, model.nv);
    for (int i = 0; i < model.nv; ++i) {
      for (int j = 0; j < model.nv; ++j) {
        const Eigen::VectorXd ei = Eigen::VectorXd::Unit(model.nv, i) * step;
        const Eigen::VectorXd ej = Eigen::VectorXd::Unit(model.nv, j) * step;
        const Eigen::Vector2d d2 =
            (values_at(ei + ej) - values_at(ei - ej) - values_at(-ei + ej) + values_at(-ei - ej)) /
            (4 * step * step);
        H_qq_fd(i, j) = d2[0];
        H_p_fd(i, j) = d2[1];
      }
    }
    EXPECT_LT(testing::RelativeError(H_qq, H_qq_fd), 1e-6) << robot << " momentum Hessian";
    EXPECT_LT(testing::RelativeError(H_p, H_p_fd), 1e-6) << robot << " frame " << last_frame;
  }
  std::printf("%s: largest scaled difference to Pinocchio: com %.1e, frames %.1e, A %.1e, h %.1e\n",
              robot.c_str(), worst_com, worst_frame, worst_A, worst_h);
}

TEST(PinocchioReference, Solo12) {
  CheckAgainstPinocchio("solo12", "solo12/robots/solo12.urdf", true);
}

TEST(PinocchioReference, HyQ) {
  CheckAgainstPinocchio("hyq", "hyq/robots/hyq_no_sensors.urdf", true);
}

TEST(PinocchioReference, PandaFixedBase) {
  CheckAgainstPinocchio("panda", "panda/urdf/panda.urdf", false);
}

}  // namespace
}  // namespace wbp
