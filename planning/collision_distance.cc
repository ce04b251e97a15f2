#include "planning/collision_distance.h"

#include <fcl/fcl.h>

#include <stdexcept>

namespace wbp {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> MakeShape(const CollisionGeometry& g) {
  switch (g.type) {
    case CollisionGeometry::Type::kBox:
      return std::make_shared<fcl::Boxd>(g.box_size);
    case CollisionGeometry::Type::kSphere:
      return std::make_shared<fcl::Sphered>(g.radius);
    case CollisionGeometry::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(g.radius, g.length);
    case CollisionGeometry::Type::kCapsule:
      return std::make_shared<fcl::Capsuled>(g.radius, g.length);
    case CollisionGeometry::Type::kMesh:
      return nullptr;
  }
  return nullptr;
}

}  // namespace

struct CollisionDistances::Impl {
  struct Side {
    int body = -1;
    Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
    std::shared_ptr<fcl::CollisionGeometryd> shape;
  };
  std::vector<std::pair<Side, Side>> pairs;
};

CollisionDistances::CollisionDistances(
    const Model& model, const std::vector<std::pair<std::string, std::string>>& pairs,
    const std::string& where)
    : impl_(std::make_unique<Impl>()) {
  auto find = [&](const std::string& name, const std::string& field) {
    for (int b = 0; b < model.num_bodies(); ++b) {
      for (const CollisionGeometry& g : model.bodies[b].collisions) {
        if (g.name == name) return Impl::Side{b, g.X_BG, MakeShape(g)};
      }
    }
    throw std::runtime_error(field + ": model '" + model.name +
                             "' has no collision geometry named '" + name + "'");
  };
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string field = where + "[" + std::to_string(i) + "]";
    impl_->pairs.emplace_back(find(pairs[i].first, field + ".a"),
                              find(pairs[i].second, field + ".b"));
  }
}

CollisionDistances::~CollisionDistances() = default;

bool CollisionDistances::supported(int i) const {
  const auto& pair = impl_->pairs.at(i);
  return pair.first.shape && pair.second.shape;
}

double CollisionDistances::Distance(const KinematicsData& data, int i) const {
  const auto& pair = impl_->pairs.at(i);
  if (!supported(i)) throw std::logic_error("CollisionDistances: pair with a mesh");
  const Eigen::Isometry3d X_WA = data.X_WB[pair.first.body] * pair.first.X_BG;
  const Eigen::Isometry3d X_WB = data.X_WB[pair.second.body] * pair.second.X_BG;
  fcl::Transform3d T_A, T_B;
  T_A.matrix() = X_WA.matrix();
  T_B.matrix() = X_WB.matrix();
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
  fcl::collide(pair.first.shape.get(), T_A, pair.second.shape.get(), T_B, collision_request,
               collision_result);
  if (collision_result.isCollision()) return -1.0;
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  request.enable_signed_distance = false;
  request.distance_tolerance = 1e-12;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(pair.first.shape.get(), T_A, pair.second.shape.get(), T_B, request, result);
  return result.min_distance;
}

}  // namespace wbp
