#include "core/model/model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/util/edit_distance.h"
#include "core/util/text.h"

namespace wbp {

std::optional<int> Model::FindFrame(const std::string& frame_name) const {
  for (int i = 0; i < num_frames(); ++i) {
    if (frames[i].name == frame_name) return i;
  }
  return std::nullopt;
}

int Model::GetFrame(const std::string& frame_name) const {
  if (auto index = FindFrame(frame_name)) return *index;
  std::vector<std::pair<int, std::string>> candidates;
  for (const Frame& frame : frames) {
    candidates.emplace_back(EditDistance(frame_name, frame.name), frame.name);
  }
  std::sort(candidates.begin(), candidates.end());
  std::ostringstream message;
  // The unknown name is echoed cut to 200 characters (escaped), so the hint stays visible.
  message << "model '" << name << "' has no frame or body named '" << OneLine(frame_name, 200)
          << "'";
  if (!candidates.empty()) {
    message << "; closest names:";
    for (size_t i = 0; i < std::min<size_t>(3, candidates.size()); ++i) {
      message << (i ? ", '" : " '") << candidates[i].second << "'";
    }
  }
  throw std::invalid_argument(message.str());
}

std::optional<int> Model::FindJoint(const std::string& joint_name) const {
  for (int i = 0; i < num_bodies(); ++i) {
    const Body& body = bodies[i];
    if ((body.joint_type == JointType::kRevolute || body.joint_type == JointType::kPrismatic) &&
        !body.is_mimic() && body.joint_name == joint_name) {
      return i;
    }
  }
  return std::nullopt;
}

std::map<std::string, int> Model::CoordinateJoints() const {
  std::map<std::string, int> joints;
  for (int i = 0; i < num_bodies(); ++i) {
    const Body& body = bodies[i];
    if ((body.joint_type == JointType::kRevolute || body.joint_type == JointType::kPrismatic) &&
        !body.is_mimic()) {
      joints[body.joint_name] = i;
    }
  }
  return joints;
}

std::optional<int> Model::FindMimicJoint(const std::string& joint_name) const {
  for (int i : mimic_bodies) {
    if (bodies[i].joint_name == joint_name) return i;
  }
  return std::nullopt;
}

std::string Model::MimicJointMessage(const std::string& joint_name) const {
  const std::optional<int> mimic = FindMimicJoint(joint_name);
  if (!mimic) return "";
  const Body& body = bodies[*mimic];
  const std::string& source = bodies[body.mimic_source].joint_name;
  std::ostringstream message;
  message << "'" << joint_name << "' is a mimic joint of '" << source << "' (" << joint_name
          << " = " << body.mimic_multiplier << " * " << source << " + " << body.mimic_offset
          << ", rad or m): it has no coordinate of its own; give '" << source << "' instead";
  return message.str();
}

Eigen::VectorXd Model::NeutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  for (const Body& body : bodies) {
    if (body.joint_type == JointType::kFloating) {
      q[body.idx_q + 3] = 1.0;  // quaternion w
    } else if (body.idx_q >= 0) {
      q[body.idx_q] = std::clamp(0.0, body.limits.lower, body.limits.upper);
    }
  }
  return q;
}

void Model::AddFrame(const std::string& frame_name, int body_index, const Eigen::Isometry3d& X_BF) {
  if (body_index < 0 || body_index >= num_bodies()) {
    throw std::invalid_argument("cannot add frame '" + frame_name + "': body index " +
                                std::to_string(body_index) + " out of range");
  }
  if (FindFrame(frame_name)) {
    throw std::invalid_argument("cannot add frame '" + frame_name +
                                "': model already has a frame with that name");
  }
  frames.push_back(Frame{frame_name, body_index, X_BF, Frame::Kind::kUser});
}

void Model::Finalize() {
  nq = 0;
  nv = 0;
  q_names.clear();
  v_names.clear();
  total_mass = 0.0;
  mimic_bodies.clear();
  floating_base = !bodies.empty() && bodies[0].joint_type == JointType::kFloating;
  for (int i = 0; i < num_bodies(); ++i) {
    Body& body = bodies[i];
    if (body.parent >= i) {
      throw std::invalid_argument("model '" + name + "': body '" + body.name +
                                  "' precedes its parent");
    }
    if (i > 0 && body.parent < 0) {
      throw std::invalid_argument("model '" + name + "': body '" + body.name +
                                  "' is a second root; a model has exactly one root");
    }
    if (body.joint_type == JointType::kFloating && i != 0) {
      throw std::invalid_argument("model '" + name + "': only the root may float");
    }
    switch (body.joint_type) {
      case JointType::kFloating:
        body.idx_q = nq;
        body.idx_v = nv;
        nq += 7;
        nv += 6;
        for (const char* s :
             {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"}) {
          q_names.emplace_back(s);
        }
        for (const char* s : {"base_wx", "base_wy", "base_wz", "base_vx", "base_vy", "base_vz"}) {
          v_names.emplace_back(s);
        }
        break;
      case JointType::kRevolute:
      case JointType::kPrismatic:
        if (body.is_mimic()) {
          body.idx_q = -1;
          body.idx_v = -1;
          mimic_bodies.push_back(i);
          break;
        }
        // Unused by an independent joint; set so that every joint's position is
        // multiplier * q_source + offset with itself as the source.
        body.mimic_multiplier = 1.0;
        body.mimic_offset = 0.0;
        body.idx_q = nq++;
        body.idx_v = nv++;
        q_names.push_back(body.joint_name);
        v_names.push_back(body.joint_name);
        break;
      case JointType::kFixed:
        body.idx_q = -1;
        body.idx_v = -1;
        break;
    }
    if (body.is_mimic() && body.joint_type != JointType::kRevolute &&
        body.joint_type != JointType::kPrismatic) {
      throw std::invalid_argument("model '" + name + "': body '" + body.name +
                                  "' has a mimic joint that is not revolute or prismatic");
    }
    const bool welded_root = i == 0 && body.joint_type == JointType::kFixed;
    if (!welded_root) total_mass += body.inertia.mass;
  }
  for (int i : mimic_bodies) {
    const Body& body = bodies[i];
    const int source = body.mimic_source;
    const bool one_dof =
        source < num_bodies() && (bodies[source].joint_type == JointType::kRevolute ||
                                  bodies[source].joint_type == JointType::kPrismatic);
    if (!one_dof || bodies[source].is_mimic() || !std::isfinite(body.mimic_multiplier) ||
        !std::isfinite(body.mimic_offset)) {
      throw std::invalid_argument(
          "model '" + name + "': mimic joint '" + body.joint_name +
          "' must follow an independent revolute or prismatic joint with a finite multiplier "
          "and offset");
    }
  }
  // Body frames come first, in body order; keep any other frames after them.
  std::vector<Frame> others;
  for (const Frame& frame : frames) {
    if (frame.kind != Frame::Kind::kBody) others.push_back(frame);
  }
  frames.clear();
  for (int i = 0; i < num_bodies(); ++i) {
    frames.push_back(Frame{bodies[i].name, i, Eigen::Isometry3d::Identity(), Frame::Kind::kBody});
  }
  frames.insert(frames.end(), others.begin(), others.end());
}

}  // namespace wbp
