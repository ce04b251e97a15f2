#include "planning/trajectory_guess.h"

#include <yaml-cpp/yaml.h>

#include "core/kinematics/kinematics.h"
#include "planning/contact_geometry.h"
#include "planning/ik_problem.h"
#include "solvers/solver.h"

namespace wbp {
namespace {

Eigen::Vector3d Project(const ContactSurface& surface, const Eigen::Vector3d& p, double lift) {
  const Eigen::Vector3d n = SurfaceNormal(surface, p);
  return p - (SurfaceGap(surface, p) - lift) * n;
}

YAML::Node Vec(const Eigen::Vector3d& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) node.push_back(v[i]);
  return node;
}

}  // namespace

std::vector<std::vector<std::vector<Eigen::Vector3d>>> ContactTargets(
    const TrajectorySpec& spec, const std::vector<double>& times) {
  const Model& model = *spec.model;
  const int n = static_cast<int>(times.size());
  const int num_contacts = static_cast<int>(spec.contacts.size());
  KinematicsData data(model);
  // The world position of every contact point on the nominal path at time t.
  auto nominal_points = [&](const ContactModel& c, double t) {
    ForwardKinematics(model, data, spec.NominalAt(t));
    const Eigen::Isometry3d X_WF = FramePose(model, data, model.GetFrame(c.frame));
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p_FP : c.points_on_frame) points.push_back(X_WF * p_FP);
    return points;
  };
  // Stance spans [first, last] of every scheduled contact, with their footholds.
  struct Span {
    int contact, first, last;
    std::vector<Eigen::Vector3d> foothold;
  };
  std::vector<std::vector<Span>> spans(num_contacts);
  for (int j = 0; j < num_contacts; ++j) {
    const ContactModel& c = spec.contacts[j];
    if (c.free_schedule) continue;
    for (int k = 0; k < n; ++k) {
      if (!c.schedule[k]) continue;
      if (spans[j].empty() || spans[j].back().last != k - 1) spans[j].push_back({j, k, k, {}});
      spans[j].back().last = k;
    }
    for (Span& s : spans[j]) {
      s.foothold = nominal_points(c, 0.5 * (times[s.first] + times[s.last]));
      for (Eigen::Vector3d& p : s.foothold) p = Project(c.surface, p, 0.0);
    }
  }
  auto lift_of = [](const ContactModel& c) { return c.clearance ? *c.clearance : 0.0; };
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> targets(
      num_contacts, std::vector<std::vector<Eigen::Vector3d>>(n));
  for (int j = 0; j < num_contacts; ++j) {
    const ContactModel& c = spec.contacts[j];
    if (c.free_schedule) continue;
    // The spans of every scheduled contact on the same frame (a foot that changes surface has
    // one contact per surface): between them the frame swings from one foothold to the next.
    std::vector<const Span*> frame_spans;
    for (int i = 0; i < num_contacts; ++i) {
      if (spec.contacts[i].frame != c.frame) continue;
      for (const Span& s : spans[i]) frame_spans.push_back(&s);
    }
    for (int k = 0; k < n; ++k) {
      const Span* before = nullptr;
      const Span* after = nullptr;
      for (const Span* s : frame_spans) {
        if (s->first <= k && k <= s->last) before = after = s;
      }
      if (before != nullptr) {
        // In stance on this contact, or on another one of the frame (which then has the target).
        if (before->contact == j) targets[j][k] = before->foothold;
        continue;
      }
      for (const Span* s : frame_spans) {
        if (s->last < k && (before == nullptr || s->last > before->last)) before = s;
        if (s->first > k && (after == nullptr || s->first < after->first)) after = s;
      }
      // One contact of the frame sets the target: that of the next stance (or of the last).
      const Span* owner = after != nullptr ? after : before;
      if (owner == nullptr || owner->contact != j) continue;
      std::vector<Eigen::Vector3d> points;
      if (before != nullptr && after != nullptr &&
          before->foothold.size() == after->foothold.size()) {
        const double t0 = times[before->last], t1 = times[after->first];
        const double u = (times[k] - t0) / (t1 - t0);
        for (std::size_t i = 0; i < after->foothold.size(); ++i) {
          points.push_back((1 - u) * before->foothold[i] + u * after->foothold[i]);
        }
        if (before->contact == j) {
          for (Eigen::Vector3d& p : points) p = Project(c.surface, p, lift_of(c));
        } else {
          // From one surface to another: at least each one's clearance above both.
          for (const int i : {before->contact, after->contact}) {
            const ContactModel& ci = spec.contacts[i];
            for (Eigen::Vector3d& p : points) {
              const double gap = SurfaceGap(ci.surface, p);
              if (gap < lift_of(ci)) p += (lift_of(ci) - gap) * SurfaceNormal(ci.surface, p);
            }
          }
        }
      } else {
        points = nominal_points(c, times[k]);
        for (Eigen::Vector3d& p : points) p = Project(c.surface, p, lift_of(c));
      }
      targets[j][k] = points;
    }
  }
  return targets;
}

std::vector<Eigen::VectorXd> GuessPostures(const TrajectorySpec& spec,
                                           const ConstraintRegistry& registry,
                                           const std::vector<double>& times) {
  const auto targets = ContactTargets(spec, times);
  std::vector<Eigen::VectorXd> postures;
  CommonSolverOptions options;
  options.max_iterations = 100;
  options.max_seconds = 1.0;
  options.feasibility_tolerance = 1e-6;
  std::unique_ptr<Solver> solver = MakeSolver("ceres", options);
  for (std::size_t k = 0; k < times.size(); ++k) {
    IkProblemOptions ik;
    ik.cost.q_nominal = spec.NominalAt(times[k]);
    ik.cost.weights = spec.cost.q_weights;
    ik.seed = postures.empty() ? ik.cost.q_nominal : postures.back();
    IkProblem problem(spec.model, ik);
    YAML::Node entries(YAML::NodeType::Sequence);
    for (std::size_t j = 0; j < spec.contacts.size(); ++j) {
      const ContactModel& c = spec.contacts[j];
      for (std::size_t i = 0; i < targets[j][k].size(); ++i) {
        YAML::Node entry;
        entry["type"] = "position";
        entry["name"] = "guess_" + c.name + "_" + std::to_string(i);
        entry["frame"] = c.frame;
        entry["points"].push_back(Vec(c.points_on_frame[i]));
        entry["lower"] = Vec(targets[j][k][i]);
        entry["upper"] = Vec(targets[j][k][i]);
        entries.push_back(entry);
      }
    }
    problem.AddConstraints(registry, entries, spec.context());
    const SolveResult result = solver->Solve(problem.problem());
    postures.push_back(result.x.size() == problem.problem().num_variables()
                           ? problem.ExtractPosture(result.x)
                           : ik.seed);
  }
  return postures;
}

}  // namespace wbp
