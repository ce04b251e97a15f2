#pragma once
/// @file
/// Levenshtein edit distance, for "did you mean" hints in error messages.

#include <string>

namespace wbp {

/// Number of single-character insertions, deletions and substitutions that turn a into b.
int EditDistance(const std::string& a, const std::string& b);

}  // namespace wbp
