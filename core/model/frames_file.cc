// LoadFramesFile (declared in urdf_loader.h): named frames from a YAML file.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/model/rpy.h"
#include "core/model/urdf_loader.h"
#include "core/util/file_io.h"
#include "core/util/text.h"

namespace wbp {
namespace {

std::runtime_error FramesError(const std::string& path, const YAML::Node& node,
                               const std::string& field, const std::string& what) {
  const YAML::Mark mark = node.Mark();
  const std::string line = mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : "";
  return std::runtime_error(path + line + ": " + field + ": " + what);
}

std::string ReadString(const std::string& path, const YAML::Node& entry, const std::string& key,
                       const std::string& field) {
  const YAML::Node node = entry[key];
  if (!node) throw FramesError(path, entry, field, "missing; expected a string");
  if (!node.IsScalar() || node.Scalar().empty()) {
    throw FramesError(path, node, field, "expected a non-empty string");
  }
  if (!IsValidUtf8(node.Scalar())) {
    throw FramesError(path, node, field, "is not valid UTF-8; expected a UTF-8 string");
  }
  return node.Scalar();
}

Eigen::Vector3d ReadVector3(const std::string& path, const YAML::Node& entry,
                            const std::string& key, const std::string& field) {
  const YAML::Node node = entry[key];
  if (!node) return Eigen::Vector3d::Zero();
  if (!node.IsSequence() || node.size() != 3) {
    throw FramesError(path, node, field, "expected a list of 3 numbers [x, y, z]");
  }
  Eigen::Vector3d value;
  for (int i = 0; i < 3; ++i) {
    double number = 0.0;
    if (!node[i].IsScalar() || !YAML::convert<double>::decode(node[i], number)) {
      throw FramesError(
          path, node[i], field + "[" + std::to_string(i) + "]",
          "'" + (node[i].IsScalar() ? node[i].Scalar() : std::string("?")) + "' is not a number");
    }
    if (!std::isfinite(number)) {
      throw FramesError(path, node[i], field + "[" + std::to_string(i) + "]",
                        "expected a finite number (no NaN or infinity)");
    }
    value[i] = number;
  }
  return value;
}

}  // namespace

void LoadFramesFile(const std::string& yaml_path, Model& model) {
  // Read by us, not YAML::LoadFile: a FIFO or device is refused at once, the size is bounded,
  // and yaml-cpp's LoadFile leaks when the path is a directory.
  LoadFramesFromString(ReadInputFile(yaml_path, "frames file (YAML)"), yaml_path, model);
}

void LoadFramesFromString(const std::string& text, const std::string& yaml_path, Model& model) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string line = e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : "";
    throw std::runtime_error(yaml_path + line + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["frames"]) {
    throw FramesError(yaml_path, root, "frames", "missing; expected a top-level 'frames:' list");
  }
  const YAML::Node frames = root["frames"];
  if (frames.IsNull()) return;  // "frames:" with no entries
  if (!frames.IsSequence()) throw FramesError(yaml_path, frames, "frames", "expected a list");
  for (size_t i = 0; i < frames.size(); ++i) {
    const YAML::Node entry = frames[i];
    const std::string prefix = "frames[" + std::to_string(i) + "]";
    if (!entry.IsMap()) {
      throw FramesError(yaml_path, entry, prefix,
                        "expected a map with name, parent, xyz (optional), rpy (optional)");
    }
    for (const auto& item : entry) {
      const std::string key = item.first.Scalar();
      if (key != "name" && key != "parent" && key != "xyz" && key != "rpy") {
        throw FramesError(yaml_path, item.first, prefix + "." + key,
                          "unknown field; expected name, parent, xyz or rpy");
      }
    }
    const std::string name = ReadString(yaml_path, entry, "name", prefix + ".name");
    const std::string parent = ReadString(yaml_path, entry, "parent", prefix + ".parent");
    const Eigen::Vector3d xyz = ReadVector3(yaml_path, entry, "xyz", prefix + ".xyz");
    const Eigen::Vector3d rpy = ReadVector3(yaml_path, entry, "rpy", prefix + ".rpy");
    if (model.FindFrame(name)) {
      throw FramesError(yaml_path, entry["name"], prefix + ".name",
                        "'" + name + "' is already a body or frame of model '" + model.name +
                            "'; expected a new name");
    }
    int parent_index = -1;
    try {
      parent_index = model.GetFrame(parent);
    } catch (const std::invalid_argument& e) {
      throw FramesError(yaml_path, entry["parent"], prefix + ".parent", e.what());
    }
    const Frame& parent_frame = model.frames[parent_index];
    model.AddFrame(name, parent_frame.body, parent_frame.X_BF * PoseFromXyzRpy(xyz, rpy));
  }
}

}  // namespace wbp
