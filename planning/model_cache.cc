#include "planning/model_cache.h"

#include <filesystem>
#include <sstream>

#include "planning/file_hash.h"

namespace wbp {

namespace fs = std::filesystem;

namespace {

// The frames file LoadUrdfModel reads for these options ("" if none).
std::string FramesFile(const fs::path& urdf, const UrdfLoadOptions& options) {
  if (!options.load_frames_file) return "";
  if (!options.frames_file.empty()) return options.frames_file;
  fs::path beside = urdf;
  beside.replace_extension(".frames.yaml");
  return fs::exists(beside) ? beside.string() : "";
}

}  // namespace

std::shared_ptr<const Model> ModelCache::Load(const std::string& urdf_path,
                                              const UrdfLoadOptions& options) {
  const fs::path urdf = fs::absolute(urdf_path).lexically_normal();
  const std::string frames = FramesFile(urdf, options);
  std::ostringstream key;
  key << urdf.string() << '\n'
      << HashFile(urdf.string()) << '\n'
      << frames << '\n'
      << (frames.empty() ? "" : HashFile(frames)) << '\n'
      << options.floating_base << options.load_frames_file << options.strict_inertia
      << options.independent_mimic_joints << ' ' << options.inertia_round_off;
  for (const std::string& p : options.package_path) key << '\n' << p;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = models_.find(key.str());
    if (found != models_.end()) {
      ++hits_;
      return found->second;
    }
  }
  // Loaded outside the lock; two threads missing at once both load, the first insert wins.
  auto model = std::make_shared<const Model>(LoadUrdfModel(urdf.string(), options));
  std::lock_guard<std::mutex> lock(mutex_);
  ++misses_;
  return models_.emplace(key.str(), model).first->second;
}

SpecModelLoader ModelCache::Loader() {
  return [this](const std::string& path, const UrdfLoadOptions& options) {
    return Load(path, options);
  };
}

std::size_t ModelCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return models_.size();
}
std::size_t ModelCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}
std::size_t ModelCache::misses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}

}  // namespace wbp
