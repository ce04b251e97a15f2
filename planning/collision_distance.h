#pragma once
/// @file
/// Distances between named collision geometries of a model, computed with FCL directly from the
/// model's CollisionGeometry (not through constraints/collision), for the independent plan
/// checker. Primitives only (box, sphere, cylinder, capsule); a pair with a mesh is reported as
/// unsupported.

#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"

namespace wbp {

/// The FCL distance of pairs of collision geometries named by CollisionGeometry::name.
class CollisionDistances {
 public:
  /// @throws std::runtime_error naming `where` + "[i]" if a geometry name is unknown.
  CollisionDistances(const Model& model,
                     const std::vector<std::pair<std::string, std::string>>& pairs,
                     const std::string& where);
  ~CollisionDistances();
  CollisionDistances(const CollisionDistances&) = delete;
  CollisionDistances& operator=(const CollisionDistances&) = delete;

  /// False if a geometry of pair i is a mesh (not measured).
  bool supported(int i) const;
  /// Distance (m) between the two geometries of pair i at the poses in `data` (after
  /// ForwardKinematics); -1 if they overlap (the depth is not measured: FCL 0.7's signed
  /// distance is unreliable on overlap).
  double Distance(const KinematicsData& data, int i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbp
