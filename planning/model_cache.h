#pragma once
/// @file
/// A thread-safe cache of loaded robot models, keyed by the URDF's absolute path, the loader
/// options and the content hashes (FNV-1a 64) of the URDF and of its frames file: a file that
/// changed on disk is loaded again, an unchanged one is loaded once. Used by `wbp serve`.

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "planning/spec_model_loader.h"

namespace wbp {

/// Loaded models shared between requests (each Model is immutable once loaded).
class ModelCache {
 public:
  /// The model of `urdf_path` with `options`, from the cache when its files hash as before.
  /// @throws whatever LoadUrdfModel throws, or std::runtime_error for an unreadable file.
  std::shared_ptr<const Model> Load(const std::string& urdf_path, const UrdfLoadOptions& options);
  /// A SpecModelLoader that loads through this cache (the cache must outlive it).
  SpecModelLoader Loader();

  std::size_t size() const;    ///< models held
  std::size_t hits() const;    ///< loads answered from the cache
  std::size_t misses() const;  ///< loads that read the URDF

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Model>> models_;
  std::size_t hits_ = 0;
  std::size_t misses_ = 0;
};

}  // namespace wbp
