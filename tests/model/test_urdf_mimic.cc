// Reading `<mimic>`: a mimic joint follows its source (no coordinate of its own), chains of
// mimics compose, and invalid mimics are errors naming both joints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

// A base with a revolute joint "a" (link la), a joint "b" of type `b_type` on la (link lb) with
// `b_extra` spliced in, and a fixed joint "f" on the base (link lf).
std::string Robot(const std::string& b_type, const std::string& b_extra,
                  const std::string& a_extra = "") {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  return "<robot name=\"r\">\n<link name=\"base\"/><link name=\"la\"/><link name=\"lb\"/>"
         "<link name=\"lf\"/>\n"
         "<joint name=\"a\" type=\"revolute\"><parent link=\"base\"/><child link=\"la\"/>"
         "<axis xyz=\"0 0 1\"/>" +
         limit + a_extra +
         "</joint>\n"
         "<joint name=\"b\" type=\"" +
         b_type + "\"><parent link=\"la\"/><child link=\"lb\"/><axis xyz=\"1 0 0\"/>" + limit +
         b_extra +
         "</joint>\n"
         "<joint name=\"f\" type=\"fixed\"><parent link=\"base\"/><child link=\"lf\"/></joint>\n"
         "</robot>\n";
}

std::string LoadError(const std::string& xml, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> ignored;
  try {
    LoadUrdfModelFromString(xml, "mimic.urdf", ".", {}, warnings ? warnings : &ignored);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void ExpectErrorParts(const std::string& xml, const std::vector<std::string>& parts) {
  const std::string message = LoadError(xml);
  ASSERT_FALSE(message.empty()) << xml;
  EXPECT_EQ(message.rfind("mimic.urdf: ", 0), 0u) << message;
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(UrdfMimic, RevoluteAndPrismaticMimicsHaveNoCoordinate) {
  for (const std::string type : {"revolute", "prismatic", "continuous"}) {
    std::vector<std::string> warnings;
    const Model model = LoadUrdfModelFromString(
        Robot(type, "<mimic joint=\"a\" multiplier=\"-2\" offset=\"0.25\"/>"), "mimic.urdf", ".",
        {}, &warnings);
    EXPECT_EQ(model.nv, 6 + 1) << type;
    EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
    ASSERT_EQ(model.mimic_bodies.size(), 1u);
    const Body& b = model.bodies[model.mimic_bodies[0]];
    EXPECT_EQ(b.joint_name, "b");
    EXPECT_EQ(model.bodies[b.mimic_source].joint_name, "a");
    EXPECT_EQ(b.mimic_multiplier, -2.0);
    EXPECT_EQ(b.mimic_offset, 0.25);
    Eigen::VectorXd q = model.NeutralConfiguration();
    q[model.bodies[b.mimic_source].idx_q] = 0.5;
    EXPECT_DOUBLE_EQ(model.JointPosition(model.mimic_bodies[0], q), -2.0 * 0.5 + 0.25);
  }
}

TEST(UrdfMimic, DefaultsAreMultiplierOneOffsetZero) {
  const Model model = LoadUrdfModelFromString(Robot("revolute", "<mimic joint=\"a\"/>"),
                                              "mimic.urdf", ".", {}, nullptr);
  const Body& b = model.bodies[model.mimic_bodies.at(0)];
  EXPECT_EQ(b.mimic_multiplier, 1.0);
  EXPECT_EQ(b.mimic_offset, 0.0);
}

TEST(UrdfMimic, InvalidMimicsNameBothJoints) {
  ExpectErrorParts(Robot("revolute", "<mimic joint=\"nope\"/>"),
                   {"joint 'b' > mimic", "joint 'b' mimics joint 'nope', which does not exist"});
  ExpectErrorParts(Robot("revolute", "<mimic joint=\"b\"/>"), {"joint 'b' mimics itself"});
  ExpectErrorParts(Robot("revolute", "<mimic joint=\"f\"/>"),
                   {"joint 'b' mimics joint 'f', which is fixed",
                    "expected a revolute, continuous or prismatic joint"});
  ExpectErrorParts(Robot("revolute", "<mimic/>"), {"joint 'b' > mimic", "'joint'"});
  ExpectErrorParts(Robot("revolute", "<mimic joint=\"a\" multiplier=\"inf\"/>"),
                   {"joint 'b' > mimic", "'multiplier'"});
  ExpectErrorParts(Robot("revolute", "<mimic joint=\"a\"/>", "<mimic joint=\"b\"/>"),
                   {"mimic joints form a cycle", "'a'", "'b'"});
}

TEST(UrdfMimic, MimicOfAMimicComposes) {
  // b mimics a (q_b = 0.5 q_a + 0.2) and c, a prismatic joint on another branch, mimics b.
  const std::string xml =
      "<robot name=\"r\"><link name=\"base\"/><link name=\"la\"/><link name=\"lb\"/>"
      "<link name=\"lc\"/>"
      "<joint name=\"a\" type=\"revolute\"><parent link=\"base\"/><child link=\"la\"/>"
      "<axis xyz=\"0 0 1\"/></joint>"
      "<joint name=\"b\" type=\"revolute\"><parent link=\"la\"/><child link=\"lb\"/>"
      "<axis xyz=\"1 0 0\"/><mimic joint=\"a\" multiplier=\"0.5\" offset=\"0.2\"/></joint>"
      "<joint name=\"c\" type=\"prismatic\"><parent link=\"base\"/><child link=\"lc\"/>"
      "<axis xyz=\"0 1 0\"/><mimic joint=\"b\" multiplier=\"-3\" offset=\"0.1\"/></joint>"
      "</robot>";
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModelFromString(xml, "mimic.urdf", ".", {}, &warnings);
  EXPECT_EQ(model.nv, 6 + 1);
  const Body& c = model.bodies[*model.FindMimicJoint("c")];
  EXPECT_EQ(model.bodies[c.mimic_source].joint_name, "a");
  EXPECT_DOUBLE_EQ(c.mimic_multiplier, -1.5);          // -3 * 0.5
  EXPECT_DOUBLE_EQ(c.mimic_offset, -3.0 * 0.2 + 0.1);  // -0.5
}

TEST(UrdfMimic, MimicOnAFixedJointIsIgnoredWithAWarning) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"base\"/><link name=\"la\"/><link name=\"lf\"/>"
      "<joint name=\"a\" type=\"revolute\"><parent link=\"base\"/><child link=\"la\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
      "</joint><joint name=\"f\" type=\"fixed\"><parent link=\"la\"/><child link=\"lf\"/>"
      "<mimic joint=\"a\"/></joint></robot>";
  std::vector<std::string> warnings;
  EXPECT_EQ(LoadError(xml, &warnings), "");
  bool warned = false;
  for (const std::string& w : warnings) {
    warned = warned || (w.find("joint 'f' > mimic") != std::string::npos &&
                        w.find("ignored") != std::string::npos);
  }
  EXPECT_TRUE(warned) << ::testing::PrintToString(warnings);
}

TEST(UrdfMimic, IndependentMimicJointsOption) {
  UrdfLoadOptions options;
  options.independent_mimic_joints = true;
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModelFromString(Robot("revolute", "<mimic joint=\"a\"/>"),
                                              "mimic.urdf", ".", options, &warnings);
  EXPECT_EQ(model.nv, 6 + 2);
  EXPECT_TRUE(model.mimic_bodies.empty());
  EXPECT_TRUE(model.FindJoint("b").has_value());
}

}  // namespace
}  // namespace wbp
