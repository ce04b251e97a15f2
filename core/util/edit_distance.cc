#include "core/util/edit_distance.h"

#include <algorithm>
#include <vector>

namespace wbp {

int EditDistance(const std::string& a, const std::string& b) {
  if (a == b) return 0;
  if (a.size() > kMaxEditDistanceLength || b.size() > kMaxEditDistanceLength) {
    return static_cast<int>(std::max(a.size(), b.size()));
  }
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace wbp
