// libFuzzer target: the IK spec reader of `wbp ik` (ParseIkSpec), relative paths anchored in
// examples/ik so that mutated specs still reach the bundled models.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/ik_spec.h"
#include "planning/model_cache.h"

// Models load once (the URDF reader has its own target, fuzz_urdf): a spec that names a bundled
// model costs its parse, not the model's, so the target runs at the reader's own speed.
static wbp::ModelCache& Models() {
  static wbp::ModelCache cache;
  return cache;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wbp::IkSpec spec =
        wbp::ParseIkSpec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml",
                         std::string(WBP_SOURCE_DIR) + "/examples/ik", Models().Loader());
    (void)spec.samples.size();
  } catch (const std::exception&) {
  }
  return 0;
}
