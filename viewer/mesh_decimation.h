#pragma once
/// @file
/// Making meshes small enough to embed in a page: vertex-clustering decimation (Rossignac and
/// Borrel's method: snap vertices to a grid, merge each cell's vertices into their mean, drop
/// the triangles that collapse), which keeps a mesh's shape to within one cell.

#include "viewer/mesh_triangles.h"

namespace wbp::viewer {

/// Merges the vertices that fall in one cubic grid cell of side `cell` (m, > 0; the grid starts
/// at the mesh's bounding-box minimum) into their mean, then drops degenerate and repeated
/// triangles and unused vertices. Every vertex moves by at most sqrt(3) * cell.
TriangleMesh ClusterVertices(const TriangleMesh& mesh, double cell);

/// The mesh itself if it has at most `max_triangles` triangles; otherwise ClusterVertices with
/// the smallest cell of the sequence d/512 * 1.25^i (d: bounding-box diagonal) that brings it
/// to at most `max_triangles` (>= 1). `*cell_used` (if given) gets that cell (m), 0 if none.
TriangleMesh DecimateMesh(const TriangleMesh& mesh, int max_triangles, double* cell_used = nullptr);

}  // namespace wbp::viewer
