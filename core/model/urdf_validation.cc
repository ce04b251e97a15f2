#include "core/model/urdf_validation.h"

#include <tinyxml2.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/model/inertia.h"

namespace wbp {
namespace {

using tinyxml2::XMLElement;

bool IsGeometryName(const std::string& name) {
  return name == "box" || name == "sphere" || name == "cylinder" || name == "mesh" ||
         name == "capsule" || name == "drake:capsule";
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

void ValidateOriginOf(const XMLElement& element, const UrdfXmlReader& reader) {
  reader.Origin(element);  // throws on bad numbers
}

void ValidateInertial(const XMLElement& link, const UrdfXmlReader& reader,
                      std::vector<std::string>& warnings) {
  const XMLElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return;
  ValidateOriginOf(*inertial, reader);
  const XMLElement* mass_element = inertial->FirstChildElement("mass");
  if (mass_element == nullptr) {
    throw reader.Error(*inertial, "missing <mass value=\"...\"/>; expected the mass in kg");
  }
  const double mass = reader.RequiredDouble(*mass_element, "value");
  if (mass < 0.0) {
    throw reader.Error(*mass_element,
                       "negative mass " + Number(mass) + " kg; expected a mass >= 0");
  }
  const XMLElement* inertia_element = inertial->FirstChildElement("inertia");
  if (inertia_element == nullptr) {
    throw reader.Error(*inertial,
                       "missing <inertia ixx ixy ixz iyy iyz izz/>; expected the rotational "
                       "inertia about the centre of mass in kg m^2");
  }
  const double ixx = reader.RequiredDouble(*inertia_element, "ixx");
  const double ixy = reader.RequiredDouble(*inertia_element, "ixy");
  const double ixz = reader.RequiredDouble(*inertia_element, "ixz");
  const double iyy = reader.RequiredDouble(*inertia_element, "iyy");
  const double iyz = reader.RequiredDouble(*inertia_element, "iyz");
  const double izz = reader.RequiredDouble(*inertia_element, "izz");
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  Eigen::Vector3d moments = PrincipalMoments(I);
  // Show eigen-solver round-off (e.g. -1e-22 next to 3e-6) as the zero it is.
  const double round_off = 1e-12 * moments.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(moments[i]) <= round_off) moments[i] = 0.0;
  }
  const std::string moments_text = "principal moments " + Number(moments[0]) + ", " +
                                   Number(moments[1]) + ", " + Number(moments[2]) + " kg m^2";
  switch (ClassifyRotationalInertia(I)) {
    case InertiaProblem::kNegativeEigenvalue:
      throw reader.Error(*inertia_element, "inertia is not positive semi-definite (" +
                                               moments_text +
                                               "); expected non-negative principal moments");
    case InertiaProblem::kZeroEigenvalue:
      warnings.push_back(reader.Warning(*inertia_element,
                                        "singular inertia (" + moments_text + "); kept as given"));
      break;
    case InertiaProblem::kTriangleInequality:
      warnings.push_back(reader.Warning(*inertia_element,
                                        "inertia violates the triangle "
                                        "inequality I1 + I2 >= I3 (" +
                                            moments_text + "); kept as given"));
      break;
    case InertiaProblem::kNone:
      break;
  }
  if (mass > 0.0 && mass < 1e-5) {
    warnings.push_back(reader.Warning(
        *mass_element, "tiny mass " + Number(mass) + " kg (< 1e-5 kg); kept as given"));
  }
}

void RequirePositive(const XMLElement& shape, const char* attribute, const UrdfXmlReader& reader,
                     bool allow_zero) {
  const double value = reader.RequiredDouble(shape, attribute);
  if (value < 0.0 || (!allow_zero && value == 0.0)) {
    throw reader.Error(shape,
                       std::string("attribute '") + attribute + "' is " + Number(value) +
                           (allow_zero ? "; expected a value >= 0" : "; expected a value > 0"));
  }
}

void ValidateCollision(const XMLElement& collision, const UrdfXmlReader& reader) {
  ValidateOriginOf(collision, reader);
  const XMLElement* geometry = collision.FirstChildElement("geometry");
  if (geometry == nullptr) {
    throw reader.Error(collision,
                       "missing <geometry>; expected one of box, sphere, cylinder, "
                       "capsule, mesh");
  }
  const XMLElement* shape = geometry->FirstChildElement();
  if (shape == nullptr || !IsGeometryName(shape->Name())) {
    throw reader.Error(shape ? *shape : *geometry,
                       std::string("unsupported geometry ") +
                           (shape ? std::string("<") + shape->Name() + ">" : "(empty)") +
                           "; expected one of box, sphere, cylinder, capsule, mesh");
  }
  const std::string type = shape->Name();
  if (type == "box") {
    if (shape->Attribute("size") == nullptr) {
      throw reader.Error(*shape, "missing attribute 'size'; expected \"x y z\" in m");
    }
    const Eigen::Vector3d size = reader.Vector3(*shape, "size", Eigen::Vector3d::Zero());
    if ((size.array() < 0.0).any()) {
      throw reader.Error(*shape, "negative box size; expected side lengths >= 0");
    }
  } else if (type == "sphere") {
    RequirePositive(*shape, "radius", reader, true);
  } else if (type == "cylinder" || type == "capsule" || type == "drake:capsule") {
    RequirePositive(*shape, "radius", reader, true);
    RequirePositive(*shape, "length", reader, true);
  } else {  // mesh
    reader.RequiredString(*shape, "filename");
    reader.Vector3(*shape, "scale", Eigen::Vector3d::Ones());
  }
}

struct JointEdge {
  std::string name;
  std::string parent;
  std::string child;
  const XMLElement* element = nullptr;
};

void ValidateJoint(const XMLElement& joint, const UrdfXmlReader& reader,
                   const std::map<std::string, const XMLElement*>& links, JointEdge& edge,
                   std::vector<std::string>& warnings) {
  edge.name = reader.RequiredString(joint, "name");
  edge.element = &joint;
  const char* type_text = joint.Attribute("type");
  if (type_text == nullptr) {
    throw reader.Error(joint,
                       "missing attribute 'type'; expected revolute, continuous, "
                       "prismatic or fixed");
  }
  const std::string type = type_text;
  if (type == "floating" || type == "planar") {
    throw reader.Error(joint, "unsupported joint type '" + type +
                                  "' inside the tree; expected revolute, continuous, prismatic "
                                  "or fixed (only the root link floats, see --fixed-base)");
  }
  if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
    throw reader.Error(joint, "unknown joint type '" + type +
                                  "'; expected revolute, continuous, prismatic or fixed");
  }
  for (const char* role : {"parent", "child"}) {
    const XMLElement* element = joint.FirstChildElement(role);
    if (element == nullptr) {
      throw reader.Error(joint, std::string("missing <") + role + " link=\"...\"/>");
    }
    const std::string link = reader.RequiredString(*element, "link");
    if (links.count(link) == 0) {
      throw reader.Error(*element, std::string(role) + " link '" + link +
                                       "' does not exist; expected the name of a <link>");
    }
    (std::string(role) == "parent" ? edge.parent : edge.child) = link;
  }
  ValidateOriginOf(joint, reader);
  if (const XMLElement* axis = joint.FirstChildElement("axis")) {
    const Eigen::Vector3d xyz = reader.Vector3(*axis, "xyz", Eigen::Vector3d::UnitX());
    if (type != "fixed" && xyz.norm() < 1e-12) {
      throw reader.Error(*axis, "zero joint axis; expected a non-zero direction \"x y z\"");
    }
  }
  if (const XMLElement* limit = joint.FirstChildElement("limit")) {
    const auto lower = reader.OptionalDouble(*limit, "lower");
    const auto upper = reader.OptionalDouble(*limit, "upper");
    for (const char* attribute : {"effort", "velocity"}) {
      const auto value = reader.OptionalDouble(*limit, attribute);
      if (value && *value < 0.0) {
        throw reader.Error(*limit, std::string("attribute '") + attribute + "' is " +
                                       Number(*value) + "; expected a value >= 0");
      }
    }
    if (lower && upper && *lower > *upper && (type == "revolute" || type == "prismatic")) {
      throw reader.Error(*limit, "lower limit " + Number(*lower) + " exceeds upper limit " +
                                     Number(*upper) + "; expected lower <= upper");
    }
  } else if (type == "revolute" || type == "prismatic") {
    warnings.push_back(reader.Warning(joint, "no <limit>; treated as unbounded"));
  }
  if (const XMLElement* mimic = joint.FirstChildElement("mimic")) {
    warnings.push_back(reader.Warning(
        *mimic, "<mimic> is ignored; joint '" + edge.name + "' is an independent coordinate"));
  }
}

// One root, every link reachable from it, no link with two parents (no loops).
void ValidateTree(const std::map<std::string, const XMLElement*>& links,
                  const std::vector<JointEdge>& joints, const XMLElement& robot,
                  const UrdfXmlReader& reader) {
  std::map<std::string, const JointEdge*> parent_joint;
  for (const JointEdge& joint : joints) {
    if (joint.parent == joint.child) {
      throw reader.Error(*joint.element, "kinematic loop: link '" + joint.child +
                                             "' is its own parent; expected a tree");
    }
    auto [it, inserted] = parent_joint.emplace(joint.child, &joint);
    if (!inserted) {
      throw reader.Error(*joint.element,
                         "link '" + joint.child + "' has two parents (joints '" + it->second->name +
                             "' and '" + joint.name +
                             "'): kinematic loops are not supported; expected a tree");
    }
  }
  std::vector<std::string> roots;
  for (const auto& [name, element] : links) {
    if (parent_joint.count(name) == 0) roots.push_back(name);
  }
  if (roots.size() > 1) {
    std::string list;
    for (const std::string& root : roots) list += (list.empty() ? "'" : ", '") + root + "'";
    throw reader.Error(robot, "several root links (" + list +
                                  "); expected one tree: connect every link by a joint");
  }
  // Walk up from every link; with at most one parent each, a walk longer than the number of
  // links (or one without a root) is a loop.
  for (const auto& [name, element] : links) {
    std::string link = name;
    std::set<std::string> seen;
    std::string path = "'" + link + "'";
    while (parent_joint.count(link)) {
      if (!seen.insert(link).second) {
        throw reader.Error(*parent_joint.at(name)->element,
                           "kinematic loop through links " + path + "; expected a tree");
      }
      link = parent_joint.at(link)->parent;
      path += " <- '" + link + "'";
    }
  }
  if (roots.empty()) throw reader.Error(robot, "no root link; expected a tree");
}

}  // namespace

void ValidateUrdfDocument(const XMLElement& robot, const UrdfXmlReader& reader,
                          std::vector<std::string>& warnings) {
  if (std::string(robot.Name()) != "robot") {
    throw reader.Error(robot,
                       std::string("root element is <") + robot.Name() + ">; expected <robot>");
  }
  reader.RequiredString(robot, "name");
  std::map<std::string, const XMLElement*> links;
  std::set<std::string> frame_names;
  for (const XMLElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string name = reader.RequiredString(*link, "name");
    if (!links.emplace(name, link).second) {
      throw reader.Error(*link, "duplicate link name '" + name + "'; expected unique names");
    }
    ValidateInertial(*link, reader, warnings);
    for (const XMLElement* collision = link->FirstChildElement("collision"); collision != nullptr;
         collision = collision->NextSiblingElement("collision")) {
      ValidateCollision(*collision, reader);
    }
    for (const XMLElement* visual = link->FirstChildElement("visual"); visual != nullptr;
         visual = visual->NextSiblingElement("visual")) {
      ValidateOriginOf(*visual, reader);
    }
  }
  if (links.empty()) throw reader.Error(robot, "no <link>; expected at least one link");
  std::vector<JointEdge> joints;
  std::set<std::string> joint_names;
  for (const XMLElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    JointEdge edge;
    ValidateJoint(*joint, reader, links, edge, warnings);
    if (!joint_names.insert(edge.name).second) {
      throw reader.Error(*joint, "duplicate joint name '" + edge.name + "'; expected unique names");
    }
    joints.push_back(edge);
  }
  ValidateTree(links, joints, robot, reader);
  for (const XMLElement* frame = robot.FirstChildElement("frame"); frame != nullptr;
       frame = frame->NextSiblingElement("frame")) {
    const std::string name = reader.RequiredString(*frame, "name");
    const std::string link = reader.RequiredString(*frame, "link");
    if (links.count(link) == 0) {
      throw reader.Error(*frame,
                         "link '" + link + "' does not exist; expected the name of a <link>");
    }
    if (links.count(name) || !frame_names.insert(name).second) {
      throw reader.Error(*frame, "frame name '" + name +
                                     "' is already used by a link or frame; expected a unique "
                                     "name");
    }
    reader.Vector3(*frame, "xyz", Eigen::Vector3d::Zero());
    reader.Vector3(*frame, "rpy", Eigen::Vector3d::Zero());
  }
  static const std::set<std::string> kKnownTopLevel = {"link",     "joint",        "frame",
                                                       "material", "transmission", "gazebo"};
  for (const XMLElement* child = robot.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    if (kKnownTopLevel.count(child->Name()) == 0) {
      warnings.push_back(reader.Warning(
          *child, std::string("element <") + child->Name() + "> is not used by wbp; ignored"));
    }
  }
}

}  // namespace wbp
