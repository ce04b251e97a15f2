#pragma once
/// @file
/// Base64 (RFC 4648, with padding) of raw bytes, for binary arrays embedded in a page.

#include <cstddef>
#include <string>

namespace wbp::viewer {

/// The base64 text of `size` bytes at `data`.
std::string Base64(const void* data, std::size_t size);

}  // namespace wbp::viewer
