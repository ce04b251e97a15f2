#pragma once
/// @file
/// How a spec parser loads its robot model: a function from the resolved URDF path and the
/// loader options to a shared, immutable Model. The default (an empty function) is
/// LoadUrdfModel; `wbp serve` passes a ModelCache (planning/model_cache.h).

#include <functional>
#include <memory>
#include <string>

#include "core/model/model.h"
#include "core/model/urdf_loader.h"

namespace wbp {

/// Loads the model of a spec; throws (any std::exception) with the loader's message.
using SpecModelLoader = std::function<std::shared_ptr<const Model>(const std::string& urdf_path,
                                                                   const UrdfLoadOptions& options)>;

/// Calls `loader` if set, otherwise LoadUrdfModel.
inline std::shared_ptr<const Model> LoadSpecModel(const SpecModelLoader& loader,
                                                  const std::string& urdf_path,
                                                  const UrdfLoadOptions& options) {
  if (loader) return loader(urdf_path, options);
  return std::make_shared<const Model>(LoadUrdfModel(urdf_path, options));
}

}  // namespace wbp
