#include "planning/close_collision_pairs.h"

#include <algorithm>
#include <sstream>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/trajectory/interpolated_posture_constraint.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "planning/collision_distance.h"

namespace wbp {

std::vector<PlanCollisionPair> RobotCollisionPairs(const Problem& problem) {
  std::vector<PlanCollisionPair> pairs;
  auto record = [&](const CollisionAvoidanceConstraint& c, const double* alpha) {
    const CollisionShapes& shapes = c.shapes();
    for (const CollisionPair& p : c.pairs()) {
      if (p.a >= shapes.num_model_shapes() || p.b >= shapes.num_model_shapes()) continue;
      const std::string& a = shapes.info(p.a).name;
      const std::string& b = shapes.info(p.b).name;
      auto it = std::find_if(pairs.begin(), pairs.end(), [&](const PlanCollisionPair& x) {
        return x.geometry_a == a && x.geometry_b == b;
      });
      if (it == pairs.end()) {
        pairs.push_back({a, b, c.options().min_distance, {}});
        it = pairs.end() - 1;
      }
      it->min_distance = std::max(it->min_distance, c.options().min_distance);
      if (alpha && std::find(it->between_knots.begin(), it->between_knots.end(), *alpha) ==
                       it->between_knots.end()) {
        it->between_knots.push_back(*alpha);
      }
    }
  };
  for (const Problem::ConstraintBinding& binding : problem.constraints()) {
    const ConstraintBlock* block = binding.constraint.get();
    if (const auto* c = dynamic_cast<const CollisionAvoidanceConstraint*>(block)) {
      record(*c, nullptr);
    } else if (const auto* i = dynamic_cast<const InterpolatedPostureConstraint*>(block)) {
      if (const auto* inner = dynamic_cast<const CollisionAvoidanceConstraint*>(&i->inner())) {
        const double alpha = i->alpha();
        record(*inner, &alpha);
      }
    }
  }
  for (PlanCollisionPair& p : pairs) std::sort(p.between_knots.begin(), p.between_knots.end());
  return pairs;
}

std::vector<CloseCollisionPair> CloseCollisionPairs(const Model& model,
                                                    const std::vector<PlanCollisionPair>& pairs,
                                                    const Eigen::VectorXd& q) {
  std::vector<CloseCollisionPair> close;
  if (pairs.empty()) return close;
  std::vector<std::pair<std::string, std::string>> names;
  names.reserve(pairs.size());
  for (const PlanCollisionPair& pair : pairs) names.emplace_back(pair.geometry_a, pair.geometry_b);
  const CollisionDistances distances(model, names, "collision_pairs");
  KinematicsData data(model);
  ForwardKinematics(model, data, q);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!distances.supported(static_cast<int>(i))) continue;
    const double d = std::max(0.0, distances.Distance(data, static_cast<int>(i)));
    if (d < pairs[i].min_distance + 1e-6) {
      close.push_back({pairs[i].geometry_a, pairs[i].geometry_b, d, pairs[i].min_distance});
    }
  }
  std::stable_sort(close.begin(), close.end(),
                   [](const CloseCollisionPair& a, const CloseCollisionPair& b) {
                     return a.distance < b.distance;
                   });
  return close;
}

std::string CloseCollisionPairsWarning(const std::vector<CloseCollisionPair>& close,
                                       const std::string& posture, int max_named) {
  std::ostringstream out;
  out << close.size() << " robot collision pair" << (close.size() == 1 ? " is" : "s are")
      << " within their clearance at the " << posture << " posture: ";
  const int named = std::min<int>(max_named, static_cast<int>(close.size()));
  for (int i = 0; i < named; ++i) {
    const CloseCollisionPair& c = close[i];
    out << (i ? ", " : "") << c.geometry_a << " / " << c.geometry_b << " " << c.distance
        << " m (min_distance " << c.min_distance << ")";
  }
  if (named < static_cast<int>(close.size())) {
    out << " and " << close.size() - named << " more";
  }
  out << "; a pair that no joint moves apart makes the clearance infeasible at every knot: "
         "list its bodies under the entry's `exclude`";
  return out.str();
}

}  // namespace wbp
