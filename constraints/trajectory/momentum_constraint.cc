#include "constraints/trajectory/momentum_constraint.h"

#include <stdexcept>

#include "constraints/posture_kinematics.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "constraints/trajectory/trajectory_support.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {
namespace {

constexpr int kQ = 0, kV = 1, kCom = 2, kAngularMomentum = 3;

const std::shared_ptr<const Model>& CheckedModel(const std::shared_ptr<const Model>& model,
                                                 const std::string& name) {
  if (!model) throw std::invalid_argument(name + ": null model");
  if (!model->floating_base) throw std::invalid_argument(name + ": needs a floating base");
  return model;
}

}  // namespace

/// Per-binding workspace: the momentum kinematics and the derivative scratch.
struct MomentumConstraint::Data : TermData {
  explicit Data(const Model& model)
      : kinematics(model),
        J_tangent(Eigen::MatrixXd::Zero(6, model.nv)),
        J_raw(Eigen::MatrixXd::Zero(6, model.nq)),
        H_com(Eigen::MatrixXd::Zero(model.nv, model.nv)),
        H_qq(Eigen::MatrixXd::Zero(model.nv, model.nv)),
        H_qv(Eigen::MatrixXd::Zero(model.nv, model.nv)),
        gradient(Eigen::VectorXd::Zero(model.nv)),
        HG(Eigen::MatrixXd::Zero(model.nv, model.nq)),
        H_raw(Eigen::MatrixXd::Zero(model.nq, model.nq)),
        H_vq_raw(Eigen::MatrixXd::Zero(model.nq, model.nv)) {}
  KinematicsData kinematics;
  Eigen::MatrixXd J_tangent;          // 6 x nv
  Eigen::MatrixXd J_raw;              // 6 x nq
  Eigen::MatrixXd H_com, H_qq, H_qv;  // nv x nv
  Eigen::VectorXd gradient;           // nv
  Eigen::MatrixXd HG;                 // nv x nq
  Eigen::MatrixXd H_raw;              // nq x nq
  Eigen::MatrixXd H_vq_raw;           // nq x nv
};

MomentumConstraint::MomentumConstraint(std::string name, std::shared_ptr<const Model> model)
    : ConstraintBlock(std::move(name)),
      model_(CheckedModel(model, this->name())),
      weight_(TrajectoryWeight(*model_, this->name())) {}

std::vector<int> MomentumConstraint::block_sizes() const { return {model_->nq, model_->nv, 3, 3}; }

std::string MomentumConstraint::row_name(int row) const {
  static const char* names[] = {
      "com_x", "com_y", "com_z", "angular_momentum_x", "angular_momentum_y", "angular_momentum_z"};
  if (row < 0 || row >= 6) return ConstraintBlock::row_name(row);
  return name() + "[" + names[row] + "]";
}

std::vector<SharedInput> MomentumConstraint::shared_inputs() const {
  return {SharedInput::Of<PostureKinematics>({kQ})};
}

std::unique_ptr<TermData> MomentumConstraint::CreateData() const {
  return std::make_unique<Data>(*model_);
}

std::vector<SparsityPattern> MomentumConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(4);
  patterns[kQ] = SparsityPattern::Dense(6, model_->nq);
  patterns[kV].AddDense(3, model_->nv, 3, 0);
  for (int i = 0; i < 3; ++i) {
    patterns[kCom].Add(i, i);
    patterns[kAngularMomentum].Add(3 + i, i);
  }
  return patterns;
}

void MomentumConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                  const BlockOutputs* jacobian) const {
  const Model& model = *model_;
  const PostureKinematics& posture = x.shared<PostureKinematics>(0);
  Data& data = x.data<Data>();
  const Eigen::Map<const Eigen::VectorXd> v = x[kV];
  KinematicsData& kin = data.kinematics;
  ForwardKinematics(model, kin, posture.q());
  g.head<3>() = Eigen::Vector3d(x[kCom]) - posture.data().p_WCm;
  if (!jacobian) {
    CentroidalMomentumMatrix(model, kin);
    g.tail<3>().noalias() = -kin.A.bottomRows<3>() * v;
    g.tail<3>() += Eigen::Vector3d(x[kAngularMomentum]);
    g.tail<3>() /= weight_;
    return;
  }
  CentroidalMomentumDerivatives(model, kin, v);
  g.tail<3>() = (Eigen::Vector3d(x[kAngularMomentum]) - kin.h.tail<3>()) / weight_;
  data.J_tangent.topRows<3>() = -posture.data().J_com;
  data.J_tangent.bottomRows<3>() = -kin.dh_dq.bottomRows<3>() / weight_;
  TangentToRawJacobian(data.J_tangent, posture.tangent_map(), data.J_raw);
  (*jacobian).Dense(kQ, 6, model.nq) = data.J_raw;
  (*jacobian).Dense(kV, 3, model.nv) = -kin.A.bottomRows<3>() / weight_;
  auto com = (*jacobian)[kCom];
  auto momentum = (*jacobian)[kAngularMomentum];
  for (int i = 0; i < 3; ++i) {
    com[i] = 1.0;
    momentum[i] = 1.0 / weight_;
  }
}

std::vector<HessianBlockPattern> MomentumConstraint::hessian_structure() const {
  HessianBlockPattern qq, vq;
  qq.pattern = SparsityPattern::LowerTriangle(model_->nq);
  vq.block_a = kV;
  vq.block_b = kQ;
  vq.pattern = SparsityPattern::Dense(model_->nv, model_->nq);
  return {qq, vq};
}

void MomentumConstraint::EvaluateHessian(const TermContext& x,
                                         const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                         const BlockOutputs& hessian) const {
  const Model& model = *model_;
  const PostureKinematics& posture = x.shared<PostureKinematics>(0);
  Data& data = x.data<Data>();
  const Eigen::Map<const Eigen::VectorXd> v = x[kV];
  KinematicsData& kin = data.kinematics;
  ForwardKinematics(model, kin, posture.q());
  CentroidalMomentumDerivatives(model, kin, v);
  // Tangent Hessians of lambda . g: -lambda_r . com(q) - lambda_L . A_ang(q) v / W_g.
  CenterOfMassHessian(model, posture.data(), -lambda.head<3>(), data.H_com);
  Vector6d weights;
  weights.head<3>().setZero();
  weights.tail<3>() = -lambda.tail<3>() / weight_;
  CentroidalMomentumHessians(model, kin, weights, data.H_qq, data.H_qv);
  data.H_qq += data.H_com;
  data.J_tangent.topRows<3>() = -posture.data().J_com;
  data.J_tangent.bottomRows<3>() = -kin.dh_dq.bottomRows<3>() / weight_;
  data.gradient.noalias() = data.J_tangent.transpose() * lambda;
  TangentToRawHessian(model, data.H_qq, data.gradient, posture.q(), posture.tangent_map(), data.HG,
                      data.H_raw);
  auto qq = hessian[0];
  int k = 0;
  for (int r = 0; r < model.nq; ++r)
    for (int c = 0; c <= r; ++c) qq[k++] = data.H_raw(r, c);
  // d2 / dv_i dq_j = (G' H_qv)(j, i): no chart curvature in the mixed block.
  data.H_vq_raw.noalias() = posture.tangent_map().transpose() * data.H_qv;
  hessian.Dense(1, model.nv, model.nq) = data.H_vq_raw.transpose();
}

ConstraintType MomentumConstraintType() {
  ConstraintType type;
  type.name = "momentum";
  type.summary =
      "the knot's CoM and angular momentum are those of its q and v (trajectory; m, m s)";
  type.example_yaml = R"(type: momentum
name: momentum
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    reader.CheckNoUnknownFields();
    namespace roles = trajectory_roles;
    for (const Knot& knot : knots.knots) {
      const std::vector<BlockId> blocks = {TrajectoryBlock(reader, knot, roles::kQ),
                                           TrajectoryBlock(reader, knot, roles::kV),
                                           TrajectoryBlock(reader, knot, roles::kCom),
                                           TrajectoryBlock(reader, knot, roles::kAngularMomentum)};
      problem.AddConstraint(std::make_shared<MomentumConstraint>(
                                KnotEntryName(reader.entry_name(), knot.index), context.model),
                            blocks);
    }
  };
  return type;
}

}  // namespace wbp
