// CollisionShapes: FCL objects of a model's collision geometry and environment, signed
// distances and witness points, checked against closed forms and against FCL called directly;
// meshes (OBJ and STL fixtures written here) become their convex hulls.

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "constraints/collision/collision_shapes.h"
#include "constraints/collision/convex_hull.h"
#include "constraints/collision/mesh_vertices.h"

namespace wbp {
namespace {

CollisionGeometry Sphere(double radius, const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  CollisionGeometry g;
  g.type = CollisionGeometry::Type::kSphere;
  g.name = "sphere";
  g.radius = radius;
  g.X_BG.translation() = p;
  return g;
}

CollisionGeometry Box(const Eigen::Vector3d& size) {
  CollisionGeometry g;
  g.type = CollisionGeometry::Type::kBox;
  g.name = "box";
  g.box_size = size;
  return g;
}

// A fixed-base model with one body carrying `geometries`.
Model OneBodyModel(const std::vector<CollisionGeometry>& geometries) {
  Model model;
  model.name = "one_body";
  Body root;
  root.name = "root";
  root.joint_type = JointType::kFixed;
  root.collisions = geometries;
  model.bodies.push_back(root);
  model.Finalize();
  return model;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, double angle = 0.0,
                       const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

TEST(CollisionShapes, SphereSphereDistanceAndWitnessPoints) {
  const Model model = OneBodyModel({Sphere(0.1), Sphere(0.2)});
  const CollisionShapes shapes(model);
  ASSERT_EQ(shapes.size(), 2);
  EXPECT_EQ(shapes.num_model_shapes(), 2);
  const Eigen::Vector3d c_a(0.1, 0.2, 0.3), c_b(0.6, -0.1, 0.5);
  const ShapeDistance d = shapes.Distance(0, Pose(c_a), 1, Pose(c_b));
  const double expected = (c_b - c_a).norm() - 0.3;
  EXPECT_NEAR(d.distance, expected, 1e-9);
  const Eigen::Vector3d u = (c_b - c_a).normalized();
  // Witness points: GJK on curved shapes converges to ~1e-6 m (documented accuracy).
  EXPECT_NEAR((d.p_WA - (c_a + 0.1 * u)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((d.p_WB - (c_b - 0.2 * u)).norm(), 0.0, 1e-6);
  // Overlapping: negative distance (minus the penetration depth).
  const ShapeDistance o = shapes.Distance(0, Pose(c_a), 1, Pose(c_a + 0.25 * u));
  EXPECT_NEAR(o.distance, -0.05, 1e-6);
  // n = (p_A - p_B) / d points from B towards A in both cases.
  EXPECT_GT(((d.p_WA - d.p_WB) / d.distance).dot(-u), 0.99);
  EXPECT_GT(((o.p_WA - o.p_WB) / o.distance).dot(-u), 0.99);
}

TEST(CollisionShapes, BoxDistancesAgreeWithFclCalledDirectly) {
  CollisionGeometry capsule;
  capsule.type = CollisionGeometry::Type::kCapsule;
  capsule.name = "capsule";
  capsule.radius = 0.05;
  capsule.length = 0.3;
  CollisionGeometry cylinder = capsule;
  cylinder.type = CollisionGeometry::Type::kCylinder;
  cylinder.name = "cylinder";
  const Model model = OneBodyModel({Box({0.2, 0.3, 0.4}), capsule, cylinder, Sphere(0.07)});
  const CollisionShapes shapes(model);
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> direct = {
      std::make_shared<fcl::Boxd>(0.2, 0.3, 0.4), std::make_shared<fcl::Capsuled>(0.05, 0.3),
      std::make_shared<fcl::Cylinderd>(0.05, 0.3), std::make_shared<fcl::Sphered>(0.07)};
  fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-10);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        if (a == b) continue;
        const Eigen::Isometry3d X_a = Pose(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                           3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0));
        const Eigen::Isometry3d X_b =
            Pose(Eigen::Vector3d(0.5, 0, 0) + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                 3 * u(rng), Eigen::Vector3d(1.0, u(rng), u(rng)));
        const ShapeDistance d = shapes.Distance(a, X_a, b, X_b);
        // The bounding-volume bound never exceeds the distance.
        EXPECT_LE(DistanceLowerBound(shapes.info(a), X_a, shapes.info(b), X_b),
                  std::max(d.distance, 0.0) + 1e-9)
            << "pair " << a << "," << b;
        fcl::Transform3d T_a, T_b;
        T_a.matrix() = X_a.matrix();
        T_b.matrix() = X_b.matrix();
        fcl::DistanceResultd result;
        fcl::distance(direct[a].get(), T_a, direct[b].get(), T_b, request, result);
        if (result.min_distance <= 0.0) continue;  // compare separated pairs only
        EXPECT_NEAR(d.distance, result.min_distance, 1e-6) << "pair " << a << "," << b;
        EXPECT_NEAR(d.distance, (d.p_WA - d.p_WB).norm(), 1e-6) << "pair " << a << "," << b;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CollisionShapes, EnvironmentShapesFollowModelShapes) {
  const Model model = OneBodyModel({Sphere(0.1)});
  CollisionGeometry table = Box({1.0, 1.0, 0.1});
  table.name = "table";
  table.X_BG.translation() = Eigen::Vector3d(0, 0, -0.05);
  const CollisionShapes shapes(model, {table});
  ASSERT_EQ(shapes.size(), 2);
  EXPECT_EQ(shapes.num_model_shapes(), 1);
  EXPECT_EQ(shapes.info(1).body, -1);
  EXPECT_EQ(shapes.info(1).name, "table");
  const ShapeDistance d = shapes.Distance(0, Pose({0.1, 0.2, 0.3}), 1, shapes.info(1).X_BG);
  EXPECT_NEAR(d.distance, 0.2, 1e-9);
}

// Writes a unit cube (side 0.2, centred at (0.1, 0, 0)) plus interior points as OBJ, and a
// tetrahedron as ASCII STL, into a fresh temporary folder.
class MeshFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("wbp_collision_mesh_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    std::ofstream obj(obj_path());
    for (int i = 0; i < 8; ++i) {
      obj << "v " << (i & 1 ? 0.2 : 0.0) << " " << (i & 2 ? 0.1 : -0.1) << " "
          << (i & 4 ? 0.1 : -0.1) << "\n";
    }
    obj << "v 0.1 0 0\nv 0.05 0.02 -0.03\n";  // interior vertices, dropped by the hull
    // Faces of the cube (1-based), plus one using the interior vertices.
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\nf 9 10 1\n";
    std::ofstream stl(stl_path());
    stl << "solid tetra\n";
    const double v[4][3] = {{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {0, 0, 0.3}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& f : faces) {
      stl << " facet normal 0 0 0\n  outer loop\n";
      for (int k : f) stl << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      stl << "  endloop\n endfacet\n";
    }
    stl << "endsolid tetra\n";
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string obj_path() const { return (folder_ / "cube.obj").string(); }
  std::string stl_path() const { return (folder_ / "tetra.stl").string(); }

  std::filesystem::path folder_;
};

CollisionGeometry Mesh(const std::string& path, const Eigen::Vector3d& scale) {
  CollisionGeometry g;
  g.type = CollisionGeometry::Type::kMesh;
  g.name = "mesh";
  g.mesh_path = path;
  g.mesh_scale = scale;
  return g;
}

TEST_F(MeshFixture, ObjMeshIsItsHull) {
  const Model model = OneBodyModel({Mesh(obj_path(), {1, 2, 1}), Sphere(0.05)});
  const CollisionShapes shapes(model);
  // Scaled cube: x in [0, 0.2], y in [-0.2, 0.2], z in [-0.1, 0.1]. A sphere above its top.
  const ShapeDistance top = shapes.Distance(0, Pose({0, 0, 0}), 1, Pose({0.1, 0.05, 0.4}));
  EXPECT_NEAR(top.distance, 0.4 - 0.1 - 0.05, 1e-6);
  EXPECT_NEAR(top.p_WA.z(), 0.1, 1e-6);
  // Beside the scaled y face, with the mesh rotated by 90 degrees about z: y face -> -x face.
  const ShapeDistance side =
      shapes.Distance(0, Pose({0, 0, 0}, M_PI / 2), 1, Pose({-0.5, 0.1, 0.0}));
  EXPECT_NEAR(side.distance, 0.5 - 0.2 - 0.05, 1e-6);
  // Mesh vertices are single precision (assimp): 1e-7 relative.
  EXPECT_NEAR(shapes.info(0).bounding_radius, Eigen::Vector3d(0.1, 0.2, 0.1).norm(), 1e-7);
}

TEST_F(MeshFixture, StlTetrahedronDistanceToItsSlantedFace) {
  const Model model = OneBodyModel({Mesh(stl_path(), {1, 1, 1}), Sphere(0.01)});
  const CollisionShapes shapes(model);
  // The slanted face x + y + z = 0.3; a point far along (1, 1, 1) from its centre.
  const Eigen::Vector3d n = Eigen::Vector3d::Ones().normalized();
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.1);
  const ShapeDistance d = shapes.Distance(0, Pose({0, 0, 0}), 1, Pose(centre + 0.2 * n));
  EXPECT_NEAR(d.distance, 0.2 - 0.01, 1e-6);
}

// A real robot mesh (the Panda's collision STLs, thousands of vertices): a closed hull that
// contains every vertex, usable as an FCL shape.
TEST(CollisionShapes, RealMeshHullsContainEveryVertex) {
  const std::string folder = std::string(WBP_SHARED_DIR) + "/models/panda/meshes/collision";
  if (!std::filesystem::exists(folder)) GTEST_SKIP() << folder << " is missing";
  for (const char* name : {"link0.stl", "link4.stl", "hand.stl"}) {
    const std::string path = folder + "/" + name;
    const std::vector<Eigen::Vector3d> vertices = LoadMeshVertices(path, Eigen::Vector3d::Ones());
    const ConvexHull hull = ComputeConvexHull(vertices);
    ASSERT_GE(hull.triangles.size(), 4u) << name;
    double worst = -1.0;
    for (const auto& t : hull.triangles) {
      const Eigen::Vector3d& a = hull.vertices[t[0]];
      const Eigen::Vector3d n =
          (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
      if (!n.allFinite()) continue;  // a sliver face
      for (const Eigen::Vector3d& v : vertices) worst = std::max(worst, n.dot(v - a));
    }
    EXPECT_LE(worst, 1e-8) << name << ": a vertex lies outside the hull";
    const Model model = OneBodyModel({Mesh(path, Eigen::Vector3d::Ones()), Sphere(0.01)});
    const CollisionShapes shapes(model);
    // A sphere 1 m above the top vertex v: the hull lies below v.z, so the distance is at
    // least 1 m - radius, and at most the distance to v minus the radius.
    Eigen::Vector3d v_top = vertices[0];
    for (const Eigen::Vector3d& v : vertices) {
      if (v.z() > v_top.z()) v_top = v;
    }
    const Eigen::Vector3d centre(0, 0, v_top.z() + 1.0);
    const double d = shapes.Distance(0, Pose({0, 0, 0}), 1, Pose(centre)).distance;
    EXPECT_GE(d, 1.0 - 0.01 - 1e-6) << name;
    EXPECT_LE(d, (centre - v_top).norm() - 0.01 + 1e-6) << name;
  }
}

TEST(CollisionShapes, BadGeometryNamesTheGeometry) {
  CollisionGeometry bad = Sphere(-1.0);
  bad.name = "bad_ball";
  try {
    const CollisionShapes shapes(OneBodyModel({bad}));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_ball"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
  try {
    const CollisionShapes shapes(OneBodyModel({Mesh("/nonexistent/mesh.stl", {1, 1, 1})}));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mesh.stl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wbp
