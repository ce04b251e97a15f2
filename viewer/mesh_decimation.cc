#include "viewer/mesh_decimation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace wbp::viewer {

TriangleMesh ClusterVertices(const TriangleMesh& mesh, double cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("ClusterVertices: cell must be > 0");
  TriangleMesh out;
  out.rgba = mesh.rgba;
  if (mesh.vertices.empty()) return out;
  Eigen::Vector3f lo = mesh.vertices.front();
  for (const Eigen::Vector3f& v : mesh.vertices) lo = lo.cwiseMin(v);
  // Cell -> new vertex index; sums of the members for the mean.
  std::unordered_map<std::uint64_t, int> cells;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d d = (mesh.vertices[i] - lo).cast<double>() / cell;
    const auto key = [&](int axis) {
      return static_cast<std::uint64_t>(std::min(std::floor(d[axis]), double{(1 << 21) - 1}));
    };
    const std::uint64_t k = key(0) | (key(1) << 21) | (key(2) << 42);
    auto [it, inserted] = cells.emplace(k, static_cast<int>(sums.size()));
    if (inserted) {
      sums.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[it->second] += mesh.vertices[i].cast<double>();
    ++counts[it->second];
    remap[i] = it->second;
  }
  std::set<std::array<int, 3>> seen;
  std::vector<int> used(sums.size(), -1);
  for (const std::array<int, 3>& t : mesh.triangles) {
    const std::array<int, 3> r = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    // The same triangle in any rotation (orientation kept) counts once.
    const int first = static_cast<int>(std::min_element(r.begin(), r.end()) - r.begin());
    const std::array<int, 3> canonical = {r[first], r[(first + 1) % 3], r[(first + 2) % 3]};
    if (!seen.insert(canonical).second) continue;
    std::array<int, 3> n{};
    for (int j = 0; j < 3; ++j) {
      if (used[r[j]] < 0) {
        used[r[j]] = static_cast<int>(out.vertices.size());
        out.vertices.push_back((sums[r[j]] / counts[r[j]]).cast<float>());
      }
      n[j] = used[r[j]];
    }
    out.triangles.push_back(n);
  }
  return out;
}

TriangleMesh DecimateMesh(const TriangleMesh& mesh, int max_triangles, double* cell_used) {
  if (max_triangles < 1) throw std::invalid_argument("DecimateMesh: max_triangles must be >= 1");
  if (cell_used != nullptr) *cell_used = 0.0;
  if (mesh.num_triangles() <= max_triangles) return mesh;
  Eigen::Vector3f lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diagonal = std::max(static_cast<double>((hi - lo).norm()), 1e-9);
  for (double cell = diagonal / 512.0;; cell *= 1.25) {
    TriangleMesh out = ClusterVertices(mesh, cell);
    // A cell as large as the mesh leaves at most a handful of triangles: the loop ends.
    if (out.num_triangles() <= max_triangles || cell > 2.0 * diagonal) {
      if (cell_used != nullptr) *cell_used = cell;
      return out;
    }
  }
}

}  // namespace wbp::viewer
