#include "core/model/urdf_visuals.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/model/package_path.h"
#include "core/model/urdf_xml_reader.h"

namespace wbp {
namespace {

using tinyxml2::XMLElement;

// The RGBA of a `<material>` element's `<color>`, if it has a readable one.
std::optional<Eigen::Vector4d> MaterialColor(const XMLElement& material) {
  const XMLElement* color = material.FirstChildElement("color");
  if (color == nullptr || color->Attribute("rgba") == nullptr) return std::nullopt;
  std::istringstream in(color->Attribute("rgba"));
  Eigen::Vector4d rgba;
  for (int i = 0; i < 4; ++i) {
    if (!(in >> rgba[i]) || !std::isfinite(rgba[i])) return std::nullopt;
  }
  return rgba.cwiseMax(0.0).cwiseMin(1.0);
}

// Reads the index-th `<visual>` of `link` (shape in the link frame, mesh URI as given).
// @throws std::runtime_error (UrdfXmlReader) on anything unreadable.
VisualGeometry ReadVisual(const XMLElement& link, const XMLElement& visual, int index,
                          const std::map<std::string, Eigen::Vector4d>& materials,
                          const UrdfXmlReader& reader) {
  VisualGeometry out;
  CollisionGeometry& shape = out.shape;
  const char* name = visual.Attribute("name");
  shape.name = name != nullptr && *name != '\0'
                   ? std::string(name)
                   : std::string(link.Attribute("name")) + "_visual_" + std::to_string(index);
  shape.X_BG = reader.Origin(visual);
  const XMLElement* geometry = visual.FirstChildElement("geometry");
  const XMLElement* s = geometry != nullptr ? geometry->FirstChildElement() : nullptr;
  if (s == nullptr) throw reader.Error(visual, "no <geometry> shape");
  const std::string type = s->Name();
  if (type == "box") {
    shape.type = CollisionGeometry::Type::kBox;
    shape.box_size = reader.Vector3(*s, "size", Eigen::Vector3d::Zero());
  } else if (type == "sphere") {
    shape.type = CollisionGeometry::Type::kSphere;
    shape.radius = reader.RequiredDouble(*s, "radius");
  } else if (type == "cylinder" || type == "capsule" || type == "drake:capsule") {
    shape.type =
        type == "cylinder" ? CollisionGeometry::Type::kCylinder : CollisionGeometry::Type::kCapsule;
    shape.radius = reader.RequiredDouble(*s, "radius");
    shape.length = reader.RequiredDouble(*s, "length");
  } else if (type == "mesh") {
    shape.type = CollisionGeometry::Type::kMesh;
    shape.mesh_path = reader.RequiredString(*s, "filename");
    shape.mesh_scale = reader.Vector3(*s, "scale", Eigen::Vector3d::Ones());
  } else {
    throw reader.Error(*s, "unsupported visual geometry <" + type +
                               ">; expected box, sphere, cylinder, capsule or mesh");
  }
  if (const XMLElement* material = visual.FirstChildElement("material")) {
    std::optional<Eigen::Vector4d> rgba = MaterialColor(*material);
    if (!rgba && material->Attribute("name") != nullptr) {
      if (auto it = materials.find(material->Attribute("name")); it != materials.end()) {
        rgba = it->second;
      }
    }
    if (rgba) {
      out.has_color = true;
      out.rgba = *rgba;
    }
  }
  return out;
}

}  // namespace

VisualModel LoadUrdfVisualModelFromString(const Model& model, const std::string& xml,
                                          const std::string& source_name,
                                          const std::string& base_directory,
                                          const std::vector<std::string>& package_path,
                                          std::vector<std::string>* warnings) {
  std::vector<std::string> local;
  std::vector<std::string>& out_warnings = warnings != nullptr ? *warnings : local;
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(source_name + ": not valid XML: " + document.ErrorStr());
  }
  const XMLElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) throw std::runtime_error(source_name + ": no <robot> element");
  const UrdfXmlReader reader(source_name);
  const std::vector<std::string> search_path = PackageSearchPath(package_path, base_directory);

  std::map<std::string, Eigen::Vector4d> materials;
  for (const XMLElement* m = robot->FirstChildElement("material"); m != nullptr;
       m = m->NextSiblingElement("material")) {
    const std::optional<Eigen::Vector4d> rgba = MaterialColor(*m);
    if (rgba && m->Attribute("name") != nullptr) materials[m->Attribute("name")] = *rgba;
  }
  VisualModel visuals;
  for (const XMLElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* link_name = link->Attribute("name");
    const std::optional<int> frame =
        link_name != nullptr ? model.FindFrame(link_name) : std::nullopt;
    int index = 0;
    for (const XMLElement* element = link->FirstChildElement("visual"); element != nullptr;
         element = element->NextSiblingElement("visual"), ++index) {
      if (!frame) continue;  // a link outside the model's tree has no body
      VisualGeometry visual;
      try {
        visual = ReadVisual(*link, *element, index, materials, reader);
      } catch (const std::runtime_error& e) {
        out_warnings.push_back(std::string(e.what()) + "; visual skipped");
        continue;
      }
      const Frame& f = model.frames[*frame];
      visual.body = f.body;
      visual.shape.X_BG = f.X_BF * visual.shape.X_BG;
      if (visual.shape.type == CollisionGeometry::Type::kMesh) {
        if (auto path = ResolveUri(visual.shape.mesh_path, search_path, base_directory)) {
          visual.shape.mesh_path = *path;
        } else {
          out_warnings.push_back(source_name + ": link '" + link_name + "': visual mesh '" +
                                 visual.shape.mesh_path + "' not found (searched " +
                                 std::to_string(search_path.size()) +
                                 " package roots; add one with --package-path or "
                                 "WBP_PACKAGE_PATH); kept as given");
        }
      }
      visuals.geometries.push_back(visual);
    }
  }
  if (warnings == nullptr) {
    for (const std::string& w : local) std::cerr << "wbp: warning: " << w << "\n";
  }
  return visuals;
}

VisualModel LoadUrdfVisualModel(const Model& model, const std::string& urdf_path,
                                const std::vector<std::string>& package_path,
                                std::vector<std::string>* warnings) {
  std::ifstream file(urdf_path, std::ios::binary);
  if (!file) throw std::runtime_error(urdf_path + ": cannot read the URDF file");
  std::ostringstream text;
  text << file.rdbuf();
  const std::string directory =
      std::filesystem::absolute(urdf_path).parent_path().lexically_normal().string();
  return LoadUrdfVisualModelFromString(model, text.str(), urdf_path, directory, package_path,
                                       warnings);
}

}  // namespace wbp
