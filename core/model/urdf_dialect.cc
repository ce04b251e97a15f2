#include "core/model/urdf_dialect.h"

#include <tinyxml2.h>

#include <limits>

#include "core/model/rpy.h"

namespace wbp {
namespace {

using tinyxml2::XMLElement;

void DeleteChildren(XMLElement& parent, const char* name) {
  while (XMLElement* child = parent.FirstChildElement(name)) parent.DeleteChild(child);
}

JointLimits ReadLimits(const XMLElement& joint, const UrdfXmlReader& reader) {
  JointLimits limits;
  const std::string type = joint.Attribute("type");
  const XMLElement* limit = joint.FirstChildElement("limit");
  if (limit == nullptr) return limits;
  if (type != "continuous") {
    limits.lower = reader.OptionalDouble(*limit, "lower").value_or(limits.lower);
    limits.upper = reader.OptionalDouble(*limit, "upper").value_or(limits.upper);
  }
  limits.velocity = reader.OptionalDouble(*limit, "velocity").value_or(limits.velocity);
  limits.effort = reader.OptionalDouble(*limit, "effort").value_or(limits.effort);
  return limits;
}

}  // namespace

UrdfDialectRecord NormalizeUrdfDialect(XMLElement& robot, const UrdfXmlReader& reader) {
  UrdfDialectRecord record;
  robot.DeleteAttribute("xmlns");
  for (const XMLElement* frame = robot.FirstChildElement("frame"); frame != nullptr;
       frame = frame->NextSiblingElement("frame")) {
    UrdfFrameElement element;
    element.name = frame->Attribute("name");
    element.link = frame->Attribute("link");
    element.X_LF = PoseFromXyzRpy(reader.Vector3(*frame, "xyz", Eigen::Vector3d::Zero()),
                                  reader.Vector3(*frame, "rpy", Eigen::Vector3d::Zero()));
    record.frames.push_back(element);
  }
  for (const char* unused : {"frame", "material", "transmission", "gazebo"}) {
    DeleteChildren(robot, unused);
  }
  for (XMLElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    DeleteChildren(*link, "visual");
    int index = 0;
    for (XMLElement* collision = link->FirstChildElement("collision"); collision != nullptr;
         collision = collision->NextSiblingElement("collision"), ++index) {
      XMLElement* shape = collision->FirstChildElement("geometry")->FirstChildElement();
      const std::string type = shape->Name();
      if (type == "capsule" || type == "drake:capsule") {
        const double radius = reader.RequiredDouble(*shape, "radius");
        const double length = reader.RequiredDouble(*shape, "length");
        record.capsules[{link->Attribute("name"), index}] = {radius, length};
        shape->SetName("cylinder");
      }
    }
  }
  for (XMLElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string type = joint->Attribute("type");
    if (const XMLElement* mimic = joint->FirstChildElement("mimic"); mimic && type != "fixed") {
      UrdfMimicElement element;
      element.source_joint = reader.RequiredString(*mimic, "joint");
      element.multiplier = reader.OptionalDouble(*mimic, "multiplier").value_or(1.0);
      element.offset = reader.OptionalDouble(*mimic, "offset").value_or(0.0);
      record.mimics[joint->Attribute("name")] = element;
    }
    for (const char* unused : {"mimic", "dynamics", "calibration", "safety_controller"}) {
      DeleteChildren(*joint, unused);
    }
    record.joint_limits[joint->Attribute("name")] = ReadLimits(*joint, reader);
    if (type == "fixed") continue;
    XMLElement* limit = joint->FirstChildElement("limit");
    if (limit == nullptr) {
      limit = joint->InsertNewChildElement("limit");
      limit->SetAttribute("lower", 0.0);
      limit->SetAttribute("upper", 0.0);
    }
    // urdfdom requires effort and velocity; the recorded limits keep absent ones infinite.
    if (limit->Attribute("effort") == nullptr) limit->SetAttribute("effort", 0.0);
    if (limit->Attribute("velocity") == nullptr) limit->SetAttribute("velocity", 0.0);
  }
  return record;
}

}  // namespace wbp
