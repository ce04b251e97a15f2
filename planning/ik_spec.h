#pragma once
/// @file
/// The IK spec file (YAML): model, nominal posture, cost, constraints, solver, and optional
/// time samples for a sequence of postures. Format in docs/ik.md:
/// ```yaml
/// model: ../../models/humanoid/humanoid.urdf   # relative to the spec
/// frames: extra.frames.yaml                     # optional frames file (default: beside URDF)
/// fixed_base: false                             # default false
/// plugins: [libmy_constraints.so]               # optional, relative to the spec
/// nominal: ../../models/humanoid/nominal_state.json   # state JSON, or inline (see below)
/// seed: nominal                                 # optional; "nominal", a file, or inline
/// cost: {base_position: 10, base_orientation: 10, joints: 1, joint_weights: {back_bkz: 10}}
/// joint_limits: true                            # default true
/// constraints: [ {type: position, ...}, ... ]   # registry entries
/// solver: {name: ceres, max_iterations: 200, max_seconds: 5, feasibility_tolerance: 1e-6,
///          restarts: 8, random_seed: 1}
/// samples: [0.0, 0.5, 1.0]                      # optional: times (s) of a sequence
/// ```
/// Inline postures: `{base: {position: [x, y, z], quaternion_wxyz: [w, x, y, z]},
/// joints: {name: value, ...}}`; joints not listed take the model's neutral value.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/model/model.h"
#include "planning/spec_model_loader.h"
#include "solvers/solver.h"

namespace wbp {

/// Restarts of a failed IK solve: local solvers end in infeasible stationary points for some
/// far targets; a new start usually escapes them. Restart r (1-based) starts from the seed
/// with every joint moved by a uniform random offset in [-r * perturbation, r * perturbation]
/// (rad or m, clamped into the joint limits; the base is kept), from a generator seeded with
/// `random_seed` + r, so runs are reproducible.
/// `max_seconds` bounds the first attempt and all restarts together (one deadline).
struct IkRestartOptions {
  int max_restarts = 0;
  double perturbation = 0.2;
  unsigned random_seed = 1;
  double max_seconds = std::numeric_limits<double>::infinity();
};

/// A parsed IK spec. Paths are resolved against the spec's folder.
struct IkSpec {
  std::string file;       ///< The spec path as given.
  std::string directory;  ///< Its folder.
  std::string model_path;
  std::shared_ptr<const Model> model;
  std::vector<std::string> plugins;  ///< Shared libraries to load before the constraints.
  Eigen::VectorXd q_nominal;         ///< size nq
  Eigen::VectorXd q_seed;            ///< size nq
  Eigen::VectorXd cost_weights;      ///< size nq (diag of Q)
  bool joint_limits = true;
  YAML::Node constraints;  ///< The `constraints` list (built later, after plugins).
  std::string solver_name = "slsqp";
  CommonSolverOptions solver_options;
  IkRestartOptions restarts;    ///< `solver.restarts` (default 8) and `solver.random_seed`.
  std::vector<double> samples;  ///< Times (s); a single posture at t = 0 if absent.

  /// The SpecContext of the constraint entries (model, spec file, folder).
  SpecContext context() const;
};

/// The default backend of `wbp ik` and of specs without `solver.name`.
constexpr const char* kDefaultIkSolver = "ceres";

/// Reads an IK spec file (loads the model through LoadUrdfModel).
/// @throws SpecError "<file>:<line>: <field>: ..." for a bad field, std::runtime_error naming
/// the file for an unreadable file or a bad model/state file.
IkSpec LoadIkSpec(const std::string& path);
/// Same from YAML text; `file` names it in messages and `directory` anchors relative paths.
/// `load_model` loads the URDF (default LoadUrdfModel; `wbp serve` passes its model cache).
IkSpec ParseIkSpec(const std::string& yaml_text, const std::string& file,
                   const std::string& directory, const SpecModelLoader& load_model = {});

}  // namespace wbp
