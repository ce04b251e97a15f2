#pragma once
/// @file
/// The tangent basis of a contact plane (docs/trajectory.md, "Contacts"), shared by the plan
/// checker (planning/) and the trajectory constraint types (constraints/trajectory/).

#include <Eigen/Core>

namespace wbp {

/// A tangent basis [t1, t2] of the unit normal n (world): t1 is the world x axis projected on the
/// plane (world y if n is within 25 degrees of x), normalised; t2 = n x t1. The first facet of a
/// linearised friction cone is measured from t1.
void PlaneTangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

}  // namespace wbp
