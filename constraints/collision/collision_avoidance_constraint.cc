#include "constraints/collision/collision_avoidance_constraint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "constraints/collision/pair_distance_model.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {
namespace {

// The nearest strict ancestor of `body` that carries collision geometry, or -1.
int CollisionParent(const Model& model, int body) {
  for (int b = model.bodies[body].parent; b >= 0; b = model.bodies[b].parent) {
    if (!model.bodies[b].collisions.empty()) return b;
  }
  return -1;
}

// True if some joint between the root and `body` moves (so the body can move in world).
bool CanMove(const Model& model, int body) {
  for (int b = body; b >= 0; b = model.bodies[b].parent) {
    if (model.bodies[b].idx_v >= 0) return true;
  }
  return false;
}

}  // namespace

std::vector<CollisionPair> SelectCollisionPairs(const Model& model, const CollisionShapes& shapes,
                                                const CollisionAvoidanceOptions& options) {
  std::set<std::pair<int, int>> excluded;
  for (const auto& [a, b] : options.excluded_body_pairs) {
    excluded.insert({std::min(a, b), std::max(a, b)});
  }
  std::vector<CollisionPair> pairs;
  const int n_model = shapes.num_model_shapes();
  for (int a = 0; a < n_model; ++a) {
    const int body_a = shapes.info(a).body;
    if (options.self_collision) {
      for (int b = a + 1; b < n_model; ++b) {
        const int body_b = shapes.info(b).body;
        if (body_a == body_b) continue;
        if (excluded.count({std::min(body_a, body_b), std::max(body_a, body_b)})) continue;
        if (options.exclude_adjacent && (CollisionParent(model, body_a) == body_b ||
                                         CollisionParent(model, body_b) == body_a)) {
          continue;
        }
        if (!CanMove(model, body_a) && !CanMove(model, body_b)) continue;
        pairs.push_back({a, b});
      }
    }
    if (!CanMove(model, body_a)) continue;
    for (int b = n_model; b < shapes.size(); ++b) pairs.push_back({a, b});
  }
  return pairs;
}

std::vector<int> CollisionAvoidanceConstraint::Dependencies(
    const Model& model, const CollisionShapes& shapes, const std::vector<CollisionPair>& pairs) {
  std::set<int> dofs;
  for (const CollisionPair& pair : pairs) {
    for (int shape : {pair.a, pair.b}) {
      if (shape < 0 || shape >= shapes.size()) {
        throw std::invalid_argument("collision pair indexes shape " + std::to_string(shape) +
                                    " of " + std::to_string(shapes.size()));
      }
      const int body = shapes.info(shape).body;
      if (body < 0) continue;
      for (int dof : FrameDependencies(model, body)) dofs.insert(dof);
    }
  }
  // An empty list would mean "all"; a pair set that cannot move at all depends on nothing, but
  // SelectCollisionPairs never produces one, so list dof 0 to keep the structure well-formed.
  if (dofs.empty() && model.nv > 0) dofs.insert(0);
  return std::vector<int>(dofs.begin(), dofs.end());
}

CollisionAvoidanceConstraint::CollisionAvoidanceConstraint(
    std::string name, std::shared_ptr<const Model> model,
    std::shared_ptr<const CollisionShapes> shapes, std::vector<CollisionPair> pairs,
    const CollisionAvoidanceOptions& options)
    : PostureConstraint(name, model, options.one_row_per_pair ? static_cast<int>(pairs.size()) : 1,
                        Dependencies(ModelOf(model, name), *shapes, pairs)),
      shapes_(std::move(shapes)),
      pairs_(std::move(pairs)),
      options_(options) {
  if (!std::isfinite(options_.min_distance)) {
    throw std::invalid_argument(this->name() + ": min_distance must be finite");
  }
  if (!(options_.influence_distance > options_.min_distance) ||
      !std::isfinite(options_.influence_distance)) {
    throw std::invalid_argument(this->name() +
                                ": influence_distance must be finite and greater than "
                                "min_distance");
  }
  if (!(options_.exponent >= 2.0) || !std::isfinite(options_.exponent)) {
    throw std::invalid_argument(this->name() + ": exponent must be finite and >= 2");
  }
  if (pairs_.empty()) {
    throw std::invalid_argument(this->name() + ": no pair of collision shapes to check");
  }
  const int rows = num_rows();
  // Rows scaled by width / k: slope -1 per m at d = d_min, so a row violation reads metres.
  SetRowBounds(Eigen::VectorXd::Constant(rows, -std::numeric_limits<double>::infinity()),
               Eigen::VectorXd::Constant(rows, RowScale()));
  std::vector<std::string> names;
  if (options_.one_row_per_pair) {
    for (int i = 0; i < static_cast<int>(pairs_.size()); ++i) {
      names.push_back(this->name() + "[" + PairName(i) + "]");
    }
  } else {
    names.push_back(this->name() + "[sum of " + std::to_string(pairs_.size()) + " pairs]");
  }
  SetRowNames(std::move(names));
}

double CollisionAvoidanceConstraint::RowScale() const {
  return (options_.influence_distance - options_.min_distance) / options_.exponent;
}

std::string CollisionAvoidanceConstraint::PairName(int i) const {
  return shapes_->info(pairs_[i].a).name + "|" + shapes_->info(pairs_[i].b).name;
}

Eigen::Isometry3d CollisionAvoidanceConstraint::ShapePose(const KinematicsData& data,
                                                          int shape) const {
  const CollisionShapeInfo& info = shapes_->info(shape);
  if (info.body < 0) return info.X_BG;
  return data.X_WB[info.body] * info.X_BG;
}

std::vector<double> CollisionAvoidanceConstraint::PairDistances(const KinematicsData& data) const {
  std::vector<double> distances;
  for (const CollisionPair& pair : pairs_) {
    distances.push_back(
        shapes_->Distance(pair.a, ShapePose(data, pair.a), pair.b, ShapePose(data, pair.b))
            .distance);
  }
  return distances;
}

std::unique_ptr<TermData> CollisionAvoidanceConstraint::CreateWorkspace() const {
  const int nv = model().nv;
  auto w = std::make_unique<Workspace>();
  w->J_a = w->J_b = Eigen::Matrix3Xd::Zero(3, nv);
  w->J_frame = Matrix6Xd::Zero(6, nv);
  w->J_inputs = w->Gamma_J = Eigen::MatrixXd::Zero(18, nv);
  w->J_d = Eigen::RowVectorXd::Zero(nv);
  w->H_input = Eigen::MatrixXd::Zero(nv, nv);
  return w;
}

namespace {

// The gradient of the model distance in its inputs y (3 per input).
template <int K>
void DistanceGradient(const PairDistanceModel& model, const Eigen::Matrix<double, 18, 1>& y,
                      Eigen::Matrix<double, 18, 1>& gradient) {
  constexpr int N = 3 * K;
  using T = Jet1<N>;
  Vec3<T> inputs[K];
  for (int k = 0; k < K; ++k) {
    inputs[k] = {T::Variable(y[3 * k], 3 * k), T::Variable(y[3 * k + 1], 3 * k + 1),
                 T::Variable(y[3 * k + 2], 3 * k + 2)};
  }
  gradient.setZero();
  gradient.head<N>() = ModelDistance(model, inputs).d;
}

// gamma (3 per input) and Gamma (square) of w1 d + w2 d^2 / 2 in the inputs y: the gradient
// w1 dd/dy and the Hessian w1 d2d/dy2 + w2 dd/dy dd/dy'.
template <int K>
void DistanceDerivatives(const PairDistanceModel& model, const Eigen::Matrix<double, 18, 1>& y,
                         double w1, double w2, Eigen::Matrix<double, 18, 1>& gamma,
                         Eigen::Matrix<double, 18, 18>& Gamma) {
  constexpr int N = 3 * K;
  using T = Jet2<N>;
  Vec3<T> inputs[K];
  for (int k = 0; k < K; ++k) {
    inputs[k] = {T::Variable(y[3 * k], 3 * k), T::Variable(y[3 * k + 1], 3 * k + 1),
                 T::Variable(y[3 * k + 2], 3 * k + 2)};
  }
  const T d = ModelDistance(model, inputs);
  gamma.setZero();
  Gamma.setZero();
  gamma.head<N>() = w1 * d.d;
  Gamma.topLeftCorner<N, N>() = w1 * d.h;
  Gamma.topLeftCorner<N, N>().noalias() += w2 * d.d * d.d.transpose();
}

}  // namespace

bool CollisionAvoidanceConstraint::EvaluatePair(const PostureKinematics& kinematics, Workspace& w,
                                                int pair_index, bool jacobian,
                                                PairState& state) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  const CollisionPair& pair = pairs_[pair_index];
  const CollisionShapeInfo& info_a = shapes_->info(pair.a);
  const CollisionShapeInfo& info_b = shapes_->info(pair.b);
  const Eigen::Isometry3d X_WGa = ShapePose(data, pair.a);
  const Eigen::Isometry3d X_WGb = ShapePose(data, pair.b);
  // Bounding volumes give a lower bound on the distance: skip pairs surely out of range.
  if (DistanceLowerBound(info_a, X_WGa, info_b, X_WGb) >= options_.influence_distance) {
    return false;
  }
  state.result = shapes_->Distance(pair.a, X_WGa, pair.b, X_WGb);
  state.model = ClassifyPair(info_a, X_WGa, info_b, X_WGb, state.result);
  state.d = state.result.distance;
  if (state.model.kind == PairDistanceModel::Kind::kNone) {
    // n: direction in which moving A's witness point increases the distance.
    Eigen::Vector3d n = state.result.p_WA - state.result.p_WB;
    if (n.norm() > 1e-12 && std::abs(state.d) > 1e-12) {
      n /= state.d;
    } else {
      n = X_WGa * info_a.p_GC - X_WGb * info_b.p_GC;  // touching: between the centres
      n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    }
    state.n = n;
    if (!jacobian) return true;
    w.J_d.setZero();
    if (info_a.body >= 0) {
      const Eigen::Vector3d p_BA = data.X_WB[info_a.body].inverse() * state.result.p_WA;
      PointJacobian(m, data, info_a.body, p_BA, w.J_a);
      w.J_d.noalias() += n.transpose() * w.J_a;
    }
    if (info_b.body >= 0) {
      const Eigen::Vector3d p_BB = data.X_WB[info_b.body].inverse() * state.result.p_WB;
      PointJacobian(m, data, info_b.body, p_BB, w.J_b);
      w.J_d.noalias() -= n.transpose() * w.J_b;
    }
    return true;
  }
  // Smooth: value and derivatives from the closest features' formula (FCL only chose them).
  const PairDistanceModel& model = state.model;
  const int K = model.num_inputs;
  state.y.setZero();
  if (jacobian) w.J_inputs.setZero();
  for (int k = 0; k < K; ++k) {
    const DistanceInput& input = model.inputs[k];
    if (input.body < 0) {
      state.y.segment<3>(3 * k) = input.value;
      continue;
    }
    const Eigen::Isometry3d& X_WB = data.X_WB[input.body];
    if (input.point) {
      state.y.segment<3>(3 * k) = X_WB * input.value;
      if (!jacobian) continue;
      PointJacobian(m, data, input.body, input.value, w.J_a);
      w.J_inputs.middleRows<3>(3 * k) = w.J_a;
    } else {
      const Eigen::Vector3d u_W = X_WB.linear() * input.value;
      state.y.segment<3>(3 * k) = u_W;
      if (!jacobian) continue;
      // du_W = w x u_W.
      FrameJacobian(m, data, input.body, JacobianFrame::kWorld, w.J_frame);
      for (int c = 0; c < m.nv; ++c) {
        w.J_inputs.block<3, 1>(3 * k, c) = w.J_frame.block<3, 1>(0, c).cross(u_W);
      }
    }
  }
  Vec3<double> y[6] = {};
  for (int k = 0; k < K; ++k) y[k] = {state.y[3 * k], state.y[3 * k + 1], state.y[3 * k + 2]};
  state.d = ModelDistance(model, y);
  if (!jacobian) return true;
  Eigen::Matrix<double, 18, 1> gradient;
  switch (K) {
    case 2:
      DistanceGradient<2>(model, state.y, gradient);
      break;
    case 3:
      DistanceGradient<3>(model, state.y, gradient);
      break;
    case 4:
      DistanceGradient<4>(model, state.y, gradient);
      break;
    default:
      DistanceGradient<6>(model, state.y, gradient);
      break;
  }
  w.J_d.noalias() = gradient.transpose() * w.J_inputs;
  return true;
}

void CollisionAvoidanceConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                                     TermData* workspace,
                                                     Eigen::Ref<Eigen::VectorXd> g,
                                                     Eigen::MatrixXd* J_tangent) const {
  Workspace& w = static_cast<Workspace&>(*workspace);
  const double d_influence = options_.influence_distance;
  const double width = d_influence - options_.min_distance;
  g.setZero();
  PairState state;
  for (int i = 0; i < static_cast<int>(pairs_.size()); ++i) {
    const int row = options_.one_row_per_pair ? i : 0;
    if (!EvaluatePair(kinematics, w, i, J_tangent != nullptr, state)) continue;
    const double s = (d_influence - state.d) / width;
    if (s <= 0.0) continue;
    // phi = s^k up to s = 1 (d = d_min), then its tangent line 1 + k (s - 1): deep overlaps
    // keep a gradient that pushes apart without s^k amplifying FCL's depth noise.
    const double k = options_.exponent;
    const double scale = width / k;
    const double s_k1 = s < 1.0 ? std::pow(s, k - 1.0) : 1.0;
    g[row] += scale * (s < 1.0 ? s_k1 * s : 1.0 + k * (s - 1.0));
    if (!J_tangent) continue;
    J_tangent->row(row).noalias() -= s_k1 * w.J_d;  // scale * d phi / dd = -s^(k-1)
  }
}

void CollisionAvoidanceConstraint::EvaluateTangentHessianIn(
    const PostureKinematics& kinematics, TermData* workspace,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_tangent) const {
  Workspace& w = static_cast<Workspace&>(*workspace);
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  const double d_influence = options_.influence_distance;
  const double width = d_influence - options_.min_distance;
  const double k = options_.exponent;
  PairState state;
  for (int i = 0; i < static_cast<int>(pairs_.size()); ++i) {
    const double l = lambda[options_.one_row_per_pair ? i : 0];
    if (l == 0.0) continue;
    if (!EvaluatePair(kinematics, w, i, true, state)) continue;
    const double s = (d_influence - state.d) / width;
    if (s <= 0.0) continue;
    // Row = (width / k) phi(s): d row / dd = -s^(k-1), d2 row / dd2 = (k - 1) s^(k-2) / width
    // (0 on the linear part s > 1).
    const double w1 = l * (s < 1.0 ? -std::pow(s, k - 1.0) : -1.0);
    const double w2 = l * (s < 1.0 ? (k - 1.0) * std::pow(s, k - 2.0) / width : 0.0);
    H_tangent.noalias() += w2 * w.J_d.transpose() * w.J_d;
    const CollisionShapeInfo& info_a = shapes_->info(pairs_[i].a);
    const CollisionShapeInfo& info_b = shapes_->info(pairs_[i].b);
    if (state.model.kind == PairDistanceModel::Kind::kNone) {
      // Not twice differentiable here: witness points fixed on their bodies, n fixed.
      if (info_a.body >= 0) {
        const Eigen::Vector3d p_BA = data.X_WB[info_a.body].inverse() * state.result.p_WA;
        PointPositionHessian(m, data, info_a.body, p_BA, w1 * state.n, w.H_input);
        H_tangent += w.H_input;
      }
      if (info_b.body >= 0) {
        const Eigen::Vector3d p_BB = data.X_WB[info_b.body].inverse() * state.result.p_WB;
        PointPositionHessian(m, data, info_b.body, p_BB, -w1 * state.n, w.H_input);
        H_tangent += w.H_input;
      }
      continue;
    }
    // w1 (sum_k dd/dy_k d2 y_k + J_y' d2d/dy2 J_y); the w2 term is above.
    const PairDistanceModel& model = state.model;
    Eigen::Matrix<double, 18, 1> gamma;
    Eigen::Matrix<double, 18, 18> Gamma;
    switch (model.num_inputs) {
      case 2:
        DistanceDerivatives<2>(model, state.y, w1, 0.0, gamma, Gamma);
        break;
      case 3:
        DistanceDerivatives<3>(model, state.y, w1, 0.0, gamma, Gamma);
        break;
      case 4:
        DistanceDerivatives<4>(model, state.y, w1, 0.0, gamma, Gamma);
        break;
      default:
        DistanceDerivatives<6>(model, state.y, w1, 0.0, gamma, Gamma);
        break;
    }
    for (int j = 0; j < model.num_inputs; ++j) {
      const DistanceInput& input = model.inputs[j];
      const Eigen::Vector3d weights = gamma.segment<3>(3 * j);
      if (input.body < 0 || weights.isZero(0.0)) continue;
      if (input.point) {
        PointPositionHessian(m, data, input.body, input.value, weights, w.H_input);
      } else {
        FrameVectorHessian(m, data, input.body, input.value, weights, w.H_input);
      }
      H_tangent += w.H_input;
    }
    w.Gamma_J.noalias() = Gamma * w.J_inputs;
    H_tangent.noalias() += w.J_inputs.transpose() * w.Gamma_J;
  }
}

}  // namespace wbp
