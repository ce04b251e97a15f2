#pragma once
/// @file
/// Levenshtein edit distance, for "did you mean" hints in error messages.

#include <cstddef>
#include <string>

namespace wbp {

/// Longest string EditDistance compares exactly (characters).
inline constexpr std::size_t kMaxEditDistanceLength = 256;

/// Number of single-character insertions, deletions and substitutions that turn a into b.
/// The cost is bounded for hints on hostile input: if either string is longer than
/// kMaxEditDistanceLength, returns 0 if they are equal and otherwise max(|a|, |b|) (an upper
/// bound of the distance) without comparing them, so a 30,000-character name costs O(1) per
/// candidate, not O(|a| |b|).
int EditDistance(const std::string& a, const std::string& b);

}  // namespace wbp
