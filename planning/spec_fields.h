#pragma once
/// @file
/// Checked accessors of spec-file fields (IK and trajectory specs): every error is a SpecError
/// naming the file, the line and the field, and saying what was expected.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "constraints/spec_error.h"
#include "core/model/model.h"
#include "core/model/robot_state.h"
#include "core/util/file_io.h"
#include "solvers/solver.h"

namespace wbp {

/// Reads fields of one spec file (`file`, relative paths anchored at `directory`).
class SpecFields {
 public:
  SpecFields(const std::string& file, const std::string& directory)
      : file_(file), directory_(directory) {}

  int Line(const YAML::Node& node) const {
    return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  }
  SpecError Error(const YAML::Node& node, const std::string& field,
                  const std::string& message) const {
    return SpecError(file_, Line(node), field, message);
  }
  void CheckKeys(const YAML::Node& map, const std::set<std::string>& allowed,
                 const std::string& where) const {
    for (const auto& item : map) {
      const std::string key = item.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw Error(item.first, where.empty() ? key : where + "." + key,
                    "unknown field; expected one of: " + list);
      }
    }
  }
  double Double(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) throw Error(node, field, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      throw Error(node, field, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) throw Error(node, field, "expected a finite number");
    return value;
  }
  double NonNegative(const YAML::Node& node, const std::string& field) const {
    const double value = Double(node, field);
    if (value < 0.0) throw Error(node, field, "must be >= 0");
    return value;
  }
  bool Bool(const YAML::Node& node, const std::string& field) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      throw Error(node, field, "expected true or false");
    }
  }
  std::string String(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty()) throw Error(node, field, "expected a string");
    return node.Scalar();
  }
  int PositiveInt(const YAML::Node& node, const std::string& field) const {
    const double value = Double(node, field);
    if (value != std::floor(value) || value < 1 || value > 1e9) {
      throw Error(node, field, "expected a positive integer");
    }
    return static_cast<int>(value);
  }
  int NonNegativeInt(const YAML::Node& node, const std::string& field) const {
    const double value = Double(node, field);
    if (value != std::floor(value) || value < 0 || value > 1e9) {
      throw Error(node, field, "expected an integer >= 0");
    }
    return static_cast<int>(value);
  }
  std::string Path(const YAML::Node& node, const std::string& field) const {
    std::filesystem::path path = String(node, field);
    if (path.is_relative()) path = std::filesystem::path(directory_) / path;
    if (!std::filesystem::exists(path)) {
      throw Error(node, field, "file '" + path.string() + "' does not exist");
    }
    return path.lexically_normal().string();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != N) {
      throw Error(node, field, "expected a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Double(node[i], field + "[" + std::to_string(i) + "]");
    return v;
  }

  // A posture: "nominal" (if allowed), a state JSON file, or an inline map.
  Eigen::VectorXd Posture(const YAML::Node& node, const std::string& field, const Model& model,
                          const Eigen::VectorXd* nominal) const {
    if (node.IsScalar()) {
      if (nominal && node.Scalar() == "nominal") return *nominal;
      const std::string path = Path(node, field);
      try {
        return ParseRobotStateJson(model, ReadInputFile(path, "state file (JSON)"), path).q;
      } catch (const std::exception& e) {
        throw Error(node, field, e.what());
      }
    }
    if (!node.IsMap()) {
      throw Error(node, field,
                  std::string("expected a state JSON path") + (nominal ? ", 'nominal'" : "") +
                      " or {base: {...}, joints: {...}}");
    }
    CheckKeys(node, {"base", "joints"}, field);
    Eigen::VectorXd q = model.NeutralConfiguration();
    if (const YAML::Node base = node["base"]) {
      if (!model.floating_base) throw Error(base, field + ".base", "the model has a fixed base");
      CheckKeys(base, {"position", "quaternion_wxyz"}, field + ".base");
      if (base["position"]) q.head<3>() = Vector<3>(base["position"], field + ".base.position");
      if (base["quaternion_wxyz"]) {
        const Eigen::Vector4d wxyz =
            Vector<4>(base["quaternion_wxyz"], field + ".base.quaternion_wxyz");
        if (std::abs(wxyz.norm() - 1.0) > 1e-6) {
          throw Error(base["quaternion_wxyz"], field + ".base.quaternion_wxyz",
                      "expected a unit quaternion (norm " + std::to_string(wxyz.norm()) + ")");
        }
        q.segment<4>(3) = wxyz;
      }
    }
    if (const YAML::Node joints = node["joints"]) {
      if (!joints.IsMap()) throw Error(joints, field + ".joints", "expected {joint: value}");
      for (const auto& item : joints) {
        const std::string name = item.first.Scalar();
        const auto body = model.FindJoint(name);
        if (!body) {
          const std::string mimic = model.MimicJointMessage(name);
          throw Error(
              item.first, field + ".joints." + name,
              !mimic.empty() ? mimic : "model '" + model.name + "' has no joint of that name");
        }
        q[model.bodies[*body].idx_q] = Double(item.second, field + ".joints." + name);
      }
    }
    return q;
  }

  /// The `plugins` list: paths resolved against the spec's folder (each must exist).
  std::vector<std::string> Plugins(const YAML::Node& node) const {
    if (!node.IsSequence()) throw Error(node, "plugins", "expected a list of paths");
    std::vector<std::string> paths;
    for (std::size_t i = 0; i < node.size(); ++i) {
      paths.push_back(Path(node[i], "plugins[" + std::to_string(i) + "]"));
    }
    return paths;
  }

  /// Throws unless `name` is a backend of this build (AvailableSolvers), naming them all;
  /// `solver` is the spec's `solver` node (a name, or a map with `name`).
  void CheckSolverName(const YAML::Node& solver, const std::string& name) const {
    std::string list;
    bool known = false;
    for (const std::string& available : AvailableSolvers()) {
      known = known || available == name;
      list += (list.empty() ? "" : ", ") + available;
    }
    if (!known) {
      throw Error(solver.IsMap() && solver["name"] ? solver["name"] : solver, "solver.name",
                  "unknown solver '" + name + "'; available: " + list);
    }
  }

 private:
  std::string file_;
  std::string directory_;
};

/// A spec file's text and folder ("." for a bare file name).
struct SpecFileText {
  std::string text;
  std::string directory;
};
/// Reads a spec file (a regular file, at most kMaxInputFileBytes). @throws std::runtime_error
/// naming the path (ReadInputFile).
inline SpecFileText ReadSpecFile(const std::string& path, const std::string& what) {
  const std::string text = ReadInputFile(path, what + " file (YAML)");
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (directory.empty()) directory = ".";
  return {text, directory.string()};
}

/// Parses a spec's YAML text, which must be a map. @throws SpecError (malformed YAML with its
/// line; "<what> must be a YAML map").
inline YAML::Node ParseSpecRoot(const std::string& yaml_text, const std::string& file,
                                const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw SpecError(file, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw SpecError(file, 1, "", what + " must be a YAML map");
  return root;
}

}  // namespace wbp
