// libFuzzer target: the trajectory spec reader of `wbp plan` (ParseTrajectorySpec), relative
// paths anchored in examples/plans.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/model_cache.h"
#include "planning/trajectory_spec.h"

// Models load once (the URDF reader has its own target, fuzz_urdf): a spec that names a bundled
// model costs its parse, not the model's, so the target runs at the reader's own speed.
static wbp::ModelCache& Models() {
  static wbp::ModelCache cache;
  return cache;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wbp::TrajectorySpec spec = wbp::ParseTrajectorySpec(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml",
        std::string(WBP_SOURCE_DIR) + "/examples/plans", Models().Loader());
    (void)spec;
  } catch (const std::exception&) {
  }
  return 0;
}
