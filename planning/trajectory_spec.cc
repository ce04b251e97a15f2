#include "planning/trajectory_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "constraints/spec_error.h"
#include "core/model/urdf_loader.h"
#include "planning/ik_problem.h"
#include "planning/spec_fields.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

std::string Index(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

std::vector<Eigen::Vector3d> Points(const SpecFields& f, const YAML::Node& node,
                                    const std::string& field, std::size_t min_count) {
  if (!node.IsSequence() || node.size() < min_count) {
    throw f.Error(node, field,
                  "expected a list of at least " + std::to_string(min_count) + " [x, y, z] points");
  }
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < node.size(); ++i)
    points.push_back(f.Vector<3>(node[i], Index(field, i)));
  return points;
}

Eigen::Vector3d UnitVector(const SpecFields& f, const YAML::Node& node, const std::string& field) {
  const Eigen::Vector3d v = f.Vector<3>(node, field);
  if (v.norm() < 1e-9) throw f.Error(node, field, "expected a non-zero direction");
  return v.normalized();
}

ContactSurface Surface(const SpecFields& f, const YAML::Node& node, const std::string& field) {
  if (!node || !node.IsMap()) {
    throw f.Error(node, field,
                  "expected {type: plane, point: [x, y, z], normal: [x, y, z]} or {type: bar, "
                  "end_a: [..], end_b: [..], radius: r}");
  }
  ContactSurface surface;
  const std::string type = node["type"] ? f.String(node["type"], field + ".type") : "plane";
  if (type == "plane") {
    f.CheckKeys(node, {"type", "point", "normal", "region"}, field);
    if (node["point"]) surface.point = f.Vector<3>(node["point"], field + ".point");
    if (node["normal"]) surface.normal = UnitVector(f, node["normal"], field + ".normal");
    if (node["region"]) {
      surface.region = Points(f, node["region"], field + ".region", 3);
      for (std::size_t i = 0; i < surface.region.size(); ++i) {
        const double off = surface.normal.dot(surface.region[i] - surface.point);
        if (std::abs(off) > 1e-6) {
          throw f.Error(node["region"][i], Index(field + ".region", i),
                        "region vertex is " + std::to_string(off) + " m off the plane");
        }
      }
    }
  } else if (type == "bar") {
    f.CheckKeys(node, {"type", "end_a", "end_b", "radius"}, field);
    surface.type = ContactSurface::Type::kBar;
    if (!node["end_a"] || !node["end_b"]) {
      throw f.Error(node, field, "a bar needs end_a and end_b (m, world)");
    }
    surface.end_a = f.Vector<3>(node["end_a"], field + ".end_a");
    surface.end_b = f.Vector<3>(node["end_b"], field + ".end_b");
    if ((surface.end_b - surface.end_a).norm() < 1e-6) {
      throw f.Error(node, field, "end_a and end_b must differ");
    }
    if (node["radius"]) surface.radius = f.NonNegative(node["radius"], field + ".radius");
  } else {
    throw f.Error(node["type"], field + ".type", "expected 'plane' or 'bar', got '" + type + "'");
  }
  return surface;
}

// `schedule`: "always", "free", or a list of inclusive knot spans [first, last].
void Schedule(const SpecFields& f, const YAML::Node& node, const std::string& field, int n,
              ContactModel& contact) {
  contact.schedule.assign(n, false);
  if (!node || (node.IsScalar() && node.Scalar() == "always")) {
    contact.schedule.assign(n, true);
    return;
  }
  if (node.IsScalar() && node.Scalar() == "free") {
    contact.free_schedule = true;
    contact.schedule.clear();
    return;
  }
  if (!node.IsSequence()) {
    throw f.Error(node, field, "expected 'always', 'free' or a list of knot spans [first, last]");
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node span = node[i];
    if (!span.IsSequence() || span.size() != 2) {
      throw f.Error(span, Index(field, i), "expected a knot span [first, last]");
    }
    const double a = f.Double(span[0], Index(field, i) + "[0]");
    const double b = f.Double(span[1], Index(field, i) + "[1]");
    if (a != std::floor(a) || b != std::floor(b) || a < 0 || b < a || b > n - 1) {
      throw f.Error(span, Index(field, i),
                    "expected integer knots 0 <= first <= last <= " + std::to_string(n - 1));
    }
    for (int k = static_cast<int>(a); k <= static_cast<int>(b); ++k) contact.schedule[k] = true;
  }
}

ContactModel Contact(const SpecFields& f, const YAML::Node& node, const std::string& field,
                     const Model& model, int n) {
  if (!node.IsMap()) throw f.Error(node, field, "expected a contact map {name, frame, ...}");
  f.CheckKeys(node,
              {"name", "frame", "points", "kind", "surface", "friction", "grasp", "schedule",
               "clearance", "complementarity_eps"},
              field);
  ContactModel c;
  if (!node["name"]) throw f.Error(node, field + ".name", "missing");
  c.name = f.String(node["name"], field + ".name");
  if (c.name.find_first_of("/@ ") != std::string::npos) {
    throw f.Error(node["name"], field + ".name", "must not contain '/', '@' or spaces");
  }
  if (!node["frame"]) throw f.Error(node, field + ".frame", "missing (the contact's frame)");
  c.frame = f.String(node["frame"], field + ".frame");
  try {
    model.GetFrame(c.frame);
  } catch (const std::exception& e) {
    throw f.Error(node["frame"], field + ".frame", e.what());
  }
  c.points_on_frame = node["points"] ? Points(f, node["points"], field + ".points", 1)
                                     : std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero()};
  const std::string kind = node["kind"] ? f.String(node["kind"], field + ".kind") : "point";
  if (kind == "point") {
    c.kind = ContactModel::Kind::kPoint;
    if (c.points_on_frame.size() != 1) {
      throw f.Error(node["points"], field + ".points", "a point contact has exactly one point");
    }
  } else if (kind == "surface") {
    c.kind = ContactModel::Kind::kSurface;
  } else if (kind == "grasp") {
    c.kind = ContactModel::Kind::kGrasp;
  } else {
    throw f.Error(node["kind"], field + ".kind",
                  "expected point, surface or grasp, got '" + kind + "'");
  }
  if (!node["surface"])
    throw f.Error(node, field + ".surface", "missing (what the contact touches)");
  c.surface = Surface(f, node["surface"], field + ".surface");
  if (c.kind != ContactModel::Kind::kGrasp && c.surface.type != ContactSurface::Type::kPlane) {
    throw f.Error(node["surface"], field + ".surface",
                  "a " + kind + " contact needs a plane (bars are for grasps)");
  }
  if (const YAML::Node friction = node["friction"]) {
    if (!friction.IsMap())
      throw f.Error(friction, field + ".friction", "expected {mu, cone, edges, torsion}");
    f.CheckKeys(friction, {"mu", "cone", "edges", "torsion"}, field + ".friction");
    if (friction["mu"]) {
      c.cone.mu = f.Double(friction["mu"], field + ".friction.mu");
      if (!(c.cone.mu > 0)) throw f.Error(friction["mu"], field + ".friction.mu", "must be > 0");
    }
    if (friction["cone"]) {
      const std::string cone = f.String(friction["cone"], field + ".friction.cone");
      if (cone == "exact") {
        c.cone.type = FrictionCone::Type::kExact;
      } else if (cone == "linear") {
        c.cone.type = FrictionCone::Type::kLinear;
      } else {
        throw f.Error(friction["cone"], field + ".friction.cone", "expected exact or linear");
      }
    }
    if (friction["edges"]) {
      c.cone.edges = f.PositiveInt(friction["edges"], field + ".friction.edges");
      if (c.cone.edges < 3)
        throw f.Error(friction["edges"], field + ".friction.edges", "must be >= 3");
    }
    if (friction["torsion"]) {
      if (c.kind != ContactModel::Kind::kSurface) {
        throw f.Error(
            friction["torsion"], field + ".friction.torsion",
            "only a surface contact has a torque to bound (this one is a " + kind + " contact)");
      }
      c.cone.torsion = f.NonNegative(friction["torsion"], field + ".friction.torsion");
    }
  }
  if (const YAML::Node grasp = node["grasp"]) {
    if (c.kind != ContactModel::Kind::kGrasp) {
      throw f.Error(grasp, field + ".grasp", "only a grasp contact has grasp limits");
    }
    f.CheckKeys(grasp, {"force_max", "torque_max"}, field + ".grasp");
    if (grasp["force_max"])
      c.grasp.force_max = f.NonNegative(grasp["force_max"], field + ".grasp.force_max");
    if (grasp["torque_max"])
      c.grasp.torque_max = f.Vector<3>(grasp["torque_max"], field + ".grasp.torque_max");
  }
  if (c.kind == ContactModel::Kind::kGrasp && !(c.grasp.force_max > 0)) {
    throw f.Error(node, field + ".grasp.force_max", "a grasp needs force_max > 0 (N)");
  }
  Schedule(f, node["schedule"], field + ".schedule", n, c);
  if (node["clearance"]) {
    if (c.free_schedule) {
      throw f.Error(node["clearance"], field + ".clearance",
                    "a free schedule has no clearance (complementarity keeps phi >= 0)");
    }
    c.clearance = f.NonNegative(node["clearance"], field + ".clearance");
  }
  if (node["complementarity_eps"]) {
    c.complementarity_eps =
        f.NonNegative(node["complementarity_eps"], field + ".complementarity_eps");
  }
  return c;
}

}  // namespace

SpecContext TrajectorySpec::context() const {
  SpecContext ctx;
  ctx.model = model;
  ctx.file = file;
  ctx.directory = directory;
  return ctx;
}

Eigen::VectorXd TrajectorySpec::NominalAt(double t) const {
  Eigen::VectorXd q = q_nominal;
  q.head<3>() += velocity * t;
  return q;
}

TrajectorySpec LoadTrajectorySpec(const std::string& path) {
  const SpecFileText file = ReadSpecFile(path, "trajectory spec");
  return ParseTrajectorySpec(file.text, path, file.directory);
}

TrajectorySpec ParseTrajectorySpec(const std::string& yaml_text, const std::string& file,
                                   const std::string& directory,
                                   const SpecModelLoader& load_model) {
  const SpecFields f(file, directory);
  YAML::Node root = ParseSpecRoot(yaml_text, file, "a trajectory spec");
  f.CheckKeys(root,
              {"model", "frames", "plugins", "nominal", "knots", "duration", "duration_tolerance",
               "time_step", "velocity", "contacts", "periodic", "cost", "constraints", "solver",
               "complementarity"},
              "");
  TrajectorySpec spec;
  spec.file = file;
  spec.directory = directory;
  spec.yaml_text = yaml_text;

  if (!root["model"]) throw SpecError(file, 1, "model", "missing (path of the URDF)");
  spec.model_path = f.Path(root["model"], "model");
  UrdfLoadOptions load;
  if (root["frames"]) {
    spec.frames_path = f.Path(root["frames"], "frames");
    load.frames_file = spec.frames_path;
  }
  try {
    spec.model = LoadSpecModel(load_model, spec.model_path, load);
  } catch (const std::exception& e) {
    throw f.Error(root["model"], "model", e.what());
  }
  const Model& model = *spec.model;
  if (!model.floating_base) {
    throw f.Error(root["model"], "model", "trajectory planning needs a floating-base model");
  }
  if (root["plugins"]) spec.plugins = f.Plugins(root["plugins"]);
  spec.q_nominal = root["nominal"] ? f.Posture(root["nominal"], "nominal", model, nullptr)
                                   : model.NeutralConfiguration();

  if (!root["knots"]) throw SpecError(file, 1, "knots", "missing (number of knots N >= 2)");
  spec.num_knots = f.PositiveInt(root["knots"], "knots");
  if (spec.num_knots < 2 || spec.num_knots > 10000) {
    throw f.Error(root["knots"], "knots", "expected 2 <= N <= 10000");
  }
  const int n = spec.num_knots;

  const YAML::Node duration = root["duration"];
  if (!duration) throw SpecError(file, 1, "duration", "missing (T in s, or {min, max})");
  if (duration.IsMap()) {
    f.CheckKeys(duration, {"min", "max"}, "duration");
    if (!duration["min"] || !duration["max"]) {
      throw f.Error(duration, "duration", "expected both min and max (s)");
    }
    spec.duration_min = f.Double(duration["min"], "duration.min");
    spec.duration_max = f.Double(duration["max"], "duration.max");
    if (!(spec.duration_min > 0) || spec.duration_max < spec.duration_min) {
      throw f.Error(duration, "duration", "expected 0 < min <= max");
    }
    spec.duration = 0.5 * (spec.duration_min + spec.duration_max);
    if (root["duration_tolerance"]) {
      throw f.Error(root["duration_tolerance"], "duration_tolerance",
                    "only with a scalar duration (min and max are given)");
    }
  } else {
    spec.duration = f.Double(duration, "duration");
    if (!(spec.duration > 0)) throw f.Error(duration, "duration", "must be > 0 (s)");
    double tolerance = 0.0;
    if (root["duration_tolerance"]) {
      tolerance = f.NonNegative(root["duration_tolerance"], "duration_tolerance");
      if (tolerance >= 1.0) {
        throw f.Error(root["duration_tolerance"], "duration_tolerance",
                      "a relative tolerance in [0, 1)");
      }
    }
    spec.duration_min = spec.duration * (1.0 - tolerance);
    spec.duration_max = spec.duration * (1.0 + tolerance);
  }
  spec.h_min = spec.duration / (2.0 * n);
  spec.h_max = 2.0 * spec.duration / n;
  if (const YAML::Node step = root["time_step"]) {
    if (!step.IsMap()) throw f.Error(step, "time_step", "expected {min: s, max: s}");
    f.CheckKeys(step, {"min", "max"}, "time_step");
    if (step["min"]) spec.h_min = f.Double(step["min"], "time_step.min");
    if (step["max"]) spec.h_max = f.Double(step["max"], "time_step.max");
    if (!(spec.h_min > 0) || spec.h_max < spec.h_min) {
      throw f.Error(step, "time_step", "expected 0 < min <= max (an h of 0 is degenerate)");
    }
  }
  if (spec.h_min * (n - 1) > spec.duration_max + 1e-12 ||
      spec.h_max * (n - 1) < spec.duration_min - 1e-12) {
    throw f.Error(root["time_step"] ? root["time_step"] : duration, "time_step",
                  "no time steps in [" + std::to_string(spec.h_min) + ", " +
                      std::to_string(spec.h_max) + "] s give a duration in [" +
                      std::to_string(spec.duration_min) + ", " + std::to_string(spec.duration_max) +
                      "] s over " + std::to_string(n - 1) + " steps");
  }
  if (root["velocity"]) spec.velocity = f.Vector<3>(root["velocity"], "velocity");

  const YAML::Node contacts = root["contacts"];
  if (contacts && !contacts.IsSequence()) {
    throw f.Error(contacts, "contacts", "expected a list of contacts");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; contacts && i < contacts.size(); ++i) {
    ContactModel c = Contact(f, contacts[i], Index("contacts", i), model, n);
    if (!names.insert(c.name).second) {
      throw f.Error(contacts[i]["name"], Index("contacts", i) + ".name",
                    "contact '" + c.name + "' is listed twice");
    }
    spec.contacts.push_back(std::move(c));
  }

  if (const YAML::Node periodic = root["periodic"]) {
    if (!periodic.IsMap())
      throw f.Error(periodic, "periodic", "expected {stride: [..], mirror: ..}");
    f.CheckKeys(periodic, {"stride", "mirror"}, "periodic");
    spec.periodicity.enabled = true;
    if (periodic["stride"])
      spec.periodicity.stride = f.Vector<3>(periodic["stride"], "periodic.stride");
    if (periodic["mirror"]) spec.periodicity.mirror = periodic["mirror"];
  }

  TrajectoryCostWeights& w = spec.cost;
  if (const YAML::Node cost = root["cost"]) {
    if (!cost.IsMap()) throw f.Error(cost, "cost", "expected a map of weights");
    f.CheckKeys(cost, {"posture", "velocity", "com_acceleration", "force", "torque"}, "cost");
    if (const YAML::Node posture = cost["posture"]) {
      if (!posture.IsMap()) throw f.Error(posture, "cost.posture", "expected a map of weights");
      f.CheckKeys(posture, {"base_position", "base_orientation", "joints", "joint_weights"},
                  "cost.posture");
      if (posture["base_position"])
        w.base_position = f.NonNegative(posture["base_position"], "cost.posture.base_position");
      if (posture["base_orientation"]) {
        w.base_orientation =
            f.NonNegative(posture["base_orientation"], "cost.posture.base_orientation");
      }
      if (posture["joints"]) w.joints = f.NonNegative(posture["joints"], "cost.posture.joints");
    }
    if (cost["velocity"]) w.velocity = f.NonNegative(cost["velocity"], "cost.velocity");
    if (cost["com_acceleration"])
      w.com_acceleration = f.NonNegative(cost["com_acceleration"], "cost.com_acceleration");
    if (cost["force"]) w.force = f.NonNegative(cost["force"], "cost.force");
    if (cost["torque"]) w.torque = f.NonNegative(cost["torque"], "cost.torque");
  }
  w.q_weights = IkCost::UniformWeights(model, w.base_position, w.base_orientation, w.joints);
  const YAML::Node posture_cost = root["cost"] ? root["cost"]["posture"] : YAML::Node();
  if (const YAML::Node joint_weights =
          posture_cost ? posture_cost["joint_weights"] : YAML::Node()) {
    if (!joint_weights.IsMap()) {
      throw f.Error(joint_weights, "cost.posture.joint_weights", "expected {joint: weight}");
    }
    for (const auto& item : joint_weights) {
      const std::string name = item.first.Scalar();
      const auto body = model.FindJoint(name);
      if (!body) {
        const std::string mimic = model.MimicJointMessage(name);
        throw f.Error(
            item.first, "cost.posture.joint_weights." + name,
            !mimic.empty() ? mimic : "model '" + model.name + "' has no joint of that name");
      }
      w.q_weights[model.bodies[*body].idx_q] =
          f.NonNegative(item.second, "cost.posture.joint_weights." + name);
    }
  }

  spec.constraints = root["constraints"];
  if (spec.constraints && !spec.constraints.IsSequence() && !spec.constraints.IsNull()) {
    throw f.Error(spec.constraints, "constraints", "expected a list of constraint entries");
  }

  spec.complementarity_eps = {1e-2, 1e-4, 1e-6};
  if (const YAML::Node comp = root["complementarity"]) {
    if (!comp.IsMap()) throw f.Error(comp, "complementarity", "expected {eps: [..]}");
    f.CheckKeys(comp, {"eps"}, "complementarity");
    const YAML::Node eps = comp["eps"];
    if (!eps || !eps.IsSequence() || eps.size() == 0) {
      throw f.Error(eps ? eps : comp, "complementarity.eps",
                    "expected a non-empty list of decreasing eps values (N m)");
    }
    spec.complementarity_eps.clear();
    for (std::size_t i = 0; i < eps.size(); ++i) {
      spec.complementarity_eps.push_back(f.NonNegative(eps[i], Index("complementarity.eps", i)));
    }
  }

  spec.solver_name = kDefaultPlanSolver;
  spec.solver_options.max_iterations = 1000;
  spec.solver_options.max_seconds = 120.0;
  spec.solver_options.feasibility_tolerance = 1e-6;
  if (const YAML::Node solver = root["solver"]) {
    if (solver.IsScalar()) {
      spec.solver_name = f.String(solver, "solver");
    } else {
      if (!solver.IsMap()) throw f.Error(solver, "solver", "expected a name or {name: ..., ...}");
      f.CheckKeys(solver,
                  {"name", "max_iterations", "max_seconds", "tolerance", "optimality_tolerance",
                   "variable_scaling", "jacobian_regularization", "ipopt_linear_solver",
                   "warm_start_newton_iterations"},
                  "solver");
      if (solver["name"]) spec.solver_name = f.String(solver["name"], "solver.name");
      CommonSolverOptions& o = spec.solver_options;
      if (solver["max_iterations"])
        o.max_iterations = f.PositiveInt(solver["max_iterations"], "solver.max_iterations");
      if (solver["max_seconds"])
        o.max_seconds = f.Double(solver["max_seconds"], "solver.max_seconds");
      if (solver["tolerance"])
        o.feasibility_tolerance = f.Double(solver["tolerance"], "solver.tolerance");
      if (solver["optimality_tolerance"]) {
        o.optimality_tolerance =
            f.Double(solver["optimality_tolerance"], "solver.optimality_tolerance");
      }
      if (solver["jacobian_regularization"]) {
        o.jacobian_regularization =
            f.Double(solver["jacobian_regularization"], "solver.jacobian_regularization");
      }
      if (solver["ipopt_linear_solver"]) {
        o.ipopt_linear_solver =
            f.String(solver["ipopt_linear_solver"], "solver.ipopt_linear_solver");
      }
      if (solver["warm_start_newton_iterations"]) {
        o.warm_start_newton_iterations = f.NonNegativeInt(solver["warm_start_newton_iterations"],
                                                          "solver.warm_start_newton_iterations");
      }
      if (solver["variable_scaling"]) {
        spec.variable_scaling = f.Bool(solver["variable_scaling"], "solver.variable_scaling");
      }
      std::string error;
      if (!o.Validate(&error)) throw f.Error(solver, "solver", error);
    }
    f.CheckSolverName(solver, spec.solver_name);
  }
  return spec;
}

}  // namespace wbp
