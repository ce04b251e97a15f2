#include "constraints/tangent_hessian_map.h"

namespace wbp {

TangentHessianMap::TangentHessianMap(const Model& model, std::vector<int> raw_columns)
    : floating_(model.floating_base), raw_columns_(std::move(raw_columns)) {
  H_raw_ = Eigen::MatrixXd::Zero(model.nq, model.nq);
}

SparsityPattern TangentHessianMap::Pattern() const {
  SparsityPattern pattern;
  for (size_t i = 0; i < raw_columns_.size(); ++i) {
    for (size_t j = 0; j <= i; ++j) pattern.Add(raw_columns_[i], raw_columns_[j]);
  }
  return pattern;
}

void TangentHessianMap::Convert(const Eigen::MatrixXd& H_tangent,
                                const Eigen::VectorXd& gradient_tangent,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::MatrixXd& G,
                                Eigen::Ref<Eigen::VectorXd> values) const {
  const int nv = static_cast<int>(H_tangent.rows());
  if (!floating_) {
    H_raw_ = H_tangent;
  } else {
    const int nj = nv - 6;
    const Eigen::Matrix<double, 6, 7> G_b = G.topLeftCorner<6, 7>();
    const Eigen::Matrix<double, 6, 6> H_bb = H_tangent.topLeftCorner<6, 6>();
    Eigen::Matrix<double, 7, 7> base = G_b.transpose() * H_bb * G_b;
    // Curvature of the quaternion chart: -(a r_hat' + r_hat a') / |r|, a = G_w' g_w.
    const Eigen::Vector4d r = q.segment<4>(3);
    const double norm = r.norm();
    const Eigen::Vector4d r_hat = r / norm;
    const Eigen::Vector4d a = G.block<3, 4>(0, 3).transpose() * gradient_tangent.head<3>();
    base.bottomRightCorner<4, 4>() -= (a * r_hat.transpose() + r_hat * a.transpose()) / norm;
    H_raw_.topLeftCorner<7, 7>() = base;
    if (nj > 0) {
      H_raw_.block(0, 7, 7, nj).noalias() = G_b.transpose() * H_tangent.block(0, 6, 6, nj);
      H_raw_.block(7, 0, nj, 7) = H_raw_.block(0, 7, 7, nj).transpose();
      H_raw_.block(7, 7, nj, nj) = H_tangent.block(6, 6, nj, nj);
    }
  }
  int k = 0;
  for (size_t i = 0; i < raw_columns_.size(); ++i) {
    for (size_t j = 0; j <= i; ++j) values[k++] = H_raw_(raw_columns_[i], raw_columns_[j]);
  }
}

}  // namespace wbp
