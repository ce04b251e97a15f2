#include "core/kinematics/configuration.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/kinematics/kinematics_data.h"
#include "core/kinematics/spatial_algebra.h"

namespace wbp {
namespace {

constexpr double kPi = 3.14159265358979323846;

void CheckSize(const char* function, const char* what, Eigen::Index size, int expected) {
  if (size != expected) {
    throw std::invalid_argument(std::string(function) + ": " + what + " has size " +
                                std::to_string(size) + ", expected " + std::to_string(expected));
  }
}

void CheckSquare(const char* function, const char* what, Eigen::Index rows, Eigen::Index cols,
                 int nv) {
  if (rows != nv || cols != nv) {
    throw std::invalid_argument(std::string(function) + ": " + what + " is " +
                                std::to_string(rows) + " x " + std::to_string(cols) +
                                ", expected nv x nv = " + std::to_string(nv) + " x " +
                                std::to_string(nv));
  }
}

Eigen::Quaterniond BaseQuaternion(const Eigen::Ref<const Eigen::VectorXd>& q, int idx_q) {
  return Eigen::Quaterniond(q[idx_q + 3], q[idx_q + 4], q[idx_q + 5], q[idx_q + 6]).normalized();
}

// exp of a rotation vector as a unit quaternion; exact series near zero.
Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const double half = 0.5 * theta;
  const double s = theta < 1e-8 ? 0.5 - theta * theta / 48.0 : std::sin(half) / theta;
  Eigen::Quaterniond out;
  out.w() = std::cos(half);
  out.vec() = s * phi;
  return out;
}

// log of a unit quaternion as a rotation vector in [0, pi] (sign of q chosen with w >= 0).
Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& quat) {
  const double sign = quat.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * quat.w();
  const Eigen::Vector3d u = sign * quat.vec();
  const double n = u.norm();
  if (n < 1e-8) return (2.0 / w) * (1.0 - n * n / (3.0 * w * w)) * u;
  return (2.0 * std::atan2(n, w) / n) * u;
}

// Right Jacobian of SO(3): exp(phi + d) = exp(phi) exp(Jr(phi) d) to first order.
Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& phi) {
  const double t2 = phi.squaredNorm();
  const double t = std::sqrt(t2);
  double a, b;  // Jr = I - a [phi] + b [phi]^2
  if (t < 1e-4) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d K = Skew(phi);
  return Eigen::Matrix3d::Identity() - a * K + b * K * K;
}

// Inverse of RightJacobian: log(exp(phi) exp(d)) = phi + JrInv(phi) d to first order.
Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi) {
  const double t2 = phi.squaredNorm();
  const double t = std::sqrt(t2);
  const double c =
      t < 1e-4 ? 1.0 / 12.0 + t2 / 720.0 : 1.0 / t2 - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  const Eigen::Matrix3d K = Skew(phi);
  return Eigen::Matrix3d::Identity() + 0.5 * K + c * K * K;
}

}  // namespace

void Integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  CheckSize("Integrate", "q", q.size(), model.nq);
  CheckSize("Integrate", "v", v.size(), model.nv);
  CheckSize("Integrate", "q_out", q_out.size(), model.nq);
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    switch (body.joint_type) {
      case JointType::kFloating: {
        const Eigen::Quaterniond quat = BaseQuaternion(q, body.idx_q);
        const Eigen::Vector3d p = q.segment<3>(body.idx_q);
        const Eigen::Vector3d w_B = v.segment<3>(body.idx_v);
        const Eigen::Vector3d v_B = v.segment<3>(body.idx_v + 3);
        const Eigen::Quaterniond next = (quat * QuaternionExp(w_B * dt)).normalized();
        q_out.segment<3>(body.idx_q) = p + quat.toRotationMatrix() * v_B * dt;
        q_out.segment<4>(body.idx_q + 3) << next.w(), next.x(), next.y(), next.z();
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic:
        q_out[body.idx_q] = q[body.idx_q] + v[body.idx_v] * dt;
        break;
      case JointType::kFixed:
        break;
    }
  }
}

void Difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  CheckSize("Difference", "q0", q0.size(), model.nq);
  CheckSize("Difference", "q1", q1.size(), model.nq);
  CheckSize("Difference", "v_out", v_out.size(), model.nv);
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    switch (body.joint_type) {
      case JointType::kFloating: {
        const Eigen::Quaterniond quat0 = BaseQuaternion(q0, body.idx_q);
        const Eigen::Quaterniond quat1 = BaseQuaternion(q1, body.idx_q);
        v_out.segment<3>(body.idx_v) = QuaternionLog(quat0.conjugate() * quat1);
        v_out.segment<3>(body.idx_v + 3) = quat0.toRotationMatrix().transpose() *
                                           (q1.segment<3>(body.idx_q) - q0.segment<3>(body.idx_q));
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic:
        v_out[body.idx_v] = q1[body.idx_q] - q0[body.idx_q];
        break;
      case JointType::kFixed:
        break;
    }
  }
}

void IntegrateJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                        Eigen::Ref<Eigen::MatrixXd> J_q, Eigen::Ref<Eigen::MatrixXd> J_v) {
  CheckSize("IntegrateJacobians", "q", q.size(), model.nq);
  CheckSize("IntegrateJacobians", "v", v.size(), model.nv);
  CheckSquare("IntegrateJacobians", "J_q", J_q.rows(), J_q.cols(), model.nv);
  CheckSquare("IntegrateJacobians", "J_v", J_v.rows(), J_v.cols(), model.nv);
  J_q.setZero();
  J_v.setZero();
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    const int i = body.idx_v;
    switch (body.joint_type) {
      case JointType::kFloating: {
        const Eigen::Vector3d phi = v.segment<3>(i) * dt;
        const Eigen::Vector3d step = v.segment<3>(i + 3) * dt;
        // Tangents of the result live in the new base frame R+ = R exp(phi).
        const Eigen::Matrix3d Et = QuaternionExp(phi).toRotationMatrix().transpose();
        J_q.block<3, 3>(i, i) = Et;
        J_q.block<3, 3>(i + 3, i) = -Et * Skew(step);
        J_q.block<3, 3>(i + 3, i + 3) = Et;
        J_v.block<3, 3>(i, i) = RightJacobian(phi) * dt;
        J_v.block<3, 3>(i + 3, i + 3) = Et * dt;
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic:
        J_q(i, i) = 1.0;
        J_v(i, i) = dt;
        break;
      case JointType::kFixed:
        break;
    }
  }
}

void DifferenceJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                         const Eigen::Ref<const Eigen::VectorXd>& q1,
                         Eigen::Ref<Eigen::MatrixXd> J_q0, Eigen::Ref<Eigen::MatrixXd> J_q1) {
  CheckSize("DifferenceJacobians", "q0", q0.size(), model.nq);
  CheckSize("DifferenceJacobians", "q1", q1.size(), model.nq);
  CheckSquare("DifferenceJacobians", "J_q0", J_q0.rows(), J_q0.cols(), model.nv);
  CheckSquare("DifferenceJacobians", "J_q1", J_q1.rows(), J_q1.cols(), model.nv);
  J_q0.setZero();
  J_q1.setZero();
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    const int i = body.idx_v;
    switch (body.joint_type) {
      case JointType::kFloating: {
        const Eigen::Quaterniond quat0 = BaseQuaternion(q0, body.idx_q);
        const Eigen::Quaterniond quat1 = BaseQuaternion(q1, body.idx_q);
        const Eigen::Matrix3d R0t = quat0.toRotationMatrix().transpose();
        const Eigen::Vector3d phi = QuaternionLog(quat0.conjugate() * quat1);
        const Eigen::Vector3d d_lin = R0t * (q1.segment<3>(body.idx_q) - q0.segment<3>(body.idx_q));
        const Eigen::Matrix3d Jr_inv = RightJacobianInverse(phi);
        J_q1.block<3, 3>(i, i) = Jr_inv;
        J_q1.block<3, 3>(i + 3, i + 3) = R0t * quat1.toRotationMatrix();
        J_q0.block<3, 3>(i, i) = -Jr_inv.transpose();
        J_q0.block<3, 3>(i + 3, i) = Skew(d_lin);
        J_q0.block<3, 3>(i + 3, i + 3) = -Eigen::Matrix3d::Identity();
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic:
        J_q0(i, i) = -1.0;
        J_q1(i, i) = 1.0;
        break;
      case JointType::kFixed:
        break;
    }
  }
}

void ConfigurationTangentMap(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             Eigen::Ref<Eigen::MatrixXd> G) {
  CheckSize("ConfigurationTangentMap", "q", q.size(), model.nq);
  if (G.rows() != model.nv || G.cols() != model.nq) {
    throw std::invalid_argument("ConfigurationTangentMap: G is " + std::to_string(G.rows()) +
                                " x " + std::to_string(G.cols()) + ", expected nv x nq = " +
                                std::to_string(model.nv) + " x " + std::to_string(model.nq));
  }
  G.setZero();
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    const int iq = body.idx_q;
    const int iv = body.idx_v;
    switch (body.joint_type) {
      case JointType::kFloating: {
        const Eigen::Vector4d raw = q.segment<4>(iq + 3);
        const double norm = raw.norm();
        const Eigen::Quaterniond quat = BaseQuaternion(q, iq);
        const Eigen::Vector3d u = quat.vec();
        // delta_w = 2 Im(conj(q_hat) (x) dq) / |q|; the radial part of dq drops out.
        G.block<3, 1>(iv, iq + 3) = -(2.0 / norm) * u;
        G.block<3, 3>(iv, iq + 4) =
            (2.0 / norm) * (quat.w() * Eigen::Matrix3d::Identity() - Skew(u));
        G.block<3, 3>(iv + 3, iq) = quat.toRotationMatrix().transpose();
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic:
        G(iv, iq) = 1.0;
        break;
      case JointType::kFixed:
        break;
    }
  }
}

Eigen::VectorXd RandomConfiguration(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q = model.NeutralConfiguration();
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0) continue;  // fixed, or a mimic joint without a coordinate
    switch (body.joint_type) {
      case JointType::kFloating: {
        for (int k = 0; k < 3; ++k) q[body.idx_q + k] = 2.0 * unit(rng) - 1.0;
        // Uniform unit quaternion (Shoemake's subgroup algorithm).
        const double u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        q.segment<4>(body.idx_q + 3) << b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2),
            a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3);
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic: {
        double lo = body.limits.lower, hi = body.limits.upper;
        if (!std::isfinite(lo) && !std::isfinite(hi)) {
          lo = -kPi;
          hi = kPi;
        } else if (!std::isfinite(lo)) {
          lo = hi - 2 * kPi;
        } else if (!std::isfinite(hi)) {
          hi = lo + 2 * kPi;
        }
        q[body.idx_q] = lo + (hi - lo) * unit(rng);
        break;
      }
      case JointType::kFixed:
        break;
    }
  }
  return q;
}

}  // namespace wbp
