// The visual model (core/model/urdf_visuals.h), apart from the collision geometry: shapes,
// placements on bodies (merged fixed-joint links moved into their body), material colours
// (inline or named), meshes resolved through the package path; unreadable visuals are skipped
// with a warning and never stop the model from loading.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/model/urdf_loader.h"
#include "core/model/urdf_visuals.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

class UrdfVisualTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("wbp_visual_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "pkg" / "meshes");
    std::ofstream(root_ / "pkg" / "meshes" / "shin.stl") << "solid s\nendsolid s\n";
  }
  void TearDown() override { fs::remove_all(root_); }

  // The model and its visual model; `warnings` gets the visual loader's warnings only.
  std::pair<Model, VisualModel> Load(const std::string& xml, std::vector<std::string>& warnings) {
    UrdfLoadOptions options;
    options.package_path = {root_.string()};
    std::vector<std::string> model_warnings;
    Model model =
        LoadUrdfModelFromString(xml, "visual.urdf", root_.string(), options, &model_warnings);
    VisualModel visuals = LoadUrdfVisualModelFromString(model, xml, "visual.urdf", root_.string(),
                                                        {root_.string()}, &warnings);
    return {model, visuals};
  }

  static std::vector<VisualGeometry> OnBody(const VisualModel& visuals, int body) {
    std::vector<VisualGeometry> out;
    for (const VisualGeometry& g : visuals.geometries) {
      if (g.body == body) out.push_back(g);
    }
    return out;
  }

  fs::path root_;
};

const char* kRobot = R"(<robot name="v">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="hull"><origin xyz="0.1 0 0"/><geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="red"/></visual>
    <visual><geometry><sphere radius="0.05"/></geometry>
      <material name="inline"><color rgba="0 0.5 1 0.5"/></material></visual>
    <collision><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <link name="head">
    <visual><geometry><cylinder radius="0.02" length="0.1"/></geometry></visual>
  </link>
  <joint name="neck" type="fixed"><parent link="base"/><child link="head"/>
    <origin xyz="0 0 0.2"/></joint>
  <link name="shin">
    <inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://pkg/meshes/shin.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="unknown_name_only"/></visual>
    <visual><geometry><capsule radius="0.01" length="0.2"/></geometry></visual>
    <visual><geometry><torus radius="1"/></geometry></visual>
  </link>
  <joint name="knee" type="revolute"><parent link="base"/><child link="shin"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

TEST_F(UrdfVisualTest, ShapesPlacementsAndColours) {
  std::vector<std::string> warnings;
  const auto [model, visual_model] = Load(kRobot, warnings);
  ASSERT_EQ(model.num_bodies(), 2);
  // The collision geometry is the model's own, untouched by visuals.
  ASSERT_EQ(model.bodies[0].collisions.size(), 1u);
  EXPECT_TRUE(model.bodies[1].collisions.empty());
  const std::vector<VisualGeometry> base = OnBody(visual_model, 0);
  ASSERT_EQ(base.size(), 3u);  // hull, sphere, the merged head's cylinder
  const VisualGeometry& hull = base[0];
  EXPECT_EQ(hull.shape.name, "hull");
  EXPECT_EQ(hull.shape.type, CollisionGeometry::Type::kBox);
  EXPECT_TRUE(hull.shape.box_size.isApprox(Eigen::Vector3d(0.3, 0.2, 0.1)));
  EXPECT_TRUE(hull.shape.X_BG.translation().isApprox(Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_TRUE(hull.has_color);
  EXPECT_TRUE(hull.rgba.isApprox(Eigen::Vector4d(1, 0, 0, 1)));
  const VisualGeometry& ball = base[1];
  EXPECT_EQ(ball.shape.name, "base_visual_1");
  EXPECT_EQ(ball.shape.type, CollisionGeometry::Type::kSphere);
  EXPECT_DOUBLE_EQ(ball.shape.radius, 0.05);
  EXPECT_TRUE(ball.rgba.isApprox(Eigen::Vector4d(0, 0.5, 1, 0.5)));
  const VisualGeometry& head = base[2];
  EXPECT_EQ(head.shape.type, CollisionGeometry::Type::kCylinder);
  EXPECT_TRUE(head.shape.X_BG.translation().isApprox(Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_FALSE(head.has_color);

  const std::vector<VisualGeometry> shin = OnBody(visual_model, 1);
  ASSERT_EQ(shin.size(), 2u);  // the torus is skipped
  EXPECT_EQ(shin[0].shape.type, CollisionGeometry::Type::kMesh);
  EXPECT_EQ(fs::path(shin[0].shape.mesh_path), fs::absolute(root_ / "pkg" / "meshes" / "shin.stl"));
  EXPECT_TRUE(shin[0].shape.mesh_scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  EXPECT_FALSE(shin[0].has_color);
  EXPECT_EQ(shin[1].shape.type, CollisionGeometry::Type::kCapsule);
  EXPECT_DOUBLE_EQ(shin[1].shape.length, 0.2);

  ASSERT_EQ(warnings.size(), 1u) << ::testing::PrintToString(warnings);
  EXPECT_NE(warnings[0].find("torus"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("visual skipped"), std::string::npos) << warnings[0];
}

TEST_F(UrdfVisualTest, UnresolvedVisualMeshWarnsAndKeepsTheUri) {
  const std::string xml = R"(<robot name="m"><link name="a">
    <visual><geometry><mesh filename="package://nowhere/x.dae"/></geometry></visual>
    </link></robot>)";
  std::vector<std::string> warnings;
  const VisualModel visual_model = Load(xml, warnings).second;
  ASSERT_EQ(visual_model.geometries.size(), 1u);
  EXPECT_EQ(visual_model.geometries[0].shape.mesh_path, "package://nowhere/x.dae");
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.back().find("visual mesh 'package://nowhere/x.dae' not found"),
            std::string::npos)
      << warnings.back();
}

}  // namespace
}  // namespace wbp
