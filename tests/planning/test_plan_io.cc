// The plan file: a write/read round trip keeps every value exactly, writing is atomic, and every
// malformed file gives an error naming the file and the JSON path of the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planning/file_hash.h"
#include "planning/plan_io.h"
#include "tests/planning/synthetic_plans.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using testing::FlyingHumanoid;
using testing::StandingQuadruped;

class PlanIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wbp_plan_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

void ExpectSamePeriodicity(const PlanPeriodicity& a, const PlanPeriodicity& b) {
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.first_knot, b.first_knot);
  EXPECT_EQ(a.last_knot, b.last_knot);
  EXPECT_EQ(a.stride, b.stride);
  EXPECT_EQ(a.mirror, b.mirror);
  ASSERT_EQ(a.joint_pairs.size(), b.joint_pairs.size());
  for (std::size_t i = 0; i < a.joint_pairs.size(); ++i) {
    EXPECT_EQ(a.joint_pairs[i].a, b.joint_pairs[i].a);
    EXPECT_EQ(a.joint_pairs[i].b, b.joint_pairs[i].b);
    EXPECT_EQ(a.joint_pairs[i].sign, b.joint_pairs[i].sign);
  }
}

void ExpectSamePlan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.model.path, b.model.path);
  EXPECT_EQ(a.model.resolved_path, b.model.resolved_path);
  EXPECT_EQ(a.model.hash, b.model.hash);
  EXPECT_EQ(a.model.frames_path, b.model.frames_path);
  EXPECT_EQ(a.model.frames_hash, b.model.frames_hash);
  EXPECT_EQ(a.spec_yaml, b.spec_yaml);
  EXPECT_EQ(a.q_names, b.q_names);
  EXPECT_EQ(a.v_names, b.v_names);
  ExpectSamePeriodicity(a.periodicity, b.periodicity);
  ASSERT_EQ(a.periodic_constraints.size(), b.periodic_constraints.size());
  for (std::size_t i = 0; i < a.periodic_constraints.size(); ++i) {
    ExpectSamePeriodicity(a.periodic_constraints[i], b.periodic_constraints[i]);
  }
  EXPECT_EQ(a.time_bounds.h_min, b.time_bounds.h_min);
  EXPECT_EQ(a.time_bounds.h_max, b.time_bounds.h_max);
  EXPECT_EQ(a.time_bounds.duration_min, b.time_bounds.duration_min);
  EXPECT_EQ(a.time_bounds.duration_max, b.time_bounds.duration_max);
  EXPECT_EQ(a.tolerances.feasibility, b.tolerances.feasibility);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t j = 0; j < a.contacts.size(); ++j) {
    const ContactModel& x = a.contacts[j];
    const ContactModel& y = b.contacts[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.frame, y.frame);
    EXPECT_EQ(x.points_on_frame, y.points_on_frame);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.surface.type, y.surface.type);
    EXPECT_EQ(x.surface.point, y.surface.point);
    EXPECT_EQ(x.surface.normal, y.surface.normal);
    EXPECT_EQ(x.surface.region, y.surface.region);
    if (x.surface.type == ContactSurface::Type::kBar) {
      EXPECT_EQ(x.surface.end_a, y.surface.end_a);
      EXPECT_EQ(x.surface.end_b, y.surface.end_b);
      EXPECT_EQ(x.surface.radius, y.surface.radius);
    }
    if (x.kind == ContactModel::Kind::kGrasp) {
      EXPECT_EQ(x.grasp.force_max, y.grasp.force_max);
      EXPECT_EQ(x.grasp.torque_max, y.grasp.torque_max);
    } else {
      EXPECT_EQ(x.cone.type, y.cone.type);
      EXPECT_EQ(x.cone.mu, y.cone.mu);
      EXPECT_EQ(x.cone.torsion, y.cone.torsion);
      if (x.cone.type == FrictionCone::Type::kLinear) {
        EXPECT_EQ(x.cone.edges, y.cone.edges);
      }
    }
    EXPECT_EQ(x.free_schedule, y.free_schedule);
    EXPECT_EQ(x.schedule, y.schedule);
    EXPECT_EQ(x.clearance, y.clearance);
    EXPECT_EQ(x.complementarity_eps, y.complementarity_eps);
  }
  ASSERT_EQ(a.collision_pairs.size(), b.collision_pairs.size());
  for (std::size_t i = 0; i < a.collision_pairs.size(); ++i) {
    EXPECT_EQ(a.collision_pairs[i].geometry_a, b.collision_pairs[i].geometry_a);
    EXPECT_EQ(a.collision_pairs[i].geometry_b, b.collision_pairs[i].geometry_b);
    EXPECT_EQ(a.collision_pairs[i].min_distance, b.collision_pairs[i].min_distance);
    EXPECT_EQ(a.collision_pairs[i].between_knots, b.collision_pairs[i].between_knots);
  }
  ASSERT_EQ(a.knots.size(), b.knots.size());
  for (std::size_t k = 0; k < a.knots.size(); ++k) {
    const PlanKnot& x = a.knots[k];
    const PlanKnot& y = b.knots[k];
    EXPECT_EQ(x.t, y.t);
    EXPECT_EQ(x.h, y.h);
    EXPECT_EQ(x.q, y.q);
    EXPECT_EQ(x.v, y.v);
    EXPECT_EQ(x.com, y.com);
    EXPECT_EQ(x.com_velocity, y.com_velocity);
    EXPECT_EQ(x.com_acceleration, y.com_acceleration);
    EXPECT_EQ(x.angular_momentum, y.angular_momentum);
    EXPECT_EQ(x.angular_momentum_rate, y.angular_momentum_rate);
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t j = 0; j < x.contacts.size(); ++j) {
      EXPECT_EQ(x.contacts[j].points_W, y.contacts[j].points_W);
      EXPECT_EQ(x.contacts[j].force_W, y.contacts[j].force_W);
      EXPECT_EQ(x.contacts[j].torque_W, y.contacts[j].torque_W);
      EXPECT_EQ(x.contacts[j].active, y.contacts[j].active);
    }
  }
  EXPECT_EQ(a.solver.backend, b.solver.backend);
  EXPECT_EQ(a.solver.status, b.solver.status);
  EXPECT_EQ(a.solver.solved, b.solver.solved);
  EXPECT_EQ(a.solver.iterations, b.solver.iterations);
  EXPECT_EQ(a.solver.time_seconds, b.solver.time_seconds);
  EXPECT_EQ(a.solver.worst_violation, b.solver.worst_violation);
  EXPECT_EQ(a.multipliers.structure, b.multipliers.structure);
  EXPECT_EQ(a.multipliers.constraints, b.multipliers.constraints);
  EXPECT_EQ(a.multipliers.quaternions, b.multipliers.quaternions);
  EXPECT_EQ(a.multipliers.lower_bounds, b.multipliers.lower_bounds);
  EXPECT_EQ(a.multipliers.upper_bounds, b.multipliers.upper_bounds);
  ASSERT_EQ(a.other_blocks.size(), b.other_blocks.size());
  for (std::size_t i = 0; i < a.other_blocks.size(); ++i) {
    EXPECT_EQ(a.other_blocks[i].name, b.other_blocks[i].name);
    EXPECT_EQ(a.other_blocks[i].values, b.other_blocks[i].values);
  }
}

// Some multipliers of awkward magnitudes (they must round-trip bit for bit).
PlanMultipliers SomeMultipliers() {
  PlanMultipliers m;
  m.structure = "fnv1a64:0123456789abcdef";
  m.constraints = Eigen::VectorXd::LinSpaced(7, -3.25, 1e3) / 3.0;
  m.quaternions = Eigen::VectorXd::Constant(1, -1.0 / 7.0);
  m.lower_bounds = Eigen::VectorXd::LinSpaced(5, 0.0, 1e-9) / 3.0;
  m.upper_bounds = Eigen::VectorXd::LinSpaced(5, 2.0, 1e-12);
  return m;
}

TEST_F(PlanIo, RoundTripKeepsEveryValue) {
  for (testing::SyntheticPlan s : {StandingQuadruped(), FlyingHumanoid()}) {
    s.plan.solver.iterations = 17;
    s.plan.solver.time_seconds = 0.123456789;
    s.plan.solver.worst_violation = 3.5e-8;
    s.plan.tolerances.feasibility = 2e-7;
    s.plan.collision_pairs.push_back({"a_collision", "b_collision", 0.015, {}});
    s.plan.collision_pairs.push_back({"a_collision", "c_collision", 0.03, {0.25, 0.5}});
    const std::string path = (dir_ / "plan.json").string();
    WritePlanFile(s.plan, path);
    const Plan back = ReadPlanFile(path);
    ExpectSamePlan(s.plan, back);
    EXPECT_EQ(PlanToJson(back), PlanToJson(s.plan));
  }
  // Multipliers round-trip; a plan without them writes none.
  testing::SyntheticPlan with = StandingQuadruped();
  with.plan.multipliers = SomeMultipliers();
  const Plan back = ParsePlanJson(PlanToJson(with.plan), "plan.json");
  ExpectSamePlan(with.plan, back);
  EXPECT_EQ(PlanToJson(back), PlanToJson(with.plan));
  EXPECT_EQ(PlanToJson(StandingQuadruped().plan).find("multipliers"), std::string::npos);
  // A version 1 plan (before multipliers) still reads.
  ordered_json v1 = ordered_json::parse(PlanToJson(StandingQuadruped().plan));
  v1["version"] = 1;
  const Plan old = ParsePlanJson(v1.dump(), "old.json");
  EXPECT_EQ(old.version, 1);
  EXPECT_TRUE(old.multipliers.empty());
  ExpectSamePlan(StandingQuadruped().plan, old);
  // The periodicity (version 3) round-trips; a plan without it writes none.
  testing::SyntheticPlan gait = FlyingHumanoid();
  gait.plan.periodicity.enabled = true;
  gait.plan.periodicity.stride = Eigen::Vector3d(0.5, 0.0, 0.0);
  gait.plan.periodicity.mirror = true;
  gait.plan.periodicity.joint_pairs = {{"l_leg_hpx", "r_leg_hpx", -1.0},
                                       {"l_leg_kny", "r_leg_kny", 1.0}};
  ExpectSamePlan(gait.plan, ParsePlanJson(PlanToJson(gait.plan), "plan.json"));
  EXPECT_EQ(PlanToJson(StandingQuadruped().plan).find("periodic"), std::string::npos);
  // A spec's own periodic entries (version 4) round-trip with their names and knots.
  PlanPeriodicity entry = gait.plan.periodicity;
  entry.name = "half_stride";
  entry.first_knot = 1;
  entry.last_knot = 4;
  gait.plan.periodic_constraints = {entry};
  const Plan read = ParsePlanJson(PlanToJson(gait.plan), "plan.json");
  ExpectSamePlan(gait.plan, read);
  EXPECT_EQ(read.periodic_constraints[0].joint_pairs[1].a, "l_leg_kny");
  // A sole's torsional friction (version 5) round-trips; a contact without it writes none.
  gait.plan.contacts[0].cone.torsion = 0.05;
  const Plan twisted = ParsePlanJson(PlanToJson(gait.plan), "plan.json");
  ExpectSamePlan(gait.plan, twisted);
  EXPECT_EQ(twisted.contacts[0].cone.torsion, 0.05);
  EXPECT_FALSE(twisted.contacts[1].cone.torsion.has_value());
  EXPECT_EQ(PlanToJson(FlyingHumanoid().plan).find("torsion"), std::string::npos);
  // The NLP's other blocks (version 6) round-trip bit for bit; a plan without them writes none.
  gait.plan.other_blocks = {
      {"friction_left_foot/normal_force_shares@3", Eigen::VectorXd::LinSpaced(4, 1.0 / 3.0, 7.25)},
      {"my_plugin/slack@0", Eigen::VectorXd::Constant(1, -1e-17)}};
  const Plan with_blocks = ParsePlanJson(PlanToJson(gait.plan), "plan.json");
  ExpectSamePlan(gait.plan, with_blocks);
  EXPECT_EQ(with_blocks.other_blocks[1].values[0], -1e-17);
  EXPECT_EQ(PlanToJson(FlyingHumanoid().plan).find("other_blocks"), std::string::npos);
  // A free schedule and unbounded time steps round-trip too.
  testing::SyntheticPlan s = StandingQuadruped();
  s.plan.contacts[1].free_schedule = true;
  s.plan.contacts[1].schedule.clear();
  s.plan.contacts[1].complementarity_eps = 1e-4;
  s.plan.time_bounds = PlanTimeBounds{};
  ExpectSamePlan(s.plan, ParsePlanJson(PlanToJson(s.plan), "plan.json"));
}

TEST_F(PlanIo, WriteIsAtomicAndRefusesWhatWouldNotReadBack) {
  testing::SyntheticPlan s = StandingQuadruped();
  const std::string path = (dir_ / "plan.json").string();
  WritePlanFile(s.plan, path);
  const std::string before = PlanToJson(s.plan);
  s.plan.knots[2].q[8] = std::nan("");
  try {
    WritePlanFile(s.plan, path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("knots[2].q[8]: is null"), std::string::npos) << e.what();
  }
  // The earlier file is intact and no temporary file is left.
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), before);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "plan.json");
  }
  EXPECT_EQ(files, 1);
}

TEST_F(PlanIo, Fnv1a64KnownValues) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
  const std::string path = (dir_ / "bytes").string();
  std::ofstream(path) << "foobar";
  EXPECT_EQ(HashFile(path), "fnv1a64:85944171f73967e8");
}

// Applies `edit` to the JSON of `base` (default: the flying humanoid plan) and expects the
// reader's message.
void ExpectReadError(const std::function<void(ordered_json&)>& edit, const std::string& message,
                     const Plan& base = FlyingHumanoid().plan) {
  ordered_json doc = ordered_json::parse(PlanToJson(base));
  edit(doc);
  try {
    ParsePlanJson(doc.dump(), "plan.json");
    ADD_FAILURE() << "no error; expected: " << message;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "got: " << e.what() << "\nexpected: " << message;
    EXPECT_EQ(std::string(e.what()).rfind("plan.json: ", 0), 0u) << e.what();
  }
}

void ExpectTextError(const std::string& text, const std::string& message) {
  try {
    ParsePlanJson(text, "plan.json");
    ADD_FAILURE() << "no error; expected: " << message;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "got: " << e.what() << "\nexpected: " << message;
  }
}

TEST(PlanRead, MalformedFieldsNameTheirPath) {
  using J = ordered_json;
  ExpectReadError([](J& d) { d["knots"][3]["q"].erase(d["knots"][3]["q"].size() - 1); },
                  "plan.json: knots[3].q: expected 37 numbers, got 36");
  ExpectReadError([](J& d) { d["knots"][1]["v"].push_back(0.0); },
                  "knots[1].v: expected 36 numbers, got 37");
  ExpectReadError([](J& d) { d["knots"][1].erase("v"); }, "knots[1].v: missing");
  ExpectReadError([](J& d) { d["knots"][0]["com"][1] = nullptr; },
                  "knots[0].com[1]: is null; expected a number");
  ExpectReadError([](J& d) { d["knots"][0]["com"][1] = "0.5"; },
                  "knots[0].com[1]: is the string \"0.5\"; expected a number");
  ExpectReadError([](J& d) { d["knots"][2]["com_velocity"] = 3; },
                  "knots[2].com_velocity: is 3; expected an array of 3 numbers");
  ExpectReadError([](J& d) { d["version"] = "1"; },
                  "version: is the string \"1\"; expected an integer");
  ExpectReadError([](J& d) { d["version"] = 7; },
                  "version: unknown version 7; this wbp reads versions 1 to 6");
  ExpectReadError(
      [](J& d) {
        d["other_blocks"] = J::array({{{"name", "b@1"}, {"values", {1.0, 2.0}}}});
        d["version"] = 5;
      },
      "other_blocks: unknown field");
  ExpectReadError(
      [](J& d) {
        d["other_blocks"] = J::array({{{"name", "b@1"}}});
      },
      "other_blocks[0].values: missing");
  ExpectReadError(
      [](J& d) {
        d["other_blocks"] = J::array({{{"name", ""}, {"values", J::array()}}});
      },
      "other_blocks[0].name: is empty; expected a block name");
  ExpectReadError(
      [](J& d) {
        d["other_blocks"] = J::array({{{"name", "b@1"}, {"values", {1.0, "x"}}}});
      },
      "other_blocks[0].values[1]: is the string \"x\"; expected a number");
  const auto periodic = [](J& d) {
    d["periodic"] = {
        {"stride", {0.5, 0.0, 0.0}},
        {"mirror", true},
        {"joint_pairs", J::array({{{"a", "l_leg_hpx"}, {"b", "r_leg_hpx"}, {"sign", -1}}})}};
  };
  ExpectReadError(
      [&](J& d) {
        periodic(d);
        d["periodic"]["joint_pairs"][0]["sign"] = 2;
      },
      "periodic.joint_pairs[0].sign: is 2.000000; expected 1 or -1");
  ExpectReadError(
      [&](J& d) {
        periodic(d);
        d["periodic"]["joint_pairs"][0]["b"] = "r_leg_hpq";
      },
      "periodic.joint_pairs[0]: names joint \"r_leg_hpq\", which is not among q_names");
  ExpectReadError(
      [&](J& d) {
        periodic(d);
        d["periodic"]["mirror"] = false;
      },
      "periodic.joint_pairs: given without mirror; expected mirror: true");
  ExpectReadError(
      [&](J& d) {
        periodic(d);
        d["version"] = 2;
      },
      "periodic");
  const auto entry = [](J& d) {
    d["periodic_constraints"] = J::array(
        {{{"name", "gait"}, {"knots", {0, 3}}, {"stride", {0.5, 0.0, 0.0}}, {"mirror", false}}});
  };
  ExpectReadError(
      [&](J& d) {
        entry(d);
        d["periodic_constraints"][0]["knots"] = {3, 3};
      },
      "periodic_constraints[0].knots: expected 0 <= first < last, got [3, 3]");
  ExpectReadError(
      [&](J& d) {
        entry(d);
        d["periodic_constraints"][0]["knots"] = {0, 9};
      },
      "periodic_constraints[0].knots: names knot 9; the plan has 6 knots");
  ExpectReadError(
      [&](J& d) {
        entry(d);
        d["periodic_constraints"][0].erase("name");
      },
      "periodic_constraints[0].name: missing");
  ExpectReadError(
      [&](J& d) {
        entry(d);
        d["version"] = 3;
      },
      "periodic_constraints");
  const auto with_multipliers = [](J& d) {
    d["multipliers"] = {{"structure", "fnv1a64:0123456789abcdef"},
                        {"constraints", {1.0, -2.0}},
                        {"quaternions", {0.5}},
                        {"lower_bounds", {0.0, 1e-3}},
                        {"upper_bounds", {2.0, 0.0}}};
  };
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["version"] = 1;
      },
      "plan.json: multipliers: unknown field");
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["multipliers"]["upper_bounds"].push_back(1.0);
      },
      "multipliers.upper_bounds: expected 2 numbers (as lower_bounds), got 3");
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["multipliers"]["lower_bounds"][1] = -1.0;
      },
      "multipliers.lower_bounds[1]: is -1; expected >= 0");
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["multipliers"]["structure"] = "abc";
      },
      "multipliers.structure: is \"abc\"; expected \"fnv1a64:\"");
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["multipliers"]["constraints"][0] = nullptr;
      },
      "multipliers.constraints[0]: is null; expected a number");
  ExpectReadError(
      [&](J& d) {
        with_multipliers(d);
        d["multipliers"].erase("quaternions");
      },
      "multipliers.quaternions: missing");
  ExpectReadError([](J& d) { d["format"] = "wbp-ik"; },
                  "format: is \"wbp-ik\"; expected \"wbp-plan\"");
  ExpectReadError([](J& d) { d.erase("format"); }, "format: missing");
  ExpectReadError([](J& d) { d["knots"][0]["extra"] = 1; },
                  "knots[0].extra: unknown field; expected one of");
  ExpectReadError([](J& d) { d["knots"][0]["h"] = 0.1; }, "knots[0].h: unknown field");
  ExpectReadError([](J& d) { d["knots"][2]["q"][3] = 0.9; },
                  "knots[2].q[3:7]: base quaternion (w, x, y, z) has norm");
  ExpectReadError([](J& d) { d["knots"][2]["t"] = d["knots"][1]["t"]; },
                  "knots[2].t: is 0.05, not after knots[1].t = 0.05; expected increasing times");
  ExpectReadError([](J& d) { d["knots"][2]["h"] = 0.5; },
                  "knots[2].h: is 0.5 but t - t_prev = 0.07");
  ExpectReadError([](J& d) { d["knots"][2]["h"] = -0.07; },
                  "knots[2].h: is -0.07; expected a number > 0");
  ExpectReadError([](J& d) { d["knots"] = J::array(); }, "knots: is empty");
  ExpectReadError([](J& d) { d["knots"][1]["contacts"].erase(2); },
                  "knots[1].contacts: expected 3 contact states (one per contact), got 2");
  ExpectReadError([](J& d) { d["knots"][4]["contacts"][0]["points"].erase(1); },
                  "knots[4].contacts[0].points: expected 4 points, got 3");
  ExpectReadError([](J& d) { d["knots"][4]["contacts"][0]["active"] = true; },
                  "knots[4].contacts[0].active: true but contacts[0].schedule[4] is false");
  ExpectReadError([](J& d) { d["contacts"][1]["schedule"].erase(0); },
                  "contacts[1].schedule: expected 6 flags (one per knot), got 5");
  ExpectReadError([](J& d) { d["contacts"][1]["schedule"] = "sometimes"; },
                  "contacts[1].schedule: is \"sometimes\"; expected \"free\" or one flag per knot");
  ExpectReadError([](J& d) { d["contacts"][0]["kind"] = "foot"; },
                  "contacts[0].kind: is \"foot\"; expected \"point\", \"surface\" or \"grasp\"");
  ExpectReadError([](J& d) { d["contacts"][1]["name"] = "l_sole"; },
                  "contacts[1].name: duplicate contact name \"l_sole\"");
  ExpectReadError(
      [](J& d) {
        d["contacts"][0]["surface"]["normal"] = {0, 0, 2};
      },
      "contacts[0].surface.normal: has norm 2; expected a unit vector");
  ExpectReadError([](J& d) { d["contacts"][0]["surface"]["type"] = "sphere"; },
                  "contacts[0].surface.type: is \"sphere\"; expected \"plane\" or \"bar\"");
  ExpectReadError(
      [](J& d) {
        auto& region = d["contacts"][0]["surface"]["region"];
        std::swap(region[1], region[2]);
      },
      "contacts[0].surface.region: turns clockwise or goes straight at point");
  ExpectReadError([](J& d) { d["contacts"][0]["surface"]["region"][2][2] = 0.1; },
                  "contacts[0].surface.region[2]: is 0.1 m off the plane");
  ExpectReadError([](J& d) { d["contacts"][2]["surface"]["radius"] = -0.01; },
                  "contacts[2].surface.radius: is -0.01; expected a number >= 0");
  ExpectReadError([](J& d) { d["contacts"][2].erase("grasp"); },
                  "contacts[2].grasp: missing; a grasp needs its limits");
  ExpectReadError([](J& d) { d["contacts"][0]["friction"]["cone"] = "round"; },
                  "contacts[0].friction.cone: is \"round\"; expected \"exact\" or \"linear\"");
  ExpectReadError([](J& d) { d["contacts"][0]["friction"]["torsion"] = -0.1; },
                  "contacts[0].friction.torsion: is -0.1; expected a number >= 0");
  ExpectReadError(
      [](J& d) {
        d["contacts"][0]["friction"]["torsion"] = 0.05;
        d["version"] = 4;
      },
      "contacts[0].friction.torsion: unknown field");
  // A point contact (the standing quadruped's feet) has no torque, so no torsional friction.
  ExpectReadError([](J& d) { d["contacts"][0]["friction"]["torsion"] = 0.05; },
                  "contacts[0].friction.torsion: given for a point contact; only a surface "
                  "contact has it",
                  StandingQuadruped().plan);
  ExpectReadError([](J& d) { d["contacts"][0]["friction"]["edges"] = 2; },
                  "contacts[0].friction.edges: is 2; expected >= 3");
  ExpectReadError([](J& d) { d["contacts"][0]["friction"]["mu"] = 0; },
                  "contacts[0].friction.mu: is 0; expected a number > 0");
  ExpectReadError([](J& d) { d["contacts"][0]["points_on_frame"] = J::array(); },
                  "contacts[0].points_on_frame: expected at least 1 point");
  ExpectReadError([](J& d) { d["model"]["hash"] = "md5:1234"; },
                  "model.hash: is \"md5:1234\"; expected \"fnv1a64:\" and 16 lower-case hex");
  ExpectReadError([](J& d) { d["model"].erase("path"); }, "model.path: missing");
  ExpectReadError([](J& d) { d["q_names"][0] = "x"; }, "q_names[0]: is \"x\"; expected \"base_x\"");
  ExpectReadError([](J& d) { d["v_names"].erase(10); },
                  "v_names: has 35 names for 37 q_names; expected one fewer");
  ExpectReadError([](J& d) { d["time_bounds"]["h_min"] = 1.0; },
                  "time_bounds.h_max: is below h_min");
  ExpectReadError([](J& d) { d["solver"].erase("status"); }, "solver.status: missing");
  ExpectReadError(
      [](J& d) {
        d["collision_pairs"] = J::array({{{"a", "x"}, {"b", "y"}, {"min_distance", -0.1}}});
      },
      "collision_pairs[0].min_distance: is -0.1; expected a number >= 0");
  ExpectReadError(
      [](J& d) {
        d["collision_pairs"] = J::array({{{"a", "x"}}});
      },
      "collision_pairs[0].b: missing");
}

TEST(PlanRead, MalformedTextNamesTheProblem) {
  ExpectTextError("{", "plan.json: malformed JSON");
  ExpectTextError("[1, 2]", "plan.json: (top level): is an array; expected an object");
  // JSON has no NaN; a number too large for a double is an error too, not an infinity.
  const std::string text = PlanToJson(FlyingHumanoid().plan);
  const std::string t1 = "\"t\": 0.05";
  ASSERT_NE(text.find(t1), std::string::npos);
  std::string nan = text;
  nan.replace(nan.find(t1), t1.size(), "\"t\": NaN");
  ExpectTextError(nan, "plan.json: malformed JSON");
  std::string huge = text;
  huge.replace(huge.find(t1), t1.size(), "\"t\": 1e999");
  ExpectTextError(huge,
                  "plan.json: malformed JSON: [json.exception.out_of_range.406] number overflow");
}

TEST_F(PlanIo, FilesAreRegularAndBounded) {
  try {
    ReadPlanFile((dir_ / "missing.json").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json: no such file"), std::string::npos);
  }
  try {
    ReadPlanFile(dir_.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos);
  }
  const std::string path = (dir_ / "plan.json").string();
  WritePlanFile(StandingQuadruped().plan, path);
  PlanReadOptions options;
  options.max_bytes = 100;
  try {
    ReadPlanFile(path, options);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit of 100 bytes"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadPlanFile(path).num_knots(), 5);
}

}  // namespace
}  // namespace wbp
