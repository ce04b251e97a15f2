#include "messaging/plan_messages.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "core/model/robot_state.h"
#include "planning/plan_io.h"

namespace wbp {

std::int64_t NowMicroseconds() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::vector<std::string> JointNames(const Model& model) {
  std::vector<std::string> names;
  for (const Body& body : model.bodies) {
    if (!body.joint_name.empty() && body.idx_q >= 0) names.push_back(body.joint_name);
  }
  return names;
}

std::vector<lcmt_wbp_residual> ResidualsOf(const PlanCheckReport& check) {
  std::vector<lcmt_wbp_residual> residuals;
  for (const ResidualCategory& c : check.categories) {
    lcmt_wbp_residual r{};
    r.name = c.name;
    r.unit = c.unit;
    r.worst = c.worst;
    r.scaled = c.scaled();
    r.tolerance = check.tolerance;
    r.knot = c.knot;
    r.where = c.contact.empty() ? c.detail : c.contact + (c.detail.empty() ? "" : " " + c.detail);
    r.ok = c.scaled() <= check.tolerance;
    residuals.push_back(r);
  }
  return residuals;
}

namespace {

void Copy3(const Eigen::Vector3d& v, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

lcmt_wbp_plan PlanToMessage(const Plan& plan, const Model& model, const PlanCheckReport* check,
                            bool solved, const std::string& message, bool include_json) {
  lcmt_wbp_plan m{};
  m.utime = NowMicroseconds();
  m.solved = solved;
  m.message = message;
  m.model_name = model.name;
  m.model_hash = plan.model.hash;
  m.q_names = plan.q_names;
  m.num_q = static_cast<int>(m.q_names.size());
  m.v_names = plan.v_names;
  m.num_v = static_cast<int>(m.v_names.size());
  m.joint_names = JointNames(model);
  m.num_joints = static_cast<int>(m.joint_names.size());
  for (const ContactModel& c : plan.contacts) {
    m.contact_names.push_back(c.name);
    m.contact_frames.push_back(c.frame);
  }
  m.num_contacts = static_cast<int>(plan.contacts.size());
  for (const PlanKnot& k : plan.knots) {
    lcmt_wbp_plan_knot knot{};
    knot.t = k.t;
    knot.q.assign(k.q.data(), k.q.data() + k.q.size());
    knot.num_q = static_cast<int>(knot.q.size());
    knot.v.assign(k.v.data(), k.v.data() + k.v.size());
    knot.num_v = static_cast<int>(knot.v.size());
    Copy3(k.com, knot.com);
    Copy3(k.com_velocity, knot.com_velocity);
    Copy3(k.com_acceleration, knot.com_acceleration);
    Copy3(model.total_mass * k.com_velocity, knot.linear_momentum);
    Copy3(k.angular_momentum, knot.angular_momentum);
    Copy3(k.angular_momentum_rate, knot.angular_momentum_rate);
    for (const PlanContactState& c : k.contacts) {
      lcmt_wbp_contact_state state{};
      for (const Eigen::Vector3d& p : c.points_W) state.p_WP.push_back({p.x(), p.y(), p.z()});
      state.num_points = static_cast<int>(state.p_WP.size());
      Copy3(c.force_W, state.f_W);
      Copy3(c.torque_W, state.tau_W);
      state.active = c.active;
      knot.contacts.push_back(state);
    }
    knot.num_contacts = static_cast<int>(knot.contacts.size());
    m.knots.push_back(std::move(knot));
  }
  m.num_knots = static_cast<int>(m.knots.size());
  if (check) m.residuals = ResidualsOf(*check);
  m.num_residuals = static_cast<int>(m.residuals.size());
  if (include_json) m.plan_json = PlanToJson(plan);
  return m;
}

std::string PostureFileText(const IkSpec& spec, const std::vector<IkSolution>& solutions) {
  const Model& model = *spec.model;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  if (spec.samples.size() <= 1 && solutions.size() == 1) {
    return RobotStateToJson(model, solutions.front().q, v);
  }
  nlohmann::ordered_json document;
  document["times"] = nlohmann::ordered_json::array();
  document["states"] = nlohmann::ordered_json::array();
  for (const IkSolution& s : solutions) {
    document["times"].push_back(s.time);
    document["states"].push_back(nlohmann::ordered_json::parse(RobotStateToJson(model, s.q, v)));
  }
  return document.dump(2) + "\n";
}

lcmt_wbp_posture PostureToMessage(const IkSpec& spec, const std::vector<IkSolution>& solutions,
                                  bool solved, const std::string& message) {
  const Model& model = *spec.model;
  lcmt_wbp_posture m{};
  m.utime = NowMicroseconds();
  m.solved = solved;
  m.message = message;
  m.model_name = model.name;
  m.q_names = model.q_names;
  m.num_q = static_cast<int>(m.q_names.size());
  for (const IkSolution& s : solutions) {
    m.t.push_back(s.time);
    m.q.emplace_back(s.q.data(), s.q.data() + s.q.size());
    m.worst_violation.push_back(s.check.worst());
  }
  m.num_samples = static_cast<int>(solutions.size());
  if (!solutions.empty()) {
    const IkSolution& last = solutions.back();
    for (const EntryCheck& e : last.check.entries) {
      lcmt_wbp_residual r{};
      r.name = e.name;
      r.unit = "m or rad";  // the entry's natural unit (planning/ik_check.h)
      r.worst = e.violation;
      r.scaled = e.violation;
      r.tolerance = last.tolerance;
      r.knot = last.knot;
      r.where = e.type + (e.checked ? ": " : ", not checked: ") + e.detail;
      r.ok = e.checked && e.violation <= last.tolerance;
      m.residuals.push_back(r);
    }
    m.state_json = PostureFileText(spec, solutions);
  }
  m.num_residuals = static_cast<int>(m.residuals.size());
  return m;
}

}  // namespace wbp
