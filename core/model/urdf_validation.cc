#include "core/model/urdf_validation.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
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

// The inertial data of one link, read and range-checked, classified once the model's scale is
// known.
struct LinkInertial {
  const XMLElement* inertia_element = nullptr;
  double mass = 0.0;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  double com_offset = 0.0;  ///< |inertial origin| (m), part of the model's size.
};

std::optional<LinkInertial> ReadInertial(const XMLElement& link, const UrdfXmlReader& reader,
                                         std::vector<std::string>& warnings) {
  const XMLElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return std::nullopt;
  LinkInertial out;
  out.com_offset = reader.Origin(*inertial).translation().norm();  // throws on bad numbers
  const XMLElement* mass_element = inertial->FirstChildElement("mass");
  if (mass_element == nullptr) {
    throw reader.Error(*inertial, "missing <mass value=\"...\"/>; expected the mass in kg");
  }
  out.mass = reader.RequiredDouble(*mass_element, "value");
  if (out.mass < 0.0) {
    throw reader.Error(*mass_element,
                       "negative mass " + Number(out.mass) + " kg; expected a mass >= 0");
  }
  const XMLElement* inertia_element = inertial->FirstChildElement("inertia");
  if (inertia_element == nullptr) {
    throw reader.Error(*inertial,
                       "missing <inertia ixx ixy ixz iyy iyz izz/>; expected the rotational "
                       "inertia about the centre of mass in kg m^2");
  }
  out.inertia_element = inertia_element;
  const double ixx = reader.RequiredDouble(*inertia_element, "ixx");
  const double ixy = reader.RequiredDouble(*inertia_element, "ixy");
  const double ixz = reader.RequiredDouble(*inertia_element, "ixz");
  const double iyy = reader.RequiredDouble(*inertia_element, "iyy");
  const double iyz = reader.RequiredDouble(*inertia_element, "iyz");
  const double izz = reader.RequiredDouble(*inertia_element, "izz");
  out.I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  if (out.mass > 0.0 && out.mass < 1e-5) {
    warnings.push_back(reader.Warning(
        *mass_element, "tiny mass " + Number(out.mass) + " kg (< 1e-5 kg); kept as given"));
  }
  return out;
}

// Classifies one link's rotational inertia; `round_off` (kg m^2) is the model's absolute floor.
void CheckInertia(const LinkInertial& link, const UrdfXmlReader& reader,
                  const UrdfValidationOptions& options, double round_off,
                  std::vector<std::string>& warnings) {
  Eigen::Vector3d moments = PrincipalMoments(link.I);
  // Show eigen-solver and exporter round-off (e.g. -1e-22 next to 3e-6) as the zero it is.
  const double shown_zero = std::max(1e-12 * moments.cwiseAbs().maxCoeff(), round_off);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(moments[i]) <= shown_zero) moments[i] = 0.0;
  }
  const std::string moments_text = "principal moments " + Number(moments[0]) + ", " +
                                   Number(moments[1]) + ", " + Number(moments[2]) + " kg m^2";
  std::string invalid;
  switch (ClassifyRotationalInertia(link.I, round_off)) {
    case InertiaProblem::kNegativeEigenvalue:
      invalid = "inertia is not positive semi-definite (" + moments_text + ")";
      break;
    case InertiaProblem::kTriangleInequality:
      invalid = "inertia violates the triangle inequality I1 + I2 >= I3 (" + moments_text + ")";
      break;
    case InertiaProblem::kZeroEigenvalue:
      warnings.push_back(reader.Warning(*link.inertia_element,
                                        "singular inertia (" + moments_text + "); kept as given"));
      return;
    case InertiaProblem::kNone:
      return;
  }
  if (options.strict_inertia) {
    throw reader.Error(*link.inertia_element,
                       invalid +
                           "; expected a physically valid inertia (non-negative principal "
                           "moments with I1 + I2 >= I3), or load without --strict-inertia "
                           "to keep it with a warning");
  }
  warnings.push_back(reader.Warning(
      *link.inertia_element,
      invalid + "; kept as given (kinematics do not use it; the centroidal momentum uses it as "
                "written); --strict-inertia makes this an error"));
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
  double offset = 0.0;  ///< |joint origin| (m), part of the model's size.
  std::string type;
  const XMLElement* mimic = nullptr;  ///< The `<mimic>` child, if any.
  std::string mimic_source;           ///< Its `joint` attribute.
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
  edge.type = type;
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
  edge.offset = reader.Origin(joint).translation().norm();  // throws on bad numbers
  if (const XMLElement* axis = joint.FirstChildElement("axis")) {
    const Eigen::Vector3d xyz = reader.Vector3(*axis, "xyz", Eigen::Vector3d::UnitX());
    if (type != "fixed" && xyz.norm() < 1e-12) {
      throw reader.Error(*axis, "zero joint axis; expected a non-zero direction \"x y z\"");
    }
    if (type != "fixed" && !std::isfinite(xyz.squaredNorm())) {
      throw reader.Error(*axis, "attribute 'xyz' (" + Number(xyz.x()) + " " + Number(xyz.y()) +
                                    " " + Number(xyz.z()) +
                                    ") overflows when normalised; expected a direction with "
                                    "components below 1e150");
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
    edge.mimic = mimic;
    edge.mimic_source = reader.RequiredString(*mimic, "joint");
    reader.OptionalDouble(*mimic, "multiplier");  // throws on bad numbers
    reader.OptionalDouble(*mimic, "offset");
  }
}

// Each `<mimic>` follows an existing 1-dof joint; chains of mimics end at an independent joint.
void ValidateMimics(const std::vector<JointEdge>& joints, const UrdfXmlReader& reader,
                    const UrdfValidationOptions& options, std::vector<std::string>& warnings) {
  std::map<std::string, const JointEdge*> by_name;
  for (const JointEdge& joint : joints) by_name[joint.name] = &joint;
  const auto is_one_dof = [](const JointEdge& joint) { return joint.type != "fixed"; };
  for (const JointEdge& joint : joints) {
    if (joint.mimic == nullptr) continue;
    if (options.independent_mimic_joints) {
      warnings.push_back(reader.Warning(*joint.mimic,
                                        "<mimic> is ignored (independent mimic "
                                        "joints requested); joint '" +
                                            joint.name + "' is an independent coordinate"));
      continue;
    }
    if (!is_one_dof(joint)) {
      warnings.push_back(reader.Warning(
          *joint.mimic, "<mimic> on fixed joint '" + joint.name + "' has no effect; ignored"));
      continue;
    }
    const auto source = by_name.find(joint.mimic_source);
    if (source == by_name.end()) {
      throw reader.Error(*joint.mimic, "joint '" + joint.name + "' mimics joint '" +
                                           joint.mimic_source +
                                           "', which does not exist; expected the name of a "
                                           "revolute, continuous or prismatic joint");
    }
    if (source->second == &joint) {
      throw reader.Error(*joint.mimic,
                         "joint '" + joint.name + "' mimics itself; expected another joint");
    }
    if (!is_one_dof(*source->second)) {
      throw reader.Error(*joint.mimic, "joint '" + joint.name + "' mimics joint '" +
                                           joint.mimic_source + "', which is " +
                                           source->second->type +
                                           "; expected a revolute, continuous or prismatic "
                                           "joint to follow");
    }
    // Follow the chain of mimics; reaching a joint twice is a cycle.
    std::string chain = "'" + joint.name + "'";
    std::set<const JointEdge*> visited = {&joint};
    for (const JointEdge* at = &joint; at->mimic != nullptr;) {
      const auto next = by_name.find(at->mimic_source);
      if (next == by_name.end()) break;  // reported when that joint is checked
      at = next->second;
      chain += " -> '" + at->name + "'";
      if (!visited.insert(at).second) {
        throw reader.Error(*joint.mimic, "mimic joints form a cycle (" + chain +
                                             "); expected a chain ending at an independent "
                                             "joint");
      }
    }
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
  // With at most one parent per link, every link not reachable from the root lies on a loop or
  // hangs below one: walk down from the root once (O(n log n)), then up from one unreached link
  // until a link repeats to name the loop.
  std::map<std::string, std::vector<std::string>> children;
  for (const JointEdge& joint : joints) children[joint.parent].push_back(joint.child);
  std::set<std::string> reached;
  std::vector<std::string> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    if (!reached.insert(link).second) continue;
    if (auto it = children.find(link); it != children.end()) {
      stack.insert(stack.end(), it->second.begin(), it->second.end());
    }
  }
  if (reached.size() != links.size()) {
    std::string start;
    for (const auto& [name, element] : links) {
      if (reached.count(name) == 0) {
        start = name;
        break;
      }
    }
    std::set<std::string> seen;
    std::string link = start;
    while (seen.insert(link).second) link = parent_joint.at(link)->parent;
    // `link` is on the loop: list it once around.
    std::string path = "'" + link + "'";
    for (std::string at = parent_joint.at(link)->parent;; at = parent_joint.at(at)->parent) {
      path += " <- '" + at + "'";
      if (at == link) break;
    }
    throw reader.Error(*parent_joint.at(link)->element,
                       "kinematic loop through links " + path + "; expected a tree");
  }
  if (roots.empty()) throw reader.Error(robot, "no root link; expected a tree");
}

}  // namespace

void ValidateUrdfDocument(const XMLElement& robot, const UrdfXmlReader& reader,
                          const UrdfValidationOptions& options,
                          std::vector<std::string>& warnings) {
  if (std::string(robot.Name()) != "robot") {
    throw reader.Error(robot,
                       std::string("root element is <") + robot.Name() + ">; expected <robot>");
  }
  reader.RequiredString(robot, "name");
  std::map<std::string, const XMLElement*> links;
  std::set<std::string> frame_names;
  std::vector<LinkInertial> inertials;
  for (const XMLElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string name = reader.RequiredString(*link, "name");
    if (!links.emplace(name, link).second) {
      throw reader.Error(*link, "duplicate link name '" + name + "'; expected unique names");
    }
    if (auto inertial = ReadInertial(*link, reader, warnings)) inertials.push_back(*inertial);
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
  ValidateMimics(joints, reader, options, warnings);
  // Round-off is judged against the model's inertia scale M L^2: M the total mass, L the sum of
  // the joint offsets plus the largest CoM offset (no point of the robot is farther than L
  // from the root's origin).
  double total_mass = 0.0, max_com_offset = 0.0, length = 0.0;
  for (const LinkInertial& inertial : inertials) {
    total_mass += inertial.mass;
    max_com_offset = std::max(max_com_offset, inertial.com_offset);
  }
  if (!std::isfinite(total_mass)) {
    throw reader.Error(robot,
                       "the total mass (the sum of the links' <mass value>) overflows to "
                       "infinity; expected masses whose sum is a finite number of kg");
  }
  for (const JointEdge& joint : joints) length += joint.offset;
  length += max_com_offset;
  if (!std::isfinite(length)) {
    throw reader.Error(robot,
                       "the sum of the joint <origin xyz> offsets overflows to infinity; expected "
                       "a robot of finite size in m");
  }
  const double round_off = options.inertia_round_off * total_mass * length * length;
  if (!std::isfinite(round_off)) {
    throw reader.Error(robot, "the model's inertia scale (total mass " + Number(total_mass) +
                                  " kg times its size " + Number(length) +
                                  " m squared) overflows; expected finite kg m^2");
  }
  for (const LinkInertial& inertial : inertials) {
    CheckInertia(inertial, reader, options, round_off, warnings);
  }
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
