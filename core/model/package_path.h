#pragma once
/// @file
/// Resolving mesh URIs of a URDF: `package://pkg/rest` through a search path, `file://` and
/// relative paths against the URDF's folder.

#include <optional>
#include <string>
#include <vector>

namespace wbp {

/// The roots searched for `package://` URIs, in order: `extra_roots`, then the colon-separated
/// WBP_PACKAGE_PATH and ROS_PACKAGE_PATH environment variables, then `urdf_directory` and each
/// of its parents up to the file-system root. Empty entries are dropped.
std::vector<std::string> PackageSearchPath(const std::vector<std::string>& extra_roots,
                                           const std::string& urdf_directory);

/// The absolute path of an existing file named by `uri`, or nullopt if none is found.
/// `package://pkg/rest`: the first root R with R/pkg/rest, or with basename(R) == pkg and R/rest.
/// `package:///pkg/rest` (three slashes, an empty authority) is read as `package://pkg/rest`.
/// `file://path` and plain paths: relative ones are taken relative to `urdf_directory`.
std::optional<std::string> ResolveUri(const std::string& uri,
                                      const std::vector<std::string>& search_path,
                                      const std::string& urdf_directory);

}  // namespace wbp
