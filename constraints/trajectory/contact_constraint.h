#pragma once
/// @file
/// `contact`: a contact's points follow its frame, and, by its schedule, lie on its surface
/// (inside the region), do not slip while active, and keep a clearance while inactive
/// (docs/trajectory.md, "Contacts"). Every row in m. Row groups evaluated through KnotRows.

#include "constraints/constraint_registry.h"
#include "constraints/second_order_jet.h"
#include "constraints/trajectory/surface_geometry.h"

namespace wbp {

/// c_i - p_WP_i(q) (3 rows, m, world): locals [p_WP_i (the point p_FP,i fixed on the contact
/// frame, at the knot's posture), c_i (the point's 3 entries of the points block)].
struct ContactPointRows {
  static constexpr int kMaxLocals = 6;
  template <typename T>
  void operator()(const T* y, T* out) const {
    for (int a = 0; a < 3; ++a) out[a] = y[3 + a] - y[a];
  }
};

/// The surface rows of one point c (locals [c], m): optionally the gap phi(c) first (or, with
/// `axis`, for a bar of radius 0, the two offsets across its axis, SurfaceGeometry::AxisRow),
/// then optionally the region rows (SurfaceGeometry::RegionRow).
struct SurfacePointRows {
  static constexpr int kMaxLocals = 3;
  SurfaceGeometry surface;
  bool gap = true;
  bool region = false;
  bool axis = false;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> c{y[0], y[1], y[2]};
    int r = 0;
    if (gap && axis) {
      out[r++] = surface.AxisRow(0, c);
      out[r++] = surface.AxisRow(1, c);
    } else if (gap) {
      out[r++] = surface.Gap(c);
    }
    if (region) {
      for (int j = 0; j < surface.num_region_rows(); ++j) out[r++] = surface.RegionRow(j, c);
    }
  }
};

/// No slip, c_i[k] - c_i[k-1] (3 rows, m): locals [c_i[k-1], c_i[k]].
struct NoSlipRows {
  static constexpr int kMaxLocals = 6;
  template <typename T>
  void operator()(const T* y, T* out) const {
    for (int a = 0; a < 3; ++a) out[a] = y[3 + a] - y[a];
  }
};

/// The registry entry of `contact`. Fields: contact (name), frame, points (list of [x, y, z]
/// in the frame, m; as many as the points block holds), surface (see ReadSurfaceGeometry),
/// clearance (m, optional), schedule (`free`, optional), knots/time.
ConstraintType ContactConstraintType();

}  // namespace wbp
