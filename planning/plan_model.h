#pragma once
/// @file
/// The link between a plan and its robot model files: recording which URDF (and frames file) a
/// plan was made for, with content hashes, and loading that model again to check the plan.

#include <string>
#include <vector>

#include "core/model/model.h"
#include "planning/plan.h"

namespace wbp {

/// PlanModelInfo for a URDF path as given (and the frames file actually read, "" if none):
/// absolute resolved paths and FNV-1a 64 hashes of the files' bytes.
/// @throws std::runtime_error if a file cannot be read.
PlanModelInfo DescribeModelFiles(const std::string& urdf_path, const std::string& frames_path = "");

/// "" if the plan's coordinates are the model's (q_names and v_names equal), else what differs:
/// the first differing name of each and the counts, ending "the plan is for another model".
std::string PlanCoordinatesMismatch(const Plan& plan, const Model& model);

/// The model a plan is checked against, where it came from, and whether its files still hash
/// to what the plan recorded.
struct LoadedPlanModel {
  Model model;
  std::string urdf_path;    ///< the file loaded
  std::string frames_path;  ///< the frames file loaded ("" = none or the default beside the URDF)
  bool hash_matches = true;
  std::string hash_message;  ///< why not, naming the file and both hashes
};

/// Loads the plan's model (floating base): `urdf_override` if not empty (its default frames
/// file), else model.resolved_path if it exists, else model.path (relative paths are taken from
/// the plan file's folder). The recorded frames file is used when the recorded URDF is.
/// @throws std::runtime_error naming the paths tried, or the loader's error.
LoadedPlanModel LoadPlanModel(const Plan& plan, const std::string& plan_path,
                              const std::string& urdf_override = "",
                              const std::vector<std::string>& package_path = {});

}  // namespace wbp
