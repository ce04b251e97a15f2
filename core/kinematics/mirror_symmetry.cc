#include "core/kinematics/mirror_symmetry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"

namespace wbp {
namespace {

// A fixed sequence of numbers in [0, 1) (a 64-bit linear congruential generator), so the
// measured states are the same on every machine.
class UnitSequence {
 public:
  double Next() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_ = 0x2545f4914f6cdd1dULL;
};

double Within(double lower, double upper, double unit) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return -1.0 + 2.0 * unit;
  return lower + (upper - lower) * unit;
}

}  // namespace

void MirrorState(const Model& model, const SagittalMirror& mirror, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& v, Eigen::VectorXd* q_out, Eigen::VectorXd* v_out) {
  if (!model.floating_base || model.bodies.empty() ||
      model.bodies[0].joint_type != JointType::kFloating) {
    throw std::invalid_argument("MirrorState: model '" + model.name + "' has no floating base");
  }
  *q_out = q;
  *v_out = v;
  const Body& base = model.bodies[0];
  const int iq = base.idx_q, iv = base.idx_v;
  (*q_out)[iq + 1] = -q[iq + 1];  // y
  (*q_out)[iq + 4] = -q[iq + 4];  // quaternion x
  (*q_out)[iq + 6] = -q[iq + 6];  // quaternion z
  (*v_out)[iv + 0] = -v[iv + 0];  // w_x
  (*v_out)[iv + 2] = -v[iv + 2];  // w_z
  (*v_out)[iv + 4] = -v[iv + 4];  // v_y
  for (const auto& [b, source_and_sign] : mirror.partner) {
    const Body& body = model.bodies[b];
    const Body& source = model.bodies[source_and_sign.first];
    (*q_out)[body.idx_q] = source_and_sign.second * q[source.idx_q];
    (*v_out)[body.idx_v] = source_and_sign.second * v[source.idx_v];
  }
}

bool MirrorSymmetryDefect::symmetric() const {
  return com <= 1e-9 && angular_momentum <= 1e-9 * angular_momentum_scale;
}

MirrorSymmetryDefect MeasureMirrorSymmetryDefect(const Model& model, const SagittalMirror& mirror) {
  KinematicsData data(model), data_mirror(model);
  UnitSequence unit;
  Eigen::VectorXd q(model.nq), v(model.nv), q_m, v_m;
  MirrorSymmetryDefect defect;
  const Eigen::Vector3d M(1.0, -1.0, 1.0), M_L(-1.0, 1.0, -1.0);
  const Body& base = model.bodies[0];
  constexpr int kStates = 4;
  for (int state = 0; state < kStates; ++state) {
    q.setZero();
    for (int a = 0; a < 3; ++a) q[base.idx_q + a] = Within(-1.0, 1.0, unit.Next());
    Eigen::Vector4d quaternion;
    for (int a = 0; a < 4; ++a) quaternion[a] = Within(-1.0, 1.0, unit.Next());
    q.segment<4>(base.idx_q + 3) = quaternion.normalized();
    for (const Body& body : model.bodies) {
      if (body.joint_type != JointType::kRevolute && body.joint_type != JointType::kPrismatic)
        continue;
      if (body.is_mimic()) continue;
      q[body.idx_q] = Within(body.limits.lower, body.limits.upper, unit.Next());
    }
    for (int i = 0; i < model.nv; ++i) v[i] = Within(-1.0, 1.0, unit.Next());
    MirrorState(model, mirror, q, v, &q_m, &v_m);
    ForwardKinematics(model, data, q);
    ForwardKinematics(model, data_mirror, q_m);
    CentroidalMomentumDerivatives(model, data, v);
    CentroidalMomentumDerivatives(model, data_mirror, v_m);
    const Eigen::Vector3d L = data.h.tail<3>();
    const Eigen::Vector3d L_m = data_mirror.h.tail<3>();
    defect.com = std::max(
        defect.com, (data_mirror.p_WCm - M.cwiseProduct(data.p_WCm)).lpNorm<Eigen::Infinity>());
    defect.angular_momentum =
        std::max(defect.angular_momentum, (L_m - M_L.cwiseProduct(L)).lpNorm<Eigen::Infinity>());
    defect.angular_momentum_scale =
        std::max(defect.angular_momentum_scale, L.lpNorm<Eigen::Infinity>());
  }
  return defect;
}

}  // namespace wbp
