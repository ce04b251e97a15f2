#include "planning/close_collision_pairs.h"

#include <algorithm>
#include <sstream>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "planning/collision_distance.h"

namespace wbp {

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
