// ComputeConvexHull: closed outward-oriented hulls containing every input point, and errors for
// degenerate input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

#include "constraints/collision/convex_hull.h"

namespace wbp {
namespace {

// Signed distance of p to the plane of triangle t (positive outside).
double PlaneDistance(const ConvexHull& hull, const std::array<int, 3>& t,
                     const Eigen::Vector3d& p) {
  const Eigen::Vector3d& a = hull.vertices[t[0]];
  const Eigen::Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
  return n.dot(p - a);
}

// Every directed edge appears once and its twin once: a closed, consistently oriented surface.
void ExpectClosedAndOriented(const ConvexHull& hull) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : hull.triangles) {
    for (int e = 0; e < 3; ++e) ++edges[{t[e], t[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u)
        << "edge " << edge.first << "-" << edge.second << " has no twin";
  }
  // Euler: V - E + F = 2 for a closed genus-0 triangulated surface.
  const int V = static_cast<int>(hull.vertices.size());
  const int F = static_cast<int>(hull.triangles.size());
  const int E = static_cast<int>(edges.size()) / 2;
  EXPECT_EQ(V - E + F, 2);
}

TEST(ConvexHull, CubeWithInteriorPointsHasEightVerticesAndContainsAll) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    points.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.2 : -0.2, i & 4 ? 1.0 : -1.0);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.19, 0.19);
  for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng), 5 * u(rng));
  std::shuffle(points.begin(), points.end(), rng);
  const ConvexHull hull = ComputeConvexHull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  ExpectClosedAndOriented(hull);
  for (const auto& t : hull.triangles) {
    for (const Eigen::Vector3d& p : points) EXPECT_LE(PlaneDistance(hull, t, p), 1e-9);
  }
  // Volume by the divergence theorem: 1 x 0.4 x 2 = 0.8.
  double volume = 0.0;
  for (const auto& t : hull.triangles) {
    volume += hull.vertices[t[0]].dot(hull.vertices[t[1]].cross(hull.vertices[t[2]])) / 6.0;
  }
  EXPECT_NEAR(volume, 0.8, 1e-12);
}

TEST(ConvexHull, RandomSphereCloudIsConvexAndContainsAll) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3d p(n(rng), n(rng), n(rng));
    points.push_back(0.1 * p.normalized() * (i % 3 == 0 ? 1.0 : 0.7) + Eigen::Vector3d(1, 2, 3));
  }
  const ConvexHull hull = ComputeConvexHull(points);
  ExpectClosedAndOriented(hull);
  for (const auto& t : hull.triangles) {
    for (const Eigen::Vector3d& p : points) EXPECT_LE(PlaneDistance(hull, t, p), 1e-9);
    // Outward: the centre lies behind every face.
    EXPECT_LT(PlaneDistance(hull, t, Eigen::Vector3d(1, 2, 3)), 0.0);
  }
  // Only points on the outer sphere can be hull vertices.
  for (const Eigen::Vector3d& v : hull.vertices) {
    EXPECT_NEAR((v - Eigen::Vector3d(1, 2, 3)).norm(), 0.1, 1e-12);
  }
}

TEST(ConvexHull, DegenerateInputIsRejected) {
  EXPECT_THROW(ComputeConvexHull(
                   {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}),
               std::invalid_argument);
  std::vector<Eigen::Vector3d> planar;
  for (int i = 0; i < 10; ++i) planar.emplace_back(i, i * i, 0.0);
  EXPECT_THROW(ComputeConvexHull(planar), std::invalid_argument);
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2 * i, 3 * i);
  EXPECT_THROW(ComputeConvexHull(line), std::invalid_argument);
  std::vector<Eigen::Vector3d> nan = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                                      Eigen::Vector3d::UnitY(),
                                      Eigen::Vector3d(0, 0, std::nan(""))};
  EXPECT_THROW(ComputeConvexHull(nan), std::invalid_argument);
}

}  // namespace
}  // namespace wbp
