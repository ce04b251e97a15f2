#pragma once
/// @file
/// Reading a URDF's `<visual>` elements into a VisualModel for a Model loaded from the same URDF
/// (Pinocchio's buildGeom(VISUAL) beside buildModel): each visual is placed on the body its link
/// belongs to (fixed-joint links are merged into their parent body, so X_BG = X_BL X_LG), its
/// mesh resolved through the same package search path as collision meshes
/// (core/model/package_path.h), its colour from an inline `<material><color rgba>` or a
/// top-level `<material>` of that name.

#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/visual_model.h"

namespace wbp {

/// The visual model of `model`, which was loaded from `urdf_path`. A visual that cannot be read
/// (no geometry, an unknown shape, bad numbers) or whose mesh is not found is a warning (appended
/// to *warnings, or printed to stderr as "wbp: warning: ..." if null): visual geometry never
/// stops a model from loading; an unreadable one is skipped, an unresolved mesh kept as given.
/// @throws std::runtime_error if the file cannot be read or parsed as XML.
VisualModel LoadUrdfVisualModel(const Model& model, const std::string& urdf_path,
                                const std::vector<std::string>& package_path = {},
                                std::vector<std::string>* warnings = nullptr);

/// Same for URDF text in memory; `source_name` names it in messages and relative mesh paths and
/// the package search fall back to `base_directory`.
VisualModel LoadUrdfVisualModelFromString(const Model& model, const std::string& xml,
                                          const std::string& source_name,
                                          const std::string& base_directory,
                                          const std::vector<std::string>& package_path = {},
                                          std::vector<std::string>* warnings = nullptr);

}  // namespace wbp
