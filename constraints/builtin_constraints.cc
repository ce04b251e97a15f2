// RegisterBuiltinConstraints: the one explicit list of built-in constraint types (no static
// self-registration, which linkers drop from static libraries).

#include "constraints/collision/collision_avoidance_type.h"
#include "constraints/com_constraint.h"
#include "constraints/constraint_registry.h"
#include "constraints/fixed_orientation_constraint.h"
#include "constraints/fixed_position_constraint.h"
#include "constraints/frame_pose_constraint.h"
#include "constraints/gaze_direction_constraint.h"
#include "constraints/gaze_target_constraint.h"
#include "constraints/joint_bounds_constraint.h"
#include "constraints/orientation_constraint.h"
#include "constraints/point_distance_constraint.h"
#include "constraints/position_constraint.h"
#include "constraints/posture_bounds_type.h"
#include "constraints/quasi_static_constraint.h"
#include "constraints/trajectory/centroidal_dynamics_constraint.h"
#include "constraints/trajectory/complementarity_constraint.h"
#include "constraints/trajectory/contact_constraint.h"
#include "constraints/trajectory/duration_constraint.h"
#include "constraints/trajectory/friction_cone_constraint.h"
#include "constraints/trajectory/grasp_limits_constraint.h"
#include "constraints/trajectory/integration_type.h"
#include "constraints/trajectory/momentum_constraint.h"
#include "constraints/trajectory/periodic_constraint.h"

namespace wbp {

void RegisterBuiltinConstraints(ConstraintRegistry& registry) {
  registry.Register(PositionConstraintType());
  registry.Register(OrientationConstraintType());
  registry.Register(GazeDirectionConstraintType());
  registry.Register(GazeTargetConstraintType());
  registry.Register(ComConstraintType());
  registry.Register(QuasiStaticConstraintType());
  registry.Register(PostureBoundsConstraintType());
  registry.Register(JointLimitsConstraintType());
  registry.Register(PointDistanceConstraintType());
  registry.Register(FixedPositionConstraintType());
  registry.Register(FixedOrientationConstraintType());
  registry.Register(FramePoseConstraintType());
  registry.Register(CollisionAvoidanceConstraintType());
  registry.Register(CollisionAvoidanceBetweenKnotsConstraintType());
  // Trajectory types (need the blocks of constraints/trajectory/trajectory_knots.h).
  registry.Register(CentroidalDynamicsConstraintType());
  registry.Register(MomentumConstraintType());
  registry.Register(IntegrationConstraintType());
  registry.Register(DurationConstraintType());
  registry.Register(ContactConstraintType());
  registry.Register(FrictionConeConstraintType());
  registry.Register(GraspLimitsConstraintType());
  registry.Register(ComplementarityConstraintType());
  registry.Register(PeriodicConstraintType());
}

}  // namespace wbp
