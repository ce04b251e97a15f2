// libFuzzer target: frames YAML files (LoadFramesFromString) added to the bundled humanoid.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "core/model/urdf_loader.h"

namespace {
const wbp::Model& Humanoid() {
  static const wbp::Model model = [] {
    wbp::UrdfLoadOptions options;
    options.load_frames_file = false;
    std::vector<std::string> warnings;
    return wbp::LoadUrdfModel(std::string(WBP_SOURCE_DIR) + "/models/humanoid/humanoid.urdf",
                              options, &warnings);
  }();
  return model;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wbp::Model model = Humanoid();
  try {
    wbp::LoadFramesFromString(std::string(reinterpret_cast<const char*>(data), size),
                              "fuzz.frames.yaml", model);
  } catch (const std::exception&) {
  }
  return 0;
}
