#pragma once
/// @file
/// Normalising a validated URDF document to what urdfdom accepts, while recording the parts of
/// Drake's dialect (and the values) that urdfdom would lose.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/model/model.h"
#include "core/model/urdf_xml_reader.h"

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace wbp {

/// A Drake-dialect top-level `<frame name link xyz rpy>` element.
struct UrdfFrameElement {
  std::string name;
  std::string link;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();  ///< Frame F in link frame L.
};

/// A joint's `<mimic joint multiplier offset>` element (multiplier 1 and offset 0 if absent).
struct UrdfMimicElement {
  std::string source_joint;
  double multiplier = 1.0;
  double offset = 0.0;  ///< rad or m
};

/// What urdfdom does not read and the loader takes from here instead.
struct UrdfDialectRecord {
  std::vector<UrdfFrameElement> frames;
  /// Capsules by (link name, index of the `<collision>` in that link): (radius, length), m.
  std::map<std::pair<std::string, int>, std::pair<double, double>> capsules;
  /// Limits of each joint as written, absent values infinite (urdfdom defaults them to 0).
  std::map<std::string, JointLimits> joint_limits;
  /// `<mimic>` of each 1-dof joint that has one, by joint name.
  std::map<std::string, UrdfMimicElement> mimics;
};

/// Rewrites `robot` (validated by ValidateUrdfDocument) in place for urdfdom: removes the
/// default `xmlns` attribute, the top-level `<frame>` elements, `<visual>`, `<material>`,
/// `<transmission>`, `<gazebo>`, `<mimic>`, `<dynamics>`, `<calibration>` and
/// `<safety_controller>` elements (wbp does not use them), replaces `<capsule>` by `<cylinder>`
/// and gives every 1-dof joint a `<limit>` with effort and velocity. Returns what it removed.
UrdfDialectRecord NormalizeUrdfDialect(tinyxml2::XMLElement& robot, const UrdfXmlReader& reader);

}  // namespace wbp
