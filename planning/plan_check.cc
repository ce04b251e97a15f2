#include "planning/plan_check.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "planning/collision_distance.h"
#include "planning/contact_geometry.h"
#include "planning/plan_mirror.h"
#include "planning/plan_model.h"

namespace wbp {
namespace {

// Category names, in report order.
enum Category {
  kNewton,
  kEuler,
  kCom,
  kAngularMomentum,
  kIntegrationQ,
  kIntegrationL,
  kIntegrationR,
  kIntegrationRDot,
  kContactPoint,
  kOnSurface,
  kNoSlip,
  kFrictionCone,
  kCenterOfPressure,
  kTorsion,
  kContactTorque,
  kGraspForce,
  kInactiveForce,
  kInactiveTorque,
  kClearance,
  kPenetration,
  kComplementarity,
  kTimeStep,
  kDuration,
  kJointLimits,
  kQuaternionNorm,
  kCollision,
  kCollisionBetweenKnots,
  kPeriodicQ,
  kPeriodicV,
  kPeriodicL,
  kNumCategories
};

struct CategoryInfo {
  const char* name;
  const char* unit;
  bool by_weight;  // scaled by m |g|
  const char* scaled_unit;
  const char* description;
};

constexpr CategoryInfo kCategories[kNumCategories] = {
    {"newton", "N", true, "-", "m r'' - sum F - m g, largest component"},
    {"euler", "N m", true, "m", "L' - sum (c - r) x F - tau, largest component"},
    {"com", "m", false, "m", "r - com(q), largest component"},
    {"angular_momentum", "kg m^2/s", true, "m s", "L - A_ang(q) v, largest component"},
    {"integration_q", "rad or m", false, "rad or m",
     "max |q[k] (-) (q[k-1] (+) v[k] h[k])| per tangent coordinate"},
    {"integration_L", "kg m^2/s", true, "m s", "L[k] - L[k-1] - L'[k] h[k], largest component"},
    {"integration_r", "m", false, "m",
     "r[k] - r[k-1] - (r'[k] + r'[k-1]) h[k] / 2, largest component"},
    {"integration_r_dot", "m/s", false, "m/s", "r'[k] - r'[k-1] - r''[k] h[k], largest component"},
    {"contact_point", "m", false, "m", "c - p(q) per contact point, largest component"},
    {"on_surface", "m", false, "m", "active: |gap| and distance outside the region, per point"},
    {"no_slip", "m", false, "m", "active at k-1 and k: c[k] - c[k-1] per point, largest component"},
    {"friction_cone", "N", true, "-", "active or free, point/surface: distance outside the cone"},
    {"center_of_pressure", "m", false, "m",
     "surface contacts: CoP distance outside the points' hull"},
    {"torsion", "N m", true, "m",
     "surface contacts with friction.torsion: |n . tau| beyond torsion n . F"},
    {"contact_torque", "N m", true, "m",
     "point: largest |tau_i|; grasp: |tau_i| beyond torque_max_i"},
    {"grasp_force", "N", true, "-", "grasp: |F| beyond force_max"},
    {"inactive_force", "N", true, "-", "inactive: largest |F_i|"},
    {"inactive_torque", "N m", true, "m", "inactive: largest |tau_i|"},
    {"clearance", "m", false, "m", "inactive with clearance: clearance - gap, per point"},
    {"penetration", "m", false, "m", "free: -gap, per point"},
    {"complementarity", "N m", true, "m",
     "free: gap F_n, slip min(F_n[k-1], F_n[k]), region F_n, each beyond eps"},
    {"time_step", "s", false, "s", "h[k] outside [h_min, h_max]"},
    {"duration", "s", false, "s", "t[N-1] - t[0] outside [duration_min, duration_max]"},
    {"joint_limits", "rad or m", false, "rad or m", "joint positions beyond the model's limits"},
    {"quaternion_norm", "-", false, "-", "| |base quaternion| - 1 |"},
    {"collision", "m", false, "m",
     "collision pairs: min_distance - FCL distance (overlap counts as distance 0)"},
    {"collision_between_knots", "m", false, "m",
     "collision pairs with between_knots: as collision, at q[k-1] (+) alpha h[k] v[k]"},
    {"periodic_q", "rad or m", false, "rad or m",
     "last knot against the first shifted (mirrored): q per tangent coordinate, r"},
    {"periodic_v", "rad/s, m/s", false, "rad/s, m/s",
     "last knot against the first shifted (mirrored): v per coordinate, r'"},
    {"periodic_L", "kg m^2/s", true, "m s",
     "last knot's L against the first's (mirrored: -L_x, L_y, -L_z), largest component"},
};

class Accumulator {
 public:
  Accumulator(double weight, double tolerance, int num_knots)
      : tolerance_(tolerance), knot_worst_(num_knots, 0.0) {
    for (int c = 0; c < kNumCategories; ++c) {
      ResidualCategory& r = categories_[c];
      r.name = kCategories[c].name;
      r.description = kCategories[c].description;
      r.unit = kCategories[c].unit;
      r.scale = kCategories[c].by_weight ? weight : 1.0;
      r.scaled_unit = kCategories[c].scaled_unit;
    }
  }

  // Records one residual (>= 0, physical unit).
  void Add(Category c, double value, int knot, const std::string& contact = "",
           const std::string& detail = "") {
    ResidualCategory& r = categories_[c];
    ++r.rows;
    // The first row, a larger one, or a NaN (which then stays the worst) takes the place.
    if (r.knot < 0 || (!std::isnan(r.worst) && !(value <= r.worst))) {
      r.worst = value;
      r.knot = knot;
      r.contact = contact;
      r.detail = detail;
    }
    if (!(value / r.scale <= tolerance_)) ++r.violated;
    if (knot < 0 || knot >= static_cast<int>(knot_worst_.size())) return;
    double& knot_worst = knot_worst_[knot];
    if (!std::isnan(knot_worst) && !(value / r.scale <= knot_worst)) knot_worst = value / r.scale;
  }

  const std::vector<double>& knot_worst() const { return knot_worst_; }

  std::vector<ResidualCategory> Take() {
    return std::vector<ResidualCategory>(std::begin(categories_), std::end(categories_));
  }

 private:
  double tolerance_;
  std::vector<double> knot_worst_;
  ResidualCategory categories_[kNumCategories];
};

// The largest absolute component: the measure of equality rows, the same as a solver's
// row-wise constraint violation.
double MaxAbs(const Eigen::Vector3d& x) { return x.cwiseAbs().maxCoeff(); }

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

std::string PointName(std::size_t i) { return "point " + std::to_string(i); }

// Normal force (N) of a contact's force at reference point c: n . F (grasp: |F|).
double NormalForce(const ContactModel& contact, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& F) {
  if (contact.kind == ContactModel::Kind::kGrasp) return F.norm();
  return SurfaceNormal(contact.surface, c).dot(F);
}

void CheckFits(const Plan& plan, const Model& model, std::vector<int>& frame_index) {
  if (!model.floating_base) {
    throw std::runtime_error("model '" + model.name +
                             "' has a fixed base; plans need a floating base");
  }
  const std::string mismatch = PlanCoordinatesMismatch(plan, model);
  if (!mismatch.empty()) throw std::runtime_error(mismatch);
  for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
    try {
      frame_index.push_back(model.GetFrame(plan.contacts[j].frame));
    } catch (const std::exception& e) {
      throw std::runtime_error("contacts[" + std::to_string(j) + "].frame: " + e.what());
    }
  }
}

// The last knot against the first one shifted by the stride, or mirrored through the sagittal
// x-z plane (docs/trajectory.md "Periodicity and mirror symmetry"), from the plan's knots and
// the model alone: base rotation log(R_P^T R_last) (rad) and translation R_P^T (p_last - p_P)
// (m) with P(p) = M p + stride and the mirrored quaternion (w, -x, y, -z); each joint against
// its partner times the sign (unlisted joints: themselves); body velocities (-w_x, w_y, -w_z,
// v_x, -v_y, v_z); r with the stride, r', and L (-L_x, L_y, -L_z); for a mirror of a model
// that is not mirror symmetric r' only of the three (MirrorAsymmetryNote).
void CheckPeriodicity(const Plan& plan, const PlanPeriodicity& periodic, const Model& model,
                      Accumulator& acc, std::vector<std::string>* not_checked) {
  if (plan.num_knots() < 2 || !model.floating_base) return;
  const int first_knot = periodic.first_knot < 0 ? 0 : periodic.first_knot;
  const int k = periodic.last_knot < 0 ? plan.num_knots() - 1 : periodic.last_knot;
  const PlanKnot& first = plan.knots[first_knot];
  const PlanKnot& last = plan.knots[k];
  // Details name the entry for a spec's own `periodic` entries: "gait: q[knee]".
  const std::string prefix = periodic.name.empty() ? "" : periodic.name + ": ";
  const double s = periodic.mirror ? -1.0 : 1.0;
  const Eigen::Vector3d m(1.0, s, 1.0);
  const Body& base = model.bodies[0];
  const int iq = base.idx_q, iv = base.idx_v;
  auto name_v = [&](int i) { return "q[" + model.v_names[i] + "]"; };

  const Eigen::Vector3d p_P = m.cwiseProduct(first.q.segment<3>(iq)) + periodic.stride;
  const Eigen::Quaterniond quat_P(first.q[iq + 3], s * first.q[iq + 4], first.q[iq + 5],
                                  s * first.q[iq + 6]);
  const Eigen::Quaterniond quat_last(last.q[iq + 3], last.q[iq + 4], last.q[iq + 5],
                                     last.q[iq + 6]);
  const Eigen::Matrix3d R_P = quat_P.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_last = quat_last.normalized().toRotationMatrix();
  const Eigen::AngleAxisd turn(R_P.transpose() * R_last);
  const Eigen::Vector3d log = turn.angle() * turn.axis();
  const Eigen::Vector3d offset = R_P.transpose() * (last.q.segment<3>(iq) - p_P);
  for (int a = 0; a < 3; ++a) {
    acc.Add(kPeriodicQ, std::abs(log[a]), k, "", prefix + name_v(iv + a));
    acc.Add(kPeriodicQ, std::abs(offset[a]), k, "", prefix + "q[" + model.q_names[iq + a] + "]");
  }
  const double base_sign[6] = {s, 1.0, s, 1.0, s, 1.0};  // (w_x, w_y, w_z, v_x, v_y, v_z)
  for (int i = 0; i < 6; ++i) {
    acc.Add(kPeriodicV, std::abs(last.v[iv + i] - base_sign[i] * first.v[iv + i]), k, "",
            prefix + "v[" + model.v_names[iv + i] + "]");
  }
  const std::map<std::string, int> joint_body = model.CoordinateJoints();
  const std::map<int, std::pair<int, double>> partner = SagittalMirrorOf(periodic, model).partner;
  for (const auto& [joint, b] : joint_body) {
    const Body& body = model.bodies[b];
    int from = b;
    double sign = 1.0;
    if (const auto it = partner.find(b); it != partner.end()) {
      from = it->second.first;
      sign = it->second.second;
    }
    const Body& source = model.bodies[from];
    acc.Add(kPeriodicQ, std::abs(last.q[body.idx_q] - sign * first.q[source.idx_q]), k, "",
            prefix + "q[" + joint + "]");
    acc.Add(kPeriodicV, std::abs(last.v[body.idx_v] - sign * first.v[source.idx_v]), k, "",
            prefix + "v[" + joint + "]");
  }
  // A mirror of a model that is not mirror symmetric relates r' alone (the planner leaves the
  // r and L rows out: MirrorAsymmetryNote).
  const std::string asymmetry = MirrorAsymmetryNote(periodic, model);
  if (!asymmetry.empty()) not_checked->push_back(asymmetry);
  const Eigen::Vector3d L_sign(s, 1.0, s);
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    acc.Add(kPeriodicV, std::abs(last.com_velocity[a] - m[a] * first.com_velocity[a]), k, "",
            prefix + "com_velocity[" + axis + "]");
    if (!asymmetry.empty()) continue;
    acc.Add(kPeriodicQ, std::abs(last.com[a] - (m[a] * first.com[a] + periodic.stride[a])), k, "",
            prefix + "com[" + axis + "]");
    acc.Add(kPeriodicL, std::abs(last.angular_momentum[a] - L_sign[a] * first.angular_momentum[a]),
            k, "", prefix + "angular_momentum[" + axis + "]");
  }
}

}  // namespace

const ResidualCategory* PlanCheckReport::worst() const {
  const ResidualCategory* out = nullptr;
  for (const ResidualCategory& c : categories) {
    if (c.rows > 0 && (out == nullptr || !(c.scaled() <= out->scaled()))) out = &c;
  }
  return out;
}

const ResidualCategory& PlanCheckReport::at(const std::string& name) const {
  for (const ResidualCategory& c : categories) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no residual category named '" + name + "'");
}

bool PlanCheckReport::ok() const {
  for (const ResidualCategory& c : categories) {
    if (!(c.scaled() <= tolerance)) return false;
  }
  return true;
}

PlanCheckReport CheckPlan(const Plan& plan, const Model& model, const PlanCheckOptions& options) {
  if (!(options.tolerance > 0.0)) {
    throw std::invalid_argument("PlanCheckOptions::tolerance must be > 0");
  }
  std::vector<int> frame_index;
  CheckFits(plan, model, frame_index);
  const double mass = model.total_mass;
  const Eigen::Vector3d g = model.gravity_W;
  PlanCheckReport report;
  report.tolerance = options.tolerance;
  report.weight = mass * g.norm();
  if (!(report.weight > 0.0)) {
    throw std::runtime_error("model '" + model.name + "' has no weight (mass " +
                             std::to_string(mass) + " kg); cannot check dynamics");
  }
  Accumulator acc(report.weight, options.tolerance, plan.num_knots());
  std::vector<std::pair<std::string, std::string>> pair_names;
  for (const PlanCollisionPair& pair : plan.collision_pairs) {
    pair_names.emplace_back(pair.geometry_a, pair.geometry_b);
  }
  const CollisionDistances collisions(model, pair_names, "collision_pairs");
  KinematicsData data(model);
  Eigen::VectorXd q_pred(model.nq), dq(model.nv);
  KinematicsData data_between(model);
  Eigen::VectorXd q_between(model.nq);
  const int iq = model.bodies[0].idx_q;

  for (int k = 0; k < plan.num_knots(); ++k) {
    const PlanKnot& knot = plan.knots[k];
    ForwardKinematics(model, data, knot.q);
    CentroidalMomentumMatrix(model, data);

    // Centroidal dynamics at the knot.
    Eigen::Vector3d force_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment_sum = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
      const PlanContactState& s = knot.contacts[j];
      force_sum += s.force_W;
      moment_sum += (Mean(s.points_W) - knot.com).cross(s.force_W) + s.torque_W;
    }
    acc.Add(kNewton, MaxAbs(mass * knot.com_acceleration - force_sum - mass * g), k);
    acc.Add(kEuler, MaxAbs(knot.angular_momentum_rate - moment_sum), k);
    acc.Add(kCom, MaxAbs(knot.com - data.p_WCm), k);
    const Eigen::Vector3d L_model = data.A.bottomRows<3>() * knot.v;
    acc.Add(kAngularMomentum, MaxAbs(knot.angular_momentum - L_model), k);

    // Integration rules (backward Euler on q and L, trapezoidal r, Euler r').
    if (k > 0) {
      const PlanKnot& prev = plan.knots[k - 1];
      const double h = knot.h;
      Integrate(model, prev.q, knot.v, h, q_pred);
      Difference(model, q_pred, knot.q, dq);
      int worst = 0;
      dq.cwiseAbs().maxCoeff(&worst);
      acc.Add(kIntegrationQ, std::abs(dq[worst]), k, "", plan.v_names[worst]);
      acc.Add(
          kIntegrationL,
          MaxAbs(knot.angular_momentum - prev.angular_momentum - knot.angular_momentum_rate * h),
          k);
      acc.Add(kIntegrationR,
              MaxAbs(knot.com - prev.com - 0.5 * h * (knot.com_velocity + prev.com_velocity)), k);
      acc.Add(kIntegrationRDot,
              MaxAbs(knot.com_velocity - prev.com_velocity - knot.com_acceleration * h), k);
      const PlanTimeBounds& b = plan.time_bounds;
      acc.Add(kTimeStep, std::max({0.0, b.h_min - h, h - b.h_max}), k);
    }

    // Contacts.
    for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
      const ContactModel& contact = plan.contacts[j];
      const PlanContactState& s = knot.contacts[j];
      const std::string& name = contact.name;
      const Eigen::Isometry3d X_WF = FramePose(model, data, frame_index[j]);
      for (std::size_t i = 0; i < s.points_W.size(); ++i) {
        acc.Add(kContactPoint, MaxAbs(s.points_W[i] - X_WF * contact.points_on_frame[i]), k, name,
                PointName(i));
      }
      const Eigen::Vector3d c = Mean(s.points_W);
      const bool loaded_contact = contact.free_schedule || s.active;
      if (loaded_contact && contact.kind != ContactModel::Kind::kGrasp) {
        acc.Add(kFrictionCone,
                FrictionConeViolation(contact.cone, SurfaceNormal(contact.surface, c), s.force_W),
                k, name);
      }
      if (loaded_contact) {
        if (contact.kind == ContactModel::Kind::kPoint) {
          acc.Add(kContactTorque, MaxAbs(s.torque_W), k, name);
        } else if (contact.kind == ContactModel::Kind::kGrasp) {
          acc.Add(kGraspForce, std::max(0.0, s.force_W.norm() - contact.grasp.force_max), k, name);
          const Eigen::Vector3d tau_F = X_WF.linear().transpose() * s.torque_W;
          acc.Add(kContactTorque,
                  std::max(0.0, (tau_F.cwiseAbs() - contact.grasp.torque_max).maxCoeff()), k, name);
        } else {
          const Eigen::Vector3d n = contact.surface.normal;
          const double F_n = n.dot(s.force_W);
          if (contact.cone.torsion) {
            acc.Add(kTorsion,
                    std::max(0.0, std::abs(n.dot(s.torque_W)) - *contact.cone.torsion * F_n), k,
                    name);
          }
          if (F_n > 0.0) {
            Eigen::Vector3d t1, t2;
            PlaneTangentBasis(n, t1, t2);
            std::vector<Eigen::Vector2d> hull;
            for (const Eigen::Vector3d& p : s.points_W) {
              hull.emplace_back(t1.dot(p - c), t2.dot(p - c));
            }
            const Eigen::Vector3d d = n.cross(s.torque_W) / F_n;
            acc.Add(kCenterOfPressure,
                    DistanceToConvexHull2d(hull, Eigen::Vector2d(t1.dot(d), t2.dot(d))), k, name);
          } else {
            // No normal force: no tangential torque either (|n x tau| / weight, in m).
            acc.Add(kCenterOfPressure, n.cross(s.torque_W).norm() / report.weight, k, name);
          }
        }
      }
      if (contact.free_schedule) {
        const double F_n = NormalForce(contact, c, s.force_W);
        const double loaded = std::max(F_n, 0.0);
        double gap_min = std::numeric_limits<double>::infinity();
        double region = 0.0;
        for (std::size_t i = 0; i < s.points_W.size(); ++i) {
          const double gap = SurfaceGap(contact.surface, s.points_W[i]);
          gap_min = std::min(gap_min, gap);
          region = std::max(region, SurfaceRegionViolation(contact.surface, s.points_W[i]));
          acc.Add(kPenetration, std::max(0.0, -gap), k, name, PointName(i));
        }
        const double eps = contact.complementarity_eps;
        acc.Add(kComplementarity, std::max(0.0, std::max(gap_min, 0.0) * loaded - eps), k, name,
                "gap F_n");
        acc.Add(kComplementarity, std::max(0.0, region * loaded - eps), k, name, "region F_n");
        if (k > 0) {
          const PlanContactState& before = plan.knots[k - 1].contacts[j];
          const double F_n_before =
              std::max(0.0, NormalForce(contact, Mean(before.points_W), before.force_W));
          const Eigen::Vector3d n = SurfaceNormal(contact.surface, c);
          double slip = 0.0;
          for (std::size_t i = 0; i < s.points_W.size(); ++i) {
            const Eigen::Vector3d d = s.points_W[i] - before.points_W[i];
            slip = std::max(slip, (d - n.dot(d) * n).norm());
          }
          acc.Add(kComplementarity, std::max(0.0, slip * std::min(loaded, F_n_before) - eps), k,
                  name, "slip F_n");
        }
      } else if (s.active) {
        for (std::size_t i = 0; i < s.points_W.size(); ++i) {
          acc.Add(kOnSurface,
                  std::max(std::abs(SurfaceGap(contact.surface, s.points_W[i])),
                           SurfaceRegionViolation(contact.surface, s.points_W[i])),
                  k, name, PointName(i));
          if (k > 0 && plan.knots[k - 1].contacts[j].active) {
            acc.Add(kNoSlip, MaxAbs(s.points_W[i] - plan.knots[k - 1].contacts[j].points_W[i]), k,
                    name, PointName(i));
          }
        }
      } else {
        acc.Add(kInactiveForce, MaxAbs(s.force_W), k, name);
        acc.Add(kInactiveTorque, MaxAbs(s.torque_W), k, name);
        if (contact.clearance) {
          for (std::size_t i = 0; i < s.points_W.size(); ++i) {
            acc.Add(kClearance,
                    std::max(0.0, *contact.clearance - SurfaceGap(contact.surface, s.points_W[i])),
                    k, name, PointName(i));
          }
        }
      }
    }

    // Configuration validity.
    for (const Body& body : model.bodies) {
      if (body.joint_type != JointType::kRevolute && body.joint_type != JointType::kPrismatic) {
        continue;
      }
      const double x = knot.q[body.idx_q];
      acc.Add(kJointLimits, std::max({0.0, body.limits.lower - x, x - body.limits.upper}), k, "",
              body.joint_name);
    }
    acc.Add(kQuaternionNorm, std::abs(knot.q.segment<4>(iq + 3).norm() - 1.0), k);

    for (std::size_t i = 0; i < plan.collision_pairs.size(); ++i) {
      const PlanCollisionPair& pair = plan.collision_pairs[i];
      if (!collisions.supported(static_cast<int>(i))) continue;
      const double d = collisions.Distance(data, static_cast<int>(i));
      acc.Add(kCollision, std::max(0.0, pair.min_distance - std::max(d, 0.0)), k, "",
              pair.geometry_a + " / " + pair.geometry_b + (d < 0.0 ? " overlapping" : ""));
    }
    // Between knots k-1 and k: the postures q[k-1] (+) alpha h[k] v[k] (Integrate).
    for (std::size_t i = 0; k > 0 && i < plan.collision_pairs.size(); ++i) {
      const PlanCollisionPair& pair = plan.collision_pairs[i];
      if (!collisions.supported(static_cast<int>(i))) continue;
      for (const double alpha : pair.between_knots) {
        Integrate(model, plan.knots[k - 1].q, knot.v, alpha * knot.h, q_between);
        ForwardKinematics(model, data_between, q_between);
        const double d = collisions.Distance(data_between, static_cast<int>(i));
        acc.Add(kCollisionBetweenKnots, std::max(0.0, pair.min_distance - std::max(d, 0.0)), k, "",
                pair.geometry_a + " / " + pair.geometry_b + " at alpha " +
                    std::to_string(alpha).substr(0, 4) + (d < 0.0 ? " overlapping" : ""));
      }
    }
  }
  const PlanTimeBounds& b = plan.time_bounds;
  const double duration = plan.duration();
  acc.Add(kDuration, std::max({0.0, b.duration_min - duration, duration - b.duration_max}),
          plan.num_knots() - 1);

  std::vector<std::string> periodic_not_checked;
  if (plan.periodicity.enabled) {
    CheckPeriodicity(plan, plan.periodicity, model, acc, &periodic_not_checked);
  }
  for (const PlanPeriodicity& periodic : plan.periodic_constraints) {
    CheckPeriodicity(plan, periodic, model, acc, &periodic_not_checked);
  }
  report.categories = acc.Take();
  report.knot_worst = acc.knot_worst();
  if (plan.collision_pairs.empty()) {
    report.not_checked.push_back("collision distances: the plan lists no collision pairs");
  }
  for (std::size_t i = 0; i < plan.collision_pairs.size(); ++i) {
    if (!collisions.supported(static_cast<int>(i))) {
      report.not_checked.push_back("collision_pairs[" + std::to_string(i) + "] (" +
                                   plan.collision_pairs[i].geometry_a + " / " +
                                   plan.collision_pairs[i].geometry_b +
                                   "): a mesh geometry; only primitives are measured");
    }
  }
  if (!plan.periodicity.enabled && plan.version < 3) {
    report.not_checked.push_back(
        "periodicity and mirror symmetry: plans before format version 3 do not record them");
  }
  if (plan.version == 3) {
    report.not_checked.push_back(
        "periodic entries under the spec's constraints: format version 3 does not record them");
  }
  report.not_checked.insert(report.not_checked.end(), periodic_not_checked.begin(),
                            periodic_not_checked.end());
  std::string unbounded;
  for (const ContactModel& contact : plan.contacts) {
    if (contact.kind == ContactModel::Kind::kSurface && !contact.cone.torsion)
      unbounded += (unbounded.empty() ? "" : ", ") + contact.name;
  }
  if (!unbounded.empty()) {
    report.not_checked.push_back("surface contacts without friction.torsion (" + unbounded +
                                 "): the torque about the normal is not bounded");
  }
  return report;
}

}  // namespace wbp
