#pragma once
/// @file
/// What a page draws of the robot: its visual geometry where the model has any, else its
/// collision shapes; meshes read (viewer/mesh_triangles.h), decimated to a triangle budget
/// (viewer/mesh_decimation.h) and quantised to 16 bits per coordinate, as JSON for the page.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/visual_model.h"

namespace wbp::viewer {

/// Sizes of what RobotGeometryJson embedded.
struct RobotGeometryStatistics {
  bool visual = false;     ///< true: the visual model; false: collision shapes
  int shapes = 0;          ///< shapes drawn
  int meshes = 0;          ///< distinct mesh files embedded
  int triangles_read = 0;  ///< triangles in those files
  int triangles_kept = 0;  ///< after decimation
  std::size_t bytes = 0;   ///< base64 bytes of mesh data
};

/// The robot's geometry as a JSON object:
/// {"source": "visual" | "collision",
///  "shapes": [{"body", "name", "type": "box" | "sphere" | "cylinder" | "capsule" | "mesh",
///              "size" (box, m), "radius", "length" (m), "mesh" (index), "X_BG" (4 x 4,
///              column-major), "rgba"}],
///  "meshes": [{"file", "lo", "hi" (bounding box, m), "positions" (base64 uint16 x, y, z per
///              vertex, lo + q / 65535 (hi - lo)), "indices" (base64 uint16 or uint32),
///              "index_bytes", "triangles", "triangles_read"}]}.
/// Mesh files are read once however many shapes use them; the decimation budget is
/// `max_triangles` for the whole robot, shared in proportion to each file's triangle count
/// (at least 64 each). A mesh that cannot be read is left out with a warning.
nlohmann::json RobotGeometryJson(const Model& model, const VisualModel& visual_model,
                                 int max_triangles, RobotGeometryStatistics* statistics,
                                 std::vector<std::string>& warnings);

}  // namespace wbp::viewer
