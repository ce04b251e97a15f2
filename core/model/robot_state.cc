#include "core/model/robot_state.h"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace wbp {
namespace {

using nlohmann::json;

class StateReader {
 public:
  explicit StateReader(const std::string& source_name) : source_name_(source_name) {}

  /// Largest accepted |value|: squares and products with masses stay far from overflow.
  static constexpr double kMaxMagnitude = 1e100;

  std::runtime_error Error(const std::string& field, const std::string& what) const {
    return std::runtime_error(source_name_ + ": " + field + ": " + what);
  }

  double Number(const json& value, const std::string& field) const {
    if (!value.is_number()) {
      throw Error(field, "is " + TypeName(value) + "; expected a number");
    }
    const double number = value.get<double>();
    if (!std::isfinite(number)) throw Error(field, "expected a finite number");
    if (std::abs(number) > kMaxMagnitude) {
      throw Error(field, "is " + value.dump() +
                             "; expected a magnitude below 1e100 (larger positions and "
                             "velocities overflow the kinematics)");
    }
    return number;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != N) {
      throw Error(field, "is " + TypeName(value) + "; expected an array of " + std::to_string(N) +
                             " numbers");
    }
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = Number(value[i], field + "[" + std::to_string(i) + "]");
    return out;
  }

  const json& Object(const json& parent, const char* key, const std::string& field) const {
    const json& value = parent.at(key);
    if (!value.is_object()) throw Error(field, "is " + TypeName(value) + "; expected an object");
    return value;
  }

  static std::string TypeName(const json& value) {
    if (value.is_string()) return "the string " + value.dump();
    if (value.is_number()) return "the number " + value.dump();
    if (value.is_null()) return "null (NaN or missing value?)";
    return std::string("a ") + value.type_name();
  }

 private:
  const std::string& source_name_;
};

void CheckKeys(const json& object, const std::set<std::string>& allowed, const std::string& field,
               const StateReader& reader) {
  for (const auto& item : object.items()) {
    if (allowed.count(item.key()) == 0) {
      std::string list;
      for (const std::string& key : allowed) list += (list.empty() ? "" : ", ") + key;
      throw reader.Error(field.empty() ? item.key() : field + "." + item.key(),
                         "unknown field; expected one of " + list);
    }
  }
}

// The path of the value being parsed ("joints.knee.position", "base.position[2]"), kept up to
// date from the parser's events, so that an error nlohmann raises while reading a value (a
// number that overflows a double: 1e999) can name its field.
class JsonPathTracker {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back({false, "", 0});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back({true, "", 0});
        break;
      case json::parse_event_t::key:
        if (!frames_.empty()) frames_.back().key = parsed.get<std::string>();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        NextElement();
        break;
      case json::parse_event_t::value:
        NextElement();
        break;
    }
    return true;
  }

  std::string Path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        path += "[" + std::to_string(frame.index) + "]";
      } else if (!frame.key.empty()) {
        path += (path.empty() ? "" : ".") + frame.key;
      }
    }
    return path.empty() ? "(top level)" : path;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    int index;
  };
  void NextElement() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
};

}  // namespace

RobotState ParseRobotStateJson(const Model& model, const std::string& json_text,
                               const std::string& source_name) {
  const StateReader reader(source_name);
  json document;
  JsonPathTracker path;
  try {
    document = json::parse(json_text, std::ref(path));
  } catch (const json::parse_error& e) {
    throw std::runtime_error(source_name + ": malformed JSON: " + e.what());
  } catch (const json::out_of_range& e) {
    // 406: a number outside the range of a double (1e999) while reading a value.
    throw reader.Error(path.Path(), "number out of range of a double; expected a finite number (" +
                                        std::string(e.what()) + ")");
  } catch (const json::exception& e) {
    throw std::runtime_error(source_name + ": invalid JSON: " + e.what());
  }
  if (!document.is_object()) {
    throw reader.Error("(top level)", "is " + StateReader::TypeName(document) +
                                          "; expected an object {\"base\", \"joints\", ...}");
  }
  CheckKeys(document, {"base", "joints", "fixed_base"}, "", reader);
  RobotState state;
  state.q = model.NeutralConfiguration();
  state.v = Eigen::VectorXd::Zero(model.nv);

  if (document.contains("fixed_base")) {
    const json& fixed = document["fixed_base"];
    if (!fixed.is_boolean()) {
      throw reader.Error("fixed_base",
                         "is " + StateReader::TypeName(fixed) + "; expected true or false");
    }
    if (fixed.get<bool>() == model.floating_base) {
      throw reader.Error("fixed_base", std::string("is ") + (fixed.get<bool>() ? "true" : "false") +
                                           " but model '" + model.name + "' has a " +
                                           (model.floating_base ? "floating" : "fixed") +
                                           " base; load the model accordingly");
    }
  }

  if (model.floating_base) {
    if (!document.contains("base")) {
      throw reader.Error("base", "missing; model '" + model.name +
                                     "' has a floating base: expected {\"position\", "
                                     "\"quaternion_wxyz\", ...}");
    }
    const json& base = reader.Object(document, "base", "base");
    CheckKeys(base,
              {"position", "quaternion_wxyz", "linear_velocity_world", "angular_velocity_world"},
              "base", reader);
    for (const char* key : {"position", "quaternion_wxyz"}) {
      if (!base.contains(key)) throw reader.Error(std::string("base.") + key, "missing");
    }
    const Eigen::Vector3d p_WB = reader.Vector<3>(base["position"], "base.position");
    const Eigen::Vector4d wxyz = reader.Vector<4>(base["quaternion_wxyz"], "base.quaternion_wxyz");
    const double norm = wxyz.norm();
    if (std::abs(norm - 1.0) > 1e-6) {
      throw reader.Error("base.quaternion_wxyz",
                         "has norm " + std::to_string(norm) + "; expected a unit quaternion");
    }
    const Eigen::Vector4d unit = wxyz / norm;
    const Eigen::Matrix3d R_WB =
        Eigen::Quaterniond(unit[0], unit[1], unit[2], unit[3]).toRotationMatrix();
    const int iq = model.bodies[0].idx_q;
    const int iv = model.bodies[0].idx_v;
    state.q.segment<3>(iq) = p_WB;
    state.q.segment<4>(iq + 3) = unit;
    if (base.contains("angular_velocity_world")) {
      state.v.segment<3>(iv) = R_WB.transpose() * reader.Vector<3>(base["angular_velocity_world"],
                                                                   "base.angular_velocity_world");
    }
    if (base.contains("linear_velocity_world")) {
      state.v.segment<3>(iv + 3) =
          R_WB.transpose() *
          reader.Vector<3>(base["linear_velocity_world"], "base.linear_velocity_world");
    }
  } else if (document.contains("base")) {
    throw reader.Error(
        "base", "given, but model '" + model.name + "' has a fixed base; expected no \"base\"");
  }

  std::vector<bool> seen(model.num_bodies(), false);
  if (document.contains("joints")) {
    const json& joints = reader.Object(document, "joints", "joints");
    for (const auto& item : joints.items()) {
      const std::string field = "joints." + item.key();
      if (model.FindMimicJoint(item.key())) continue;  // follows its source joint
      const auto body = model.FindJoint(item.key());
      if (!body) {
        throw reader.Error(field, "model '" + model.name +
                                      "' has no moving joint of that name; expected one of its "
                                      "revolute, continuous or prismatic joints");
      }
      const json& joint = item.value();
      if (!joint.is_object()) {
        throw reader.Error(field, "is " + StateReader::TypeName(joint) +
                                      "; expected {\"position\": p, \"velocity\": v}");
      }
      CheckKeys(joint, {"position", "velocity"}, field, reader);
      if (!joint.contains("position")) throw reader.Error(field + ".position", "missing");
      state.q[model.bodies[*body].idx_q] = reader.Number(joint["position"], field + ".position");
      if (joint.contains("velocity")) {
        state.v[model.bodies[*body].idx_v] = reader.Number(joint["velocity"], field + ".velocity");
      }
      seen[*body] = true;
    }
  }
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& body = model.bodies[i];
    const bool moving =
        (body.joint_type == JointType::kRevolute || body.joint_type == JointType::kPrismatic) &&
        !body.is_mimic();
    if (moving && !seen[i]) {
      throw reader.Error("joints." + body.joint_name, "missing; every moving joint of model '" +
                                                          model.name + "' needs a position");
    }
  }
  return state;
}

std::string RobotStateToJson(const Model& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v) {
  if (q.size() != model.nq || v.size() != model.nv) {
    throw std::invalid_argument("RobotStateToJson: q has size " + std::to_string(q.size()) +
                                " and v " + std::to_string(v.size()) + "; expected nq = " +
                                std::to_string(model.nq) + ", nv = " + std::to_string(model.nv));
  }
  json document;
  if (model.floating_base) {
    const int iq = model.bodies[0].idx_q;
    const int iv = model.bodies[0].idx_v;
    const Eigen::Vector4d wxyz = q.segment<4>(iq + 3).normalized();
    const Eigen::Matrix3d R_WB =
        Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).toRotationMatrix();
    const Eigen::Vector3d w_W = R_WB * v.segment<3>(iv);
    const Eigen::Vector3d v_W = R_WB * v.segment<3>(iv + 3);
    document["base"] = {
        {"position", {q[iq], q[iq + 1], q[iq + 2]}},
        {"quaternion_wxyz", {wxyz[0], wxyz[1], wxyz[2], wxyz[3]}},
        {"linear_velocity_world", {v_W[0], v_W[1], v_W[2]}},
        {"angular_velocity_world", {w_W[0], w_W[1], w_W[2]}},
    };
  }
  json joints = json::object();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[b];
    if (body.joint_type != JointType::kRevolute && body.joint_type != JointType::kPrismatic) {
      continue;
    }
    // A mimic joint is written with the position and rate it follows (readers ignore it).
    const double velocity = body.is_mimic()
                                ? body.mimic_multiplier * v[model.bodies[body.mimic_source].idx_v]
                                : v[body.idx_v];
    joints[body.joint_name] = {{"position", model.JointPosition(b, q)}, {"velocity", velocity}};
  }
  document["joints"] = joints;
  document["fixed_base"] = !model.floating_base;
  try {
    return document.dump(2) + "\n";
  } catch (const json::type_error& e) {  // 316: a name that is not UTF-8
    throw std::runtime_error("robot state of model '" + model.name +
                             "': a joint or model name is not valid UTF-8 (" + e.what() + ")");
  }
}

}  // namespace wbp
