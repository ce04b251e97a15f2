#pragma once
/// @file
/// The visual geometry of a robot, kept apart from the Model and its collision geometry as in
/// Pinocchio's split of a model's visual and collision geometry models: what viewers draw,
/// never used by kinematics or collision checking. Loaded from a URDF's `<visual>` elements by
/// LoadUrdfVisualModel (core/model/urdf_visuals.h).

#include <Eigen/Core>
#include <vector>

#include "core/model/model.h"

namespace wbp {

/// A visual shape fixed on body `body` of a Model: the shape fields and placement X_BG (m, in the
/// body frame B) of a CollisionGeometry (a mesh's `mesh_path` absolute, `package://` resolved,
/// or the URI as given if it was not found), and its material colour, RGBA in [0, 1]
/// (`has_color` false: the URDF gives none).
struct VisualGeometry {
  int body = 0;
  CollisionGeometry shape;  ///< name: the URDF visual name, or "<link>_visual_<i>".
  bool has_color = false;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

/// Every visual shape of a robot, in URDF document order.
struct VisualModel {
  std::vector<VisualGeometry> geometries;
  bool empty() const { return geometries.empty(); }
};

}  // namespace wbp
