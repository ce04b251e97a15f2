#include "tools/wbp/model_arguments.h"

#include <CLI/CLI.hpp>

namespace wbp::cli {

void AddModelArguments(CLI::App& command, ModelArguments& arguments) {
  command.add_option("MODEL", arguments.urdf_path, "Robot model (URDF file)")->required();
  command.add_flag("--fixed-base", arguments.fixed_base,
                   "Weld the root link to the world instead of giving it a floating base");
  command.add_option("--frames", arguments.frames_file,
                     "Frames YAML file (default: <model stem>.frames.yaml beside the URDF)");
  command
      .add_option("--package-path", arguments.package_path,
                  "Root folder for package:// URIs (repeatable; searched before "
                  "WBP_PACKAGE_PATH and ROS_PACKAGE_PATH)")
      ->expected(1)
      ->take_all();
  AddStrictInertiaFlag(command, arguments.strict_inertia);
  command.add_flag("--independent-mimic-joints", arguments.independent_mimic_joints,
                   "Ignore <mimic>: every joint is its own coordinate (default: a mimic joint "
                   "follows its source and has no coordinate)");
}

void AddStrictInertiaFlag(CLI::App& command, bool& strict_inertia) {
  command.add_flag("--strict-inertia", strict_inertia,
                   "Make a physically invalid link inertia (a negative principal moment, or "
                   "I1 + I2 < I3) an error instead of a warning");
}

UrdfLoadOptions ToLoadOptions(const ModelArguments& arguments, bool force_fixed_base) {
  UrdfLoadOptions options;
  options.floating_base = !(arguments.fixed_base || force_fixed_base);
  options.frames_file = arguments.frames_file;
  options.package_path = arguments.package_path;
  options.strict_inertia = arguments.strict_inertia;
  options.independent_mimic_joints = arguments.independent_mimic_joints;
  return options;
}

}  // namespace wbp::cli
