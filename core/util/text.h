#pragma once
/// @file
/// Text checks and escapes for messages built from user input (names, paths, file contents).

#include <cstddef>
#include <string>

namespace wbp {

/// `text` made safe for a one-line message: newlines, tabs and other control characters become
/// C escapes (\n, \t, \x1b), and text beyond `max_length` characters is cut with
/// "... (N characters)".
std::string OneLine(const std::string& text, std::size_t max_length = 1000);

/// True if `text` is well-formed UTF-8 (no stray continuation bytes, truncated or overlong
/// sequences, surrogates or code points above U+10FFFF): the names JSON output can carry.
bool IsValidUtf8(const std::string& text);

}  // namespace wbp
