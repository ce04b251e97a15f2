#include "planning/ik_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "constraints/spec_reader.h"
#include "constraints/time_span.h"
#include "core/kinematics/kinematics.h"
#include "core/model/rpy.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = M_PI / 180.0;

struct Reader {
  const IkSpec& spec;
  const YAML::Node& entry;

  SpecError Error(const YAML::Node& node, const std::string& field,
                  const std::string& message) const {
    const YAML::Node& at = node.IsDefined() ? node : entry;
    return SpecError(spec.file, at.Mark().line + 1, field, message);
  }
  double Number(const YAML::Node& node, const std::string& field) const {
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      throw Error(node, field, "expected a number");
    }
  }
  Eigen::Vector3d Vector(const std::string& key, const Eigen::Vector3d& fallback) const {
    const YAML::Node node = entry[key];
    if (!node || node.IsNull()) return fallback;
    if (!node.IsSequence() || node.size() != 3) throw Error(node, key, "expected [x, y, z]");
    return Eigen::Vector3d(Number(node[0], key), Number(node[1], key), Number(node[2], key));
  }
  double Scalar(const std::string& key, double fallback) const {
    const YAML::Node node = entry[key];
    return node && !node.IsNull() ? Number(node, key) : fallback;
  }
  int Frame(const YAML::Node& node, const std::string& field) const {
    if (!node || !node.IsScalar()) throw Error(node, field, "expected a frame name");
    const auto index = spec.model->FindFrame(node.Scalar());
    if (!index) throw Error(node, field, "unknown frame '" + node.Scalar() + "'");
    return *index;
  }
  // -1 for world.
  int FrameOrWorld(const std::string& key) const {
    const YAML::Node node = entry[key];
    if (!node || node.IsNull() || node.Scalar() == "world") return -1;
    return Frame(node, key);
  }
  // Bounds of 3 rows; null / absent entries are infinite.
  void Bounds(Eigen::Vector3d& lower, Eigen::Vector3d& upper) const {
    lower.setConstant(-kInf);
    upper.setConstant(kInf);
    for (const char* key : {"lower", "upper"}) {
      const YAML::Node node = entry[key];
      if (!node || node.IsNull()) continue;
      Eigen::Vector3d& out = std::string(key) == "lower" ? lower : upper;
      if (node.IsScalar()) {
        out.setConstant(Number(node, key));
        continue;
      }
      for (int i = 0; i < 3 && i < static_cast<int>(node.size()); ++i) {
        if (!node[i].IsNull()) out[i] = Number(node[i], key);
      }
    }
  }
  std::vector<Eigen::Vector3d> Points(const std::string& key) const {
    const YAML::Node node = entry[key];
    if (!node || node.IsNull()) return {Eigen::Vector3d::Zero()};
    std::vector<Eigen::Vector3d> points;
    for (const YAML::Node& p : node) {
      points.emplace_back(Number(p[0], key), Number(p[1], key), Number(p[2], key));
    }
    return points;
  }
};

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The target rotation of an entry (rpy_deg or quaternion_wxyz; identity if neither).
Eigen::Matrix3d TargetRotation(const Reader& r) {
  Eigen::Matrix3d R_target = Eigen::Matrix3d::Identity();
  if (r.entry["rpy_deg"]) R_target = RotationFromRpy(r.Vector("rpy_deg", {0, 0, 0}) * kDeg);
  if (const YAML::Node w = r.entry["quaternion_wxyz"]) {
    R_target =
        Eigen::Quaterniond(r.Number(w[0], "quaternion_wxyz"), r.Number(w[1], "quaternion_wxyz"),
                           r.Number(w[2], "quaternion_wxyz"), r.Number(w[3], "quaternion_wxyz"))
            .normalized()
            .toRotationMatrix();
  }
  return R_target;
}

// Excess of value over [lower, upper] (0 inside).
double Excess(double value, double lower, double upper) {
  return std::max({0.0, lower - value, value - upper});
}

std::string Axis(int i) { return i == 0 ? "x" : (i == 1 ? "y" : "z"); }

// Distance of point p outside the convex polygon `hull` (counter-clockwise), 0 inside.
double OutsideDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.size() == 1) return (p - hull[0]).norm();
  bool inside = hull.size() >= 3;
  double nearest = kInf;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const double cross = e.x() * (p - a).y() - e.y() * (p - a).x();
    if (cross < 0.0) inside = false;
    const double t = std::clamp(e.dot(p - a) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * e - p).norm());
  }
  return inside ? 0.0 : nearest;
}

// Andrew's monotone chain, counter-clockwise.
std::vector<Eigen::Vector2d> Hull2d(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// True if the entry's knots/time span (constraints/time_span.h, the registry's reading of it)
// includes the sample.
bool InSpan(const YAML::Node& entry, const IkSpec& spec, int sample) {
  const SpecContext context = spec.context();
  const SpecReader reader(entry, context);
  const TimeSpan span = ReadTimeSpan(reader);
  const double time = span.kind == TimeSpan::Kind::kTime ? spec.samples.at(sample) : 0.0;
  return span.Includes(sample, time);
}

EntryCheck CheckCollision(const Reader& r, const Eigen::VectorXd& q, EntryCheck check) {
  // The pair set and shapes come from the spec entry itself (built through the registry);
  // only exact FCL distances are used, not the constraint's penalty values.
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  Problem scratch;
  const BlockId q_block = scratch.AddVariableBlock(VariableBlock::Free("q", r.spec.model->nq, q));
  auto kinematics = std::make_shared<PostureKinematics>(r.spec.model);
  kinematics->UpdateFromConfiguration(q);
  scratch.AddSharedComputation(kinematics, {q_block});
  const KnotSet postures = KnotSet::Postures({q_block});
  YAML::Node entry = YAML::Clone(r.entry);
  entry.remove("knots");
  entry.remove("time");
  registry.Build(entry, r.spec.context(), postures, scratch);
  const double min_distance = r.Scalar("min_distance", 0.01);
  check.checked = true;
  for (const auto& binding : scratch.constraints()) {
    const auto* collision =
        dynamic_cast<const CollisionAvoidanceConstraint*>(binding.constraint.get());
    if (!collision) continue;
    const std::vector<double> d = collision->PairDistances(kinematics->data());
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double violation = std::max(0.0, min_distance - d[i]);
      if (violation > check.violation || (i == 0 && check.detail.empty())) {
        check.violation = std::max(check.violation, violation);
        std::ostringstream detail;
        detail << collision->PairName(static_cast<int>(i)) << " at " << d[i] << " m";
        check.detail = detail.str();
      }
    }
  }
  return check;
}

}  // namespace

double PostureCheck::worst() const {
  double worst = std::max(quaternion_norm_error, joint_limit_violation);
  for (const EntryCheck& e : entries) worst = std::max(worst, e.checked ? e.violation : 0.0);
  return worst;
}

bool PostureCheck::ok(double tolerance) const {
  for (const EntryCheck& e : entries) {
    if (!e.checked) return false;
  }
  return worst() <= tolerance;
}

PostureCheck CheckIkPosture(const IkSpec& spec, const Eigen::VectorXd& q_raw, int sample) {
  const Model& model = *spec.model;
  PostureCheck out;
  Eigen::VectorXd q = q_raw;
  if (model.floating_base) {
    out.quaternion_norm_error = std::abs(q.segment<4>(3).norm() - 1.0);
    q.segment<4>(3).normalize();
  }
  for (const Body& body : model.bodies) {
    if (body.idx_q < 0 || body.joint_type == JointType::kFloating || !spec.joint_limits) continue;
    out.joint_limit_violation = std::max(
        out.joint_limit_violation, Excess(q[body.idx_q], body.limits.lower, body.limits.upper));
  }
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  CenterOfMass(model, data);

  if (!spec.constraints) return out;
  for (const YAML::Node& entry : spec.constraints) {
    if (!InSpan(entry, spec, sample)) continue;
    const Reader r{spec, entry};
    EntryCheck check;
    check.type = entry["type"] ? entry["type"].Scalar() : "";
    check.name = entry["name"] ? entry["name"].Scalar() : check.type;
    std::ostringstream detail;
    if (check.type == "position") {
      const int frame = r.Frame(entry["frame"], "frame");
      const int relative = r.FrameOrWorld("relative_to");
      Eigen::Vector3d lower, upper;
      r.Bounds(lower, upper);
      for (const Eigen::Vector3d& p_FP : r.Points("points")) {
        Eigen::Vector3d p = FramePose(model, data, frame) * p_FP;
        if (relative >= 0) p = FramePose(model, data, relative).inverse() * p;
        for (int i = 0; i < 3; ++i) {
          const double e = Excess(p[i], lower[i], upper[i]);
          if (e >= check.violation) {
            check.violation = e;
            detail.str("");
            detail << Axis(i) << " = " << p[i];
          }
        }
      }
      check.checked = true;
    } else if (check.type == "orientation") {
      const int frame = r.Frame(entry["frame"], "frame");
      const int relative = r.FrameOrWorld("relative_to");
      const Eigen::Matrix3d R_target = TargetRotation(r);
      const Eigen::Matrix3d R_WT =
          relative >= 0 ? Eigen::Matrix3d(FramePose(model, data, relative).linear() * R_target)
                        : R_target;
      const Eigen::AngleAxisd error(R_WT.transpose() * FramePose(model, data, frame).linear());
      const double tolerance = r.Scalar("tolerance_deg", 0.0) * kDeg;
      check.violation = std::max(0.0, error.angle() - tolerance);
      detail << "angle " << error.angle() / kDeg << " deg";
      check.checked = true;
    } else if (check.type == "gaze_target" || check.type == "gaze_direction") {
      const int frame = r.Frame(entry["frame"], "frame");
      const Eigen::Vector3d a_W = FramePose(model, data, frame).linear() *
                                  r.Vector("axis", Eigen::Vector3d::UnitZ()).normalized();
      Eigen::Vector3d direction;
      if (check.type == "gaze_target") {
        const Eigen::Vector3d p_WO = FramePose(model, data, frame) * r.Vector("origin", {0, 0, 0});
        direction = r.Vector("target", {0, 0, 0}) - p_WO;
      } else {
        direction = r.Vector("target_direction", {0, 0, 1});
      }
      const double angle = Angle(a_W, direction);
      check.violation = std::max(0.0, angle - r.Scalar("half_angle_deg", 0.0) * kDeg);
      detail << "angle " << angle / kDeg << " deg";
      check.checked = true;
    } else if (check.type == "com") {
      Eigen::Vector3d lower, upper;
      r.Bounds(lower, upper);
      for (int i = 0; i < 3; ++i) {
        check.violation = std::max(check.violation, Excess(data.p_WCm[i], lower[i], upper[i]));
      }
      detail << "CoM " << data.p_WCm.transpose();
      check.checked = true;
    } else if (check.type == "quasi_static") {
      std::vector<Eigen::Vector2d> contacts;
      for (const YAML::Node& c : entry["contacts"]) {
        if (c.IsScalar()) {
          contacts.push_back(
              FramePose(model, data, r.Frame(c, "contacts")).translation().head<2>());
          continue;
        }
        const int frame = r.Frame(c["frame"], "contacts.frame");
        const YAML::Node points = c["points"];
        if (!points) contacts.push_back(FramePose(model, data, frame).translation().head<2>());
        for (const YAML::Node& p : points) {
          const Eigen::Vector3d p_FC(r.Number(p[0], "points"), r.Number(p[1], "points"),
                                     r.Number(p[2], "points"));
          contacts.push_back((FramePose(model, data, frame) * p_FC).head<2>());
        }
      }
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& c : contacts) centroid += c;
      centroid /= static_cast<double>(contacts.size());
      const double shrink = r.Scalar("shrink_factor", 0.9);
      for (Eigen::Vector2d& c : contacts) c = centroid + shrink * (c - centroid);
      check.violation = OutsideDistance(Hull2d(contacts), data.p_WCm.head<2>());
      detail << "CoM xy " << data.p_WCm.head<2>().transpose();
      check.checked = true;
    } else if (check.type == "frame_pose") {
      const int frame = r.Frame(entry["frame"], "frame");
      const int relative = r.FrameOrWorld("relative_to");
      const Eigen::Vector3d p_FP = r.Vector("point", {0, 0, 0});
      const Eigen::Vector3d target = r.Vector("position", {0, 0, 0});
      Eigen::Vector3d tolerance = Eigen::Vector3d::Zero();
      if (const YAML::Node t = entry["position_tolerance"]) {
        tolerance = t.IsScalar() ? Eigen::Vector3d::Constant(r.Number(t, "position_tolerance"))
                                 : r.Vector("position_tolerance", {0, 0, 0});
      }
      const Eigen::Isometry3d X_WR =
          relative >= 0 ? FramePose(model, data, relative) : Eigen::Isometry3d::Identity();
      const Eigen::Vector3d p = X_WR.inverse() * (FramePose(model, data, frame) * p_FP);
      for (int i = 0; i < 3; ++i) {
        const double e = Excess(p[i] - target[i], -tolerance[i], tolerance[i]);
        if (e > check.violation) {
          check.violation = e;
          detail.str("");
          detail << Axis(i) << " = " << p[i] << " (target " << target[i] << ")";
        }
      }
      const Eigen::Matrix3d R_WT = X_WR.linear() * TargetRotation(r);
      const Eigen::AngleAxisd error(R_WT.transpose() * FramePose(model, data, frame).linear());
      const double angle_excess =
          std::max(0.0, error.angle() - r.Scalar("orientation_tolerance_deg", 0.0) * kDeg);
      if (angle_excess > check.violation) {
        check.violation = angle_excess;
        detail.str("");
        detail << "angle " << error.angle() / kDeg << " deg";
      }
      if (detail.str().empty())
        detail << "p " << p.transpose() << ", angle " << error.angle() << " rad";
      check.checked = true;
    } else if (check.type == "point_distance") {
      const Eigen::Vector3d p_WP = FramePose(model, data, r.Frame(entry["frame_a"], "frame_a")) *
                                   r.Vector("point_a", {0, 0, 0});
      const Eigen::Vector3d p_WQ = FramePose(model, data, r.Frame(entry["frame_b"], "frame_b")) *
                                   r.Vector("point_b", {0, 0, 0});
      const double distance = (p_WQ - p_WP).norm();
      check.violation = Excess(distance, r.Scalar("lower", 0.0), r.Scalar("upper", kInf));
      detail << "distance " << distance << " m";
      check.checked = true;
    } else if (check.type == "posture") {
      for (const char* key : {"joints", "joints_deg"}) {
        const double unit = std::string(key) == "joints_deg" ? kDeg : 1.0;
        const YAML::Node joints = entry[key];
        if (!joints || !joints.IsMap()) continue;
        for (const auto& item : joints) {
          const auto body = model.FindJoint(item.first.Scalar());
          if (!body) throw r.Error(item.first, key, "unknown joint '" + item.first.Scalar() + "'");
          const Body& b = model.bodies[*body];
          const YAML::Node range = item.second;
          const double lower =
              range[0] && !range[0].IsNull() ? r.Number(range[0], key) * unit : b.limits.lower;
          const double upper =
              range[1] && !range[1].IsNull() ? r.Number(range[1], key) * unit : b.limits.upper;
          const double e =
              Excess(q[b.idx_q], std::max(lower, b.limits.lower), std::min(upper, b.limits.upper));
          if (e > check.violation) {
            check.violation = e;
            detail.str("");
            detail << b.joint_name << " = " << q[b.idx_q];
          }
        }
      }
      check.checked = true;
    } else if (check.type == "collision_avoidance") {
      check = CheckCollision(r, q, check);
    } else if (check.type == "joint_limits") {
      check.checked = true;  // the model's limits, checked below for every posture
      for (const Body& body : model.bodies) {
        if (body.idx_q < 0 || body.joint_type == JointType::kFloating) continue;
        check.violation =
            std::max(check.violation, Excess(q[body.idx_q], body.limits.lower, body.limits.upper));
      }
    } else {
      detail << "type '" << check.type << "' is not checked independently";
    }
    if (check.detail.empty()) check.detail = detail.str();
    out.entries.push_back(check);
  }
  return out;
}

}  // namespace wbp
