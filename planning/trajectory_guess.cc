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
  KinematicsData data(model);
  // The world position of every contact point on the nominal path at time t.
  auto nominal_points = [&](const ContactModel& c, double t) {
    ForwardKinematics(model, data, spec.NominalAt(t));
    const Eigen::Isometry3d X_WF = FramePose(model, data, model.GetFrame(c.frame));
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p_FP : c.points_on_frame) points.push_back(X_WF * p_FP);
    return points;
  };
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> targets;
  for (const ContactModel& c : spec.contacts) {
    std::vector<std::vector<Eigen::Vector3d>> per_knot(n);
    if (c.free_schedule) {
      targets.push_back(std::move(per_knot));
      continue;
    }
    const double lift = c.clearance ? *c.clearance : 0.0;
    // Stance spans [first, last] and their footholds.
    std::vector<std::pair<int, int>> spans;
    for (int k = 0; k < n; ++k) {
      if (!c.schedule[k]) continue;
      if (spans.empty() || spans.back().second != k - 1) spans.push_back({k, k});
      spans.back().second = k;
    }
    std::vector<std::vector<Eigen::Vector3d>> footholds;
    for (const auto& [a, b] : spans) {
      std::vector<Eigen::Vector3d> points = nominal_points(c, 0.5 * (times[a] + times[b]));
      for (Eigen::Vector3d& p : points) p = Project(c.surface, p, 0.0);
      footholds.push_back(points);
    }
    for (int k = 0; k < n; ++k) {
      int before = -1, after = -1;
      for (std::size_t s = 0; s < spans.size(); ++s) {
        if (spans[s].first <= k && k <= spans[s].second) before = after = static_cast<int>(s);
        if (spans[s].second < k) before = static_cast<int>(s);
        if (spans[s].first > k && after < 0) after = static_cast<int>(s);
      }
      if (before >= 0 && before == after) {
        per_knot[k] = footholds[before];
        continue;
      }
      std::vector<Eigen::Vector3d> points;
      if (before >= 0 && after >= 0) {
        const double t0 = times[spans[before].second], t1 = times[spans[after].first];
        const double u = (times[k] - t0) / (t1 - t0);
        for (std::size_t i = 0; i < c.points_on_frame.size(); ++i) {
          points.push_back((1 - u) * footholds[before][i] + u * footholds[after][i]);
        }
      } else {
        points = nominal_points(c, times[k]);
      }
      for (Eigen::Vector3d& p : points) p = Project(c.surface, p, lift);
      per_knot[k] = points;
    }
    targets.push_back(std::move(per_knot));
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
