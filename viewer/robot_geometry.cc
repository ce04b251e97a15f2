#include "viewer/robot_geometry.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "viewer/base64.h"
#include "viewer/mesh_decimation.h"
#include "viewer/mesh_triangles.h"

namespace wbp::viewer {
namespace {

const char* TypeName(CollisionGeometry::Type type) {
  switch (type) {
    case CollisionGeometry::Type::kBox:
      return "box";
    case CollisionGeometry::Type::kSphere:
      return "sphere";
    case CollisionGeometry::Type::kCylinder:
      return "cylinder";
    case CollisionGeometry::Type::kCapsule:
      return "capsule";
    case CollisionGeometry::Type::kMesh:
      return "mesh";
  }
  return "box";
}

// One drawable: a shape on a body with a colour.
struct Drawable {
  int body = 0;
  CollisionGeometry shape;
  bool has_color = false;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

nlohmann::json EncodeMesh(const TriangleMesh& mesh, const std::string& file, int triangles_read) {
  Eigen::Vector3f lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f extent = (hi - lo).cwiseMax(1e-9f);
  std::vector<std::uint16_t> positions;
  positions.reserve(3 * mesh.vertices.size());
  for (const Eigen::Vector3f& v : mesh.vertices) {
    for (int i = 0; i < 3; ++i) {
      const float u = std::clamp((v[i] - lo[i]) / extent[i], 0.0f, 1.0f);
      positions.push_back(static_cast<std::uint16_t>(u * 65535.0f + 0.5f));
    }
  }
  nlohmann::json out;
  out["file"] = file;
  out["lo"] = {lo.x(), lo.y(), lo.z()};
  out["hi"] = {lo.x() + extent.x(), lo.y() + extent.y(), lo.z() + extent.z()};
  out["positions"] = Base64(positions.data(), positions.size() * sizeof(std::uint16_t));
  if (mesh.vertices.size() <= 65535) {
    std::vector<std::uint16_t> indices;
    for (const auto& t : mesh.triangles) {
      for (int i : t) indices.push_back(static_cast<std::uint16_t>(i));
    }
    out["indices"] = Base64(indices.data(), indices.size() * sizeof(std::uint16_t));
    out["index_bytes"] = 2;
  } else {
    std::vector<std::uint32_t> indices;
    for (const auto& t : mesh.triangles) {
      for (int i : t) indices.push_back(static_cast<std::uint32_t>(i));
    }
    out["indices"] = Base64(indices.data(), indices.size() * sizeof(std::uint32_t));
    out["index_bytes"] = 4;
  }
  out["triangles"] = mesh.num_triangles();
  out["triangles_read"] = triangles_read;
  return out;
}

}  // namespace

nlohmann::json RobotGeometryJson(const Model& model, const VisualModel& visual_model,
                                 int max_triangles, RobotGeometryStatistics* statistics,
                                 std::vector<std::string>& warnings) {
  if (max_triangles < 1) throw std::invalid_argument("max_triangles must be >= 1");
  RobotGeometryStatistics stats;
  std::vector<Drawable> drawables;
  stats.visual = !visual_model.empty();
  if (stats.visual) {
    for (const VisualGeometry& g : visual_model.geometries) {
      drawables.push_back(Drawable{g.body, g.shape, g.has_color, g.rgba});
    }
  } else {
    for (int b = 0; b < model.num_bodies(); ++b) {
      for (const CollisionGeometry& g : model.bodies[b].collisions) {
        drawables.push_back(Drawable{b, g, false, Eigen::Vector4d(0.55, 0.6, 0.7, 1.0)});
      }
    }
  }
  // Read every distinct mesh file (path and scale) once.
  struct LoadedMesh {
    TriangleMesh mesh;
    int index = -1;
  };
  std::map<std::pair<std::string, std::vector<double>>, LoadedMesh> meshes;
  std::vector<std::pair<std::string, std::vector<double>>> order;
  for (const Drawable& d : drawables) {
    if (d.shape.type != CollisionGeometry::Type::kMesh) continue;
    const auto key = std::make_pair(
        d.shape.mesh_path, std::vector<double>{d.shape.mesh_scale.x(), d.shape.mesh_scale.y(),
                                               d.shape.mesh_scale.z()});
    if (meshes.count(key)) continue;
    try {
      meshes[key].mesh = LoadTriangleMesh(d.shape.mesh_path, d.shape.mesh_scale);
      order.push_back(key);
      stats.triangles_read += meshes[key].mesh.num_triangles();
    } catch (const std::exception& e) {
      warnings.push_back(std::string(e.what()) + "; shape '" + d.shape.name + "' not drawn");
      meshes[key].index = -2;  // unreadable
    }
  }
  nlohmann::json out;
  out["source"] = stats.visual ? "visual" : "collision";
  out["meshes"] = nlohmann::json::array();
  for (const auto& key : order) {
    LoadedMesh& loaded = meshes[key];
    const int read = loaded.mesh.num_triangles();
    const double share =
        stats.triangles_read > 0 ? static_cast<double>(read) / stats.triangles_read : 1.0;
    const int budget = std::max(64, static_cast<int>(share * max_triangles));
    const TriangleMesh kept = DecimateMesh(loaded.mesh, budget);
    if (kept.triangles.empty()) continue;
    loaded.index = static_cast<int>(out["meshes"].size());
    nlohmann::json encoded = EncodeMesh(kept, key.first, read);
    stats.bytes += encoded["positions"].get_ref<const std::string&>().size() +
                   encoded["indices"].get_ref<const std::string&>().size();
    stats.triangles_kept += kept.num_triangles();
    if (kept.rgba) loaded.mesh.rgba = kept.rgba;
    out["meshes"].push_back(encoded);
  }
  stats.meshes = static_cast<int>(out["meshes"].size());
  out["shapes"] = nlohmann::json::array();
  for (const Drawable& d : drawables) {
    nlohmann::json shape;
    shape["body"] = d.body;
    shape["name"] = d.shape.name;
    shape["type"] = TypeName(d.shape.type);
    Eigen::Vector4d rgba = d.rgba;
    switch (d.shape.type) {
      case CollisionGeometry::Type::kBox:
        shape["size"] = {d.shape.box_size.x(), d.shape.box_size.y(), d.shape.box_size.z()};
        break;
      case CollisionGeometry::Type::kSphere:
        shape["radius"] = d.shape.radius;
        break;
      case CollisionGeometry::Type::kCylinder:
      case CollisionGeometry::Type::kCapsule:
        shape["radius"] = d.shape.radius;
        shape["length"] = d.shape.length;
        break;
      case CollisionGeometry::Type::kMesh: {
        const auto key = std::make_pair(
            d.shape.mesh_path, std::vector<double>{d.shape.mesh_scale.x(), d.shape.mesh_scale.y(),
                                                   d.shape.mesh_scale.z()});
        const LoadedMesh& loaded = meshes.at(key);
        if (loaded.index < 0) continue;
        shape["mesh"] = loaded.index;
        if (!d.has_color && loaded.mesh.rgba) rgba = loaded.mesh.rgba->cast<double>();
        break;
      }
    }
    const Eigen::Matrix4d X = d.shape.X_BG.matrix();
    shape["X_BG"] = std::vector<double>(X.data(), X.data() + 16);
    shape["rgba"] = {rgba[0], rgba[1], rgba[2], rgba[3]};
    out["shapes"].push_back(shape);
    ++stats.shapes;
  }
  if (statistics != nullptr) *statistics = stats;
  return out;
}

}  // namespace wbp::viewer
