#include "planning/plan_model.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/urdf_loader.h"
#include "planning/file_hash.h"

namespace wbp {

namespace fs = std::filesystem;

PlanModelInfo DescribeModelFiles(const std::string& urdf_path, const std::string& frames_path) {
  PlanModelInfo info;
  info.path = urdf_path;
  info.resolved_path = fs::absolute(urdf_path).lexically_normal().string();
  info.hash = HashFile(urdf_path);
  if (!frames_path.empty()) {
    info.frames_path = fs::absolute(frames_path).lexically_normal().string();
    info.frames_hash = HashFile(frames_path);
  }
  return info;
}

LoadedPlanModel LoadPlanModel(const Plan& plan, const std::string& plan_path,
                              const std::string& urdf_override,
                              const std::vector<std::string>& package_path) {
  LoadedPlanModel out;
  UrdfLoadOptions options;
  options.floating_base = true;
  options.package_path = package_path;
  bool recorded = false;
  if (!urdf_override.empty()) {
    out.urdf_path = urdf_override;
  } else {
    std::vector<std::string> tried;
    if (!plan.model.resolved_path.empty()) tried.push_back(plan.model.resolved_path);
    fs::path given(plan.model.path);
    if (given.is_relative()) given = fs::path(plan_path).parent_path() / given;
    tried.push_back(given.string());
    for (const std::string& candidate : tried) {
      std::error_code error;
      if (fs::is_regular_file(candidate, error)) {
        out.urdf_path = candidate;
        break;
      }
    }
    if (out.urdf_path.empty()) {
      std::string list;
      for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
      throw std::runtime_error(plan_path + ": model.path: the plan's model was not found (tried " +
                               list + "); pass --model URDF");
    }
    recorded = true;
    if (!plan.model.frames_path.empty()) {
      std::error_code error;
      if (!fs::is_regular_file(plan.model.frames_path, error)) {
        throw std::runtime_error(plan_path + ": model.frames_path: " + plan.model.frames_path +
                                 ": no such file; pass --model URDF to use another model");
      }
      options.frames_file = plan.model.frames_path;
      out.frames_path = plan.model.frames_path;
    }
  }
  std::vector<std::string> warnings;
  out.model = LoadUrdfModel(out.urdf_path, options, &warnings);
  const std::string hash = HashFile(out.urdf_path);
  if (hash != plan.model.hash) {
    out.hash_matches = false;
    out.hash_message = out.urdf_path + " hashes to " + hash + ", the plan recorded " +
                       plan.model.hash + " (the model changed since the plan was made)";
  } else if (recorded && !out.frames_path.empty()) {
    const std::string frames_hash = HashFile(out.frames_path);
    if (frames_hash != plan.model.frames_hash) {
      out.hash_matches = false;
      out.hash_message = out.frames_path + " hashes to " + frames_hash + ", the plan recorded " +
                         plan.model.frames_hash + " (the frames changed since the plan was made)";
    }
  }
  return out;
}

std::string PlanCoordinatesMismatch(const Plan& plan, const Model& model) {
  if (plan.q_names == model.q_names && plan.v_names == model.v_names) return "";
  const bool q = plan.q_names != model.q_names;
  const std::vector<std::string>& a = q ? plan.q_names : plan.v_names;
  const std::vector<std::string>& b = q ? model.q_names : model.v_names;
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return std::string(q ? "q_names" : "v_names") + "[" + std::to_string(i) + "]: the plan has " +
         (i < a.size() ? "\"" + a[i] + "\"" : "no name") + ", model '" + model.name + "' has " +
         (i < b.size() ? "\"" + b[i] + "\"" : "no name") + " (" + std::to_string(a.size()) +
         " vs " + std::to_string(b.size()) + " coordinates); the plan is for another model";
}

}  // namespace wbp
