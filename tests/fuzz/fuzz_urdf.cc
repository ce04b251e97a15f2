// libFuzzer target: the URDF loader (plain URDF and the Drake dialect: the same entry point
// normalises both) on arbitrary bytes. The first byte picks the load options. Any exception
// is an expected rejection; a crash, a sanitizer report or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "core/model/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  wbp::UrdfLoadOptions options;
  options.floating_base = (data[0] & 1) == 0;
  options.strict_inertia = (data[0] & 2) != 0;
  options.independent_mimic_joints = (data[0] & 4) != 0;
  options.load_frames_file = false;
  const std::string xml(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> warnings;
  try {
    const wbp::Model model =
        wbp::LoadUrdfModelFromString(xml, "fuzz.urdf", "/nonexistent", options, &warnings);
    (void)model.NeutralConfiguration();
  } catch (const std::exception&) {
  }
  return 0;
}
