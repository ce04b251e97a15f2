#pragma once
/// @file
/// The kinematics of one posture q, computed once per evaluation point and shared by every
/// constraint on that posture (one per IK problem, one per trajectory knot).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// Shared computation bound to one q block (size nq): on Update runs ForwardKinematics and
/// CenterOfMass on q, and computes the tangent map G (nv x nq, core/kinematics/configuration.h)
/// that turns tangent derivatives into raw-q derivatives. Constraints on this posture read
/// `data()` and `q()`; none recomputes kinematics. Not thread-safe: one per problem.
class PostureKinematics : public SharedComputation {
 public:
  static constexpr const char* kKind = "posture_kinematics";
  explicit PostureKinematics(std::shared_ptr<const Model> model);

  std::string kind() const override { return kKind; }
  std::vector<int> block_sizes() const override { return {model_->nq}; }
  /// Values: forward kinematics and CoM; first and second level: also the tangent map G.
  /// Forward kinematics is not re-run when only the level rises at the same q.
  void Update(const BlockValues& x, DerivativeLevel level) override;
  /// Everything (all levels), from a plain vector (tests, tools).
  void UpdateFromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q);

  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& model_ptr() const { return model_; }
  const KinematicsData& data() const { return data_; }
  /// The configuration of the last Update (raw, quaternion as given).
  const Eigen::VectorXd& q() const { return q_; }
  /// G: tangent change per raw change of q (nv x nq) at q().
  const Eigen::MatrixXd& tangent_map() const { return G_; }

 private:
  std::shared_ptr<const Model> model_;
  KinematicsData data_;
  Eigen::VectorXd q_;
  Eigen::MatrixXd G_;
  bool has_values_ = false;
  bool has_tangent_map_ = false;
};

}  // namespace wbp
