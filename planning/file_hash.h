#pragma once
/// @file
/// Content hashes of files, so that a plan can record the exact model it was made for.

#include <cstdint>
#include <string>

namespace wbp {

/// 64-bit FNV-1a hash of a byte string (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t Fnv1a64(const std::string& bytes);

/// "fnv1a64:" followed by the 16 lower-case hex digits of Fnv1a64 of the file's bytes.
/// @throws std::runtime_error naming the file if it cannot be read.
std::string HashFile(const std::string& path);

}  // namespace wbp
