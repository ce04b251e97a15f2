#pragma once
/// @file
/// Reading and writing plan files (docs/plan_format.md). Reading is strict: a malformed or
/// missing field, a wrong size, a non-finite number, a non-unit quaternion, non-increasing
/// times or an unknown format version is a std::runtime_error naming the source and the JSON
/// path of the field, e.g. "plan.json: knots[3].q: expected 37 numbers, got 36".

#include <cstddef>
#include <string>

#include "planning/plan.h"

namespace wbp {

/// Options of ReadPlanFile.
struct PlanReadOptions {
  std::size_t max_bytes = std::size_t{512} << 20;  ///< larger files are refused (512 MiB)
};

/// Parses plan JSON text; `source_name` names it in error messages.
/// @throws std::runtime_error as described in the file comment.
Plan ParsePlanJson(const std::string& json_text, const std::string& source_name);

/// Reads a plan file (a regular file, at most options.max_bytes).
/// @throws std::runtime_error naming the file (missing, not a regular file, too large,
/// unreadable, or any error of ParsePlanJson).
Plan ReadPlanFile(const std::string& path, const PlanReadOptions& options = {});

/// The plan as JSON text (one space of indent per level, numbers with round-trip precision).
/// Infinite time bounds are left out (absent = unbounded).
/// @throws std::runtime_error if the plan would not read back (sizes, NaN, ...), naming the
/// field.
std::string PlanToJson(const Plan& plan);

/// Writes the plan atomically: to a temporary file in the same folder, then renamed over `path`.
/// @throws std::runtime_error naming the file on any failure (nothing is left at `path` then).
void WritePlanFile(const Plan& plan, const std::string& path);

}  // namespace wbp
