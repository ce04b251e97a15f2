#include "core/kinematics/kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/kinematics/spatial_algebra.h"

namespace wbp {
namespace {

// Size checks are cheap next to the algorithms; they turn a caller's mistake into a message.
void CheckData(const Model& model, const KinematicsData& data, const char* algorithm) {
  if (static_cast<int>(data.X_WB.size()) != model.num_bodies() ||
      data.S_W.cols() != model.nv + static_cast<int>(model.mimic_bodies.size())) {
    throw std::invalid_argument(std::string(algorithm) +
                                ": KinematicsData was not built for model '" + model.name +
                                "' (sizes differ)");
  }
}

void CheckFrame(const Model& model, int frame_index, const char* algorithm) {
  if (frame_index < 0 || frame_index >= model.num_frames()) {
    throw std::invalid_argument(std::string(algorithm) + ": frame index " +
                                std::to_string(frame_index) + " out of range [0, " +
                                std::to_string(model.num_frames()) + ") for model '" + model.name +
                                "'");
  }
}

void CheckColumns(const Model& model, Eigen::Index cols, const char* algorithm) {
  if (cols != model.nv) {
    throw std::invalid_argument(std::string(algorithm) + ": output has " + std::to_string(cols) +
                                " columns, expected nv = " + std::to_string(model.nv));
  }
}

// A welded (fixed-base) root never moves: it is left out of mass, CoM and momentum.
double MovingMass(const Model& model, int b) {
  return (b == 0 && model.bodies[0].joint_type == JointType::kFixed) ? 0.0
                                                                     : model.bodies[b].inertia.mass;
}

// Fills p_WBcm, subtree_mass, subtree_first_moment_W and p_WCm.
void ComputeSubtreeMasses(const Model& model, KinematicsData& data) {
  const int n = model.num_bodies();
  for (int b = 0; b < n; ++b) {
    const double m = MovingMass(model, b);
    data.p_WBcm.col(b) = data.X_WB[b] * model.bodies[b].inertia.p_BBcm;
    data.subtree_mass[b] = m;
    data.subtree_first_moment_W.col(b) = m * data.p_WBcm.col(b);
  }
  for (int b = n - 1; b > 0; --b) {
    const int p = model.bodies[b].parent;
    data.subtree_mass[p] += data.subtree_mass[b];
    data.subtree_first_moment_W.col(p) += data.subtree_first_moment_W.col(b);
  }
  const double total = n > 0 ? data.subtree_mass[0] : 0.0;
  data.p_WCm = total > 0.0 ? Eigen::Vector3d(data.subtree_first_moment_W.col(0) / total)
                           : Eigen::Vector3d::Zero();
}

double InverseOrZero(double x) { return x > 0.0 ? 1.0 / x : 0.0; }

// True if the model has mimic joints: their dofs (columns nv.. of S_W) then add, times their
// multiplier, to the columns of their source coordinates after the coordinates' own writes.
bool HasMimicDofs(const Model& model, const KinematicsData& data) {
  return data.num_dofs > model.nv;
}

// Index k of the coordinate axis +-e_k that `axis` is, with its sign in `sign`; -1 (and sign 1)
// for any other axis. Most URDF joints turn about a coordinate axis.
int CoordinateAxis(const Eigen::Vector3d& axis, double* sign) {
  *sign = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (axis[(k + 1) % 3] == 0.0 && axis[(k + 2) % 3] == 0.0 && std::abs(axis[k]) == 1.0) {
      *sign = axis[k];
      return k;
    }
  }
  return -1;
}

// R_out = R * Rot(axis, angle) for a unit axis and axis_W = R axis, with a cheap path for the
// coordinate axes (Rodrigues' formula otherwise). R_out must not alias R.
template <typename Rotation>
void RotateAboutAxis(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis, double angle,
                     Eigen::MatrixBase<Rotation>& R_out, Eigen::Vector3d& axis_W) {
  const double c = std::cos(angle), s = std::sin(angle);
  double sign;
  const int k = CoordinateAxis(axis, &sign);
  if (k >= 0) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const double sk = sign * s;  // rotation about +e_k or -e_k
    R_out.col(k) = R.col(k);
    R_out.col(a) = c * R.col(a) + sk * R.col(b);
    R_out.col(b) = c * R.col(b) - sk * R.col(a);
    axis_W = sign * R.col(k);
    return;
  }
  Eigen::Matrix3d rotation = (1.0 - c) * axis * axis.transpose();
  rotation.diagonal().array() += c;
  rotation += s * Skew(axis);
  R_out.noalias() = R * rotation;
  axis_W.noalias() = R * axis;
}

}  // namespace

void ForwardKinematics(const Model& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  CheckData(model, data, "ForwardKinematics");
  if (q.size() != model.nq) {
    throw std::invalid_argument("ForwardKinematics: q has size " + std::to_string(q.size()) +
                                ", expected nq = " + std::to_string(model.nq) + " for model '" +
                                model.name + "'");
  }
  const int n = model.num_bodies();
  // A 1-dof joint's position coordinate is its velocity coordinate shifted by the quaternion's
  // extra entry.
  const int q_shift = model.floating_base ? 1 : 0;
  for (int b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    // Only the linear and translation blocks are written: the last row stays [0 0 0 1].
    Eigen::Isometry3d& X_WB = data.X_WB[b];
    auto R_WB = X_WB.linear();
    auto p_WB = X_WB.translation();
    if (body.joint_type == JointType::kFloating) {
      const Eigen::Quaterniond quat(q[body.idx_q + 3], q[body.idx_q + 4], q[body.idx_q + 5],
                                    q[body.idx_q + 6]);
      R_WB = quat.normalized().toRotationMatrix();
      p_WB = q.segment<3>(body.idx_q);
      for (int k = 0; k < 3; ++k) {
        // Body-fixed columns Ad_{X_WB} e_k: rotation about the base origin, then translation.
        auto S_rotation = data.S_W.col(body.idx_v + k);
        auto S_translation = data.S_W.col(body.idx_v + 3 + k);
        S_rotation.head<3>() = R_WB.col(k);
        S_rotation.tail<3>() = p_WB.cross(R_WB.col(k));
        S_translation.head<3>().setZero();
        S_translation.tail<3>() = R_WB.col(k);
      }
      continue;
    }
    // The joint frame J before the joint's motion: X_WJ = X_WP X_PB0 (parent pose).
    Eigen::Matrix3d R_WJ;
    Eigen::Vector3d p_WJ;
    if (body.parent >= 0) {
      const Eigen::Isometry3d& X_WP = data.X_WB[body.parent];
      R_WJ.noalias() = X_WP.linear() * body.X_PB0.linear();
      p_WJ.noalias() = X_WP.linear() * body.X_PB0.translation();
      p_WJ += X_WP.translation();
    } else {
      R_WJ = body.X_PB0.linear();
      p_WJ = body.X_PB0.translation();
    }
    switch (body.joint_type) {
      case JointType::kRevolute: {
        // A mimic joint sits at multiplier q_source + offset (1 and 0 for other joints, see
        // Model::Finalize); its axis is its own dof column.
        const int dof = data.body_dof_begin[b];
        const double position =
            body.mimic_multiplier * q[data.dof_coordinate[dof] + q_shift] + body.mimic_offset;
        Eigen::Vector3d axis_W;
        RotateAboutAxis(R_WJ, body.axis_B, position, R_WB, axis_W);
        p_WB = p_WJ;
        auto S = data.S_W.col(dof);
        S.head<3>() = axis_W;
        S.tail<3>() = p_WJ.cross(axis_W);
        break;
      }
      case JointType::kPrismatic: {
        const int dof = data.body_dof_begin[b];
        const double position =
            body.mimic_multiplier * q[data.dof_coordinate[dof] + q_shift] + body.mimic_offset;
        const Eigen::Vector3d axis_W = R_WJ * body.axis_B;
        R_WB = R_WJ;
        p_WB = p_WJ + axis_W * position;
        auto S = data.S_W.col(dof);
        S.head<3>().setZero();
        S.tail<3>() = axis_W;
        break;
      }
      case JointType::kFixed:
      case JointType::kFloating:
        R_WB = R_WJ;
        p_WB = p_WJ;
        break;
    }
  }
}

namespace internal {
void ThrowFrameOutOfRange(const Model& model, int frame_index, const char* algorithm) {
  CheckFrame(model, frame_index, algorithm);
  throw std::logic_error("unreachable");  // CheckFrame threw for an out-of-range index
}
}  // namespace internal

void FrameJacobian(const Model& model, const KinematicsData& data, int frame_index,
                   JacobianFrame frame, Eigen::Ref<Matrix6Xd> J) {
  CheckFrame(model, frame_index, "FrameJacobian");
  CheckColumns(model, J.cols(), "FrameJacobian");
  J.setZero();
  const Frame& f = model.frames[frame_index];
  const Eigen::Isometry3d& X_WB = data.X_WB[f.body];
  Eigen::Vector3d p_WF = X_WB.translation();
  p_WF.noalias() += X_WB.linear() * f.X_BF.translation();
  const bool world = frame == JacobianFrame::kWorld;
  Eigen::Matrix3d R_FW = Eigen::Matrix3d::Identity();
  if (!world) R_FW.noalias() = f.X_BF.linear().transpose() * X_WB.linear().transpose();
  for (int b = f.body; b >= 0; b = model.bodies[b].parent) {
    const Body& body = model.bodies[b];
    for (int k = body.idx_v; k < body.idx_v + NumJointDofs(body); ++k) {
      const auto S = data.S_W.col(k);
      const Eigen::Vector3d w = S.head<3>();
      const Eigen::Vector3d v = S.tail<3>() + w.cross(p_WF);  // velocity of the frame origin
      auto column = J.col(k);
      if (world) {
        column.head<3>() = w;
        column.tail<3>() = v;
      } else {
        column.head<3>().noalias() = R_FW * w;
        column.tail<3>().noalias() = R_FW * v;
      }
    }
  }
  if (!data.mimic_in_chain[f.body]) return;
  for (int b = f.body; b >= 0; b = model.bodies[b].parent) {
    if (!model.bodies[b].is_mimic()) continue;
    const int i = data.body_dof_begin[b];
    const auto S = data.S_W.col(i);
    auto column = J.col(data.dof_coordinate[i]);
    const double scale = data.dof_scale[i];
    if (frame == JacobianFrame::kWorld) {
      column.head<3>() += scale * S.head<3>();
      column.tail<3>() += scale * PointVelocity(S, p_WF);
    } else {
      column.head<3>() += scale * (R_FW * S.head<3>());
      column.tail<3>() += scale * (R_FW * PointVelocity(S, p_WF));
    }
  }
}

void PointJacobian(const Model& model, const KinematicsData& data, int frame_index,
                   const Eigen::Vector3d& p_FP, Eigen::Ref<Eigen::Matrix3Xd> J) {
  CheckFrame(model, frame_index, "PointJacobian");
  CheckColumns(model, J.cols(), "PointJacobian");
  J.setZero();
  const Frame& f = model.frames[frame_index];
  const Eigen::Isometry3d& X_WB = data.X_WB[f.body];
  Eigen::Vector3d p_BP = f.X_BF.translation();
  p_BP.noalias() += f.X_BF.linear() * p_FP;
  Eigen::Vector3d p_WP = X_WB.translation();
  p_WP.noalias() += X_WB.linear() * p_BP;
  for (int b = f.body; b >= 0; b = model.bodies[b].parent) {
    const Body& body = model.bodies[b];
    for (int k = body.idx_v; k < body.idx_v + NumJointDofs(body); ++k) {
      J.col(k) = PointVelocity(data.S_W.col(k), p_WP);
    }
  }
  if (!data.mimic_in_chain[f.body]) return;
  for (int b = f.body; b >= 0; b = model.bodies[b].parent) {
    if (!model.bodies[b].is_mimic()) continue;
    const int i = data.body_dof_begin[b];
    J.col(data.dof_coordinate[i]) += data.dof_scale[i] * PointVelocity(data.S_W.col(i), p_WP);
  }
}

void CenterOfMass(const Model& model, KinematicsData& data) {
  CheckData(model, data, "CenterOfMass");
  ComputeSubtreeMasses(model, data);
  // Column k: the mean velocity of the mass moved by dof k, m_sub (v + w x c_sub) / M.
  const double inverse_mass = InverseOrZero(data.subtree_mass.size() ? data.subtree_mass[0] : 0);
  for (int k = 0; k < model.nv; ++k) {
    const int d = data.dof_body[k];
    const auto S = data.S_W.col(k);
    data.J_com.col(k) = inverse_mass * (data.subtree_mass[d] * S.tail<3>() +
                                        S.head<3>().cross(data.subtree_first_moment_W.col(d)));
  }
  for (int i = model.nv; i < data.num_dofs; ++i) {  // mimic dofs
    const int d = data.dof_body[i];
    const auto S = data.S_W.col(i);
    data.J_com.col(data.dof_coordinate[i]) +=
        (data.dof_scale[i] * inverse_mass) *
        (data.subtree_mass[d] * S.tail<3>() +
         S.head<3>().cross(data.subtree_first_moment_W.col(d)));
  }
}

void CentroidalMomentumMatrix(const Model& model, KinematicsData& data) {
  CheckData(model, data, "CentroidalMomentumMatrix");
  const int n = model.num_bodies();
  const bool welded_root = n > 0 && model.bodies[0].joint_type == JointType::kFixed;
  // One forward pass for the body CoMs and inertias about the world origin, one backward pass
  // for the subtree inertias (whose mass and first moment are the subtree masses and moments).
  for (int b = 0; b < n; ++b) {
    const BodyInertia& inertia = model.bodies[b].inertia;
    const Eigen::Isometry3d& X_WB = data.X_WB[b];
    const Eigen::Matrix3d R = X_WB.linear();
    Eigen::Vector3d c = X_WB.translation();
    c.noalias() += R * inertia.p_BBcm;
    data.p_WBcm.col(b) = c;
    WorldInertia& I = data.body_inertia_W[b];
    if (b == 0 && welded_root) {
      I = WorldInertia();
    } else {
      const double m = inertia.mass;
      const Eigen::Vector3d mc = m * c;
      // Rotational inertia about the world origin: R I_cm R^T + m (|c|^2 1 - c c^T).
      Eigen::Matrix3d RI;
      RI.noalias() = R * inertia.I_Bcm;
      I.I_O.noalias() = RI * R.transpose();
      I.I_O.noalias() -= mc * c.transpose();
      I.I_O.diagonal().array() += mc.dot(c);
      I.mass = m;
      I.first_moment = mc;
    }
    data.subtree_inertia_W[b] = I;
  }
  for (int b = n - 1; b > 0; --b) {
    data.subtree_inertia_W[model.bodies[b].parent] += data.subtree_inertia_W[b];
  }
  for (int b = 0; b < n; ++b) {
    data.subtree_mass[b] = data.subtree_inertia_W[b].mass;
    data.subtree_first_moment_W.col(b) = data.subtree_inertia_W[b].first_moment;
  }
  const double total = n > 0 ? data.subtree_mass[0] : 0.0;
  data.p_WCm = total > 0.0 ? Eigen::Vector3d(data.subtree_first_moment_W.col(0) / total)
                           : Eigen::Vector3d::Zero();
  const double inverse_mass = InverseOrZero(total);
  const Eigen::Vector3d& c = data.p_WCm;
  for (int k = 0; k < model.nv; ++k) {
    // Momentum of the subtree moved by dof k, I_sub S_k: linear m v - h x w, angular about the
    // origin I_O w + h x v, then about the CoM: minus c x linear.
    const WorldInertia& I = data.subtree_inertia_W[data.dof_body[k]];
    const auto S = data.S_W.col(k);
    const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
    const Eigen::Vector3d linear = I.mass * v - I.first_moment.cross(w);
    Eigen::Vector3d angular = I.first_moment.cross(v) - c.cross(linear);
    angular.noalias() += I.I_O * w;
    auto A = data.A.col(k);
    A.head<3>() = linear;
    A.tail<3>() = angular;
    data.J_com.col(k) = inverse_mass * linear;
  }
  for (int i = model.nv; i < data.num_dofs; ++i) {  // mimic dofs
    const Vector6d momentum =
        data.dof_scale[i] * data.subtree_inertia_W[data.dof_body[i]].Momentum(data.S_W.col(i));
    const Eigen::Vector3d linear = momentum.tail<3>();
    const int k = data.dof_coordinate[i];
    data.A.col(k).head<3>() += linear;
    data.A.col(k).tail<3>() += momentum.head<3>() - c.cross(linear);
    data.J_com.col(k) += inverse_mass * linear;
  }
}

void CentroidalMomentumDerivatives(const Model& model, KinematicsData& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (v.size() != model.nv) {
    throw std::invalid_argument(
        "CentroidalMomentumDerivatives: v has size " + std::to_string(v.size()) +
        ", expected nv = " + std::to_string(model.nv) + " for model '" + model.name + "'");
  }
  CentroidalMomentumMatrix(model, data);
  const int n = model.num_bodies();
  // Body twists and subtree momenta about the world origin.
  for (int b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    auto V = data.V_W.col(b);
    if (body.parent >= 0) {
      V = data.V_W.col(body.parent);
    } else {
      V.setZero();
    }
    for (int k = body.idx_v; k < body.idx_v + NumJointDofs(body); ++k) V += data.S_W.col(k) * v[k];
    if (body.is_mimic()) {
      const int i = data.body_dof_begin[b];
      V += data.S_W.col(i) * (data.dof_scale[i] * v[data.dof_coordinate[i]]);
    }
    data.subtree_momentum_W.col(b) = data.body_inertia_W[b].Momentum(V);
  }
  for (int b = n - 1; b > 0; --b) {
    data.subtree_momentum_W.col(model.bodies[b].parent) += data.subtree_momentum_W.col(b);
  }
  data.h.noalias() = data.A * v;
  const Eigen::Vector3d P = data.h.head<3>();
  const Eigen::Vector3d& c = data.p_WCm;
  // Moving dof k moves its subtree rigidly with twist S_k: the subtree's inertia and every axis
  // below dof k rotate with it (dS_j = S_k x S_j), so d(sum I V)/dq_k =
  // S_k x* H_sub - I_sub (S_k x V_parent); see docs/kinematics.md.
  for (int k = 0; k < model.nv; ++k) {
    const int d = data.dof_body[k];
    const int parent = model.bodies[d].parent;
    const auto S = data.S_W.col(k);
    Vector6d dH = ForceCross(S, data.subtree_momentum_W.col(d));
    if (parent >= 0) {
      dH -= data.subtree_inertia_W[d].Momentum(MotionCross(S, data.V_W.col(parent)));
    }
    const Eigen::Vector3d dP = dH.tail<3>();
    data.dmomentum_origin_dq.col(k) = dH;
    data.dh_dq.col(k) << dP, dH.head<3>() - data.J_com.col(k).cross(P) - c.cross(dP);
  }
  if (!HasMimicDofs(model, data)) return;
  // A mimic dof's dH (same formula, its own axis) adds, times its multiplier, to its source
  // coordinate; the map from dH to dh is linear, so add the mapped value.
  for (int i = model.nv; i < data.num_dofs; ++i) {
    const int d = data.dof_body[i];
    const auto S = data.S_W.col(i);
    Vector6d dH = ForceCross(S, data.subtree_momentum_W.col(d));
    dH -= data.subtree_inertia_W[d].Momentum(MotionCross(S, data.V_W.col(model.bodies[d].parent)));
    data.dmomentum_origin_dq.col(i) = dH;
    const Eigen::Vector3d dP = data.dof_scale[i] * dH.tail<3>();
    const Eigen::Vector3d dL = data.dof_scale[i] * dH.head<3>();
    auto column = data.dh_dq.col(data.dof_coordinate[i]);
    column.head<3>() += dP;
    column.tail<3>() += dL - c.cross(dP);
  }
}

}  // namespace wbp
