// libFuzzer target: the strict plan reader (`wbp check`, `wbp view`, `wbp plan --warm-start`).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/plan_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wbp::Plan plan =
        wbp::ParsePlanJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    (void)plan.num_knots();
  } catch (const std::exception&) {
  }
  return 0;
}
