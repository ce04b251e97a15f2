#pragma once
/// @file
/// Checks of a URDF document (Drake dialect included) before urdfdom parses it, so that every
/// problem a user can make gets a message naming the file, the element and its line.

#include <string>
#include <vector>

#include "core/model/urdf_xml_reader.h"

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace wbp {

/// Choices of ValidateUrdfDocument (from UrdfLoadOptions).
struct UrdfValidationOptions {
  /// true: an invalid inertia (a negative principal moment, or I1 + I2 < I3) is an error;
  /// false: a warning, and the inertia is kept as given.
  bool strict_inertia = false;
  /// Principal moments within inertia_round_off * M L^2 of zero count as zero (M: total mass in
  /// kg, L: sum of the joint offsets plus the largest CoM offset in m).
  double inertia_round_off = 1e-12;
  /// true: `<mimic>` is ignored with a warning (each joint keeps its coordinate); false: mimic
  /// elements are checked (existing, independent 1-dof source joint, no cycle).
  bool independent_mimic_joints = false;
};

/// Validates the `<robot>` element: names present and unique; every number finite; links'
/// masses >= 0; joint types supported (revolute, continuous,
/// prismatic, fixed), parent and child links existing, non-zero axes, lower <= upper; the links
/// form one tree (one root, no link with two parents, no loop); collision geometry known;
/// Drake `<frame>` elements on existing links; `<mimic>` naming an existing revolute, continuous
/// or prismatic joint (a chain of mimics is allowed, a cycle is not). Invalid inertias (a
/// negative principal moment or the triangle inequality violated, beyond round-off) are errors
/// if `options.strict_inertia`, warnings otherwise; degenerate ones (a zero principal moment,
/// 0 < mass < 1e-5 kg) and ignored elements (unknown top-level elements, `<mimic>` on a fixed
/// joint or with `independent_mimic_joints`) append a warning.
/// @throws std::runtime_error "<file>: <element> (line N): <what is wrong, what was expected>".
void ValidateUrdfDocument(const tinyxml2::XMLElement& robot, const UrdfXmlReader& reader,
                          const UrdfValidationOptions& options, std::vector<std::string>& warnings);

}  // namespace wbp
