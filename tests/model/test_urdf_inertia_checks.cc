// The loader's inertia checks on URDFs as exporters write them: round-off relative to the
// model's scale is zero, a physically invalid inertia is a warning naming the link and its
// principal moments (kept as given), and UrdfLoadOptions::strict_inertia makes it an error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/model/inertia.h"
#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kData = std::string(WBP_SOURCE_DIR) + "/tests/model/data/";

bool HasWarning(const std::vector<std::string>& warnings, const std::vector<std::string>& parts) {
  for (const std::string& warning : warnings) {
    bool all = true;
    for (const std::string& part : parts) all = all && warning.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string StrictLoadError(const std::string& file) {
  UrdfLoadOptions options;
  options.strict_inertia = true;
  std::vector<std::string> warnings;
  try {
    LoadUrdfModel(kData + file, options, &warnings);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfInertiaChecks, ExporterRoundOffIsZero) {
  for (bool strict : {false, true}) {
    UrdfLoadOptions options;
    options.strict_inertia = strict;
    std::vector<std::string> warnings;
    const Model model = LoadUrdfModel(kData + "inertia_round_off.urdf", options, &warnings);
    EXPECT_FALSE(HasWarning(warnings, {"inertia"})) << ::testing::PrintToString(warnings);
    EXPECT_DOUBLE_EQ(model.total_mass, 14.5);
  }
  // Without the model-relative floor the same link is indefinite: the floor is what accepts it.
  UrdfLoadOptions no_floor;
  no_floor.inertia_round_off = 0.0;
  std::vector<std::string> warnings;
  LoadUrdfModel(kData + "inertia_round_off.urdf", no_floor, &warnings);
  EXPECT_TRUE(HasWarning(warnings, {"link 'camera'", "not positive semi-definite"}))
      << ::testing::PrintToString(warnings);
}

TEST(UrdfInertiaChecks, PlaceholderWithIxyAboveIxxWarnsAndIsKept) {
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModel(kData + "inertia_placeholder.urdf", {}, &warnings);
  EXPECT_TRUE(HasWarning(
      warnings, {"inertia_placeholder.urdf", "link 'imu_placeholder'", "not positive semi-definite",
                 "-1e-06, 1e-06, 3e-06 kg m^2", "kept as given", "--strict-inertia"}))
      << ::testing::PrintToString(warnings);
  EXPECT_TRUE(HasWarning(warnings, {"link 'imu_placeholder'", "tiny mass"}));
  EXPECT_DOUBLE_EQ(model.total_mass, 12.5 + 1e-6 + 2.0);
  const std::string error = StrictLoadError("inertia_placeholder.urdf");
  EXPECT_NE(error.find("inertia_placeholder.urdf: link 'imu_placeholder' > inertial > inertia"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("-1e-06, 1e-06, 3e-06 kg m^2"), std::string::npos) << error;
}

TEST(UrdfInertiaChecks, NegativeTorsoMomentWarnsKeepsTheValueAndIsAnErrorWhenStrict) {
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModel(kData + "inertia_negative_torso.urdf", {}, &warnings);
  EXPECT_TRUE(HasWarning(warnings, {"link 'torso'", "not positive semi-definite",
                                    "-0.02, 0.35, 0.4 kg m^2", "kept as given"}))
      << ::testing::PrintToString(warnings);
  // Kept as given: the torso is the root body, unmerged, so its inertia is the URDF's.
  EXPECT_EQ(model.bodies[0].inertia.I_Bcm(2, 2), -0.02);
  const std::string error = StrictLoadError("inertia_negative_torso.urdf");
  EXPECT_NE(error.find("link 'torso' > inertial > inertia"), std::string::npos) << error;
  EXPECT_NE(error.find("not positive semi-definite (principal moments -0.02, 0.35, 0.4 kg m^2)"),
            std::string::npos)
      << error;
}

TEST(UrdfInertiaChecks, TriangleInequalityWarnsAndIsAnErrorWhenStrict) {
  std::vector<std::string> warnings;
  LoadUrdfModel(kData + "inertia_triangle.urdf", {}, &warnings);
  EXPECT_TRUE(HasWarning(warnings, {"link 'forearm'", "triangle inequality",
                                    "0.01, 0.01, 0.05 kg m^2", "kept as given"}))
      << ::testing::PrintToString(warnings);
  const std::string error = StrictLoadError("inertia_triangle.urdf");
  EXPECT_NE(error.find("link 'forearm'"), std::string::npos) << error;
  EXPECT_NE(error.find("triangle inequality"), std::string::npos) << error;
}

TEST(UrdfInertiaChecks, ValidModelsLoadStrictly) {
  EXPECT_EQ(StrictLoadError("merged_links.urdf"), "");
  EXPECT_EQ(StrictLoadError("little_dog_like.urdf"), "");
}

TEST(UrdfInertiaChecks, OptionsAreValidated) {
  UrdfLoadOptions options;
  EXPECT_TRUE(options.IsValid());
  for (double bad : {-1e-12, 1e-3, std::nan("")}) {
    options.inertia_round_off = bad;
    std::string error;
    EXPECT_FALSE(options.IsValid(&error));
    EXPECT_NE(error.find("inertia_round_off"), std::string::npos) << error;
    EXPECT_THROW(LoadUrdfModel(kData + "merged_links.urdf", options), std::invalid_argument);
  }
}

TEST(UrdfInertiaChecks, ClassifyWithAnAbsoluteRoundOff) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I(0, 2) = I(2, 0) = 2.4e-35;
  EXPECT_EQ(ClassifyRotationalInertia(I), InertiaProblem::kNegativeEigenvalue);
  EXPECT_EQ(ClassifyRotationalInertia(I, 1e-12), InertiaProblem::kNone);
  // A real inertia with a small negative moment stays invalid above the floor.
  EXPECT_EQ(ClassifyRotationalInertia(Eigen::Vector3d(0.4, 0.35, -0.02).asDiagonal(), 1e-12),
            InertiaProblem::kNegativeEigenvalue);
}

}  // namespace
}  // namespace wbp
