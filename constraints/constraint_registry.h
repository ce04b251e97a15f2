#pragma once
/// @file
/// The registry of constraint types: maps a type name used in spec files to a factory that
/// adds the constraint to a problem, and loads user plugins from shared libraries.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "constraints/posture_kinematics.h"
#include "core/model/model.h"
#include "core/nlp/problem.h"

namespace wbp {

/// Where a spec entry comes from: the model it constrains and the spec file (for error
/// messages and for paths relative to the spec).
struct SpecContext {
  std::shared_ptr<const Model> model;
  std::string file = "<spec>";  ///< Spec file path, as given (for errors).
  std::string directory = ".";  ///< Folder of the spec file (relative paths start here).
};

/// The postures (decision q blocks) of a problem that a spec entry may constrain: one for an
/// IK problem, one per knot for a trajectory; `times` in seconds. The registry filters them by
/// the entry's optional time span (`knots: [first, last]` or `time: [t0, t1]`) before calling
/// the factory. Blocks that a sequence of solves has already fixed stay listed (with lower ==
/// upper), so multi-posture constraints can refer to them.
struct PostureSet {
  std::vector<BlockId> q_blocks;
  std::vector<std::shared_ptr<PostureKinematics>> kinematics;
  std::vector<double> times;
  std::vector<int> knots;  ///< Knot index of each entry (after filtering).
  int size() const { return static_cast<int>(q_blocks.size()); }
};

/// Builds one constraint type from its YAML node: reads the fields (throwing SpecError naming
/// file, line and field for anything missing, mistyped or unknown, e.g. a frame the model does
/// not have), then adds its constraint blocks (and any auxiliary variable blocks) to `problem`,
/// bound to the postures' q blocks. Each block's name starts with the entry's `name` field
/// (default: the type name) so reports can name it.
using ConstraintFactory = std::function<void(const YAML::Node& node, const SpecContext& context,
                                             const PostureSet& postures, Problem& problem)>;

/// One registered type: its factory, a one-line summary, and an example YAML entry valid for
/// the bundled humanoid (models/humanoid/humanoid.urdf), used by the documentation and by the
/// derivative-check test that loops over every registered type.
struct ConstraintType {
  std::string name;
  ConstraintFactory factory;
  std::string summary;
  std::string example_yaml;
};

/// Type name -> factory. Built-ins are added by RegisterBuiltinConstraints; user types by
/// Register (C++) or LoadPlugin (a shared library).
class ConstraintRegistry {
 public:
  /// @throws std::invalid_argument if the name is empty or taken.
  void Register(ConstraintType type);
  bool Has(const std::string& type_name) const;
  const ConstraintType& Get(const std::string& type_name) const;
  std::vector<std::string> type_names() const;

  /// Adds the constraint described by `node` (a map with a `type` field) for the postures in
  /// its time span. @throws SpecError (unknown type, listing the known ones; bad fields).
  void Build(const YAML::Node& node, const SpecContext& context, const PostureSet& postures,
             Problem& problem) const;

  /// dlopen()s a shared library and calls its exported
  /// `extern "C" void wbp_register_constraints(wbp::ConstraintRegistry&)`. A loaded library
  /// stays loaded for the life of the process (constraints it made may outlive the registry).
  /// @throws std::runtime_error naming the file (missing, not loadable, symbol absent).
  void LoadPlugin(const std::string& library_path);

 private:
  std::map<std::string, ConstraintType> types_;
};

/// Registers every built-in constraint type (one explicit list; see constraints/README.md).
void RegisterBuiltinConstraints(ConstraintRegistry& registry);

/// The registration function a plugin library exports (declare it `extern "C"`).
using RegisterConstraintsFunction = void (*)(ConstraintRegistry&);
constexpr const char* kPluginRegistrationSymbol = "wbp_register_constraints";

}  // namespace wbp
