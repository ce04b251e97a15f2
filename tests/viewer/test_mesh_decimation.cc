// Mesh reading (assimp) and vertex-clustering decimation: a file's triangles arrive scaled and
// with mirrored scales flipped; decimation meets its budget and moves no vertex further than
// its cell allows.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "viewer/mesh_decimation.h"
#include "viewer/mesh_triangles.h"

namespace wbp::viewer {
namespace {

namespace fs = std::filesystem;

// A UV sphere of radius r: (rings - 1) * segments * 2 triangles, counter-clockwise outside.
TriangleMesh Sphere(double r, int rings, int segments) {
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0.0f, 0.0f, static_cast<float>(r));
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      mesh.vertices.emplace_back(static_cast<float>(r * std::sin(theta) * std::cos(phi)),
                                 static_cast<float>(r * std::sin(theta) * std::sin(phi)),
                                 static_cast<float>(r * std::cos(theta)));
    }
  }
  mesh.vertices.emplace_back(0.0f, 0.0f, static_cast<float>(-r));
  const int south = static_cast<int>(mesh.vertices.size()) - 1;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, at(1, j), at(1, j + 1)});
    mesh.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return mesh;
}

TEST(MeshDecimation, MeetsTheBudgetAndKeepsTheShape) {
  const double r = 0.3;
  const TriangleMesh sphere = Sphere(r, 120, 160);
  ASSERT_GT(sphere.num_triangles(), 30000);
  double cell = 0.0;
  const TriangleMesh small = DecimateMesh(sphere, 2000, &cell);
  EXPECT_LE(small.num_triangles(), 2000);
  EXPECT_GT(small.num_triangles(), 200);  // still a sphere, not a handful of faces
  ASSERT_GT(cell, 0.0);
  // A merged vertex is the mean of points of the sphere within one cell, so it lies within
  // sqrt(3) cell of the sphere (inside it, by at most that much).
  for (const Eigen::Vector3f& v : small.vertices) {
    EXPECT_LE(v.cast<double>().norm(), r + 1e-6);
    EXPECT_GE(v.cast<double>().norm(), r - std::sqrt(3.0) * cell);
  }
  // Every index is valid and no triangle is degenerate.
  for (const auto& t : small.triangles) {
    for (int i : t) {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, static_cast<int>(small.vertices.size()));
    }
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
  }
  // Under the budget: the mesh itself.
  const TriangleMesh same = DecimateMesh(sphere, sphere.num_triangles(), &cell);
  EXPECT_EQ(same.num_triangles(), sphere.num_triangles());
  EXPECT_EQ(cell, 0.0);
}

TEST(MeshDecimation, TinyCellsKeepEveryTriangle) {
  const TriangleMesh sphere = Sphere(1.0, 10, 12);
  const TriangleMesh kept = ClusterVertices(sphere, 1e-6);
  EXPECT_EQ(kept.num_triangles(), sphere.num_triangles());
  EXPECT_EQ(kept.vertices.size(), sphere.vertices.size());
}

TEST(MeshTriangles, ReadsAnAsciiStlScaledAndFlipsMirroredScales) {
  const fs::path path =
      fs::temp_directory_path() / ("wbp_tetra_" + std::to_string(::getpid()) + ".stl");
  {
    std::ofstream stl(path);
    stl << "solid t\n";
    const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& face : f) {
      stl << "facet normal 0 0 0\nouter loop\n";
      for (int i : face) stl << "vertex " << v[i][0] << " " << v[i][1] << " " << v[i][2] << "\n";
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid t\n";
  }
  const TriangleMesh mesh = LoadTriangleMesh(path.string(), Eigen::Vector3d(2.0, 3.0, 4.0));
  ASSERT_EQ(mesh.num_triangles(), 4);
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : mesh.vertices) hi = hi.cwiseMax(p);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(2.0f, 3.0f, 4.0f)));
  // Signed volume: positive for outward (counter-clockwise) triangles, kept by a mirror scale.
  auto volume = [](const TriangleMesh& m) {
    double sum = 0.0;
    for (const auto& t : m.triangles) {
      sum += m.vertices[t[0]].cast<double>().dot(
                 m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) /
             6.0;
    }
    return sum;
  };
  EXPECT_NEAR(volume(mesh), 2.0 * 3.0 * 4.0 / 6.0, 1e-5);
  const TriangleMesh mirrored = LoadTriangleMesh(path.string(), Eigen::Vector3d(-1.0, 1.0, 1.0));
  EXPECT_NEAR(volume(mirrored), 1.0 / 6.0, 1e-6);
  fs::remove(path);
  EXPECT_THROW(LoadTriangleMesh(path.string(), Eigen::Vector3d::Ones()), std::runtime_error);
}

}  // namespace
}  // namespace wbp::viewer
