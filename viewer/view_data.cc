#include "viewer/view_data.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "planning/contact_geometry.h"
#include "planning/contact_model.h"
#include "planning/plan_playback.h"
#include "viewer/base64.h"

namespace wbp::viewer {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Poses of every body and the CoM at each configuration, base64 float32 arrays.
void AddSamples(const Model& model, const std::vector<double>& times,
                const std::vector<Eigen::VectorXd>& configurations, nlohmann::json& out) {
  KinematicsData data(model);
  std::vector<float> poses;
  std::vector<float> com;
  poses.reserve(configurations.size() * model.num_bodies() * 7);
  for (const Eigen::VectorXd& q : configurations) {
    ForwardKinematics(model, data, q);
    CenterOfMass(model, data);
    for (int b = 0; b < model.num_bodies(); ++b) {
      const Eigen::Isometry3d& X = data.X_WB[b];
      const Eigen::Quaterniond r(X.linear());
      for (double x : {X.translation().x(), X.translation().y(), X.translation().z(), r.x(), r.y(),
                       r.z(), r.w()}) {
        poses.push_back(static_cast<float>(x));
      }
    }
    for (int i = 0; i < 3; ++i) com.push_back(static_cast<float>(data.p_WCm[i]));
  }
  out["samples"] = {{"t", times},
                    {"bodies", model.num_bodies()},
                    {"poses", Base64(poses.data(), poses.size() * sizeof(float))},
                    {"com", Base64(com.data(), com.size() * sizeof(float))}};
}

nlohmann::json SurfaceJson(const ContactSurface& s) {
  nlohmann::json out;
  out["type"] = ToString(s.type);
  if (s.type == ContactSurface::Type::kPlane) {
    out["point"] = Vec(s.point);
    out["normal"] = Vec(s.normal);
    out["region"] = nlohmann::json::array();
    for (const Eigen::Vector3d& p : s.region) out["region"].push_back(Vec(p));
  } else {
    out["end_a"] = Vec(s.end_a);
    out["end_b"] = Vec(s.end_b);
    out["radius"] = s.radius;
  }
  return out;
}

nlohmann::json Common(const Model& model, const VisualModel& visual_model,
                      const ViewDataOptions& options, RobotGeometryStatistics* statistics,
                      std::vector<std::string>& warnings) {
  if (options.samples_per_interval < 1) {
    throw std::invalid_argument("samples_per_interval must be >= 1");
  }
  nlohmann::json out;
  out["format"] = "wbp-view";
  out["version"] = 1;
  out["title"] = options.title;
  out["model"] = {
      {"name", model.name}, {"mass", model.total_mass}, {"bodies", nlohmann::json::array()}};
  for (const Body& body : model.bodies) out["model"]["bodies"].push_back(body.name);
  out["geometry"] =
      RobotGeometryJson(model, visual_model, options.max_triangles, statistics, warnings);
  out["options"] = {{"friction_cones", options.friction_cones}};
  return out;
}

}  // namespace

nlohmann::json PlanViewData(const Model& model, const VisualModel& visual_model, const Plan& plan,
                            const PlanCheckReport* check, const ViewDataOptions& options,
                            RobotGeometryStatistics* statistics,
                            std::vector<std::string>& warnings) {
  if (plan.knots.empty()) throw std::invalid_argument("the plan has no knots");
  if (plan.q_names != model.q_names) {
    throw std::invalid_argument("the plan's coordinates do not match model '" + model.name + "'");
  }
  nlohmann::json out = Common(model, visual_model, options, statistics, warnings);
  out["kind"] = "plan";
  const int S = options.samples_per_interval;
  std::vector<double> times;
  std::vector<Eigen::VectorXd> configurations;
  Eigen::VectorXd q(model.nq);
  for (int k = 0; k < plan.num_knots(); ++k) {
    if (k > 0) {
      for (int j = 1; j < S; ++j) {
        const double t = plan.knots[k - 1].t + (plan.knots[k].t - plan.knots[k - 1].t) * j / S;
        InterpolateConfiguration(model, plan, t, q);
        times.push_back(t);
        configurations.push_back(q);
      }
    }
    times.push_back(plan.knots[k].t);
    configurations.push_back(plan.knots[k].q);
  }
  AddSamples(model, times, configurations, out);
  out["samples"]["per_interval"] = S;

  // The scene: every distinct contact surface.
  nlohmann::json surfaces = nlohmann::json::array();
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactModel& c : plan.contacts) {
    const nlohmann::json surface = SurfaceJson(c.surface);
    auto it = std::find(surfaces.begin(), surfaces.end(), surface);
    const int surface_index = static_cast<int>(it - surfaces.begin());
    if (it == surfaces.end()) surfaces.push_back(surface);
    nlohmann::json contact;
    contact["name"] = c.name;
    contact["frame"] = c.frame;
    contact["kind"] = ToString(c.kind);
    contact["surface"] = surface_index;
    contact["mu"] = c.kind == ContactModel::Kind::kGrasp ? 0.0 : c.cone.mu;
    contact["free_schedule"] = c.free_schedule;
    contacts.push_back(contact);
  }
  out["scene"] = {{"surfaces", surfaces}};

  nlohmann::json knots;
  std::vector<double> t, h, residual;
  nlohmann::json com = nlohmann::json::array(), com_velocity = nlohmann::json::array(),
                 momentum = nlohmann::json::array();
  for (const PlanKnot& knot : plan.knots) {
    t.push_back(knot.t);
    h.push_back(knot.h);
    com.push_back(Vec(knot.com));
    com_velocity.push_back(Vec(knot.com_velocity));
    momentum.push_back(Vec(knot.angular_momentum));
  }
  for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
    const ContactModel& c = plan.contacts[j];
    nlohmann::json point = nlohmann::json::array(), force = nlohmann::json::array(),
                   normal = nlohmann::json::array(), active = nlohmann::json::array(),
                   normal_force = nlohmann::json::array();
    for (const PlanKnot& knot : plan.knots) {
      const PlanContactState& s = knot.contacts[j];
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& p : s.points_W) mean += p;
      if (!s.points_W.empty()) mean /= static_cast<double>(s.points_W.size());
      const Eigen::Vector3d n = SurfaceNormal(c.surface, mean);
      point.push_back(Vec(mean));
      force.push_back(Vec(s.force_W));
      normal.push_back(Vec(n));
      normal_force.push_back(c.kind == ContactModel::Kind::kGrasp ? s.force_W.norm()
                                                                  : s.force_W.dot(n));
      active.push_back(s.active);
    }
    contacts[j]["point"] = point;
    contacts[j]["force"] = force;
    contacts[j]["normal"] = normal;
    contacts[j]["normal_force"] = normal_force;
    contacts[j]["active"] = active;
  }
  out["contacts"] = contacts;
  knots["t"] = t;
  knots["h"] = h;
  knots["com"] = com;
  knots["com_velocity"] = com_velocity;
  knots["angular_momentum"] = momentum;
  if (check != nullptr) {
    knots["residual"] = check->knot_worst;
    const ResidualCategory* worst = check->worst();
    out["check"] = {{"ok", check->ok()},
                    {"tolerance", check->tolerance},
                    {"weight", check->weight},
                    {"worst_category", worst != nullptr ? worst->name : ""},
                    {"worst", worst != nullptr ? worst->scaled() : 0.0},
                    {"worst_knot", worst != nullptr ? worst->knot : -1}};
  }
  out["knots"] = knots;
  out["weight"] = model.total_mass * model.gravity_W.norm();
  out["solver"] = {{"backend", plan.solver.backend},
                   {"status", plan.solver.status},
                   {"solved", plan.solver.solved},
                   {"iterations", plan.solver.iterations}};
  return out;
}

nlohmann::json PostureViewData(const Model& model, const VisualModel& visual_model,
                               const std::vector<Eigen::VectorXd>& postures,
                               const ViewDataOptions& options, RobotGeometryStatistics* statistics,
                               std::vector<std::string>& warnings) {
  if (postures.empty()) throw std::invalid_argument("no posture to show");
  for (const Eigen::VectorXd& q : postures) {
    if (q.size() != model.nq) {
      throw std::invalid_argument("a posture has " + std::to_string(q.size()) +
                                  " coordinates; model '" + model.name +
                                  "' has nq = " + std::to_string(model.nq));
    }
  }
  nlohmann::json out = Common(model, visual_model, options, statistics, warnings);
  out["kind"] = "posture";
  std::vector<double> times;
  for (std::size_t i = 0; i < postures.size(); ++i) times.push_back(static_cast<double>(i));
  AddSamples(model, times, postures, out);
  out["samples"]["per_interval"] = 1;
  out["scene"] = {{"surfaces", nlohmann::json::array()}};
  out["contacts"] = nlohmann::json::array();
  out["knots"] = {{"t", times}};
  return out;
}

}  // namespace wbp::viewer
