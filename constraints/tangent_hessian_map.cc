#include "constraints/tangent_hessian_map.h"

namespace wbp {

TangentHessianMap::TangentHessianMap(const Model& model, std::vector<int> raw_columns)
    : floating_(model.floating_base), raw_columns_(std::move(raw_columns)) {}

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
  int k = 0;
  if (!floating_) {
    for (size_t i = 0; i < raw_columns_.size(); ++i) {
      for (size_t j = 0; j <= i; ++j) values[k++] = H_tangent(raw_columns_[i], raw_columns_[j]);
    }
    return;
  }
  // Raw column c < 7 is a base coordinate (G_b = G's top-left 6 x 7 maps to it); c >= 7 is
  // joint coordinate c with velocity index c - 1.
  const Eigen::Matrix<double, 6, 7> G_b = G.topLeftCorner<6, 7>();
  const Eigen::Matrix<double, 6, 6> H_bb = H_tangent.topLeftCorner<6, 6>();
  Eigen::Matrix<double, 7, 7> base = G_b.transpose() * H_bb * G_b;
  // Curvature of the quaternion chart: -(a r_hat' + r_hat a') / |r|, a = G_w' g_w.
  const Eigen::Vector4d r = q.segment<4>(3);
  const double norm = r.norm();
  const Eigen::Vector4d r_hat = r / norm;
  const Eigen::Vector4d a = G.block<3, 4>(0, 3).transpose() * gradient_tangent.head<3>();
  base.bottomRightCorner<4, 4>() -= (a * r_hat.transpose() + r_hat * a.transpose()) / norm;
  for (size_t i = 0; i < raw_columns_.size(); ++i) {
    const int ci = raw_columns_[i];
    for (size_t j = 0; j <= i; ++j) {
      const int cj = raw_columns_[j];
      double value;
      if (ci < 7 && cj < 7) {
        value = base(ci, cj);
      } else if (ci >= 7 && cj >= 7) {
        value = H_tangent(ci - 1, cj - 1);
      } else {
        // Mixed base / joint entry: (G_b' H_tangent(0:6, joint))(base column, joint).
        const int b = ci < 7 ? ci : cj;
        const int v = (ci < 7 ? cj : ci) - 1;
        value = 0.0;
        for (int m = 0; m < 6; ++m) value += G_b(m, b) * H_tangent(m, v);
      }
      values[k++] = value;
    }
  }
}

}  // namespace wbp
