#pragma once
/// @file
/// The model arguments shared by subcommands: `MODEL.urdf [--fixed-base] [--frames F.yaml]
/// [--package-path DIR]... [--strict-inertia] [--independent-mimic-joints]`, and loading the
/// model they name.

#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/urdf_loader.h"

namespace CLI {
class App;
}  // namespace CLI

namespace wbp::cli {

/// Values of the model arguments.
struct ModelArguments {
  std::string urdf_path;
  bool fixed_base = false;
  std::string frames_file;  ///< "" = the <stem>.frames.yaml beside the URDF, if any.
  std::vector<std::string> package_path;
  bool strict_inertia = false;  ///< --strict-inertia: an invalid link inertia is an error.
  /// --independent-mimic-joints: ignore `<mimic>`, every joint its own coordinate.
  bool independent_mimic_joints = false;
};

/// Adds the positional MODEL.urdf and the --fixed-base, --frames, --package-path,
/// --strict-inertia and --independent-mimic-joints options.
void AddModelArguments(CLI::App& command, ModelArguments& arguments);

/// Loader options for the arguments (`fixed_base` also forced by `force_fixed_base`).
UrdfLoadOptions ToLoadOptions(const ModelArguments& arguments, bool force_fixed_base = false);

/// Adds only the --strict-inertia flag (for subcommands whose model is named elsewhere, e.g. in
/// a spec file).
void AddStrictInertiaFlag(CLI::App& command, bool& strict_inertia);

}  // namespace wbp::cli
