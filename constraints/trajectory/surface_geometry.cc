#include "constraints/trajectory/surface_geometry.h"

#include <cmath>
#include <limits>
#include <set>

#include "core/geometry/plane_tangent_basis.h"

namespace wbp {

double SurfaceGeometry::RegionLower() const {
  return type == Type::kBar ? 0.0 : -std::numeric_limits<double>::infinity();
}

double SurfaceGeometry::RegionUpper() const { return type == Type::kBar ? bar_length() : 0.0; }

namespace {

constexpr double kOnPlaneTolerance = 1e-6;  // m

void CheckFields(const SpecReader& reader, const YAML::Node& node, const std::string& key,
                 const std::set<std::string>& allowed) {
  for (const auto& entry : node) {
    const std::string field = entry.first.Scalar();
    if (!allowed.count(field)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw reader.Error(entry.first, key + "." + field,
                         "unknown field of a surface of this type (accepted: " + list + ")");
    }
  }
}

Eigen::Vector3d Required3(const SpecReader& reader, const YAML::Node& node, const std::string& key,
                          const std::string& field) {
  if (!node[field].IsDefined() || node[field].IsNull()) {
    throw reader.Error(node, key + "." + field, "required list of 3 numbers [x, y, z] is missing");
  }
  return reader.ReadVector3(node[field], key + "." + field);
}

}  // namespace

SurfaceGeometry ReadSurfaceGeometry(SpecReader& reader, const std::string& key, bool plane_only) {
  const YAML::Node node = reader.Get(key);
  if (!node.IsDefined() || node.IsNull()) {
    throw reader.MissingError(key, "required surface map {type: plane | bar, ...} is missing");
  }
  if (!node.IsMap()) {
    throw reader.Error(node, key, "expected a map {type: plane | bar, ...}");
  }
  const YAML::Node type = node["type"];
  if (!type.IsDefined() || !type.IsScalar()) {
    throw reader.Error(node, key + ".type", "required surface type (plane or bar) is missing");
  }
  SurfaceGeometry s;
  if (type.Scalar() == "plane") {
    CheckFields(reader, node, key, {"type", "point", "normal", "region"});
    s.type = SurfaceGeometry::Type::kPlane;
    s.point = Required3(reader, node, key, "point");
    const Eigen::Vector3d n = Required3(reader, node, key, "normal");
    if (!(n.norm() > 1e-12)) throw reader.Error(node["normal"], key + ".normal", "is zero");
    s.normal = n.normalized();
    const YAML::Node region = node["region"];
    if (region.IsDefined() && !region.IsNull()) {
      if (!region.IsSequence() || region.size() < 3 || region.size() > 15) {
        throw reader.Error(region, key + ".region",
                           "expected a list of 3 to 15 vertices [[x, y, z], ...]");
      }
      for (size_t i = 0; i < region.size(); ++i) {
        const std::string field = key + ".region[" + std::to_string(i) + "]";
        const Eigen::Vector3d v = reader.ReadVector3(region[i], field);
        if (std::abs(s.normal.dot(v - s.point)) > kOnPlaneTolerance) {
          throw reader.Error(region[i], field,
                             "vertex is not on the plane (gap " +
                                 std::to_string(s.normal.dot(v - s.point)) + " m)");
        }
        s.region.push_back(v);
      }
      const int m = static_cast<int>(s.region.size());
      for (int j = 0; j < m; ++j) {
        const Eigen::Vector3d e = s.region[(j + 1) % m] - s.region[j];
        const Eigen::Vector3d e_next = s.region[(j + 2) % m] - s.region[(j + 1) % m];
        if (!(e.norm() > 1e-9) || !(s.normal.dot(e.cross(e_next)) > 0.0)) {
          throw reader.Error(region, key + ".region",
                             "the polygon must be convex, without repeated vertices, and "
                             "counter-clockwise seen from the normal (vertex " +
                                 std::to_string((j + 1) % m) + ")");
        }
        s.edge_normals.push_back(e.cross(s.normal).normalized());
      }
    }
    return s;
  }
  if (type.Scalar() == "bar") {
    if (plane_only) {
      throw reader.Error(type, key + ".type", "this type supports plane surfaces only, got 'bar'");
    }
    CheckFields(reader, node, key, {"type", "end_a", "end_b", "radius"});
    s.type = SurfaceGeometry::Type::kBar;
    s.end_a = Required3(reader, node, key, "end_a");
    s.end_b = Required3(reader, node, key, "end_b");
    if (!((s.end_b - s.end_a).norm() > 1e-9)) {
      throw reader.Error(node, key + ".end_b", "the bar's ends coincide");
    }
    if (node["radius"].IsDefined() && !node["radius"].IsNull()) {
      s.radius = reader.ReadDouble(node["radius"], key + ".radius");
    }
    if (s.radius < 0.0) throw reader.Error(node["radius"], key + ".radius", "must be >= 0");
    PlaneTangentBasis((s.end_b - s.end_a).normalized(), s.axis_tangents[0], s.axis_tangents[1]);
    return s;
  }
  throw reader.Error(type, key + ".type", "expected 'plane' or 'bar', got '" + type.Scalar() + "'");
}

}  // namespace wbp
