// Every user error of the URDF loader gives an exception naming the file and the element;
// degenerate-but-common input gives a warning naming the link.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

// A two-link robot; `joint` and `extra` are spliced in.
std::string Robot(const std::string& child_inertial, const std::string& joint,
                  const std::string& extra = "") {
  return "<robot name=\"r\">\n"
         "  <link name=\"base\"/>\n"
         "  <link name=\"leg\">" +
         child_inertial + "</link>\n" + joint + "\n" + extra + "</robot>\n";
}

const std::string kJoint =
    "<joint name=\"hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"leg\"/>"
    "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";

std::string Inertial(const std::string& mass, const std::string& inertia) {
  return "<inertial><mass value=\"" + mass + "\"/><inertia " + inertia + "/></inertial>";
}

const std::string kGoodInertia = "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"";

// Loads `xml` as "test.urdf" and returns the exception message ("" if none was thrown).
std::string LoadError(const std::string& xml, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> ignored;
  try {
    LoadUrdfModelFromString(xml, "test.urdf", ".", {}, warnings ? warnings : &ignored);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void ExpectError(const std::string& xml, const std::vector<std::string>& parts) {
  const std::string message = LoadError(xml);
  ASSERT_FALSE(message.empty()) << "no error for:\n" << xml;
  EXPECT_EQ(message.rfind("test.urdf: ", 0), 0u) << message;
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(UrdfErrors, ValidRobotLoads) { EXPECT_EQ(LoadError(Robot("", kJoint)), ""); }

TEST(UrdfErrors, MissingFile) {
  try {
    LoadUrdfModel("/nonexistent/robot.urdf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(UrdfErrors, MalformedXmlNamesFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / "wbp_test_malformed.urdf";
  std::ofstream(path) << "<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n";
  try {
    LoadUrdfModel(path.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    // tinyxml2 reports the line of the element whose end tag does not match: <link> on line 2.
    EXPECT_EQ(message.rfind(path.string() + ": line 2: malformed XML", 0), 0u) << message;
    EXPECT_NE(message.find("XMLElement name=link"), std::string::npos) << message;
  }
  std::filesystem::remove(path);
}

TEST(UrdfErrors, NotARobot) { ExpectError("<model name=\"x\"/>", {"<model>", "<robot>"}); }

TEST(UrdfErrors, MissingParentOrChildLink) {
  ExpectError(Robot("",
                    "<joint name=\"hip\" type=\"fixed\"><parent link=\"torso\"/>"
                    "<child link=\"leg\"/></joint>"),
              {"joint 'hip' > parent", "parent link 'torso' does not exist"});
  ExpectError(Robot("",
                    "<joint name=\"hip\" type=\"fixed\"><parent link=\"base\"/>"
                    "<child link=\"foot\"/></joint>"),
              {"joint 'hip' > child", "child link 'foot' does not exist"});
}

TEST(UrdfErrors, LinkWithTwoParents) {
  ExpectError(Robot("", kJoint,
                    "<link name=\"c\"/><joint name=\"j2\" type=\"fixed\"><parent link=\"base\"/>"
                    "<child link=\"c\"/></joint><joint name=\"j3\" type=\"fixed\">"
                    "<parent link=\"leg\"/><child link=\"c\"/></joint>"),
              {"joint 'j3'", "link 'c' has two parents", "'j2'"});
}

TEST(UrdfErrors, KinematicLoop) {
  // leg <- c <- leg is a loop disconnected from base.
  ExpectError(
      "<robot name=\"r\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>"
      "</robot>",
      {"kinematic loop"});
  ExpectError(Robot("",
                    "<joint name=\"self\" type=\"fixed\"><parent link=\"leg\"/>"
                    "<child link=\"leg\"/></joint>"),
              {"joint 'self'", "kinematic loop"});
}

TEST(UrdfErrors, SeveralRoots) {
  ExpectError(Robot("", ""), {"several root links", "'base'", "'leg'"});
}

TEST(UrdfErrors, UnsupportedJointTypes) {
  for (const std::string type : {"floating", "planar"}) {
    ExpectError(Robot("", "<joint name=\"hip\" type=\"" + type +
                              "\"><parent link=\"base\"/><child link=\"leg\"/></joint>"),
                {"joint 'hip'", "unsupported joint type '" + type + "'"});
  }
  ExpectError(Robot("",
                    "<joint name=\"hip\" type=\"ball\"><parent link=\"base\"/>"
                    "<child link=\"leg\"/></joint>"),
              {"joint 'hip'", "unknown joint type 'ball'"});
}

TEST(UrdfErrors, NegativeMass) {
  ExpectError(Robot(Inertial("-1", kGoodInertia), kJoint),
              {"link 'leg' > inertial > mass", "negative mass"});
}

TEST(UrdfErrors, IndefiniteInertiaIsAnErrorWhenStrict) {
  const std::string xml = Robot(
      Inertial("1", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"-0.5\""), kJoint);
  UrdfLoadOptions strict;
  strict.strict_inertia = true;
  std::vector<std::string> warnings;
  try {
    LoadUrdfModelFromString(xml, "test.urdf", ".", strict, &warnings);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("test.urdf: link 'leg' > inertial > inertia", 0), 0u) << message;
    EXPECT_NE(message.find("not positive semi-definite"), std::string::npos) << message;
  }
  // Without strict_inertia the same file loads, with a warning (tests/model/
  // test_urdf_inertia_checks.cc has the exporter cases).
  EXPECT_EQ(LoadError(xml), "");
}

TEST(UrdfErrors, NonFiniteNumbers) {
  ExpectError(Robot(Inertial("nan", kGoodInertia), kJoint), {"link 'leg' > inertial > mass"});
  ExpectError(
      Robot(Inertial("1", "ixx=\"inf\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\""), kJoint),
      {"inertia", "'ixx'", "finite"});
  std::string joint = kJoint;
  joint.replace(joint.find("<axis"), 0, "<origin xyz=\"0 NaN 0\"/>");
  ExpectError(Robot("", joint), {"joint 'hip' > origin", "'xyz'"});
  joint = kJoint;
  joint.replace(joint.find("0 1 0"), 5, "0 inf 0");
  ExpectError(Robot("", joint), {"joint 'hip' > axis", "'xyz'"});
  joint = kJoint;
  joint.replace(joint.find("upper=\"1\""), 9, "upper=\"nan\"");
  ExpectError(Robot("", joint), {"joint 'hip' > limit", "'upper'"});
  joint = kJoint;
  joint.replace(joint.find("velocity=\"1\""), 12, "velocity=\"-inf\"");
  ExpectError(Robot("", joint), {"joint 'hip' > limit", "'velocity'"});
  ExpectError(Robot("<inertial><origin rpy=\"0 0 x\"/><mass value=\"1\"/><inertia " + kGoodInertia +
                        "/></inertial>",
                    kJoint),
              {"link 'leg' > inertial > origin", "'rpy'"});
}

TEST(UrdfErrors, ZeroAxisAndBadLimits) {
  std::string joint = kJoint;
  joint.replace(joint.find("0 1 0"), 5, "0 0 0");
  ExpectError(Robot("", joint), {"joint 'hip' > axis", "zero joint axis"});
  joint = kJoint;
  joint.replace(joint.find("lower=\"-1\""), 10, "lower=\"2\"");
  ExpectError(Robot("", joint), {"joint 'hip' > limit", "exceeds upper"});
}

TEST(UrdfErrors, MissingAndDuplicateNames) {
  ExpectError("<robot name=\"r\"><link/></robot>", {"link", "'name'"});
  ExpectError("<robot name=\"r\"><link name=\"a\"/><link name=\"a\"/></robot>",
              {"duplicate link name 'a'"});
  ExpectError("<robot><link name=\"a\"/></robot>", {"robot", "'name'"});
}

TEST(UrdfErrors, BadGeometry) {
  ExpectError(Robot("<collision><geometry><cone radius=\"1\"/></geometry></collision>", kJoint),
              {"link 'leg' > collision > geometry > cone", "unsupported geometry"});
  ExpectError(Robot("<collision><geometry><sphere radius=\"-1\"/></geometry></collision>", kJoint),
              {"link 'leg' > collision > geometry > sphere", "'radius'"});
  ExpectError(Robot("<collision><geometry><mesh/></geometry></collision>", kJoint),
              {"mesh", "'filename'"});
}

TEST(UrdfErrors, DrakeFrameOnMissingLink) {
  ExpectError(Robot("", kJoint, "<frame name=\"f\" link=\"nope\" xyz=\"0 0 0\"/>"),
              {"frame 'f'", "link 'nope' does not exist"});
  ExpectError(Robot("", kJoint, "<frame name=\"leg\" link=\"base\"/>"),
              {"frame 'leg'", "already used"});
}

bool HasWarning(const std::vector<std::string>& warnings, const std::vector<std::string>& parts) {
  for (const std::string& warning : warnings) {
    bool all = true;
    for (const std::string& part : parts) all = all && warning.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

TEST(UrdfWarnings, DegenerateInertiasKeptAsGiven) {
  std::vector<std::string> warnings;
  // A point mass (zero principal moments).
  EXPECT_EQ(LoadError(Robot(Inertial("1",
                                     "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
                                     "izz=\"1\""),
                            kJoint),
                      &warnings),
            "");
  EXPECT_TRUE(HasWarning(warnings, {"test.urdf", "link 'leg'", "singular"}))
      << ::testing::PrintToString(warnings);
  warnings.clear();
  // Triangle inequality: 0.1 + 0.1 < 1.
  EXPECT_EQ(LoadError(Robot(Inertial("1",
                                     "ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" "
                                     "iyz=\"0\" izz=\"1\""),
                            kJoint),
                      &warnings),
            "");
  EXPECT_TRUE(HasWarning(warnings, {"link 'leg'", "triangle"}));
  warnings.clear();
  // Tiny mass: a warning, and the value is kept.
  std::vector<std::string> ignored;
  EXPECT_EQ(LoadError(Robot(Inertial("1e-6", kGoodInertia), kJoint), &warnings), "");
  EXPECT_TRUE(HasWarning(warnings, {"link 'leg'", "tiny mass"}));
  const Model model = LoadUrdfModelFromString(Robot(Inertial("1e-6", kGoodInertia), kJoint),
                                              "test.urdf", ".", {}, &ignored);
  EXPECT_EQ(model.bodies[1].inertia.mass, 1e-6);
}

TEST(UrdfWarnings, UnknownElementsAreIgnoredWithAWarning) {
  std::vector<std::string> warnings;
  EXPECT_EQ(LoadError(Robot("", kJoint, "<sensor name=\"camera\"/>"), &warnings), "");
  EXPECT_TRUE(HasWarning(warnings, {"sensor 'camera'", "ignored"}))
      << ::testing::PrintToString(warnings);
}

TEST(UrdfErrors, MimicOfAMissingJoint) {
  std::string joint = kJoint;
  joint.replace(joint.find("</joint>"), 0, "<mimic joint=\"other\" multiplier=\"2\"/>");
  ExpectError(Robot("", joint), {"joint 'hip' > mimic", "'other', which does not exist"});
  // With independent mimic joints the element is ignored, with a warning.
  UrdfLoadOptions options;
  options.independent_mimic_joints = true;
  std::vector<std::string> warnings;
  const Model model =
      LoadUrdfModelFromString(Robot("", joint), "test.urdf", ".", options, &warnings);
  EXPECT_EQ(model.nv, 7);
  EXPECT_TRUE(HasWarning(warnings, {"joint 'hip' > mimic", "ignored"}))
      << ::testing::PrintToString(warnings);
}

TEST(UrdfWarnings, RevoluteWithoutLimitIsUnbounded) {
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModelFromString(
      Robot("",
            "<joint name=\"hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"leg\"/>"
            "</joint>"),
      "test.urdf", ".", {}, &warnings);
  EXPECT_TRUE(HasWarning(warnings, {"joint 'hip'", "no <limit>"}));
  EXPECT_TRUE(std::isinf(model.bodies[1].limits.upper));
  EXPECT_TRUE(model.bodies[1].axis_B.isApprox(Eigen::Vector3d::UnitX()));  // URDF default axis
}

}  // namespace
}  // namespace wbp
