// package://, file:// and relative mesh URIs.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "core/model/package_path.h"
#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

class PackagePathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("wbp_package_path_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "ws" / "my_pkg" / "meshes");
    fs::create_directories(root_ / "robot" / "urdf");
    std::ofstream(root_ / "ws" / "my_pkg" / "meshes" / "a.stl") << "solid a\nendsolid a\n";
    std::ofstream(root_ / "robot" / "urdf" / "b.stl") << "solid b\nendsolid b\n";
    unsetenv("WBP_PACKAGE_PATH");
    unsetenv("ROS_PACKAGE_PATH");
  }
  void TearDown() override {
    fs::remove_all(root_);
    unsetenv("WBP_PACKAGE_PATH");
    unsetenv("ROS_PACKAGE_PATH");
  }
  fs::path root_;
};

TEST_F(PackagePathTest, RootContainingThePackage) {
  const auto path = PackageSearchPath({(root_ / "ws").string()}, "");
  const auto resolved = ResolveUri("package://my_pkg/meshes/a.stl", path, "");
  ASSERT_TRUE(resolved.has_value());
  EXPECT_EQ(*resolved, (root_ / "ws" / "my_pkg" / "meshes" / "a.stl").string());
}

TEST_F(PackagePathTest, RootThatIsThePackage) {
  const auto path = PackageSearchPath({(root_ / "ws" / "my_pkg").string() + "/"}, "");
  const auto resolved = ResolveUri("package://my_pkg/meshes/a.stl", path, "");
  ASSERT_TRUE(resolved.has_value());
  EXPECT_EQ(*resolved, (root_ / "ws" / "my_pkg" / "meshes" / "a.stl").string());
}

TEST_F(PackagePathTest, EnvironmentVariablesAreSearchedInOrder) {
  setenv("WBP_PACKAGE_PATH", ("/nonexistent:" + (root_ / "ws").string()).c_str(), 1);
  setenv("ROS_PACKAGE_PATH", "/also/nonexistent", 1);
  const auto path = PackageSearchPath({"/first"}, "");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], "/first");
  EXPECT_EQ(path[1], "/nonexistent");
  EXPECT_EQ(path[3], "/also/nonexistent");
  EXPECT_TRUE(ResolveUri("package://my_pkg/meshes/a.stl", path, "").has_value());
}

TEST_F(PackagePathTest, UrdfFolderAndItsParents) {
  const auto urdf_directory = root_ / "ws" / "my_pkg" / "urdf";
  const auto path = PackageSearchPath({}, urdf_directory.string());
  EXPECT_EQ(path.front(), urdf_directory.string());
  EXPECT_EQ(path.back(), "/");
  // The parent "my_pkg" matches by its name.
  EXPECT_TRUE(ResolveUri("package://my_pkg/meshes/a.stl", path, "").has_value());
  EXPECT_FALSE(ResolveUri("package://other_pkg/meshes/a.stl", path, "").has_value());
}

TEST_F(PackagePathTest, RelativeAndFileUris) {
  const std::string urdf_directory = (root_ / "robot" / "urdf").string();
  const std::string expected = (root_ / "robot" / "urdf" / "b.stl").string();
  EXPECT_EQ(ResolveUri("b.stl", {}, urdf_directory).value_or(""), expected);
  EXPECT_EQ(ResolveUri("../urdf/b.stl", {}, urdf_directory).value_or(""), expected);
  EXPECT_EQ(ResolveUri("file://" + expected, {}, urdf_directory).value_or(""), expected);
  EXPECT_EQ(ResolveUri("file://b.stl", {}, urdf_directory).value_or(""), expected);
  EXPECT_FALSE(ResolveUri("missing.stl", {}, urdf_directory).has_value());
  EXPECT_FALSE(ResolveUri("package://", {urdf_directory}, urdf_directory).has_value());
}

TEST_F(PackagePathTest, ThreeSlashesMeanAnEmptyAuthority) {
  const auto path = PackageSearchPath({(root_ / "ws").string()}, "");
  const std::string expected = (root_ / "ws" / "my_pkg" / "meshes" / "a.stl").string();
  EXPECT_EQ(ResolveUri("package:///my_pkg/meshes/a.stl", path, "").value_or(""), expected);
  EXPECT_EQ(ResolveUri("package://my_pkg/meshes/a.stl", path, "").value_or(""), expected);
  EXPECT_FALSE(ResolveUri("package:///", path, "").has_value());
  EXPECT_FALSE(ResolveUri("package:///my_pkg", path, "").has_value());
  EXPECT_FALSE(ResolveUri("package:///other_pkg/meshes/a.stl", path, "").has_value());
}

TEST_F(PackagePathTest, LoaderResolvesThreeSlashMeshUris) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"base\"><collision><geometry>"
      "<mesh filename=\"package:///my_pkg/meshes/a.stl\"/></geometry></collision></link>"
      "</robot>";
  UrdfLoadOptions options;
  options.package_path = {(root_ / "ws").string()};
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModelFromString(xml, "three_slashes.urdf", "", options, &warnings);
  EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
  ASSERT_EQ(model.bodies[0].collisions.size(), 1u);
  EXPECT_EQ(model.bodies[0].collisions[0].mesh_path,
            (root_ / "ws" / "my_pkg" / "meshes" / "a.stl").string());
}

}  // namespace
}  // namespace wbp
