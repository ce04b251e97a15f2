#include "core/model/package_path.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace wbp {
namespace {

namespace fs = std::filesystem;

void AppendColonSeparated(const char* value, std::vector<std::string>& out) {
  if (value == nullptr) return;
  std::string list(value);
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(':', start), list.size());
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
}

bool IsRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::string Absolute(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) absolute = path;
  return absolute.lexically_normal().string();
}

}  // namespace

std::vector<std::string> PackageSearchPath(const std::vector<std::string>& extra_roots,
                                           const std::string& urdf_directory) {
  std::vector<std::string> roots;
  for (const std::string& root : extra_roots) {
    if (!root.empty()) roots.push_back(root);
  }
  AppendColonSeparated(std::getenv("WBP_PACKAGE_PATH"), roots);
  AppendColonSeparated(std::getenv("ROS_PACKAGE_PATH"), roots);
  if (!urdf_directory.empty()) {
    fs::path directory = fs::path(Absolute(urdf_directory));
    while (true) {
      roots.push_back(directory.string());
      if (!directory.has_relative_path()) break;  // reached "/"
      directory = directory.parent_path();
    }
  }
  return roots;
}

std::optional<std::string> ResolveUri(const std::string& uri,
                                      const std::vector<std::string>& search_path,
                                      const std::string& urdf_directory) {
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    // `package:///pkg/rest` (an empty URI authority, written by some exporters) means
    // `package://pkg/rest`, as ROS and Pinocchio read it.
    const size_t package_start = uri.find_first_not_of('/', package_scheme.size());
    if (package_start == std::string::npos) return std::nullopt;
    const std::string rest_of_uri = uri.substr(package_start);
    const size_t slash = rest_of_uri.find('/');
    if (slash == std::string::npos || slash == 0) return std::nullopt;
    const std::string package = rest_of_uri.substr(0, slash);
    const std::string rest = rest_of_uri.substr(slash + 1);
    for (const std::string& root : search_path) {
      const fs::path root_path(root);
      if (IsRegularFile(root_path / package / rest)) return Absolute(root_path / package / rest);
      fs::path trimmed = root_path;
      if (!trimmed.has_filename()) trimmed = trimmed.parent_path();  // "dir/" -> "dir"
      if (trimmed.filename() == package && IsRegularFile(root_path / rest)) {
        return Absolute(root_path / rest);
      }
    }
    return std::nullopt;
  }
  std::string path = uri;
  if (uri.rfind(file_scheme, 0) == 0) path = uri.substr(file_scheme.size());
  fs::path file(path);
  if (file.is_relative()) file = fs::path(urdf_directory.empty() ? "." : urdf_directory) / file;
  if (IsRegularFile(file)) return Absolute(file);
  return std::nullopt;
}

}  // namespace wbp
