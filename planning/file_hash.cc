#include "planning/file_hash.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/util/file_io.h"

namespace wbp {

std::uint64_t Fnv1a64(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string HashFile(const std::string& path) {
  char digits[17];
  std::snprintf(digits, sizeof(digits), "%016llx",
                static_cast<unsigned long long>(Fnv1a64(ReadInputFile(path, "file to hash"))));
  return std::string("fnv1a64:") + digits;
}

}  // namespace wbp
