#pragma once
/// @file
/// Helpers shared by the built-in constraint factories: naming and per-posture binding.

#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"
#include "core/nlp/problem.h"

namespace wbp {

/// The name of the constraint of posture `i` of an entry: the entry name, suffixed "@<knot>"
/// when the entry spans several postures (so report rows say which knot they belong to).
inline std::string PostureEntryName(const std::string& entry_name, const PostureSet& postures,
                                    int i) {
  if (postures.size() <= 1) return entry_name;
  const int knot = i < static_cast<int>(postures.knots.size()) ? postures.knots[i] : i;
  return entry_name + "@" + std::to_string(knot);
}

/// Calls make(name, kinematics) for each posture and binds the result to its q block.
template <typename MakeConstraint>
void AddForEachPosture(const std::string& entry_name, const PostureSet& postures, Problem& problem,
                       MakeConstraint make) {
  for (int i = 0; i < postures.size(); ++i) {
    std::shared_ptr<const ConstraintBlock> constraint =
        make(PostureEntryName(entry_name, postures, i), postures.kinematics[i]);
    if (constraint && constraint->num_rows() > 0) {
      problem.AddConstraint(std::move(constraint), {postures.q_blocks[i]});
    }
  }
}

/// "x", "y", "z" for axis 0, 1, 2.
inline const char* AxisName(int axis) {
  static const char* names[] = {"x", "y", "z"};
  return names[axis];
}

}  // namespace wbp

namespace wbp {

/// The velocity coordinates that the poses of `frames` (each must exist) and `world_or_frames`
/// (-1 = world, skipped) depend on, for a PostureConstraint's constructor. Empty (= all) if
/// the frames are welded to a fixed root.
/// @throws std::invalid_argument (naming `owner`) for a null kinematics or a bad frame index.
inline std::vector<int> CheckedFrameDependencies(
    const std::shared_ptr<const PostureKinematics>& kinematics, const std::string& owner,
    const std::vector<int>& frames, const std::vector<int>& world_or_frames = {}) {
  const Model& model = PostureConstraint::ModelOf(kinematics, owner);
  std::vector<int> deps;
  for (int frame : frames) {
    PostureConstraint::CheckFrameIndex(model, frame, false, owner);
    deps = TangentJacobianMap::Union(deps, PostureConstraint::FrameDependencies(model, frame));
  }
  for (int frame : world_or_frames) {
    PostureConstraint::CheckFrameIndex(model, frame, true, owner);
    if (frame < 0) continue;
    deps = TangentJacobianMap::Union(deps, PostureConstraint::FrameDependencies(model, frame));
  }
  return deps;
}

}  // namespace wbp

namespace wbp {

/// For entries relating the first posture of the span to each later one: calls
/// make(name, kinematics_first, kinematics_k) for k = 1..n-1 and binds the result to
/// (q_first, q_k). @throws SpecError (from `reader`) if the span holds fewer than 2 postures.
template <typename Reader, typename MakeConstraint>
void AddForEachLaterPosture(const Reader& reader, const PostureSet& postures, Problem& problem,
                            MakeConstraint make) {
  if (postures.size() < 2) {
    throw reader.Error(reader.node(), "knots",
                       "type '" + reader.type() + "' relates postures across a time span and " +
                           "needs at least 2 postures in it, got " +
                           std::to_string(postures.size()));
  }
  for (int k = 1; k < postures.size(); ++k) {
    std::shared_ptr<const ConstraintBlock> constraint =
        make(PostureEntryName(reader.entry_name(), postures, k), postures.kinematics[0],
             postures.kinematics[k]);
    problem.AddConstraint(std::move(constraint), {postures.q_blocks[0], postures.q_blocks[k]});
  }
}

}  // namespace wbp
