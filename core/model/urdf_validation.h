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

/// Validates the `<robot>` element: names present and unique; every number finite; links'
/// masses >= 0 and inertias not clearly indefinite; joint types supported (revolute, continuous,
/// prismatic, fixed), parent and child links existing, non-zero axes, lower <= upper; the links
/// form one tree (one root, no link with two parents, no loop); collision geometry known;
/// Drake `<frame>` elements on existing links. Degenerate inertias (a zero principal moment,
/// the triangle inequality violated, 0 < mass < 1e-5 kg) and ignored elements (`<mimic>`,
/// unknown top-level elements) append a warning.
/// @throws std::runtime_error "<file>: <element> (line N): <what is wrong, what was expected>".
void ValidateUrdfDocument(const tinyxml2::XMLElement& robot, const UrdfXmlReader& reader,
                          std::vector<std::string>& warnings);

}  // namespace wbp
