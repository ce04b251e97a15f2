// libFuzzer target: the trajectory spec reader of `wbp plan` (ParseTrajectorySpec), relative
// paths anchored in examples/plans.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/trajectory_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wbp::TrajectorySpec spec =
        wbp::ParseTrajectorySpec(std::string(reinterpret_cast<const char*>(data), size),
                                 "fuzz.yaml", std::string(WBP_SOURCE_DIR) + "/examples/plans");
    (void)spec;
  } catch (const std::exception&) {
  }
  return 0;
}
