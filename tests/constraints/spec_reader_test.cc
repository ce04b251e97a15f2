// SpecReader: typed field reading with file:line:field errors, defaults, and the unknown-field
// check, on entries of a custom type.

#include "constraints/spec_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

std::shared_ptr<const Model> TwoLinkModel() {
  static const std::shared_ptr<const Model> model = [] {
    const char* urdf = R"(<robot name="two_link">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"
    ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"
    ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
    std::vector<std::string> warnings;
    return std::make_shared<const Model>(
        LoadUrdfModelFromString(urdf, "two_link.urdf", ".", {}, &warnings));
  }();
  return model;
}

SpecContext Context() {
  SpecContext context;
  context.model = TwoLinkModel();
  context.file = "spec.yaml";
  return context;
}

// Runs `read` on the entry and returns the SpecError message ("" if none).
template <typename Read>
std::string ErrorOf(const std::string& yaml, Read read) {
  const SpecContext context = Context();
  try {
    SpecReader reader(YAML::Load(yaml), context);
    read(reader);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(SpecReader, ReadsTypedFieldsWithDefaults) {
  const SpecContext context = Context();
  SpecReader reader(YAML::Load("type: mine\nname: n\nk: 2.5\nflag: true\nlabel: hello\n"
                               "v: [1, 2, 3]\ndir: [0, 0, 2]\nframe: arm\nangle_deg: 90\n"
                               "points: [[1, 0, 0], [0, 1, 0]]\nlower: [null, 1, 2]\n"),
                    context);
  EXPECT_EQ(reader.type(), "mine");
  EXPECT_EQ(reader.entry_name(), "n");
  EXPECT_TRUE(reader.Has("k"));
  EXPECT_FALSE(reader.Has("absent"));
  EXPECT_DOUBLE_EQ(reader.RequiredDouble("k"), 2.5);
  EXPECT_DOUBLE_EQ(reader.OptionalDouble("missing", 7.0), 7.0);
  EXPECT_TRUE(reader.OptionalBool("flag", false));
  EXPECT_FALSE(reader.OptionalBool("no_flag", false));
  EXPECT_EQ(reader.RequiredString("label"), "hello");
  EXPECT_EQ(reader.OptionalString("other", "x"), "x");
  EXPECT_EQ(reader.RequiredVector3("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(reader.RequiredDirection("dir"), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(reader.RequiredFrame("frame"), TwoLinkModel()->GetFrame("arm"));
  EXPECT_EQ(reader.OptionalFrameOrWorld("relative_to"), -1);
  EXPECT_NEAR(reader.RequiredAngleDeg("angle_deg", 0, 180), M_PI / 2, 1e-15);
  EXPECT_EQ(reader.OptionalPoints("points", {}).size(), 2u);
  const RowBounds bounds = reader.OptionalBounds("lower", "upper", 3);
  EXPECT_EQ(bounds.lower[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(bounds.lower[2], 2.0);
  EXPECT_EQ(bounds.upper[1], std::numeric_limits<double>::infinity());
  EXPECT_NO_THROW(reader.CheckNoUnknownFields());
}

TEST(SpecReader, DefaultNameIsTheType) {
  const SpecContext context = Context();
  SpecReader reader(YAML::Load("{type: mine}"), context);
  EXPECT_EQ(reader.entry_name(), "mine");
}

TEST(SpecReader, ErrorsNameFileLineAndField) {
  EXPECT_EQ(
      ErrorOf("type: mine\nflag: maybe\n", [](SpecReader& r) { r.OptionalBool("flag", false); }),
      "spec.yaml:2: flag: expected true or false, got 'maybe'");
  EXPECT_EQ(ErrorOf("type: mine\nlabel: [a]\n", [](SpecReader& r) { r.RequiredString("label"); }),
            "spec.yaml:2: label: expected a string, got a list");
  EXPECT_EQ(ErrorOf("type: mine\n", [](SpecReader& r) { r.RequiredString("label"); }),
            "spec.yaml:1: label: required field is missing");
  EXPECT_EQ(ErrorOf("type: mine\nk: .inf\n", [](SpecReader& r) { r.RequiredDouble("k"); }),
            "spec.yaml:2: k: expected a finite number, got '.inf'");
  EXPECT_EQ(ErrorOf("type: mine\nk: -1\n", [](SpecReader& r) { r.OptionalNonNegative("k", 0); }),
            "spec.yaml:2: k: expected a number >= 0, got -1.000000");
  EXPECT_EQ(ErrorOf("type: mine\nframe: armm\n", [](SpecReader& r) { r.RequiredFrame("frame"); }),
            "spec.yaml:2: frame: model 'two_link' has no frame or body named 'armm'; closest "
            "names: 'arm', 'base'");
  EXPECT_EQ(ErrorOf("type: mine\nx: 1\n", [](SpecReader& r) { r.CheckNoUnknownFields(); }),
            "spec.yaml:2: x: unknown field for type 'mine'; accepted fields: knots name time type");
  EXPECT_EQ(ErrorOf("type: mine\nlower: 1\n",
                    [](SpecReader& r) { r.OptionalBounds("lower", "upper", 1); }),
            "");
  EXPECT_EQ(ErrorOf("- a\n- b\n", [](SpecReader&) {}),
            "spec.yaml:1: a constraint entry must be a map with a 'type' field, got a list");
}

}  // namespace
}  // namespace wbp
