#include "constraints/trajectory/centroidal_dynamics_constraint.h"

#include <stdexcept>

#include "constraints/spec_reader.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "constraints/trajectory/trajectory_support.h"

namespace wbp {
namespace {

// Positions of the fixed blocks.
constexpr int kCom = 0;
constexpr int kComAcceleration = 1;
constexpr int kAngularMomentumRate = 2;

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Eigen::Vector3d MeanPoint(const Eigen::Map<const Eigen::VectorXd>& points, int num_points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < num_points; ++i) sum += points.segment<3>(3 * i);
  return sum / num_points;
}

// Writes a dense 3 x 3 matrix, row-major, into values starting at `offset`.
void Put(const Eigen::Matrix3d& M, Eigen::Map<Eigen::VectorXd>& values, int offset) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) values[offset + 3 * r + c] = M(r, c);
}

}  // namespace

CentroidalDynamicsConstraint::CentroidalDynamicsConstraint(std::string name, double mass,
                                                           const Eigen::Vector3d& gravity_W,
                                                           std::vector<Contact> contacts)
    : ConstraintBlock(std::move(name)),
      mass_(mass),
      gravity_W_(gravity_W),
      weight_(mass * gravity_W.norm()),
      contacts_(std::move(contacts)) {
  if (!(weight_ > 0.0)) {
    throw std::invalid_argument(this->name() + ": the weight m |g| must be positive");
  }
  int position = 3;
  for (const Contact& contact : contacts_) {
    if (contact.num_points < 1) {
      throw std::invalid_argument(this->name() + ": a contact needs at least one point");
    }
    points_position_.push_back(position);
    position += contact.has_torque ? 3 : 2;
  }
}

std::vector<int> CentroidalDynamicsConstraint::block_sizes() const {
  std::vector<int> sizes = {3, 3, 3};
  for (const Contact& contact : contacts_) {
    sizes.push_back(3 * contact.num_points);
    sizes.push_back(3);
    if (contact.has_torque) sizes.push_back(3);
  }
  return sizes;
}

std::string CentroidalDynamicsConstraint::row_name(int row) const {
  static const char* names[] = {"newton_x", "newton_y", "newton_z",
                                "euler_x",  "euler_y",  "euler_z"};
  if (row < 0 || row >= 6) return ConstraintBlock::row_name(row);
  return name() + "[" + names[row] + "]";
}

std::vector<SparsityPattern> CentroidalDynamicsConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(block_sizes().size());
  patterns[kCom].AddDense(3, 3, 3, 0);  // Euler: [F]x
  for (int i = 0; i < 3; ++i) {
    patterns[kComAcceleration].Add(i, i);
    patterns[kAngularMomentumRate].Add(3 + i, i);
  }
  for (size_t j = 0; j < contacts_.size(); ++j) {
    const int p = points_position_[j];
    patterns[p].AddDense(3, 3 * contacts_[j].num_points, 3, 0);  // Euler: [F]x / m_j
    for (int i = 0; i < 3; ++i) patterns[p + 1].Add(i, i);       // Newton: -I
    patterns[p + 1].AddDense(3, 3, 3, 0);                        // Euler: -[c - r]x
    if (contacts_[j].has_torque) {
      for (int i = 0; i < 3; ++i) patterns[p + 2].Add(3 + i, i);  // Euler: -I
    }
  }
  return patterns;
}

void CentroidalDynamicsConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                            const BlockOutputs* jacobian) const {
  const Eigen::Vector3d r = x[kCom];
  Eigen::Vector3d newton = mass_ * (Eigen::Vector3d(x[kComAcceleration]) - gravity_W_);
  Eigen::Vector3d euler = x[kAngularMomentumRate];
  Eigen::Matrix3d sum_skew_F = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < contacts_.size(); ++j) {
    const int p = points_position_[j];
    const int m_j = contacts_[j].num_points;
    const Eigen::Vector3d c = MeanPoint(x[p], m_j);
    const Eigen::Vector3d F = x[p + 1];
    newton -= F;
    euler -= (c - r).cross(F);
    if (contacts_[j].has_torque) euler -= Eigen::Vector3d(x[p + 2]);
    if (jacobian) {
      const Eigen::Matrix3d skew_F = Skew(F) / weight_;
      sum_skew_F += skew_F;
      auto points = (*jacobian)[p];
      for (int r_row = 0; r_row < 3; ++r_row) {
        for (int col = 0; col < 3 * m_j; ++col) {
          points[r_row * 3 * m_j + col] = skew_F(r_row, col % 3) / m_j;
        }
      }
      auto force = (*jacobian)[p + 1];
      for (int i = 0; i < 3; ++i) force[i] = -1.0 / weight_;
      Put(-Skew(c - r) / weight_, force, 3);
      if (contacts_[j].has_torque) {
        auto torque = (*jacobian)[p + 2];
        for (int i = 0; i < 3; ++i) torque[i] = -1.0 / weight_;
      }
    }
  }
  g.head<3>() = newton / weight_;
  g.tail<3>() = euler / weight_;
  if (!jacobian) return;
  auto com = (*jacobian)[kCom];
  Put(-sum_skew_F, com, 0);
  auto acceleration = (*jacobian)[kComAcceleration];
  auto rate = (*jacobian)[kAngularMomentumRate];
  for (int i = 0; i < 3; ++i) {
    acceleration[i] = mass_ / weight_;
    rate[i] = 1.0 / weight_;
  }
}

std::vector<HessianBlockPattern> CentroidalDynamicsConstraint::hessian_structure() const {
  std::vector<HessianBlockPattern> patterns;
  for (size_t j = 0; j < contacts_.size(); ++j) {
    const int p = points_position_[j];
    HessianBlockPattern force_com;
    force_com.block_a = p + 1;
    force_com.block_b = kCom;
    force_com.pattern = SparsityPattern::Dense(3, 3);
    HessianBlockPattern force_points;
    force_points.block_a = p + 1;
    force_points.block_b = p;
    force_points.pattern = SparsityPattern::Dense(3, 3 * contacts_[j].num_points);
    patterns.push_back(force_com);
    patterns.push_back(force_points);
  }
  return patterns;
}

void CentroidalDynamicsConstraint::EvaluateHessian(const TermContext& x,
                                                   const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                   const BlockOutputs& hessian) const {
  // lambda_e . (-(c - r) x F) / W_g: d2 / dF_i d(c - r)_k = -[lambda_e]x(i, k) / W_g.
  const Eigen::Matrix3d S = Skew(lambda.tail<3>()) / weight_;
  for (size_t j = 0; j < contacts_.size(); ++j) {
    const int m_j = contacts_[j].num_points;
    auto force_com = hessian[2 * j];
    Put(S, force_com, 0);
    auto force_points = hessian[2 * j + 1];
    for (int i = 0; i < 3; ++i) {
      for (int col = 0; col < 3 * m_j; ++col) {
        force_points[i * 3 * m_j + col] = -S(i, col % 3) / m_j;
      }
    }
  }
}

ConstraintType CentroidalDynamicsConstraintType() {
  ConstraintType type;
  type.name = "centroidal_dynamics";
  type.summary =
      "Newton and Euler rows of the centroidal dynamics at each knot (trajectory; / m|g|)";
  type.example_yaml = R"(type: centroidal_dynamics
name: dynamics
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    reader.CheckNoUnknownFields();
    const Model& model = reader.model();
    namespace roles = trajectory_roles;
    for (const Knot& knot : knots.knots) {
      std::vector<BlockId> blocks = {TrajectoryBlock(reader, knot, roles::kCom),
                                     TrajectoryBlock(reader, knot, roles::kComAcceleration),
                                     TrajectoryBlock(reader, knot, roles::kAngularMomentumRate)};
      std::vector<CentroidalDynamicsConstraint::Contact> contacts;
      for (const std::string& name : ContactNamesAt(knot)) {
        const std::optional<BlockId> force = knot.Find(roles::ContactForce(name));
        if (!force) continue;
        const BlockId points = knot.Get(roles::ContactPoints(name));
        CentroidalDynamicsConstraint::Contact contact;
        contact.num_points = problem.block(points).size() / 3;
        blocks.push_back(points);
        blocks.push_back(*force);
        if (const std::optional<BlockId> torque = knot.Find(roles::ContactTorque(name))) {
          contact.has_torque = true;
          blocks.push_back(*torque);
        }
        contacts.push_back(contact);
      }
      problem.AddConstraint(std::make_shared<CentroidalDynamicsConstraint>(
                                KnotEntryName(reader.entry_name(), knot.index), model.total_mass,
                                model.gravity_W, std::move(contacts)),
                            blocks);
    }
  };
  return type;
}

}  // namespace wbp
