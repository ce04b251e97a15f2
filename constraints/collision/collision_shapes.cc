#include "constraints/collision/collision_shapes.h"

#include <fcl/fcl.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "constraints/collision/convex_hull.h"
#include "constraints/collision/mesh_vertices.h"

namespace wbp {
namespace {

using FclGeometry = std::shared_ptr<fcl::CollisionGeometryd>;

struct MeshKey {
  std::string path;
  double sx, sy, sz;
  bool operator<(const MeshKey& o) const {
    return std::tie(path, sx, sy, sz) < std::tie(o.path, o.sx, o.sy, o.sz);
  }
};

std::string Describe(const CollisionGeometry& geometry, int body, const Model& model) {
  const std::string owner = body >= 0 ? "body '" + model.bodies[body].name + "'" : "environment";
  return owner + ": collision geometry '" + geometry.name + "'";
}

void RequirePositive(double value, const char* field, const std::string& where) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::runtime_error(where + ": " + field + " must be positive and finite, got " +
                             std::to_string(value));
  }
}

// Sizes beyond kMaxCollisionShapeSize are refused: FCL's distances lose precision with the
// scale (a box 1e18 m tall reads 1e-2 m off), so such a shape would make the constraint and
// the independent check disagree.
void RequireBoundedSize(double value, const char* field, const std::string& where) {
  if (!(value <= kMaxCollisionShapeSize)) {
    throw std::runtime_error(where + ": " + field + " is " + std::to_string(value) +
                             " m; expected at most " + std::to_string(kMaxCollisionShapeSize) +
                             " m (collision distances lose precision at larger scales)");
  }
}

}  // namespace

struct CollisionShapes::Impl {
  std::vector<FclGeometry> geometries;
  struct CachedHull {
    FclGeometry convex;
    Eigen::Vector3d p_GC = Eigen::Vector3d::Zero();
    double radius = 0.0;
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  };
  std::map<MeshKey, CachedHull> hulls;  // one hull per distinct mesh file and scale
  fcl::DistanceRequestd request;

  Impl() {
    request.enable_nearest_points = true;
    // FCL 0.7's signed distance (libccd EPA) aborts on an internal assertion for some
    // overlapping pairs (even two spheres), so overlaps are measured by collide() instead.
    request.enable_signed_distance = false;
    request.distance_tolerance = 1e-14;
    request.gjk_solver_type = fcl::GST_LIBCCD;
  }

  // Builds the FCL object of one geometry and fills its bounding sphere.
  FclGeometry Make(const CollisionGeometry& g, const std::string& where, CollisionShapeInfo& info) {
    using Type = CollisionGeometry::Type;
    switch (g.type) {
      case Type::kBox:
        for (int k = 0; k < 3; ++k) {
          RequirePositive(g.box_size[k], "box size", where);
          RequireBoundedSize(g.box_size[k], "box size", where);
        }
        info.bounding_radius = 0.5 * g.box_size.norm();
        info.half_extents_G = 0.5 * g.box_size;
        return std::make_shared<fcl::Boxd>(g.box_size);
      case Type::kSphere:
        RequirePositive(g.radius, "radius", where);
        RequireBoundedSize(g.radius, "radius", where);
        RequireBoundedSize(g.length, "length", where);
        info.bounding_radius = g.radius;
        info.half_extents_G.setConstant(g.radius);
        return std::make_shared<fcl::Sphered>(g.radius);
      case Type::kCylinder:
        RequirePositive(g.radius, "radius", where);
        RequireBoundedSize(g.radius, "radius", where);
        RequireBoundedSize(g.length, "length", where);
        RequirePositive(g.length, "length", where);
        info.bounding_radius = std::hypot(g.radius, 0.5 * g.length);
        info.half_extents_G = Eigen::Vector3d(g.radius, g.radius, 0.5 * g.length);
        return std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      case Type::kCapsule:
        RequirePositive(g.radius, "radius", where);
        RequireBoundedSize(g.radius, "radius", where);
        RequireBoundedSize(g.length, "length", where);
        if (!(g.length >= 0.0) || !std::isfinite(g.length)) {
          throw std::runtime_error(where + ": capsule length must be >= 0 and finite");
        }
        info.bounding_radius = g.radius + 0.5 * g.length;
        info.half_extents_G = Eigen::Vector3d(g.radius, g.radius, g.radius + 0.5 * g.length);
        return std::make_shared<fcl::Capsuled>(g.radius, g.length);
      case Type::kMesh:
        return MakeHull(g, where, info);
    }
    throw std::runtime_error(where + ": unknown geometry type");
  }

  FclGeometry MakeHull(const CollisionGeometry& g, const std::string& where,
                       CollisionShapeInfo& info) {
    for (int k = 0; k < 3; ++k) RequirePositive(g.mesh_scale[k], "mesh scale", where);
    const MeshKey key{g.mesh_path, g.mesh_scale.x(), g.mesh_scale.y(), g.mesh_scale.z()};
    auto found = hulls.find(key);
    if (found == hulls.end()) found = hulls.emplace(key, BuildHull(g, where)).first;
    info.p_GC = found->second.p_GC;
    info.bounding_radius = found->second.radius;
    RequireBoundedSize(info.bounding_radius + info.p_GC.norm(), "mesh extent (scaled)", where);
    info.half_extents_G = found->second.half_extents;
    return found->second.convex;
  }

  static CachedHull BuildHull(const CollisionGeometry& g, const std::string& where) {
    ConvexHull hull;
    try {
      hull = ComputeConvexHull(LoadMeshVertices(g.mesh_path, g.mesh_scale));
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": mesh '" + g.mesh_path + "': " + e.what());
    }
    CachedHull cached;
    Eigen::Vector3d lo = hull.vertices[0], hi = hull.vertices[0];
    for (const Eigen::Vector3d& v : hull.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    cached.p_GC = 0.5 * (lo + hi);
    cached.half_extents = 0.5 * (hi - lo);
    for (const Eigen::Vector3d& v : hull.vertices) {
      cached.radius = std::max(cached.radius, (v - cached.p_GC).norm());
    }
    auto vertices =
        std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
    auto faces = std::make_shared<std::vector<int>>();
    faces->reserve(4 * hull.triangles.size());
    for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    cached.convex =
        std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
    return cached;
  }
};

CollisionShapes::CollisionShapes(const Model& model,
                                 const std::vector<CollisionGeometry>& environment)
    : impl_(std::make_unique<Impl>()) {
  auto add = [&](const CollisionGeometry& g, int body) {
    CollisionShapeInfo info;
    info.name = g.name;
    info.body = body;
    info.X_BG = g.X_BG;
    info.type = g.type;
    info.radius = g.radius;
    info.length = g.length;
    info.box_size = g.box_size;
    impl_->geometries.push_back(impl_->Make(g, Describe(g, body, model), info));
    impl_->geometries.back()->computeLocalAABB();
    info_.push_back(info);
  };
  for (int b = 0; b < model.num_bodies(); ++b) {
    for (const CollisionGeometry& g : model.bodies[b].collisions) add(g, b);
  }
  num_model_shapes_ = size();
  for (const CollisionGeometry& g : environment) add(g, -1);
}

CollisionShapes::~CollisionShapes() = default;

double DistanceLowerBound(const CollisionShapeInfo& a, const Eigen::Isometry3d& X_WGa,
                          const CollisionShapeInfo& b, const Eigen::Isometry3d& X_WGb) {
  const Eigen::Vector3d c_a = X_WGa * a.p_GC;
  const Eigen::Vector3d c_b = X_WGb * b.p_GC;
  const double sphere_gap = (c_a - c_b).norm() - a.bounding_radius - b.bounding_radius;
  // World-aligned boxes of the rotated local boxes: half extents |R| h.
  const Eigen::Vector3d h_a = X_WGa.linear().cwiseAbs() * a.half_extents_G;
  const Eigen::Vector3d h_b = X_WGb.linear().cwiseAbs() * b.half_extents_G;
  const Eigen::Vector3d gap = ((c_a - c_b).cwiseAbs() - h_a - h_b).cwiseMax(0.0);
  return std::max(sphere_gap, gap.norm());
}

ShapeDistance CollisionShapes::Distance(int a, const Eigen::Isometry3d& X_WGa, int b,
                                        const Eigen::Isometry3d& X_WGb) const {
  fcl::Transform3d X_a, X_b;
  X_a.matrix() = X_WGa.matrix();
  X_b.matrix() = X_WGb.matrix();
  fcl::DistanceResultd result;
  fcl::distance(impl_->geometries[a].get(), X_a, impl_->geometries[b].get(), X_b, impl_->request,
                result);
  ShapeDistance out;
  out.distance = result.min_distance;
  out.p_WA = result.nearest_points[0];
  out.p_WB = result.nearest_points[1];
  if (result.min_distance > 0.0) return out;
  // Overlap: penetration depth, contact normal (from a to b) and point from FCL's collision
  // query (libccd MPR or closed forms). The deepest points are placed half the depth on either
  // side of the contact point, so that (p_WA - p_WB) / distance = -normal.
  fcl::CollisionRequestd collision_request(1, true);
  collision_request.gjk_tolerance = 1e-12;
  fcl::CollisionResultd collision_result;
  fcl::collide(impl_->geometries[a].get(), X_a, impl_->geometries[b].get(), X_b, collision_request,
               collision_result);
  if (collision_result.numContacts() == 0) {
    out.distance = 0.0;  // touching within GJK's tolerance
    return out;
  }
  const fcl::Contactd& contact = collision_result.getContact(0);
  const double depth = std::max(contact.penetration_depth, 0.0);
  out.distance = -depth;
  out.p_WA = contact.pos + 0.5 * depth * contact.normal;
  out.p_WB = contact.pos - 0.5 * depth * contact.normal;
  return out;
}

}  // namespace wbp
