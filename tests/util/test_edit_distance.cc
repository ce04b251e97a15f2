// EditDistance is exact for names up to kMaxEditDistanceLength characters and O(1) beyond, so
// a hint for a 30,000-character unknown name costs nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "core/util/edit_distance.h"

namespace wbp {
namespace {

TEST(EditDistance, ExactForShortNames) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("left_foot", "left_foto"), 2);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  const std::string a(256, 'a'), b = std::string(255, 'a') + "b";
  EXPECT_EQ(EditDistance(a, b), 1);
}

TEST(EditDistance, LongNamesAreBoundedNotCompared) {
  const std::string huge(30000, 'x');
  const auto start = std::chrono::steady_clock::now();
  int sum = 0;
  for (int i = 0; i < 1000; ++i) sum += EditDistance(huge, "left_foot");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(sum, 1000 * 30000);  // max(|a|, |b|), an upper bound of the distance
  EXPECT_EQ(EditDistance(huge, huge), 0);
  EXPECT_LT(seconds, 0.5);  // 1,000 exact comparisons would take minutes
}

}  // namespace
}  // namespace wbp
