#include "core/model/urdf_xml_reader.h"

#include <tinyxml2.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

#include "core/model/rpy.h"
#include "core/util/text.h"

namespace wbp {
namespace {

// Parses whitespace-separated numbers (C locale, an optional leading '+'). Returns false on any
// token that is not a number; non-finite values are returned for the caller to reject.
bool ParseNumbers(const char* text, std::vector<double>& out) {
  out.clear();
  const std::string s(text);
  size_t i = 0;
  while (true) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i == s.size()) break;
    size_t end = i;
    while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
    size_t begin = i;
    if (s[begin] == '+') ++begin;
    double value = 0.0;
    const auto result = std::from_chars(s.data() + begin, s.data() + end, value);
    if (begin == end || result.ec != std::errc() || result.ptr != s.data() + end) return false;
    out.push_back(value);
    i = end;
  }
  return true;
}

std::string Quoted(const char* text) { return std::string("\"") + text + "\""; }

}  // namespace

std::string UrdfXmlReader::Describe(const tinyxml2::XMLElement& element) {
  std::string path;
  for (const tinyxml2::XMLElement* e = &element; e != nullptr;
       e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
    if (e->Parent() == nullptr || e->Parent()->ToElement() == nullptr) break;  // skip <robot>
    std::string part = e->Name();
    if (const char* name = e->Attribute("name")) part += std::string(" '") + name + "'";
    path = path.empty() ? part : part + " > " + path;
  }
  if (path.empty()) path = element.Name();
  return path + " (line " + std::to_string(element.GetLineNum()) + ")";
}

std::runtime_error UrdfXmlReader::Error(const tinyxml2::XMLElement& element,
                                        const std::string& what) const {
  return std::runtime_error(Warning(element, what));
}

std::string UrdfXmlReader::Warning(const tinyxml2::XMLElement& element,
                                   const std::string& what) const {
  return source_name_ + ": " + Describe(element) + ": " + what;
}

std::string UrdfXmlReader::RequiredString(const tinyxml2::XMLElement& element,
                                          const char* attribute) const {
  const char* value = element.Attribute(attribute);
  if (value == nullptr || value[0] == '\0') {
    throw Error(element,
                std::string("missing attribute '") + attribute + "'; expected a non-empty string");
  }
  // Names end up in JSON output (states, plans, `wbp kinematics`), which must be UTF-8.
  if (!IsValidUtf8(value)) {
    throw Error(element, std::string("attribute '") + attribute +
                             "' is not valid UTF-8; expected a UTF-8 string");
  }
  return value;
}

std::optional<double> UrdfXmlReader::OptionalDouble(const tinyxml2::XMLElement& element,
                                                    const char* attribute) const {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) return std::nullopt;
  std::vector<double> numbers;
  if (!ParseNumbers(text, numbers) || numbers.size() != 1) {
    throw Error(element, std::string("attribute '") + attribute + "' is " + Quoted(text) +
                             "; expected one number");
  }
  if (!std::isfinite(numbers[0])) {
    throw Error(element, std::string("attribute '") + attribute + "' is " + Quoted(text) +
                             "; expected a finite number (no NaN or infinity)");
  }
  return numbers[0];
}

double UrdfXmlReader::RequiredDouble(const tinyxml2::XMLElement& element,
                                     const char* attribute) const {
  if (element.Attribute(attribute) == nullptr) {
    throw Error(element, std::string("missing attribute '") + attribute + "'; expected a number");
  }
  return *OptionalDouble(element, attribute);
}

Eigen::Vector3d UrdfXmlReader::Vector3(const tinyxml2::XMLElement& element, const char* attribute,
                                       const Eigen::Vector3d& fallback) const {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) return fallback;
  std::vector<double> numbers;
  if (!ParseNumbers(text, numbers) || numbers.size() != 3) {
    throw Error(element, std::string("attribute '") + attribute + "' is " + Quoted(text) +
                             "; expected three numbers \"x y z\"");
  }
  for (double value : numbers) {
    if (!std::isfinite(value)) {
      throw Error(element, std::string("attribute '") + attribute + "' is " + Quoted(text) +
                               "; expected finite numbers (no NaN or infinity)");
    }
  }
  return Eigen::Vector3d(numbers[0], numbers[1], numbers[2]);
}

Eigen::Isometry3d UrdfXmlReader::Origin(const tinyxml2::XMLElement& element) const {
  const tinyxml2::XMLElement* origin = element.FirstChildElement("origin");
  if (origin == nullptr) return Eigen::Isometry3d::Identity();
  return PoseFromXyzRpy(Vector3(*origin, "xyz", Eigen::Vector3d::Zero()),
                        Vector3(*origin, "rpy", Eigen::Vector3d::Zero()));
}

}  // namespace wbp
