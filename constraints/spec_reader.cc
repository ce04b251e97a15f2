#include "constraints/spec_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/util/edit_distance.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegToRad = M_PI / 180.0;

const std::set<std::string>& CommonKeys() {
  static const std::set<std::string> keys = {"type", "name", "knots", "time"};
  return keys;
}

std::string NodeKind(const YAML::Node& node) {
  // yaml-cpp throws on any query but IsDefined() of a missing ("zombie") node.
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

}  // namespace

int YamlLine(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

SpecReader::SpecReader(const YAML::Node& node, const SpecContext& context)
    : node_(node), context_(context) {
  if (!node_.IsDefined() || !node_.IsMap()) {
    throw SpecError(context_.file, YamlLine(node_), "",
                    "a constraint entry must be a map with a 'type' field, got " + NodeKind(node_));
  }
}

const Model& SpecReader::model() const {
  if (!context_.model) throw std::invalid_argument(context_.file + ": SpecContext has no model");
  return *context_.model;
}

std::string SpecReader::type() const {
  const YAML::Node type = node_["type"];
  return type.IsDefined() && type.IsScalar() ? type.Scalar() : std::string();
}

std::string SpecReader::entry_name() const {
  const YAML::Node name = node_["name"];
  return name.IsDefined() && name.IsScalar() && !name.Scalar().empty() ? name.Scalar() : type();
}

int SpecReader::Line(const YAML::Node& node) const {
  const int line = YamlLine(node);
  return line > 0 ? line : YamlLine(node_);
}

SpecError SpecReader::Error(const YAML::Node& node, const std::string& field,
                            const std::string& message) const {
  return SpecError(context_.file, Line(node), field, message);
}

SpecError SpecReader::Error(const std::string& key, const std::string& message) const {
  const YAML::Node value = node_[key];
  return SpecError(context_.file, Line(value), key, message);
}

SpecError SpecReader::MissingError(const std::string& key, const std::string& what) const {
  // A key that looks like a misspelling of the missing one (or lacks the `_deg` unit suffix)
  // is the likely cause: point at it.
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) continue;
    const std::string& candidate = entry.first.Scalar();
    if (read_keys_.count(candidate) || CommonKeys().count(candidate)) continue;
    const bool unit = key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0 &&
                      candidate == key.substr(0, key.size() - 4);
    if (unit) {
      return SpecError(
          context_.file, Line(entry.first), key,
          what + " (found '" + candidate + "': angles are in degrees: write '" + key + "')");
    }
    if (EditDistance(candidate, key) <= 2) {
      return SpecError(context_.file, Line(entry.first), key,
                       what + " (found '" + candidate + "': did you mean '" + key + "'?)");
    }
  }
  return Error(key, what);
}

bool SpecReader::Has(const std::string& key) const {
  const YAML::Node value = node_[key];
  return value.IsDefined() && !value.IsNull();
}

YAML::Node SpecReader::Get(const std::string& key) {
  read_keys_.insert(key);
  const YAML::Node& self = node_;
  return self[key];
}

double SpecReader::ReadDouble(const YAML::Node& node, const std::string& field) const {
  if (!node.IsDefined() || !node.IsScalar()) {
    throw Error(node, field, "expected a number, got " + NodeKind(node));
  }
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(node, field, "expected a number, got " + NodeKind(node));
  }
  if (!std::isfinite(value))
    throw Error(node, field, "expected a finite number, got " + NodeKind(node));
  return value;
}

Eigen::Vector3d SpecReader::ReadVector3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != 3) {
    throw Error(
        node, field,
        "expected a list of 3 numbers [x, y, z], got " + NodeKind(node) +
            (node.IsDefined() && node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = ReadDouble(node[i], field + "[" + std::to_string(i) + "]");
  return v;
}

int SpecReader::ReadFrame(const YAML::Node& node, const std::string& field) const {
  if (!node.IsDefined() || !node.IsScalar() || node.Scalar().empty()) {
    throw Error(node, field, "expected a frame name, got " + NodeKind(node));
  }
  try {
    return model().GetFrame(node.Scalar());
  } catch (const std::invalid_argument& e) {
    throw Error(node, field, e.what());
  }
}

double SpecReader::RequiredDouble(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) throw MissingError(key, "required number is missing");
  return ReadDouble(value, key);
}

double SpecReader::OptionalDouble(const std::string& key, double default_value) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) return default_value;
  return ReadDouble(value, key);
}

double SpecReader::OptionalNonNegative(const std::string& key, double default_value) {
  const double value = OptionalDouble(key, default_value);
  if (value < 0.0) throw Error(key, "expected a number >= 0, got " + std::to_string(value));
  return value;
}

Eigen::Vector3d SpecReader::RequiredVector3(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) {
    throw MissingError(key, "required list of 3 numbers [x, y, z] is missing");
  }
  return ReadVector3(value, key);
}

Eigen::Vector3d SpecReader::OptionalVector3(const std::string& key,
                                            const Eigen::Vector3d& default_value) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) return default_value;
  return ReadVector3(value, key);
}

Eigen::Vector3d SpecReader::RequiredDirection(const std::string& key) {
  const Eigen::Vector3d v = RequiredVector3(key);
  if (v.norm() < 1e-12) throw Error(key, "expected a non-zero direction, got [0, 0, 0]");
  return v.normalized();
}

Eigen::Vector3d SpecReader::OptionalDirection(const std::string& key,
                                              const Eigen::Vector3d& default_value) {
  if (!Has(key)) {
    Get(key);
    return default_value.normalized();
  }
  return RequiredDirection(key);
}

bool SpecReader::OptionalBool(const std::string& key, bool default_value) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) return default_value;
  if (value.IsScalar()) {
    const std::string& s = value.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  throw Error(value, key, "expected true or false, got " + NodeKind(value));
}

std::string SpecReader::RequiredString(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) throw MissingError(key, "required field is missing");
  if (!value.IsScalar() || value.Scalar().empty()) {
    throw Error(value, key, "expected a string, got " + NodeKind(value));
  }
  return value.Scalar();
}

std::string SpecReader::OptionalString(const std::string& key, const std::string& default_value) {
  if (!Has(key)) {
    Get(key);
    return default_value;
  }
  return RequiredString(key);
}

int SpecReader::RequiredFrame(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull())
    throw MissingError(key, "required frame name is missing");
  return ReadFrame(value, key);
}

int SpecReader::OptionalFrameOrWorld(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) return -1;
  if (value.IsScalar() && value.Scalar() == "world") return -1;
  return ReadFrame(value, key);
}

std::vector<Eigen::Vector3d> SpecReader::OptionalPoints(
    const std::string& key, const std::vector<Eigen::Vector3d>& default_value) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined() || value.IsNull()) return default_value;
  if (!value.IsSequence() || value.size() == 0) {
    throw Error(value, key,
                "expected a non-empty list of points [[x, y, z], ...] (m), got " + NodeKind(value));
  }
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < value.size(); ++i) {
    points.push_back(ReadVector3(value[i], key + "[" + std::to_string(i) + "]"));
  }
  return points;
}

RowBounds SpecReader::OptionalBounds(const std::string& lower_key, const std::string& upper_key,
                                     int size) {
  RowBounds bounds{Eigen::VectorXd::Constant(size, -kInf), Eigen::VectorXd::Constant(size, kInf)};
  auto read = [&](const std::string& key, double free_value, Eigen::VectorXd& out) {
    const YAML::Node value = Get(key);
    if (!value.IsDefined() || value.IsNull()) return;
    if (value.IsScalar() && size == 1) {
      out[0] = ReadDouble(value, key);
      return;
    }
    if (!value.IsSequence() || static_cast<int>(value.size()) != size) {
      throw Error(value, key,
                  "expected a list of " + std::to_string(size) +
                      " numbers or nulls (null = unbounded), got " + NodeKind(value) +
                      (value.IsSequence() ? " of " + std::to_string(value.size()) : ""));
    }
    for (int i = 0; i < size; ++i) {
      const YAML::Node entry = value[i];
      out[i] = entry.IsNull() ? free_value : ReadDouble(entry, key + "[" + std::to_string(i) + "]");
    }
  };
  read(lower_key, -kInf, bounds.lower);
  read(upper_key, kInf, bounds.upper);
  for (int i = 0; i < size; ++i) {
    if (bounds.lower[i] > bounds.upper[i]) {
      std::ostringstream message;
      message << lower_key << "[" << i << "] = " << bounds.lower[i] << " exceeds " << upper_key
              << "[" << i << "] = " << bounds.upper[i];
      throw Error(upper_key, message.str());
    }
  }
  return bounds;
}

double SpecReader::RequiredAngleDeg(const std::string& key, double min_deg, double max_deg) {
  const double deg = RequiredDouble(key);
  if (deg < min_deg || deg > max_deg) {
    std::ostringstream message;
    message << "angle " << deg << " deg outside [" << min_deg << ", " << max_deg << "] deg";
    throw Error(key, message.str());
  }
  return deg * kDegToRad;
}

double SpecReader::OptionalAngleDeg(const std::string& key, double default_deg, double min_deg,
                                    double max_deg) {
  if (!Has(key)) {
    Get(key);
    return default_deg * kDegToRad;
  }
  return RequiredAngleDeg(key, min_deg, max_deg);
}

void SpecReader::CheckNoUnknownFields() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    if (CommonKeys().count(key) || read_keys_.count(key)) continue;
    std::ostringstream message;
    message << "unknown field for type '" << type() << "'";
    if (read_keys_.count(key + "_deg")) {
      message << " (angles are in degrees: write '" << key << "_deg')";
    }
    message << "; accepted fields:";
    for (const std::string& k : CommonKeys()) message << " " << k;
    for (const std::string& k : read_keys_) {
      if (!CommonKeys().count(k)) message << " " << k;
    }
    throw SpecError(context_.file, Line(entry.first), key.empty() ? "<key>" : key, message.str());
  }
}

}  // namespace wbp
