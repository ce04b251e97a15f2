#pragma once
/// @file
/// Loading a `Model` from a URDF file: urdfdom for the standard elements plus our own reading of
/// Drake's URDF dialect (top-level `<frame>` elements, `<capsule>` geometry, `<limit>` without
/// effort or velocity, a default XML namespace on `<robot>`), and named frames from a frames
/// YAML file. See docs/model.md for the conventions, the package search path and which problems
/// are warnings and which are errors.

#include <string>
#include <vector>

#include "core/model/model.h"

namespace wbp {

/// Options of LoadUrdfModel.
struct UrdfLoadOptions {
  /// true: the URDF root link gets a 6-dof floating joint; false: it is welded to world (arms).
  bool floating_base = true;
  /// Extra roots for `package://` URIs, searched before WBP_PACKAGE_PATH and ROS_PACKAGE_PATH.
  std::vector<std::string> package_path;
  /// Frames YAML file; "" = use "<urdf stem>.frames.yaml" beside the URDF if it exists.
  std::string frames_file;
  /// false: never read a frames file (not even the one named in `frames_file`).
  bool load_frames_file = true;
  /// true: a physically invalid link inertia (a negative principal moment, or the triangle
  /// inequality I1 + I2 >= I3 violated, beyond round-off) is an error (`--strict-inertia`);
  /// false: a warning naming the link and its principal moments, and the inertia is kept as
  /// given (docs/model.md says why).
  bool strict_inertia = false;
  /// Round-off floor of the inertia checks, relative to the model's inertia scale M L^2 (M:
  /// total mass, kg; L: sum of the joint offsets plus the largest CoM offset, m): principal
  /// moments within inertia_round_off * M L^2 of zero count as zero. In [0, 1e-6].
  double inertia_round_off = 1e-12;

  /// false: a joint with `<mimic joint="j" multiplier="m" offset="o"/>` follows joint j
  /// (q = m q_j + o) and has no coordinate of its own; true: `<mimic>` is ignored with a
  /// warning and every joint is an independent coordinate (as in Pinocchio before 3.x).
  bool independent_mimic_joints = false;

  /// True if every option is in range; otherwise false with the reason in *error (if given).
  bool IsValid(std::string* error = nullptr) const;
};

/// Loads a URDF (urdfdom + our own reading of the Drake dialect). Warnings (degenerate
/// inertias, ignored elements, unresolved meshes) are appended to *warnings, or printed to
/// stderr as "wbp: warning: ..." if `warnings` is null.
/// @throws std::runtime_error with "<file>: <element>: <what is wrong, what was expected>";
/// std::invalid_argument if `options` is not valid (UrdfLoadOptions::IsValid).
Model LoadUrdfModel(const std::string& urdf_path, const UrdfLoadOptions& options = {},
                    std::vector<std::string>* warnings = nullptr);

/// Same as LoadUrdfModel for URDF text already in memory. `source_name` names it in messages;
/// relative mesh paths and the package search fall back to `base_directory`. A frames file is
/// read only if `options.frames_file` names one (there is no URDF path to derive it from).
/// @throws std::runtime_error as LoadUrdfModel.
Model LoadUrdfModelFromString(const std::string& xml, const std::string& source_name,
                              const std::string& base_directory,
                              const UrdfLoadOptions& options = {},
                              std::vector<std::string>* warnings = nullptr);

/// Reads a frames YAML file and adds its frames to the model (Frame::Kind::kUser). Format:
/// `frames: [{name, parent, xyz (m, optional), rpy (rad, optional)}, ...]`; `parent` is a body,
/// merged link or existing frame name, and xyz/rpy are in the parent frame.
/// @throws std::runtime_error naming the file, the line and the field.
void LoadFramesFile(const std::string& yaml_path, Model& model);
/// Same from YAML text; `source_name` names it in messages.
void LoadFramesFromString(const std::string& yaml_text, const std::string& source_name,
                          Model& model);

}  // namespace wbp
