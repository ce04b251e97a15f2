#pragma once
/// @file
/// Reading typed values from URDF XML elements (tinyxml2) with error messages that name the
/// file, the element (with its named ancestors and line) and what was expected. Every number is
/// checked to be finite.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace wbp {

/// Reads attributes of URDF elements of one source (a file name or a caller-given label).
class UrdfXmlReader {
 public:
  explicit UrdfXmlReader(std::string source_name) : source_name_(std::move(source_name)) {}

  const std::string& source_name() const { return source_name_; }

  /// "joint 'knee' > limit (line 12)": the element, its named ancestors and its line.
  static std::string Describe(const tinyxml2::XMLElement& element);

  /// The error "<source>: <element>: <what>".
  std::runtime_error Error(const tinyxml2::XMLElement& element, const std::string& what) const;
  /// The warning text "<source>: <element>: <what>".
  std::string Warning(const tinyxml2::XMLElement& element, const std::string& what) const;

  /// A required, non-empty string attribute. @throws std::runtime_error if absent or empty.
  std::string RequiredString(const tinyxml2::XMLElement& element, const char* attribute) const;

  /// An optional number attribute (nullopt if absent). @throws std::runtime_error if it is not
  /// one finite number.
  std::optional<double> OptionalDouble(const tinyxml2::XMLElement& element,
                                       const char* attribute) const;
  /// A required number attribute. @throws std::runtime_error if absent or not finite.
  double RequiredDouble(const tinyxml2::XMLElement& element, const char* attribute) const;

  /// A 3-vector attribute ("x y z"), `fallback` if absent. @throws std::runtime_error if it is
  /// not three finite numbers.
  Eigen::Vector3d Vector3(const tinyxml2::XMLElement& element, const char* attribute,
                          const Eigen::Vector3d& fallback) const;

  /// The pose of the `<origin xyz rpy>` child of `element` (identity if there is none).
  Eigen::Isometry3d Origin(const tinyxml2::XMLElement& element) const;

 private:
  std::string source_name_;
};

}  // namespace wbp
