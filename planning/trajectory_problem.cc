#include "planning/trajectory_problem.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/spec_reader.h"
#include "constraints/time_span.h"
#include "constraints/trajectory/interpolated_posture_constraint.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "planning/close_collision_pairs.h"
#include "planning/file_hash.h"
#include "planning/ik_problem.h"
#include "planning/plan_model.h"
#include "planning/trajectory_cost.h"
#include "planning/trajectory_guess.h"

namespace wbp {
namespace {

namespace roles = trajectory_roles;

YAML::Node Vec(const Eigen::Vector3d& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) node.push_back(v[i]);
  return node;
}

YAML::Node SurfaceNode(const ContactSurface& surface) {
  YAML::Node node;
  if (surface.type == ContactSurface::Type::kPlane) {
    node["type"] = "plane";
    node["point"] = Vec(surface.point);
    node["normal"] = Vec(surface.normal);
    if (!surface.region.empty()) {
      for (const Eigen::Vector3d& p : surface.region) node["region"].push_back(Vec(p));
    }
  } else {
    node["type"] = "bar";
    node["end_a"] = Vec(surface.end_a);
    node["end_b"] = Vec(surface.end_b);
    node["radius"] = surface.radius;
  }
  return node;
}

YAML::Node Entry(const std::string& type, const std::string& name) {
  YAML::Node node;
  node["type"] = type;
  node["name"] = name;
  return node;
}

double Weight(const Model& model) { return model.total_mass * model.gravity_W.norm(); }

bool HasForce(const ContactModel& contact, int k) {
  return contact.free_schedule || contact.schedule[k];
}

// The spec's periodicity as the plan records it (the `periodic` type has validated the joint
// names and signs when the problem was built).
PlanPeriodicity PeriodicityOf(const Eigen::Vector3d& stride, const YAML::Node& mirror) {
  PlanPeriodicity out;
  out.enabled = true;
  out.stride = stride;
  out.mirror = mirror.IsDefined() && !mirror.IsNull();
  if (out.mirror && mirror.IsMap() && mirror["joints"] && mirror["joints"].IsSequence()) {
    for (const YAML::Node& pair : mirror["joints"]) {
      out.joint_pairs.push_back(
          {pair[0].as<std::string>(), pair[1].as<std::string>(), pair[2].as<double>()});
    }
  }
  return out;
}

}  // namespace

std::vector<YAML::Node> PlannerEntries(const TrajectorySpec& spec,
                                       const TrajectoryProblemOptions& options) {
  std::vector<YAML::Node> entries;
  entries.push_back(Entry("centroidal_dynamics", "dynamics"));
  entries.push_back(Entry("momentum", "momentum"));
  entries.push_back(Entry("integration", "integration"));
  YAML::Node duration = Entry("duration", "duration");
  duration["min"] = spec.duration_min;
  duration["max"] = spec.duration_max;
  entries.push_back(duration);
  for (const ContactModel& c : spec.contacts) {
    YAML::Node contact = Entry("contact", "contact_" + c.name);
    contact["contact"] = c.name;
    contact["frame"] = c.frame;
    for (const Eigen::Vector3d& p : c.points_on_frame) contact["points"].push_back(Vec(p));
    contact["surface"] = SurfaceNode(c.surface);
    if (c.clearance) contact["clearance"] = *c.clearance;
    if (c.free_schedule) contact["schedule"] = "free";
    entries.push_back(contact);
    if (c.kind == ContactModel::Kind::kGrasp) {
      YAML::Node grasp = Entry("grasp_limits", "grasp_" + c.name);
      grasp["contact"] = c.name;
      grasp["frame"] = c.frame;
      grasp["force_max"] = c.grasp.force_max;
      grasp["torque_max"] = Vec(c.grasp.torque_max);
      entries.push_back(grasp);
    } else {
      YAML::Node cone = Entry("friction_cone", "friction_" + c.name);
      cone["contact"] = c.name;
      cone["normal"] = Vec(c.surface.normal);
      cone["mu"] = c.cone.mu;
      cone["cone"] = c.cone.type == FrictionCone::Type::kExact ? "exact" : "linear";
      if (c.cone.type == FrictionCone::Type::kLinear) cone["edges"] = c.cone.edges;
      if (c.cone.torsion) cone["torsion"] = *c.cone.torsion;
      entries.push_back(cone);
    }
    if (c.free_schedule) {
      YAML::Node comp = Entry("complementarity", "complementarity_" + c.name);
      comp["contact"] = c.name;
      comp["surface"] = SurfaceNode(c.surface);
      comp["eps"] = c.complementarity_eps > 0 ? c.complementarity_eps : options.complementarity_eps;
      entries.push_back(comp);
    }
  }
  if (spec.periodicity.enabled) {
    YAML::Node periodic = Entry("periodic", "periodic");
    periodic["stride"] = Vec(spec.periodicity.stride);
    if (spec.periodicity.mirror.IsDefined() && !spec.periodicity.mirror.IsNull()) {
      periodic["mirror"] = spec.periodicity.mirror;
    }
    entries.push_back(periodic);
  }
  return entries;
}

TrajectoryProblem::TrajectoryProblem(const TrajectorySpec& spec, const ConstraintRegistry& registry,
                                     const TrajectoryProblemOptions& options)
    : spec_(std::make_shared<const TrajectorySpec>(spec)) {
  const int n = spec_->num_knots;
  const double h0 = spec_->duration / (n - 1);
  TrajectoryLayout layout;
  for (int k = 0; k < n; ++k) layout.times.push_back(k * h0);
  times_ = layout.times;
  for (const ContactModel& c : spec_->contacts) {
    TrajectoryContactLayout contact;
    contact.name = c.name;
    contact.num_points = static_cast<int>(c.points_on_frame.size());
    contact.has_torque = c.kind != ContactModel::Kind::kPoint;
    for (int k = 0; k < n; ++k) contact.has_force.push_back(HasForce(c, k));
    layout.contacts.push_back(std::move(contact));
  }
  blocks_ = AddTrajectoryBlocks(problem_, spec_->model, layout);
  if (spec_->variable_scaling) ScaleForceVariables();
  if (options.ik_guess) {
    const auto guess_start = std::chrono::steady_clock::now();
    guess_postures_ = GuessPostures(*spec_, registry, times_);
    guess_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - guess_start).count();
  } else {
    for (double t : times_) guess_postures_.push_back(spec_->NominalAt(t));
  }
  AddBounds();
  const SpecContext context = spec_->context();
  for (const YAML::Node& entry : PlannerEntries(*spec_, options)) {
    registry.Build(entry, context, blocks_.knots, problem_);
  }
  if (spec_->constraints && spec_->constraints.IsSequence()) {
    for (const YAML::Node& entry : spec_->constraints) {
      registry.Build(entry, context, blocks_.knots, problem_);
      if (entry["type"].Scalar() == "periodic") RecordPeriodicEntry(entry, context);
    }
  }
  AddCosts();
  const Eigen::VectorXd x0 = InitialGuess();
  for (BlockId id = 0; id < problem_.num_blocks(); ++id) {
    const VariableBlock& block = problem_.block(id);
    problem_.SetInitialValues(id, x0.segment(problem_.block_offset(id), block.size())
                                      .cwiseMax(block.lower)
                                      .cwiseMin(block.upper));
  }
}

void TrajectoryProblem::RecordPeriodicEntry(const YAML::Node& entry, const SpecContext& context) {
  // The entry was built, so its fields are valid: the rows tie the span's last knot to its
  // first (constraints/trajectory/periodic_constraint.cc).
  SpecReader reader(entry, context);
  const TimeSpan span = ReadTimeSpan(reader);
  PlanPeriodicity periodic =
      PeriodicityOf(reader.OptionalVector3("stride", Eigen::Vector3d::Zero()), entry["mirror"]);
  periodic.name = reader.entry_name();
  for (const Knot& knot : blocks_.knots.knots) {
    if (span.kind != TimeSpan::Kind::kAll && !span.Includes(knot.index, knot.time)) continue;
    if (periodic.first_knot < 0) periodic.first_knot = knot.index;
    periodic.last_knot = knot.index;
  }
  periodic_entries_.push_back(std::move(periodic));
}

void TrajectoryProblem::ScaleForceVariables() {
  // The rows of these quantities are divided by W_g (docs/trajectory.md "Row scaling"); their
  // variables get W_g (in N, N m, kg m^2/s) as typical magnitude, so that a solver's step in
  // them is in the same units as the rows (a 150 kg robot's forces are O(1) in W_g, O(1e3) in
  // N).
  const double weight = Weight(*spec_->model);
  auto scale = [&](BlockId id) {
    problem_.SetVariableScales(id, Eigen::VectorXd::Constant(problem_.block(id).size(), weight));
  };
  for (const Knot& knot : blocks_.knots.knots) {
    scale(knot.Get(roles::kAngularMomentum));
    scale(knot.Get(roles::kAngularMomentumRate));
    for (const ContactModel& c : spec_->contacts) {
      if (const auto force = knot.Find(roles::ContactForce(c.name))) scale(*force);
      if (const auto torque = knot.Find(roles::ContactTorque(c.name))) scale(*torque);
    }
  }
}

void TrajectoryProblem::AddBounds() {
  const Model& model = *spec_->model;
  Eigen::VectorXd lower, upper;
  PostureBounds(model, true, lower, upper);
  for (const Knot& knot : blocks_.knots.knots) {
    problem_.SetVariableBounds(knot.q(), lower, upper);
    if (const auto h = knot.Find(roles::kH)) {
      problem_.SetVariableBounds(*h, Eigen::VectorXd::Constant(1, spec_->h_min),
                                 Eigen::VectorXd::Constant(1, spec_->h_max));
    }
  }
}

void TrajectoryProblem::AddCosts() {
  const Model& model = *spec_->model;
  const TrajectoryCostWeights& w = spec_->cost;
  const double weight = Weight(model);
  for (const Knot& knot : blocks_.knots.knots) {
    // Knot 0 has no time step of its own: it is weighted by h[1], so that its forces and
    // accelerations (which no integration row ties to anything) are regularised too.
    const Knot& time_knot = knot.index == 0 ? blocks_.knots[1] : knot;
    std::vector<WeightedBlock> weighted;
    std::vector<BlockId> ids = {time_knot.Get(roles::kH)};
    weighted.push_back({spec_->NominalAt(knot.time), w.q_weights});
    ids.push_back(knot.q());
    weighted.push_back(
        {Eigen::VectorXd::Zero(model.nv), Eigen::VectorXd::Constant(model.nv, w.velocity)});
    ids.push_back(knot.Get(roles::kV));
    weighted.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(w.com_acceleration)});
    ids.push_back(knot.Get(roles::kComAcceleration));
    for (const ContactModel& c : spec_->contacts) {
      if (const auto force = knot.Find(roles::ContactForce(c.name))) {
        weighted.push_back(
            {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(w.force / (weight * weight))});
        ids.push_back(*force);
      }
      if (const auto torque = knot.Find(roles::ContactTorque(c.name))) {
        weighted.push_back(
            {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(w.torque / (weight * weight))});
        ids.push_back(*torque);
      }
    }
    problem_.AddCost(std::make_shared<const KnotRunningCost>(
                         "running_cost@" + std::to_string(knot.index), std::move(weighted)),
                     ids);
  }
}

Eigen::VectorXd TrajectoryProblem::InitialGuess() const {
  const Model& model = *spec_->model;
  const double weight = Weight(model);
  int size = 0;
  for (BlockId id = 0; id < problem_.num_blocks(); ++id) size += problem_.block(id).size();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(size);
  auto set = [&](BlockId id, const Eigen::VectorXd& value) {
    out.segment(problem_.block_offset(id), value.size()) = value;
  };
  KinematicsData data(model);
  const int n = spec_->num_knots;
  const double h0 = spec_->duration / (n - 1);
  std::vector<Eigen::VectorXd> v(n, Eigen::VectorXd::Zero(model.nv));
  for (int k = 1; k < n; ++k) {
    Difference(model, guess_postures_[k - 1], guess_postures_[k], v[k]);
    v[k] /= h0;
  }
  v[0] = v[1];
  Eigen::Vector3d r_previous = Eigen::Vector3d::Zero();
  for (const Knot& knot : blocks_.knots.knots) {
    const Eigen::VectorXd& q = guess_postures_[knot.index];
    set(knot.q(), q);
    set(knot.Get(roles::kV), v[knot.index]);
    if (const auto h = knot.Find(roles::kH)) set(*h, Eigen::VectorXd::Constant(1, h0));
    ForwardKinematics(model, data, q);
    CentroidalMomentumDerivatives(model, data, v[knot.index]);
    set(knot.Get(roles::kCom), data.p_WCm);
    set(knot.Get(roles::kComVelocity),
        knot.index == 0 ? spec_->velocity : ((data.p_WCm - r_previous) / h0).eval());
    set(knot.Get(roles::kAngularMomentum), data.h.tail<3>());
    r_previous = data.p_WCm;
    int active = 0;
    for (const ContactModel& c : spec_->contacts) {
      if (!c.free_schedule && c.schedule[knot.index]) ++active;
    }
    for (const ContactModel& c : spec_->contacts) {
      const int frame = model.GetFrame(c.frame);
      const Eigen::Isometry3d X_WF = FramePose(model, data, frame);
      Eigen::VectorXd points(3 * c.points_on_frame.size());
      for (std::size_t i = 0; i < c.points_on_frame.size(); ++i) {
        points.segment<3>(3 * i) = X_WF * c.points_on_frame[i];
      }
      set(knot.Get(roles::ContactPoints(c.name)), points);
      if (const auto force = knot.Find(roles::ContactForce(c.name))) {
        Eigen::Vector3d normal = c.surface.normal;
        if (c.surface.type == ContactSurface::Type::kBar) normal = -model.gravity_W.normalized();
        const double share = active > 0 && !c.free_schedule ? weight / active : 0.0;
        set(*force, share * normal);
      }
    }
  }
  return out;
}

Eigen::VectorXd TrajectoryProblem::GuessFromPlan(const Plan& plan) const {
  const Model& model = *spec_->model;
  const std::string mismatch = PlanCoordinatesMismatch(plan, model);
  if (!mismatch.empty()) throw std::invalid_argument("warm-start plan: " + mismatch);
  if (plan.num_knots() < 2) throw std::invalid_argument("warm-start plan: fewer than 2 knots");
  Eigen::VectorXd out = InitialGuess();
  auto set = [&](BlockId id, const Eigen::VectorXd& value) {
    out.segment(problem_.block_offset(id), value.size()) = value;
  };
  const int n = spec_->num_knots;
  const int m = plan.num_knots();
  // Knot k sits at the plan's fractional knot index s_k = k (m - 1) / (n - 1); its time is the
  // plan's time interpolated there, so h[k] = t(s_k) - t(s_{k-1}) keeps the plan's own
  // (optimised, unequal) time steps when n == m and resamples them otherwise.
  auto plan_position = [n, m](int k) {
    const double s = static_cast<double>(k) * (m - 1) / (n - 1);
    const int a = std::min(static_cast<int>(std::floor(s)), m - 2);
    return std::make_pair(a, s - a);
  };
  auto plan_time = [&](int k) {
    const auto [a, u] = plan_position(k);
    return (1.0 - u) * plan.knots[a].t + u * plan.knots[a + 1].t;
  };
  for (const Knot& knot : blocks_.knots.knots) {
    const auto [a, u] = plan_position(knot.index);
    const PlanKnot& ka = plan.knots[a];
    const PlanKnot& kb = plan.knots[a + 1];
    auto lerp = [u = u](const auto& x, const auto& y) { return ((1.0 - u) * x + u * y).eval(); };
    Eigen::VectorXd q = lerp(ka.q, kb.q);
    q.segment<4>(3).normalize();
    set(knot.q(), q);
    set(knot.Get(roles::kV), lerp(ka.v, kb.v));
    if (const auto h = knot.Find(roles::kH)) {
      const double step = plan_time(knot.index) - plan_time(knot.index - 1);
      set(*h, Eigen::VectorXd::Constant(1, std::clamp(step, spec_->h_min, spec_->h_max)));
    }
    set(knot.Get(roles::kCom), lerp(ka.com, kb.com));
    set(knot.Get(roles::kComVelocity), lerp(ka.com_velocity, kb.com_velocity));
    set(knot.Get(roles::kComAcceleration), lerp(ka.com_acceleration, kb.com_acceleration));
    set(knot.Get(roles::kAngularMomentum), lerp(ka.angular_momentum, kb.angular_momentum));
    set(knot.Get(roles::kAngularMomentumRate),
        lerp(ka.angular_momentum_rate, kb.angular_momentum_rate));
    for (std::size_t j = 0; j < spec_->contacts.size(); ++j) {
      const ContactModel& c = spec_->contacts[j];
      int pj = -1;
      for (std::size_t i = 0; i < plan.contacts.size(); ++i) {
        if (plan.contacts[i].name == c.name) pj = static_cast<int>(i);
      }
      if (pj < 0 || plan.contacts[pj].points_on_frame.size() != c.points_on_frame.size()) continue;
      Eigen::VectorXd points(3 * c.points_on_frame.size());
      for (std::size_t i = 0; i < c.points_on_frame.size(); ++i) {
        points.segment<3>(3 * i) = lerp(ka.contacts[pj].points_W[i], kb.contacts[pj].points_W[i]);
      }
      set(knot.Get(roles::ContactPoints(c.name)), points);
      if (const auto force = knot.Find(roles::ContactForce(c.name))) {
        set(*force, lerp(ka.contacts[pj].force_W, kb.contacts[pj].force_W));
      }
      if (const auto torque = knot.Find(roles::ContactTorque(c.name))) {
        set(*torque, lerp(ka.contacts[pj].torque_W, kb.contacts[pj].torque_W));
      }
    }
  }
  // The other blocks by name, on the same knots only (their names carry knot indices). Without
  // them a sole's normal force shares started at 0, 3.9 N off their rows on the humanoid run.
  if (m == n) {
    const std::vector<bool> knot_block = KnotQuantityBlocks();
    for (const PlanBlockValues& block : plan.other_blocks) {
      for (BlockId id = 0; id < problem_.num_blocks(); ++id) {
        if (knot_block[id] || problem_.block(id).name != block.name) continue;
        if (problem_.block(id).size() == block.values.size()) set(id, block.values);
        break;
      }
    }
  }
  return out;
}

std::vector<bool> TrajectoryProblem::KnotQuantityBlocks() const {
  std::vector<bool> out(problem_.num_blocks(), false);
  auto mark = [&](std::optional<BlockId> id) {
    if (id) out[*id] = true;
  };
  for (const Knot& knot : blocks_.knots.knots) {
    mark(knot.q());
    for (const char* role :
         {roles::kV, roles::kH, roles::kCom, roles::kComVelocity, roles::kComAcceleration,
          roles::kAngularMomentum, roles::kAngularMomentumRate}) {
      mark(knot.Find(role));
    }
    for (const ContactModel& c : spec_->contacts) {
      mark(knot.Find(roles::ContactPoints(c.name)));
      mark(knot.Find(roles::ContactForce(c.name)));
      mark(knot.Find(roles::ContactTorque(c.name)));
    }
  }
  return out;
}

std::string TrajectoryProblem::StructureHash() const {
  if (!problem_.finalized()) {
    throw std::logic_error("TrajectoryProblem::StructureHash: the problem is not finalized");
  }
  std::string text;
  for (BlockId id = 0; id < problem_.num_blocks(); ++id) {
    const VariableBlock& block = problem_.block(id);
    text += "v " + block.name + " " + std::to_string(block.size()) + "\n";
  }
  for (int r = 0; r < problem_.num_constraints(); ++r) {
    text += "g " + problem_.constraint_row_name(r) + "\n";
  }
  text += "quaternions " + std::to_string(problem_.unit_quaternion_offsets().size()) + "\n";
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(Fnv1a64(text)));
  return std::string("fnv1a64:") + hex;
}

PlanMultipliers TrajectoryProblem::MultipliersOf(const SolveResult& result) const {
  PlanMultipliers m;
  const int n = problem_.num_variables();
  const int q = static_cast<int>(problem_.unit_quaternion_offsets().size());
  if (result.multiplier_source == MultiplierSource::kNone ||
      result.constraint_multipliers.size() != problem_.num_constraints() ||
      result.quaternion_multipliers.size() != q || result.lower_bound_multipliers.size() != n ||
      result.upper_bound_multipliers.size() != n) {
    return m;
  }
  const auto finite = [](const Eigen::VectorXd& v) { return v.allFinite(); };
  if (!finite(result.constraint_multipliers) || !finite(result.quaternion_multipliers) ||
      !finite(result.lower_bound_multipliers) || !finite(result.upper_bound_multipliers)) {
    return m;
  }
  m.structure = StructureHash();
  m.constraints = result.constraint_multipliers;
  m.quaternions = result.quaternion_multipliers;
  // IPOPT's bound multipliers are >= 0; clamp rounding below 0 of an estimate (SLSQP's).
  m.lower_bounds = result.lower_bound_multipliers.cwiseMax(0.0);
  m.upper_bounds = result.upper_bound_multipliers.cwiseMax(0.0);
  return m;
}

bool TrajectoryProblem::DualsFromPlan(const Plan& plan, WarmStart* start) const {
  const PlanMultipliers& m = plan.multipliers;
  const int n = problem_.num_variables();
  if (m.empty() || m.constraints.size() != problem_.num_constraints() ||
      m.quaternions.size() != static_cast<int>(problem_.unit_quaternion_offsets().size()) ||
      m.lower_bounds.size() != n || m.upper_bounds.size() != n || m.structure != StructureHash()) {
    return false;
  }
  start->constraint_multipliers = m.constraints;
  start->quaternion_multipliers = m.quaternions;
  start->lower_bound_multipliers = m.lower_bounds;
  start->upper_bound_multipliers = m.upper_bounds;
  return true;
}

std::vector<PlanPeriodicity> TrajectoryProblem::periodicities() const {
  std::vector<PlanPeriodicity> out;
  if (spec_->periodicity.enabled) {
    out.push_back(PeriodicityOf(spec_->periodicity.stride, spec_->periodicity.mirror));
  }
  out.insert(out.end(), periodic_entries_.begin(), periodic_entries_.end());
  return out;
}

Plan TrajectoryProblem::ToPlan(const Eigen::VectorXd& x) const {
  const Model& model = *spec_->model;
  const double weight = Weight(model);
  Plan plan;
  plan.model = DescribeModelFiles(spec_->model_path, spec_->frames_path);
  plan.spec_yaml = spec_->yaml_text;
  plan.q_names = model.q_names;
  plan.v_names = model.v_names;
  plan.time_bounds.h_min = spec_->h_min;
  plan.time_bounds.h_max = spec_->h_max;
  plan.time_bounds.duration_min = spec_->duration_min;
  plan.time_bounds.duration_max = spec_->duration_max;
  plan.tolerances.feasibility = spec_->solver_options.feasibility_tolerance;
  plan.contacts = spec_->contacts;
  plan.collision_pairs = collision_pairs();
  if (spec_->periodicity.enabled) {
    plan.periodicity = PeriodicityOf(spec_->periodicity.stride, spec_->periodicity.mirror);
  }
  plan.periodic_constraints = periodic_entries_;
  auto get = [&](BlockId id) {
    return x.segment(problem_.block_offset(id), problem_.block(id).size());
  };
  double t = 0.0;
  for (const Knot& knot : blocks_.knots.knots) {
    PlanKnot pk;
    if (const auto h = knot.Find(roles::kH)) {
      pk.h = get(*h)[0];
      t += pk.h;
    }
    pk.t = t;
    pk.q = get(knot.q());
    // The plan stores a unit quaternion (the solver's |q| = 1 row holds to its tolerance).
    if (pk.q.segment<4>(3).norm() > 0) pk.q.segment<4>(3).normalize();
    pk.v = get(knot.Get(roles::kV));
    pk.com = get(knot.Get(roles::kCom));
    pk.com_velocity = get(knot.Get(roles::kComVelocity));
    pk.com_acceleration = get(knot.Get(roles::kComAcceleration));
    pk.angular_momentum = get(knot.Get(roles::kAngularMomentum));
    pk.angular_momentum_rate = get(knot.Get(roles::kAngularMomentumRate));
    for (const ContactModel& c : spec_->contacts) {
      PlanContactState state;
      const Eigen::VectorXd points = get(knot.Get(roles::ContactPoints(c.name)));
      for (std::size_t i = 0; i < c.points_on_frame.size(); ++i) {
        state.points_W.push_back(points.segment<3>(3 * i));
      }
      if (const auto force = knot.Find(roles::ContactForce(c.name))) state.force_W = get(*force);
      if (const auto torque = knot.Find(roles::ContactTorque(c.name)))
        state.torque_W = get(*torque);
      // A free schedule is "active" where the solver loaded it with more than a thousandth of
      // the weight: a relaxed complementarity row (phi F_n <= eps) lets a foot in the air carry
      // up to eps / phi, e.g. 2.5e-4 N at 4 cm for eps = 1e-5 N m.
      state.active = c.free_schedule ? state.force_W.dot(c.surface.normal) > 1e-3 * weight
                                     : static_cast<bool>(c.schedule[knot.index]);
      pk.contacts.push_back(std::move(state));
    }
    plan.knots.push_back(std::move(pk));
  }
  const std::vector<bool> knot_block = KnotQuantityBlocks();
  for (BlockId id = 0; id < problem_.num_blocks(); ++id) {
    if (!knot_block[id]) plan.other_blocks.push_back({problem_.block(id).name, get(id)});
  }
  return plan;
}

std::vector<PlanCollisionPair> TrajectoryProblem::collision_pairs() const {
  return RobotCollisionPairs(problem_);
}

}  // namespace wbp
