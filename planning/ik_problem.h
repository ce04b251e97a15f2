#pragma once
/// @file
/// The inverse-kinematics problem of one posture: the decision q (size nq) near a nominal
/// posture, subject to constraints from the registry. Earlier postures of a sequence may be
/// present as fixed blocks, so constraints across several postures can refer to them.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_kinematics.h"
#include "core/model/model.h"
#include "core/nlp/problem.h"

namespace wbp {

/// The posture cost (q - q_nom)' Q (q - q_nom) with Q = diag(weights), on the raw coordinates
/// of q (base position, the 4 quaternion coefficients, joints). The plain raw difference keeps
/// the gradient 2 Q (q - q_nom) and Hessian 2 Q exact and constant; near the nominal
/// orientation the quaternion term is 1/4 of the squared rotation angle times the weight.
struct IkCost {
  Eigen::VectorXd q_nominal;  ///< size nq
  Eigen::VectorXd weights;    ///< size nq, >= 0

  /// Weights `joint` on every joint, `base_position` on x, y, z, `base_orientation` on the
  /// 4 quaternion coefficients.
  static Eigen::VectorXd UniformWeights(const Model& model, double base_position,
                                        double base_orientation, double joint);
};

/// Bounds of a q block: the model's joint limits (if `joint_limits`), +-infinity elsewhere (the
/// base quaternion's coefficients included: the unit-norm row bounds them).
void PostureBounds(const Model& model, bool joint_limits, Eigen::VectorXd& lower,
                   Eigen::VectorXd& upper);

/// A posture already solved (kept fixed: lower == upper == q).
struct FixedPosture {
  Eigen::VectorXd q;
  double time = 0.0;
  int knot = 0;
};

/// Options of one IK problem.
struct IkProblemOptions {
  IkCost cost;
  /// Initial value of q (size nq); empty = the nominal posture.
  Eigen::VectorXd seed;
  /// Joint limits of the model as bounds on q (on by default).
  bool joint_limits = true;
  /// Time (s) and knot index of the free posture (used by spec entries' spans).
  double time = 0.0;
  int knot = 0;
  /// Earlier postures, fixed (a sequence's already solved samples), in knot order.
  std::vector<FixedPosture> fixed;
  /// Times (s) of every sample of the sequence this problem belongs to (empty: just this one).
  /// An entry that fails to build while its span still includes a later sample is deferred:
  /// types relating several postures need at least 2 of them, which only later samples have.
  std::vector<double> sequence_times;
};

/// One IK problem. Blocks: the fixed postures "q@<knot>" in order, then the free posture
/// "q" (or "q@<knot>" when there are fixed ones). Each posture has its PostureKinematics as
/// a shared computation. The free q block has the model's joint limits as bounds (if on),
/// +-inf on the base position, [-1, 1] on the quaternion, which is marked as a unit quaternion
/// at offset 3 of a floating-base block.
class IkProblem {
 public:
  /// @throws std::invalid_argument on wrong sizes or negative weights.
  IkProblem(std::shared_ptr<const Model> model, IkProblemOptions options);

  /// Adds the constraint entries (a YAML list of registry entries) for the postures in their
  /// spans. An entry whose span excludes the free posture is skipped; with fixed postures,
  /// only the constraint blocks that involve a free variable are kept (rows on fixed postures
  /// alone are constants, already met when they were solved), and only the fixed postures
  /// that a kept block reads stay in problem() (so a sequence's k-th sample costs the same as
  /// the first; postures() still lists every posture, with the block ids the entries saw).
  /// With fixed postures, call it once (a second call throws std::logic_error).
  /// @throws SpecError for a bad entry.
  void AddConstraints(const ConstraintRegistry& registry, const YAML::Node& entries,
                      const SpecContext& context);

  Problem& problem() { return problem_; }
  const Problem& problem() const { return problem_; }
  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& model_ptr() const { return model_; }
  BlockId q_block() const { return q_block_; }
  /// The kinematics of the free posture (updated at every evaluation of the problem).
  const std::shared_ptr<PostureKinematics>& kinematics() const { return kinematics_.back(); }
  /// Every posture (fixed ones first, the free one last), as knots with a "q" block.
  const KnotSet& postures() const { return postures_; }
  const IkProblemOptions& options() const { return options_; }

  /// The free posture's q within a solution vector x, with the quaternion normalised.
  Eigen::VectorXd ExtractPosture(const Eigen::VectorXd& x) const;

 private:
  std::shared_ptr<const Model> model_;
  IkProblemOptions options_;
  Problem problem_;
  KnotSet postures_;
  std::vector<std::shared_ptr<PostureKinematics>> kinematics_;  // one per posture
  BlockId q_block_ = -1;
  int num_fixed_ = 0;
  bool pruned_ = false;  // AddConstraints removed the fixed postures no term reads
};

}  // namespace wbp
