#include "constraints/collision/collision_avoidance_constraint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/kinematics/kinematics.h"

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
      options_(options),
      J_a_(Eigen::Matrix3Xd::Zero(3, model->nv)),
      J_b_(Eigen::Matrix3Xd::Zero(3, model->nv)) {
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

void CollisionAvoidanceConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                                   Eigen::Ref<Eigen::VectorXd> g,
                                                   Eigen::MatrixXd* J_tangent) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  const double d_influence = options_.influence_distance;
  const double width = d_influence - options_.min_distance;
  g.setZero();
  for (int i = 0; i < static_cast<int>(pairs_.size()); ++i) {
    const CollisionPair& pair = pairs_[i];
    const int row = options_.one_row_per_pair ? i : 0;
    const CollisionShapeInfo& info_a = shapes_->info(pair.a);
    const CollisionShapeInfo& info_b = shapes_->info(pair.b);
    const Eigen::Isometry3d X_WGa = ShapePose(data, pair.a);
    const Eigen::Isometry3d X_WGb = ShapePose(data, pair.b);
    // Bounding volumes give a lower bound on the distance: skip pairs surely out of range.
    if (DistanceLowerBound(info_a, X_WGa, info_b, X_WGb) >= d_influence) continue;
    const ShapeDistance result = shapes_->Distance(pair.a, X_WGa, pair.b, X_WGb);
    const double s = (d_influence - result.distance) / width;
    if (s <= 0.0) continue;
    // phi = s^k up to s = 1 (d = d_min), then its tangent line 1 + k (s - 1): deep overlaps
    // keep a gradient that pushes apart without s^k amplifying FCL's depth noise.
    const double k = options_.exponent;
    const double scale = width / k;
    const double s_k1 = s < 1.0 ? std::pow(s, k - 1.0) : 1.0;
    g[row] += scale * (s < 1.0 ? s_k1 * s : 1.0 + k * (s - 1.0));
    if (!J_tangent) continue;
    // n: direction in which moving A's witness point increases the distance.
    Eigen::Vector3d n = result.p_WA - result.p_WB;
    const double separation = n.norm();
    if (separation > 1e-12 && std::abs(result.distance) > 1e-12) {
      n /= result.distance;
    } else {
      n = X_WGa * info_a.p_GC - X_WGb * info_b.p_GC;  // touching: between the centres
      n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    }
    const double dphi_dd = -s_k1;  // scale * d phi / dd
    if (info_a.body >= 0) {
      const Eigen::Vector3d p_BA = data.X_WB[info_a.body].inverse() * result.p_WA;
      PointJacobian(m, data, info_a.body, p_BA, J_a_);
      J_tangent->row(row).noalias() += dphi_dd * (n.transpose() * J_a_);
    }
    if (info_b.body >= 0) {
      const Eigen::Vector3d p_BB = data.X_WB[info_b.body].inverse() * result.p_WB;
      PointJacobian(m, data, info_b.body, p_BB, J_b_);
      J_tangent->row(row).noalias() -= dphi_dd * (n.transpose() * J_b_);
    }
  }
}

}  // namespace wbp
