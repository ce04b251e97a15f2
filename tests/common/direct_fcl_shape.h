#pragma once
/// @file
/// Builds an FCL shape straight from a model's CollisionGeometry, without wbp's collision code,
/// so tests can re-check distances independently. Primitives only (null for meshes).

#include <fcl/fcl.h>

#include <memory>

#include "core/model/model.h"

namespace wbp::testing {

inline std::shared_ptr<fcl::CollisionGeometryd> DirectFclShape(const CollisionGeometry& g) {
  switch (g.type) {
    case CollisionGeometry::Type::kBox:
      return std::make_shared<fcl::Boxd>(g.box_size);
    case CollisionGeometry::Type::kSphere:
      return std::make_shared<fcl::Sphered>(g.radius);
    case CollisionGeometry::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(g.radius, g.length);
    case CollisionGeometry::Type::kCapsule:
      return std::make_shared<fcl::Capsuled>(g.radius, g.length);
    default:
      return nullptr;
  }
}

}  // namespace wbp::testing
