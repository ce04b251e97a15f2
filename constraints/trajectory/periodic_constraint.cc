#include "constraints/trajectory/periodic_constraint.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/knot_rows.h"
#include "constraints/trajectory/trajectory_entry.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/kinematics/mirror_symmetry.h"
#include "core/util/edit_distance.h"

namespace wbp {
namespace {

// One row of PeriodicPairRows: entry `first` of the first knot's block, entry `last` of the
// last knot's.
struct PairRow {
  int first = 0;
  int last = 0;
  double sign = 1.0;
  double offset = 0.0;
  double scale = 1.0;
  std::string name;
};

// Adds PairRows between role@first and role@last in blocks of at most 16 rows.
void AddPairRows(Problem& problem, const std::string& name, const std::string& role,
                 const Knot& first, const Knot& last, const std::vector<PairRow>& rows) {
  const int size = problem.block(first.Get(role)).size();
  constexpr int kChunk = 16;
  for (size_t begin = 0; begin < rows.size(); begin += kChunk) {
    const size_t end = std::min(rows.size(), begin + kChunk);
    KnotRowsLayout layout;
    layout.block_sizes = {size, size};
    layout.linear = true;
    PeriodicPairRows functor;
    for (size_t r = begin; r < end; ++r) {
      layout.entries.push_back({0, rows[r].first});
      layout.entries.push_back({1, rows[r].last});
      functor.sign.push_back(rows[r].sign);
      functor.offset.push_back(rows[r].offset);
      functor.scale.push_back(rows[r].scale);
      layout.row_names.push_back(rows[r].name);
    }
    layout.lower = layout.upper = Eigen::VectorXd::Zero(static_cast<int>(end - begin));
    const std::string block_name =
        name + "." + role + (rows.size() > kChunk ? "#" + std::to_string(begin / kChunk) : "");
    problem.AddConstraint(MakeKnotRows(block_name, std::move(layout), functor),
                          {first.Get(role), last.Get(role)});
  }
}

int ReadJoint(const SpecReader& reader, const YAML::Node& node, const std::string& field,
              const std::map<std::string, int>& joints) {
  if (!node.IsDefined() || !node.IsScalar()) {
    throw reader.Error(node, field, "expected a joint name");
  }
  const std::string name = node.Scalar();
  const auto it = joints.find(name);
  if (it != joints.end()) return it->second;
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [candidate, body] : joints)
    ranked.push_back({EditDistance(name, candidate), candidate});
  std::sort(ranked.begin(), ranked.end());
  std::string closest;
  for (size_t i = 0; i < ranked.size() && i < 3; ++i) {
    closest += (i ? ", " : "") + ranked[i].second;
  }
  throw reader.Error(node, field,
                     "unknown joint '" + name + "' (closest joints with a coordinate: " +
                         (closest.empty() ? "none" : closest) + ")");
}

}  // namespace

ConstraintType PeriodicConstraintType() {
  ConstraintType type;
  type.name = "periodic";
  type.summary =
      "the last knot of the span is the first shifted by a stride, or its sagittal mirror image "
      "(q, v, CoM velocity; CoM and angular momentum unless the model lacks the mirror symmetry)";
  type.example_yaml = R"(type: periodic
name: half_stride
stride: [0.3, 0, 0]
mirror:
  joints: [[l_leg_hpz, r_leg_hpz, -1], [l_leg_hpx, r_leg_hpx, -1], [l_leg_hpy, r_leg_hpy, 1],
           [l_leg_kny, r_leg_kny, 1], [l_leg_aky, r_leg_aky, 1], [l_leg_akx, r_leg_akx, -1],
           [l_arm_shz, r_arm_shz, -1], [l_arm_shx, r_arm_shx, -1], [l_arm_ely, r_arm_ely, 1],
           [l_arm_elx, r_arm_elx, -1], [l_arm_wry, r_arm_wry, 1], [l_arm_wrx, r_arm_wrx, -1],
           [l_arm_wry2, r_arm_wry2, 1], [back_bkz, back_bkz, -1], [back_bkx, back_bkx, -1]]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    namespace roles = trajectory_roles;
    SpecReader reader(node, context);
    RequireTrajectoryKnots(
        reader, knots,
        {roles::kQ, roles::kV, roles::kCom, roles::kComVelocity, roles::kAngularMomentum});
    const Model& model = reader.model();
    if (!model.floating_base) {
      throw reader.Error(reader.node(), "type", "needs a model with a floating base");
    }
    const Eigen::Vector3d stride = reader.OptionalVector3("stride", Eigen::Vector3d::Zero());
    const bool mirror = reader.Has("mirror");
    const std::map<std::string, int> joints = model.CoordinateJoints();
    // Joint coordinate map: the last knot's joint (body) b equals sign * the first's partner.
    std::map<int, std::pair<int, double>> partner;
    if (mirror) {
      const YAML::Node m = reader.Get("mirror");
      if (!m.IsMap())
        throw reader.Error(m, "mirror", "expected a map {joints: [[a, b, sign], ...]}");
      for (const auto& item : m) {
        if (item.first.Scalar() != "joints") {
          throw reader.Error(item.first, "mirror." + item.first.Scalar(),
                             "unknown field (accepted: joints)");
        }
      }
      const YAML::Node list = m["joints"];
      if (list.IsDefined() && !list.IsNull()) {
        if (!list.IsSequence()) {
          throw reader.Error(list, "mirror.joints", "expected a list of [a, b, sign]");
        }
        for (size_t i = 0; i < list.size(); ++i) {
          const std::string field = "mirror.joints[" + std::to_string(i) + "]";
          const YAML::Node pair = list[i];
          if (!pair.IsSequence() || pair.size() != 3) {
            throw reader.Error(pair, field, "expected [joint_a, joint_b, sign]");
          }
          const int a = ReadJoint(reader, pair[0], field + "[0]", joints);
          const int b = ReadJoint(reader, pair[1], field + "[1]", joints);
          const double sign = reader.ReadDouble(pair[2], field + "[2]");
          if (sign != 1.0 && sign != -1.0) {
            throw reader.Error(pair[2], field + "[2]", "the sign must be 1 or -1");
          }
          if (partner.count(a) || partner.count(b)) {
            throw reader.Error(pair, field,
                               "joint '" + model.bodies[partner.count(a) ? a : b].joint_name +
                                   "' is mapped twice");
          }
          partner[a] = {b, sign};
          partner[b] = {a, sign};
        }
      }
    }
    reader.CheckNoUnknownFields();
    if (knots.size() < 2) {
      throw reader.Error(reader.node(), "knots",
                         "type 'periodic' relates the first and the last knot of its span and "
                         "needs at least 2 postures in it, got " +
                             std::to_string(knots.size()));
    }
    const Knot& first = knots[0];
    const Knot& last = knots[knots.size() - 1];
    const std::string name = reader.entry_name();
    const double s = mirror ? -1.0 : 1.0;
    // Floating base of q: Difference(P(q_first), q_last).
    int base_q = -1, base_v = -1;
    for (const Body& body : model.bodies) {
      if (body.joint_type == JointType::kFloating) {
        base_q = body.idx_q;
        base_v = body.idx_v;
      }
    }
    {
      KnotRowsLayout layout;
      layout.block_sizes = {model.nq, model.nq};
      for (int b = 0; b < 2; ++b) {
        for (int i = 0; i < 7; ++i) layout.entries.push_back({b, base_q + i});
      }
      layout.lower = layout.upper = Eigen::VectorXd::Zero(6);
      for (int i = 0; i < 6; ++i)
        layout.row_names.push_back(name + ".q[" + model.v_names[base_v + i] + "]");
      problem.AddConstraint(
          MakeKnotRows(name + ".q_base", std::move(layout), PeriodicBaseRows{stride, mirror}),
          {first.q(), last.q()});
    }
    std::vector<PairRow> q_rows, v_rows;
    const double base_v_sign[6] = {s, 1.0, s, 1.0, s, 1.0};  // (-wx, wy, -wz, vx, -vy, vz)
    for (int i = 0; i < 6; ++i) {
      v_rows.push_back({base_v + i, base_v + i, base_v_sign[i], 0.0, 1.0,
                        name + ".v[" + model.v_names[base_v + i] + "]"});
    }
    for (const auto& [joint, body_index] : joints) {
      (void)joint;
      const Body& body = model.bodies[body_index];
      int from = body_index;
      double sign = 1.0;
      const auto it = partner.find(body_index);
      if (it != partner.end()) {
        from = it->second.first;
        sign = it->second.second;
      }
      const Body& source = model.bodies[from];
      q_rows.push_back({source.idx_q, body.idx_q, sign, 0.0, 1.0,
                        name + ".q[" + model.v_names[body.idx_v] + "]"});
      v_rows.push_back({source.idx_v, body.idx_v, sign, 0.0, 1.0,
                        name + ".v[" + model.v_names[body.idx_v] + "]"});
    }
    auto by_index = [](const PairRow& a, const PairRow& b) { return a.last < b.last; };
    std::sort(q_rows.begin(), q_rows.end(), by_index);
    std::sort(v_rows.begin(), v_rows.end(), by_index);
    if (!q_rows.empty()) AddPairRows(problem, name, roles::kQ, first, last, q_rows);
    AddPairRows(problem, name, roles::kV, first, last, v_rows);
    const double inv_weight = 1.0 / TrajectoryWeight(model);
    std::vector<PairRow> r_rows, rd_rows, L_rows;
    const double r_sign[3] = {1.0, s, 1.0};
    const double L_sign[3] = {s, 1.0, s};
    for (int a = 0; a < 3; ++a) {
      const std::string axis = AxisName(a);
      r_rows.push_back({a, a, r_sign[a], stride[a], 1.0, name + ".com[" + axis + "]"});
      rd_rows.push_back({a, a, r_sign[a], 0.0, 1.0, name + ".com_velocity[" + axis + "]"});
      L_rows.push_back(
          {a, a, L_sign[a], 0.0, inv_weight, name + ".angular_momentum[" + axis + "]"});
    }
    // r and L follow from q and v through the momentum rows: exactly for a shift, and for a
    // mirror of a mirror-symmetric model, so their rows are redundant there. For a model that is
    // not mirror symmetric they are left out: with the q and v rows they would impose
    // com(M q) = M com(q) on the first knot's posture, a row whose gradient is of the size of
    // the model's asymmetry, which leaves the problem degenerate (docs/trajectory.md).
    const bool r_and_L_follow =
        !mirror || MeasureMirrorSymmetryDefect(model, SagittalMirror{partner}).symmetric();
    if (r_and_L_follow) AddPairRows(problem, name, roles::kCom, first, last, r_rows);
    AddPairRows(problem, name, roles::kComVelocity, first, last, rd_rows);
    if (r_and_L_follow) AddPairRows(problem, name, roles::kAngularMomentum, first, last, L_rows);
  };
  return type;
}

}  // namespace wbp
