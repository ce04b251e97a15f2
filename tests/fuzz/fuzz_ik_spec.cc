// libFuzzer target: the IK spec reader of `wbp ik` (ParseIkSpec), relative paths anchored in
// examples/ik so that mutated specs still reach the bundled models.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/ik_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wbp::IkSpec spec =
        wbp::ParseIkSpec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml",
                         std::string(WBP_SOURCE_DIR) + "/examples/ik");
    (void)spec.samples.size();
  } catch (const std::exception&) {
  }
  return 0;
}
