// URDFs at the edges of scale: a 10,000-link chain loads (the loader walks the tree without
// recursion and checks it in near-linear time; timing is in bench/model), and values whose
// results overflow (a 1e308 axis, a total mass or a merged inertia of infinity) are errors
// naming the field, never a silently wrong model.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

std::string Chain(int links, const std::string& joint_type) {
  std::string xml = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i < links; ++i) {
    const std::string n = std::to_string(i), p = std::to_string(i - 1);
    xml += "<link name=\"l" + n +
           "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>\n<joint name=\"j" +
           n + "\" type=\"" + joint_type + "\"><parent link=\"l" + p + "\"/><child link=\"l" + n +
           "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

std::string LoadError(const std::string& xml) {
  std::vector<std::string> warnings;
  try {
    LoadUrdfModelFromString(xml, "scale.urdf", ".", {}, &warnings);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfScale, TenThousandLinkChainLoads) {
  std::vector<std::string> warnings;
  const Model model =
      LoadUrdfModelFromString(Chain(10000, "revolute"), "chain.urdf", ".", {}, &warnings);
  EXPECT_EQ(model.num_bodies(), 10000);
  EXPECT_EQ(model.nv, 6 + 9999);
  EXPECT_EQ(model.bodies.back().name, "l9999");
  EXPECT_EQ(model.bodies.back().parent, 9998);
  EXPECT_NEAR(model.total_mass, 999.9, 1e-9);
}

// Linear time: 4x the links take about 4x the time, not 16x (quadratic tree validation took
// 0.9 s for 2,000 links and 8.4 s for 5,000).
TEST(UrdfScale, LoadTimeIsLinearInTheLinks) {
  const auto best_of_three = [](int links) {
    const std::string xml = Chain(links, "revolute");
    double best = 1e9;
    for (int i = 0; i < 3; ++i) {
      std::vector<std::string> warnings;
      const auto start = std::chrono::steady_clock::now();
      LoadUrdfModelFromString(xml, "chain.urdf", ".", {}, &warnings);
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  };
  const double small = best_of_three(1250), large = best_of_three(5000);
#if defined(WBP_SANITIZED) || !defined(NDEBUG)
  GTEST_SKIP() << "timing not asserted in sanitized or debug builds (1,250 links " << small
               << " s, 5,000 links " << large << " s)";
#endif
  // Linear: 4x the links, about 4x the time (quadratic validation gave 16x). The absolute time
  // depends on the machine (docs/reliability.md has the figures), so only the ratio is
  // asserted.
  EXPECT_LT(large / std::max(small, 1e-4), 8.0) << small << " s, " << large << " s";
}

TEST(UrdfScale, TenThousandFixedLinksMergeIntoOneBody) {
  std::vector<std::string> warnings;
  const Model model =
      LoadUrdfModelFromString(Chain(10000, "fixed"), "chain.urdf", ".", {}, &warnings);
  EXPECT_EQ(model.num_bodies(), 1);
  EXPECT_EQ(model.num_frames(), 10000);
  EXPECT_NEAR(model.bodies[0].inertia.mass, 999.9, 1e-9);
}

TEST(UrdfScale, LoopInALongChainIsNamed) {
  // l0 -> ... -> l99, plus a joint l99 -> l50 would give l50 two parents; a detached loop
  // x <- y <- x is reported as a loop.
  std::string xml = Chain(100, "revolute");
  xml.replace(xml.find("</robot>"), 0,
              "<link name=\"x\"/><link name=\"y\"/>"
              "<joint name=\"xy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>"
              "<joint name=\"yx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint>");
  const std::string error = LoadError(xml);
  EXPECT_NE(error.find("kinematic loop through links"), std::string::npos) << error;
  EXPECT_NE(error.find("'x'"), std::string::npos) << error;
  EXPECT_NE(error.find("'y'"), std::string::npos) << error;
}

TEST(UrdfScale, OverflowingAxisIsRejectedNamingTheField) {
  std::string xml = Chain(3, "revolute");
  xml.replace(xml.find("<axis xyz=\"0 1 0\"/>"), 19, "<axis xyz=\"1e308 0 0\"/>");
  const std::string error = LoadError(xml);
  EXPECT_NE(error.find("scale.urdf: joint 'j1' > axis"), std::string::npos) << error;
  EXPECT_NE(error.find("'xyz'"), std::string::npos) << error;
  EXPECT_NE(error.find("overflows"), std::string::npos) << error;
  // A large but representable direction is normalised.
  std::string big = Chain(3, "revolute");
  big.replace(big.find("<axis xyz=\"0 1 0\"/>"), 19, "<axis xyz=\"1e100 0 0\"/>");
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModelFromString(big, "scale.urdf", ".", {}, &warnings);
  EXPECT_TRUE(model.bodies[1].axis_B.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(UrdfScale, OverflowingTotalMassIsRejected) {
  std::string xml = Chain(3, "revolute");
  for (int k = 0; k < 2; ++k)
    xml.replace(xml.find("<mass value=\"0.1\"/>"), 19, "<mass value=\"1.7e308\"/>");
  const std::string error = LoadError(xml);
  EXPECT_NE(error.find("scale.urdf: robot"), std::string::npos) << error;
  EXPECT_NE(error.find("total mass"), std::string::npos) << error;
}

TEST(UrdfScale, OverflowingMergedInertiaIsRejectedNamingTheLink) {
  // Two fixed links of 1e300 kg, 1e10 m apart: m d^2 overflows in the parallel-axis term.
  const std::string xml =
      "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"1e300\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<link name=\"b\"><inertial><mass value=\"1e300\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
      "<origin xyz=\"1e-200 0 0\"/></joint></robot>";
  // The model scale 2e300 kg * (1e-200 m)^2 is finite, so the validation passes; the merge is
  // finite too here (m d^2 = 1e-100): this model loads.
  EXPECT_EQ(LoadError(xml), "");
  std::string far = xml;
  far.replace(far.find("1e-200"), 6, "1e5");
  const std::string error = LoadError(far);
  EXPECT_NE(error.find("scale.urdf: link 'a' > inertial"), std::string::npos) << error;
  EXPECT_NE(error.find("overflows"), std::string::npos) << error;
}

}  // namespace
}  // namespace wbp
