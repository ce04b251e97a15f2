#pragma once
/// @file
/// Typed, checked reading of one constraint entry of a spec (a YAML map). Every error is a
/// SpecError naming the spec file, the 1-based line of the offending node and the field.
///
/// Units: lengths in metres, times in seconds. Angles are in degrees and only in fields whose
/// name ends in `_deg` (the reader converts them to radians); no other field holds an angle,
/// except joint bounds in `joints` (SI: rad or m), see docs/constraints.md.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"

namespace wbp {

/// Lower and upper bounds of some rows; a missing (absent or null) bound is -inf / +inf.
struct RowBounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

/// Reads the fields of one spec entry and remembers which keys were read, so that
/// `CheckNoUnknownFields` can reject typos. The keys common to all entries (`type`, `name`,
/// `knots`, `time`), which the registry reads, count as read.
class SpecReader {
 public:
  /// @throws SpecError if `node` is not a map.
  SpecReader(const YAML::Node& node, const SpecContext& context);

  const SpecContext& context() const { return context_; }
  /// @throws std::invalid_argument if the context has no model.
  const Model& model() const;
  const YAML::Node& node() const { return node_; }

  /// The entry's `type` (as the registry read it) and its `name` (default: the type).
  std::string type() const;
  std::string entry_name() const;

  /// True if the key is present and not null (does not mark it as read).
  bool Has(const std::string& key) const;
  /// The node of a key (marks it as read); null node if absent.
  YAML::Node Get(const std::string& key);

  double RequiredDouble(const std::string& key);
  double OptionalDouble(const std::string& key, double default_value);
  /// A finite double >= 0.
  double OptionalNonNegative(const std::string& key, double default_value);
  /// Exactly 3 finite numbers.
  Eigen::Vector3d RequiredVector3(const std::string& key);
  Eigen::Vector3d OptionalVector3(const std::string& key, const Eigen::Vector3d& default_value);
  /// A non-zero 3-vector, returned normalised.
  Eigen::Vector3d RequiredDirection(const std::string& key);
  Eigen::Vector3d OptionalDirection(const std::string& key, const Eigen::Vector3d& default_value);
  bool OptionalBool(const std::string& key, bool default_value);
  std::string RequiredString(const std::string& key);
  std::string OptionalString(const std::string& key, const std::string& default_value);
  /// A frame name resolved to its index (unknown frame: the model's message, with the closest
  /// names).
  int RequiredFrame(const std::string& key);
  /// As RequiredFrame; absent, null or "world" give -1 (the world frame).
  int OptionalFrameOrWorld(const std::string& key);
  /// A list of 3-vectors (m); absent gives `default_value`; an empty list is an error.
  std::vector<Eigen::Vector3d> OptionalPoints(const std::string& key,
                                              const std::vector<Eigen::Vector3d>& default_value);
  /// Bounds of `size` rows from the keys `lower_key` and `upper_key`: each absent or null (all
  /// free), a number (size must be 1), or a list of `size` entries, each a number or null.
  /// @throws SpecError if some lower > upper.
  RowBounds OptionalBounds(const std::string& lower_key, const std::string& upper_key, int size);
  /// An angle field (name ending in `_deg`) in degrees, returned in radians, in [min, max] deg.
  double RequiredAngleDeg(const std::string& key, double min_deg, double max_deg);
  double OptionalAngleDeg(const std::string& key, double default_deg, double min_deg,
                          double max_deg);

  /// A number read from `node` (reported as `field`): finite, else SpecError.
  double ReadDouble(const YAML::Node& node, const std::string& field) const;
  Eigen::Vector3d ReadVector3(const YAML::Node& node, const std::string& field) const;
  /// A frame name node resolved to its index.
  int ReadFrame(const YAML::Node& node, const std::string& field) const;

  /// @throws SpecError naming the first key that was never read, and the accepted keys.
  void CheckNoUnknownFields() const;

  /// A SpecError at `node`'s line (the entry's line if the node has no mark).
  SpecError Error(const YAML::Node& node, const std::string& field,
                  const std::string& message) const;
  /// A SpecError at the line of key `key` (the entry's line if absent).
  SpecError Error(const std::string& key, const std::string& message) const;
  /// 1-based line of a node (the entry's line if it has none).
  int Line(const YAML::Node& node) const;

  /// For a required key that is absent: the error `what` at the entry, or at a similar unread
  /// key if there is one (a misspelling, or the key without its `_deg` suffix), saying so.
  SpecError MissingError(const std::string& key, const std::string& what) const;

 private:
  YAML::Node node_;
  const SpecContext& context_;
  std::set<std::string> read_keys_;
};

/// The 1-based line of a YAML node, or 0 if it has no position (built in code).
int YamlLine(const YAML::Node& node);

}  // namespace wbp
