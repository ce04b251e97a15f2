#include "core/model/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/model/inertia.h"
#include "core/model/package_path.h"
#include "core/model/urdf_dialect.h"
#include "core/model/urdf_validation.h"
#include "core/model/urdf_xml_reader.h"
#include "core/util/file_io.h"
#include "core/util/text.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Builds the Model from urdfdom's tree, merging fixed-joint children into their parent body.
class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf_model, const UrdfDialectRecord& record,
               const std::string& source_name, const std::string& base_directory,
               const UrdfLoadOptions& options, std::vector<std::string>& warnings)
      : urdf_model_(urdf_model),
        record_(record),
        source_name_(source_name),
        base_directory_(base_directory),
        search_path_(PackageSearchPath(options.package_path, base_directory)),
        floating_base_(options.floating_base),
        independent_mimic_joints_(options.independent_mimic_joints),
        warnings_(warnings) {}

  Model Build() {
    const urdf::LinkConstSharedPtr root = urdf_model_.getRoot();
    if (!root) throw std::runtime_error(source_name_ + ": robot: no root link found");
    model_.name = urdf_model_.getName();
    Body body;
    body.name = root->name;
    body.joint_type = floating_base_ ? JointType::kFloating : JointType::kFixed;
    model_.bodies.push_back(body);
    AddTree(*root);
    CheckFiniteInertias();
    for (const UrdfFrameElement& frame : record_.frames) {
      const Placement& placement = placements_.at(frame.link);
      model_.frames.push_back(
          Frame{frame.name, placement.body, placement.X_BL * frame.X_LF, Frame::Kind::kUrdfFrame});
    }
    if (!independent_mimic_joints_) AddMimics();
    model_.Finalize();
    return model_;
  }

 private:
  struct Placement {
    int body = -1;
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  };

  // A joint still to be added: its parent link sits on body `body` at X_BL.
  struct PendingJoint {
    const urdf::Joint* joint = nullptr;
    int body = -1;
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  };

  // Adds the root link (on body 0) and everything below it, depth first with the children of
  // a link in urdfdom's order, with an explicit stack (a 10,000-link chain would overflow the
  // call stack if this recursed).
  void AddTree(const urdf::Link& root) {
    std::vector<PendingJoint> stack;
    AddLinkContents(root, 0, Eigen::Isometry3d::Identity(), stack);
    while (!stack.empty()) {
      const PendingJoint pending = stack.back();
      stack.pop_back();
      const urdf::Joint& joint = *pending.joint;
      const urdf::LinkConstSharedPtr child = urdf_model_.getLink(joint.child_link_name);
      if (!child) {
        throw std::runtime_error(source_name_ + ": joint '" + joint.name + "': child link '" +
                                 joint.child_link_name + "' does not exist");
      }
      const Eigen::Isometry3d X_BJ =
          pending.X_BL * ToIsometry(joint.parent_to_joint_origin_transform);
      if (joint.type == urdf::Joint::FIXED) {
        model_.frames.push_back(Frame{child->name, pending.body, X_BJ, Frame::Kind::kMergedLink});
        AddLinkContents(*child, pending.body, X_BJ, stack);
        continue;
      }
      model_.bodies.push_back(MakeBody(joint, *child, pending.body, X_BJ));
      AddLinkContents(*child, model_.num_bodies() - 1, Eigen::Isometry3d::Identity(), stack);
    }
  }

  // Adds link L's placement, inertia and collisions to body `body_index` (L at X_BL in it) and
  // pushes L's child joints so that the first child is taken next.
  void AddLinkContents(const urdf::Link& link, int body_index, const Eigen::Isometry3d& X_BL,
                       std::vector<PendingJoint>& stack) {
    placements_[link.name] = Placement{body_index, X_BL};
    if (link.inertial) AddInertia(*link.inertial, body_index, X_BL);
    for (size_t i = 0; i < link.collision_array.size(); ++i) {
      AddCollision(link, static_cast<int>(i), body_index, X_BL);
    }
    for (auto it = link.child_joints.rbegin(); it != link.child_joints.rend(); ++it) {
      stack.push_back(PendingJoint{it->get(), body_index, X_BL});
    }
  }

  Body MakeBody(const urdf::Joint& joint, const urdf::Link& child, int parent_body,
                const Eigen::Isometry3d& X_PB0) {
    Body body;
    body.name = child.name;
    body.parent = parent_body;
    body.joint_name = joint.name;
    body.X_PB0 = X_PB0;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        body.joint_type = JointType::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        body.joint_type = JointType::kPrismatic;
        break;
      default:
        throw std::runtime_error(source_name_ + ": joint '" + joint.name +
                                 "': unsupported joint type; expected revolute, continuous, "
                                 "prismatic or fixed");
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12) || !std::isfinite(axis.squaredNorm())) {
      throw std::runtime_error(source_name_ + ": joint '" + joint.name +
                               "': joint axis of zero or overflowing length; expected a "
                               "non-zero direction");
    }
    body.axis_B = axis.normalized();
    if (auto it = record_.joint_limits.find(joint.name); it != record_.joint_limits.end()) {
      body.limits = it->second;
    }
    return body;
  }

  // Merging fixed links can overflow (masses near 1e308, or huge offsets in the parallel-axis
  // term): reject a body whose combined mass properties are not finite, naming it.
  void CheckFiniteInertias() const {
    for (const Body& body : model_.bodies) {
      const BodyInertia& inertia = body.inertia;
      if (!std::isfinite(inertia.mass) || !inertia.p_BBcm.allFinite() ||
          !inertia.I_Bcm.allFinite()) {
        throw std::runtime_error(source_name_ + ": link '" + body.name +
                                 "' > inertial: the mass, centre of mass or inertia (with the "
                                 "links merged into it by fixed joints) overflows to infinity; "
                                 "expected finite kg, m and kg m^2");
      }
    }
  }

  // Links each mimic joint to the independent joint at the end of its chain (validated: the
  // chain exists, has no cycle and ends at a 1-dof joint), composing q_k = m q_j + o along it.
  void AddMimics() {
    std::map<std::string, int> body_of_joint;
    for (int b = 1; b < model_.num_bodies(); ++b) body_of_joint[model_.bodies[b].joint_name] = b;
    for (const auto& [joint_name, first] : record_.mimics) {
      const auto mimicking = body_of_joint.find(joint_name);
      if (mimicking == body_of_joint.end()) continue;  // a fixed joint (merged)
      double multiplier = 1.0, offset = 0.0;
      std::string source = joint_name;
      for (size_t steps = 0; record_.mimics.count(source); ++steps) {
        if (steps > record_.mimics.size()) {
          throw std::runtime_error(source_name_ + ": joint '" + joint_name +
                                   "': mimic joints form a cycle; expected a chain ending at an "
                                   "independent joint");
        }
        const UrdfMimicElement& element = record_.mimics.at(source);
        offset = multiplier * element.offset + offset;  // q = m (m' q'' + o') + o
        multiplier *= element.multiplier;
        source = element.source_joint;
      }
      const auto source_body = body_of_joint.find(source);
      if (source_body == body_of_joint.end()) {
        throw std::runtime_error(source_name_ + ": joint '" + joint_name + "': mimics joint '" +
                                 source +
                                 "', which is not a revolute, continuous or prismatic "
                                 "joint; expected a 1-dof joint to follow");
      }
      if (!std::isfinite(multiplier) || !std::isfinite(offset)) {
        throw std::runtime_error(source_name_ + ": joint '" + joint_name +
                                 "' > mimic: the composed multiplier or offset overflows; "
                                 "expected finite values");
      }
      Body& body = model_.bodies[mimicking->second];
      body.mimic_source = source_body->second;
      body.mimic_multiplier = multiplier;
      body.mimic_offset = offset;
    }
  }

  void AddInertia(const urdf::Inertial& inertial, int body_index, const Eigen::Isometry3d& X_BL) {
    BodyInertia inertia_I;  // in the inertial frame I, whose origin is the CoM
    inertia_I.mass = inertial.mass;
    inertia_I.I_Bcm << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy,
        inertial.iyz, inertial.ixz, inertial.iyz, inertial.izz;
    const BodyInertia inertia_B = TransformInertia(inertia_I, X_BL * ToIsometry(inertial.origin));
    BodyInertia& total = model_.bodies[body_index].inertia;
    if (total.mass == 0.0 && total.I_Bcm.isZero(0.0)) {
      total = inertia_B;  // exact for a body made of one link
    } else {
      total = CombineInertias(total, inertia_B);
    }
  }

  void AddCollision(const urdf::Link& link, int index, int body_index,
                    const Eigen::Isometry3d& X_BL) {
    const urdf::Collision& collision = *link.collision_array[index];
    if (!collision.geometry) return;
    CollisionGeometry geometry;
    geometry.name = !collision.name.empty() ? collision.name
                                            : link.name + "_collision_" + std::to_string(index);
    geometry.X_BG = X_BL * ToIsometry(collision.origin);
    switch (collision.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*collision.geometry);
        geometry.type = CollisionGeometry::Type::kBox;
        geometry.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        geometry.type = CollisionGeometry::Type::kSphere;
        geometry.radius = static_cast<const urdf::Sphere&>(*collision.geometry).radius;
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision.geometry);
        geometry.type = CollisionGeometry::Type::kCylinder;
        geometry.radius = cylinder.radius;
        geometry.length = cylinder.length;
        if (record_.capsules.count({link.name, index})) {
          geometry.type = CollisionGeometry::Type::kCapsule;
        }
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*collision.geometry);
        geometry.type = CollisionGeometry::Type::kMesh;
        geometry.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        if (auto path = ResolveUri(mesh.filename, search_path_, base_directory_)) {
          geometry.mesh_path = *path;
        } else {
          geometry.mesh_path = mesh.filename;
          warnings_.push_back(source_name_ + ": link '" + link.name + "': collision mesh '" +
                              mesh.filename + "' not found (searched " +
                              std::to_string(search_path_.size()) +
                              " package roots; add one with --package-path or "
                              "WBP_PACKAGE_PATH); kept as given");
        }
        break;
      }
    }
    model_.bodies[body_index].collisions.push_back(geometry);
  }

  const urdf::ModelInterface& urdf_model_;
  const UrdfDialectRecord& record_;
  const std::string& source_name_;
  const std::string& base_directory_;
  std::vector<std::string> search_path_;
  bool floating_base_;
  bool independent_mimic_joints_;
  std::vector<std::string>& warnings_;
  Model model_;
  std::map<std::string, Placement> placements_;
};

Model BuildModel(const std::string& xml, const std::string& source_name,
                 const std::string& base_directory, const UrdfLoadOptions& options,
                 std::vector<std::string>& warnings) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(source_name + ": line " + std::to_string(document.ErrorLineNum()) +
                             ": malformed XML: " + document.ErrorStr() +
                             "; expected a well-formed URDF document");
  }
  // tinyxml2 keeps a DOCTYPE as an opaque node and expands no entities; urdfdom would then
  // reject what we printed. Refuse an internal subset here, with its line.
  for (const tinyxml2::XMLNode* node = document.FirstChild(); node != nullptr;
       node = node->NextSibling()) {
    const tinyxml2::XMLUnknown* unknown = node->ToUnknown();
    if (unknown == nullptr || unknown->Value() == nullptr) continue;
    const std::string text = unknown->Value();
    if (text.rfind("DOCTYPE", 0) == 0 && text.find('[') != std::string::npos) {
      throw std::runtime_error(source_name + ": line " + std::to_string(node->GetLineNum()) +
                               ": <!DOCTYPE> with an internal subset (entity or element "
                               "declarations) is not supported; expected a URDF without DTD "
                               "declarations");
    }
  }
  tinyxml2::XMLElement* robot = document.RootElement();
  if (robot == nullptr) {
    throw std::runtime_error(source_name + ": no root element; expected <robot>");
  }
  const UrdfXmlReader reader(source_name);
  UrdfValidationOptions validation;
  validation.strict_inertia = options.strict_inertia;
  validation.inertia_round_off = options.inertia_round_off;
  validation.independent_mimic_joints = options.independent_mimic_joints;
  ValidateUrdfDocument(*robot, reader, validation, warnings);
  const UrdfDialectRecord record = NormalizeUrdfDialect(*robot, reader);
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(printer.CStr());
  if (!urdf_model) {
    throw std::runtime_error(source_name +
                             ": robot: urdfdom rejected the document after wbp's checks passed; "
                             "expected a URDF that urdfdom can read (please report this file)");
  }
  return ModelBuilder(*urdf_model, record, source_name, base_directory, options, warnings).Build();
}

void DeliverWarnings(const std::vector<std::string>& collected, std::vector<std::string>* out) {
  if (out != nullptr) {
    out->insert(out->end(), collected.begin(), collected.end());
    return;
  }
  for (const std::string& warning : collected)
    std::cerr << "wbp: warning: " << OneLine(warning) << "\n";
}

}  // namespace

bool UrdfLoadOptions::IsValid(std::string* error) const {
  if (!(inertia_round_off >= 0.0 && inertia_round_off <= 1e-6)) {
    if (error != nullptr) {
      std::ostringstream message;
      message << "UrdfLoadOptions: inertia_round_off is " << inertia_round_off
              << "; expected a value in [0, 1e-6] (relative to the model's M L^2)";
      *error = message.str();
    }
    return false;
  }
  return true;
}

Model LoadUrdfModelFromString(const std::string& xml, const std::string& source_name,
                              const std::string& base_directory, const UrdfLoadOptions& options,
                              std::vector<std::string>* warnings) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument(error);
  std::vector<std::string> collected;
  Model model;
  try {
    model = BuildModel(xml, source_name, base_directory, options, collected);
  } catch (...) {
    DeliverWarnings(collected, warnings);
    throw;
  }
  DeliverWarnings(collected, warnings);
  if (options.load_frames_file && !options.frames_file.empty()) {
    LoadFramesFile(options.frames_file, model);
  }
  return model;
}

Model LoadUrdfModel(const std::string& urdf_path, const UrdfLoadOptions& options,
                    std::vector<std::string>* warnings) {
  std::error_code error;
  const std::string text = ReadInputFile(urdf_path, "URDF file");
  const fs::path path(urdf_path);
  UrdfLoadOptions load_options = options;
  if (load_options.load_frames_file && load_options.frames_file.empty()) {
    const fs::path beside = path.parent_path() / (path.stem().string() + ".frames.yaml");
    if (fs::is_regular_file(beside, error)) load_options.frames_file = beside.string();
  }
  std::string directory = path.parent_path().string();
  if (directory.empty()) directory = ".";
  return LoadUrdfModelFromString(text, urdf_path, directory, load_options, warnings);
}

}  // namespace wbp
