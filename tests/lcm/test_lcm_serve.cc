// `wbp serve` end to end on an LCM bus (docs/lcm.md). ctest runs each test in its own network
// namespace (tests/lcm/run_isolated.sh: `unshare -r -n` with a multicast route on lo), so the
// tests have a bus each; a test skips when the bus cannot be opened. Each test starts the
// server as a child process, talks to it with lcm::LCM directly (and with `wbp request`,
// `wbp listen`, lcm-logger and lcm-logplayer) and checks every answer.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/model/urdf_loader.h"
#include "planning/plan_check.h"
#include "planning/plan_io.h"
#include "wbp/lcmt_wbp_cancel.hpp"
#include "wbp/lcmt_wbp_plan.hpp"
#include "wbp/lcmt_wbp_plan_request.hpp"
#include "wbp/lcmt_wbp_progress.hpp"
#include "wbp/lcmt_wbp_result.hpp"
#include "wbp/lcmt_wbp_server_status.hpp"

namespace wbp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kSource = WBP_SOURCE_DIR;
const std::string kWbp = WBP_EXE;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A child process (argv[0] a path), its stderr and stdout in files.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(log.c_str(), "w", stderr);
      std::freopen((log + ".out").c_str(), "w", stdout);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  void Signal(int signal) { kill(pid_, signal); }
  // The exit code, or -1 if it did not exit within `seconds` (then killed), -2 on a signal.
  int Wait(double seconds) {
    const Clock::time_point end = Clock::now() + std::chrono::milliseconds(int(1e3 * seconds));
    int status = 0;
    while (Clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  std::string Log() const { return ReadText(log_); }
  std::string Out() const { return ReadText(log_ + ".out"); }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string log_;
};

// Collects what the server publishes.
class Bus {
 public:
  Bus() {
    if (!lcm_.good()) return;
    lcm_.subscribe("WBP_RESULT", &Bus::OnResult, this)->setQueueCapacity(1000);
    lcm_.subscribe("WBP_PROGRESS", &Bus::OnProgress, this)->setQueueCapacity(10000);
    lcm_.subscribe("WBP_STATUS", &Bus::OnStatus, this)->setQueueCapacity(1000);
    lcm_.subscribe("WBP_PLAN", &Bus::OnPlan, this)->setQueueCapacity(100);
  }
  bool good() { return lcm_.good(); }
  lcm::LCM& lcm() { return lcm_; }

  // Handles messages until `done` or `seconds` pass; returns done().
  bool WaitFor(const std::function<bool()>& done, double seconds) {
    const Clock::time_point end = Clock::now() + std::chrono::milliseconds(int(1e3 * seconds));
    while (!done() && Clock::now() < end) lcm_.handleTimeout(20);
    return done();
  }
  // Waits for a heartbeat: the server is up and subscribed.
  bool WaitForServer(double seconds = 20) {
    return WaitFor([this] { return !status.empty(); }, seconds);
  }
  const lcmt_wbp_result* Result(const std::string& id) const {
    for (const auto& r : results) {
      if (r.request_id == id) return &r;
    }
    return nullptr;
  }
  int CountResults(const std::string& id) const {
    int n = 0;
    for (const auto& r : results) n += r.request_id == id;
    return n;
  }
  bool HasPhase(const std::string& id, int phase) const {
    for (const auto& p : progress) {
      if (p.request_id == id && p.phase == phase) return true;
    }
    return false;
  }
  bool WaitForResult(const std::string& id, double seconds) {
    return WaitFor([&] { return Result(id) != nullptr; }, seconds);
  }

  std::vector<lcmt_wbp_result> results;
  std::vector<lcmt_wbp_progress> progress;
  std::vector<lcmt_wbp_server_status> status;
  std::vector<lcmt_wbp_plan> plans;

 private:
  template <typename M>
  static void Decode(const lcm::ReceiveBuffer* b, std::vector<M>* out) {
    M m{};
    if (m.decode(b->data, 0, b->data_size) >= 0) out->push_back(std::move(m));
  }
  void OnResult(const lcm::ReceiveBuffer* b, const std::string&) { Decode(b, &results); }
  void OnProgress(const lcm::ReceiveBuffer* b, const std::string&) { Decode(b, &progress); }
  void OnStatus(const lcm::ReceiveBuffer* b, const std::string&) { Decode(b, &status); }
  void OnPlan(const lcm::ReceiveBuffer* b, const std::string&) { Decode(b, &plans); }

  // LCM's default group with a 4 MB receive buffer (capped by net.core.rmem_max): a solved
  // trot's result and plan arrive together, about 320 kB, more than the default 212 kB buffer
  // holds (docs/lcm.md "Large messages and bursts").
  lcm::LCM lcm_{"udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"};
};

lcmt_wbp_plan_request Request(const std::string& id, const std::string& spec_path, int8_t kind) {
  lcmt_wbp_plan_request r{};
  r.utime = 0;
  r.request_id = id;
  r.client_name = "test_lcm_serve";
  r.kind = kind;
  r.spec_yaml = ReadText(spec_path);
  r.spec_name = fs::path(spec_path).filename().string();
  r.spec_directory = fs::path(spec_path).parent_path().string();
  r.tolerance = 0;
  r.max_seconds = 0;
  r.deadline_seconds = 0;
  return r;
}

const std::string kReach = kSource + "/tests/lcm/specs/reach.yaml";
const std::string kFlight = kSource + "/tests/lcm/specs/flight.yaml";
const std::string kClosePairs = kSource + "/tests/lcm/specs/close_pairs.yaml";
const std::string kIkClosePairs = kSource + "/tests/planning/specs/ik_close_pairs.yaml";
const std::string kTrot = kSource + "/examples/plans/quadruped_walking_trot.yaml";

const std::string kLanding = kSource + "/examples/plans/quadruped_landing_uneven.yaml";

// A trajectory request that runs until cancelled or past its deadline: the contact-implicit
// landing (about 2000 IPOPT iterations, tens of seconds) to a tolerance of 1e-14. (The walking
// trot, used before, now ends in well under a second, unsolved at that tolerance.)
lcmt_wbp_plan_request LongRequest(const std::string& id) {
  lcmt_wbp_plan_request r = Request(id, kLanding, lcmt_wbp_plan_request::KIND_TRAJECTORY);
  r.tolerance = 1e-14;
  r.max_seconds = 120;
  return r;
}

class LcmServe : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!bus_.good()) {
      GTEST_SKIP() << "no LCM bus (needs a multicast route; ctest runs this test through "
                      "tests/lcm/run_isolated.sh)";
    }
    dir_ =
        fs::temp_directory_path() /
        ("wbp_lcm_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
         "_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (HasFailure() && server_) std::cerr << "server log:\n" << server_->Log() << "\n";
    server_.reset();
    std::error_code ignored;
    if (!HasFailure()) fs::remove_all(dir_, ignored);
  }
  void StartServer(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {kWbp, "serve", "--status-interval", "0.2"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    server_ = std::make_unique<Child>(argv, (dir_ / "serve.log").string());
    ASSERT_TRUE(bus_.WaitForServer()) << "no heartbeat from wbp serve:\n" << server_->Log();
  }
  void Send(const lcmt_wbp_plan_request& r) { bus_.lcm().publish("WBP_REQUEST", &r); }
  void Cancel(const std::string& id) {
    lcmt_wbp_cancel c{};
    c.utime = 0;
    c.request_id = id;
    c.client_name = "test_lcm_serve";
    bus_.lcm().publish("WBP_CANCEL", &c);
  }
  void SendRaw(const std::string& bytes) {
    bus_.lcm().publish("WBP_REQUEST", bytes.data(), static_cast<unsigned>(bytes.size()));
  }
  // The error result of the next unreadable message (request id "") after `before` of them.
  const lcmt_wbp_result* ErrorAfter(std::size_t before) {
    auto count = [&] {
      std::size_t n = 0;
      for (const auto& r : bus_.results) n += r.request_id.empty();
      return n;
    };
    if (!bus_.WaitFor([&] { return count() > before; }, 10)) return nullptr;
    std::size_t n = 0;
    for (const auto& r : bus_.results) {
      if (r.request_id.empty() && n++ == before) return &r;
    }
    return nullptr;
  }

  Bus bus_;
  fs::path dir_;
  std::unique_ptr<Child> server_;
};

// An IK request and a small trajectory request: progress, SOLVED results that the checkers
// accept, the plan also on WBP_PLAN; `wbp request` writes the posture and exits 0.
TEST_F(LcmServe, SolvesAnIkAndATrajectoryRequest) {
  StartServer({"--workers", "2"});
  Send(Request("ik-1", kReach, lcmt_wbp_plan_request::KIND_IK));
  Send(Request("traj-1", kFlight, lcmt_wbp_plan_request::KIND_TRAJECTORY));
  ASSERT_TRUE(bus_.WaitForResult("ik-1", 60));
  ASSERT_TRUE(bus_.WaitForResult("traj-1", 120));

  const lcmt_wbp_result& ik = *bus_.Result("ik-1");
  EXPECT_EQ(ik.status, lcmt_wbp_result::STATUS_SOLVED) << ik.message;
  EXPECT_EQ(ik.kind, lcmt_wbp_plan_request::KIND_IK);
  ASSERT_EQ(ik.posture.num_samples, 1);
  EXPECT_EQ(ik.posture.num_q, 6);
  EXPECT_TRUE(ik.posture.solved);
  EXPECT_LE(ik.posture.worst_violation[0], 1e-7);
  int found = 0;
  for (const auto& r : ik.posture.residuals) {
    if (r.name != "tool_at_target") continue;
    ++found;
    EXPECT_TRUE(r.ok) << r.where;
    EXPECT_LE(r.worst, 1e-7);
  }
  EXPECT_EQ(found, 1);
  EXPECT_NE(ik.posture.state_json.find("joints"), std::string::npos);
  EXPECT_TRUE(bus_.HasPhase("ik-1", lcmt_wbp_progress::PHASE_QUEUED));
  EXPECT_TRUE(bus_.HasPhase("ik-1", lcmt_wbp_progress::PHASE_CHECKING));

  const lcmt_wbp_result& traj = *bus_.Result("traj-1");
  ASSERT_EQ(traj.status, lcmt_wbp_result::STATUS_SOLVED) << traj.message;
  const lcmt_wbp_plan& plan = traj.plan;
  EXPECT_TRUE(plan.solved);
  ASSERT_EQ(plan.num_knots, 6);
  EXPECT_NEAR(plan.knots.back().t - plan.knots.front().t, 0.2, 1e-9);
  EXPECT_EQ(plan.knots[0].num_q, plan.num_q);
  EXPECT_GT(traj.iterations, 0);
  ASSERT_GT(plan.num_residuals, 0);
  for (const auto& r : plan.residuals) EXPECT_TRUE(r.ok) << r.name << " " << r.scaled;
  // No contact: the CoM falls freely.
  for (const auto& knot : plan.knots) EXPECT_NEAR(knot.com_acceleration[2], -9.81, 1e-3);
  EXPECT_TRUE(bus_.HasPhase("traj-1", lcmt_wbp_progress::PHASE_SOLVING));
  // The plan file text reads back and passes the independent check on its own.
  const Plan parsed = ParsePlanJson(plan.plan_json, "traj-1");
  const Model model = LoadUrdfModel(kSource + "/models/quadruped/quadruped.urdf");
  EXPECT_TRUE(CheckPlan(parsed, model).ok());
  ASSERT_TRUE(bus_.WaitFor([&] { return !bus_.plans.empty(); }, 5)) << "nothing on WBP_PLAN";
  EXPECT_EQ(bus_.plans[0].request_id, "traj-1");

  // The client: progress on stderr, the posture file, exit 0.
  const std::string out = (dir_ / "posture.json").string();
  Child client({kWbp, "request", kReach, "-o", out, "--timeout", "60"},
               (dir_ / "request.log").string());
  EXPECT_EQ(client.Wait(90), 0) << client.Log() << client.Out();
  EXPECT_NE(client.Out().find(": solved"), std::string::npos) << client.Out();
  EXPECT_NE(ReadText(out).find("joints"), std::string::npos);
  // The model was loaded once: the heartbeat counts one cached model per URDF.
  bus_.WaitFor([&] { return false; }, 0.5);
  EXPECT_EQ(bus_.status.back().num_models_cached, 2);
}

// Unreadable messages and bad specs get ERROR results naming what was wrong; the server
// carries on and solves the next request.
TEST_F(LcmServe, AnswersBadMessagesAndCarriesOn) {
  StartServer({"--max-message-bytes", "8192"});
  std::size_t errors = 0;
  SendRaw("this is not an LCM message of any wbp type");
  const lcmt_wbp_result* e = ErrorAfter(errors++);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->status, lcmt_wbp_result::STATUS_ERROR);
  EXPECT_NE(e->message.find("wrong fingerprint"), std::string::npos) << e->message;

  lcmt_wbp_plan_request good = Request("x", kReach, lcmt_wbp_plan_request::KIND_IK);
  std::string bytes(good.getEncodedSize(), '\0');
  good.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  SendRaw(bytes.substr(0, bytes.size() / 2));
  e = ErrorAfter(errors++);
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->message.find("truncated"), std::string::npos) << e->message;
  SendRaw("abc");
  e = ErrorAfter(errors++);
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->message.find("truncated"), std::string::npos) << e->message;

  lcmt_wbp_plan_request big = Request("big", kReach, lcmt_wbp_plan_request::KIND_IK);
  big.spec_yaml += "\n#" + std::string(20000, 'x') + "\n";
  Send(big);
  e = ErrorAfter(errors++);
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->message.find("oversized"), std::string::npos) << e->message;

  auto expect_error = [&](lcmt_wbp_plan_request r, const std::string& words) {
    Send(r);
    ASSERT_TRUE(bus_.WaitForResult(r.request_id, 20)) << r.request_id;
    const lcmt_wbp_result& result = *bus_.Result(r.request_id);
    EXPECT_EQ(result.status, lcmt_wbp_result::STATUS_ERROR) << r.request_id;
    EXPECT_NE(result.message.find(words), std::string::npos)
        << r.request_id << ": " << result.message;
  };
  lcmt_wbp_plan_request malformed = Request("malformed", kReach, lcmt_wbp_plan_request::KIND_IK);
  malformed.spec_yaml = "model: [unclosed\nconstraints: {\n";
  expect_error(malformed, "malformed YAML");
  lcmt_wbp_plan_request unknown = Request("unknown-model", kReach, lcmt_wbp_plan_request::KIND_IK);
  unknown.model_path = "no/such/robot.urdf";
  expect_error(unknown, "unknown model 'no/such/robot.urdf'");
  lcmt_wbp_plan_request nan = Request("nan", kReach, lcmt_wbp_plan_request::KIND_IK);
  nan.tolerance = std::numeric_limits<double>::quiet_NaN();
  expect_error(nan, "NaN in field tolerance");
  lcmt_wbp_plan_request nan_spec =
      Request("nan-spec", kFlight, lcmt_wbp_plan_request::KIND_TRAJECTORY);
  nan_spec.spec_yaml.replace(nan_spec.spec_yaml.find("duration: 0.2"), 13, "duration: .nan");
  expect_error(nan_spec, "duration");
  lcmt_wbp_plan_request kind = Request("kind", kReach, 7);
  expect_error(kind, "unknown kind 7");
  lcmt_wbp_plan_request plugin = Request("plugin", kReach, lcmt_wbp_plan_request::KIND_IK);
  plugin.spec_yaml += "plugins: [reach.yaml]\n";
  expect_error(plugin, "--allow-plugins");

  Send(Request("after", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("after", 60));
  EXPECT_EQ(bus_.Result("after")->status, lcmt_wbp_result::STATUS_SOLVED)
      << bus_.Result("after")->message;
}

// A cancel stops a running solve within an iteration or so: CANCELLED soon after; the next
// request is solved. `wbp request` sends a cancel on Ctrl-C and exits 4.
TEST_F(LcmServe, ACancelStopsALongSolve) {
  StartServer();
  Send(LongRequest("long"));
  ASSERT_TRUE(
      bus_.WaitFor([&] { return bus_.HasPhase("long", lcmt_wbp_progress::PHASE_SOLVING); }, 60));
  const Clock::time_point sent = Clock::now();
  Cancel("long");
  ASSERT_TRUE(bus_.WaitForResult("long", 20));
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  EXPECT_EQ(bus_.Result("long")->status, lcmt_wbp_result::STATUS_CANCELLED)
      << bus_.Result("long")->message;
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(bus_.CountResults("long"), 1);

  Child client({kWbp, "request", kLanding, "--tolerance", "1e-14", "--id", "ctrl-c"},
               (dir_ / "request.log").string());
  ASSERT_TRUE(
      bus_.WaitFor([&] { return bus_.HasPhase("ctrl-c", lcmt_wbp_progress::PHASE_SOLVING); }, 60));
  client.Signal(SIGINT);
  EXPECT_EQ(client.Wait(20), 4) << client.Log() << client.Out();
  ASSERT_TRUE(bus_.WaitForResult("ctrl-c", 10));
  EXPECT_EQ(bus_.Result("ctrl-c")->status, lcmt_wbp_result::STATUS_CANCELLED);
}

// A deadline stops a long solve: TIMEOUT, and a request whose deadline passed in the queue is
// not started.
// The planner's warnings (here: collision pairs within their clearance at the nominal posture)
// reach the client in the result's message.
TEST_F(LcmServe, TheAnswerCarriesThePlannersWarnings) {
  StartServer({"--workers", "1"});
  Send(Request("close", kClosePairs, lcmt_wbp_plan_request::KIND_TRAJECTORY));
  ASSERT_TRUE(bus_.WaitForResult("close", 60));
  const lcmt_wbp_result& result = *bus_.Result("close");
  EXPECT_EQ(result.status, lcmt_wbp_result::STATUS_FAILED) << result.message;
  EXPECT_NE(result.message.find("; warning: 4 robot collision pairs are within their clearance at "
                                "the nominal posture: "),
            std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("pelvis_collision / l_lglut_collision 0.015 m"), std::string::npos)
      << result.message;
  // The same warning, on its own, in the answer's warnings.
  ASSERT_EQ(result.num_warnings, 1);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].find("4 robot collision pairs are within their clearance at the "
                                    "nominal posture: "),
            0u)
      << result.warnings[0];
  EXPECT_NE(result.message.find("; warning: " + result.warnings[0]), std::string::npos);
  // An IK request's answer carries the same kind of warning.
  Send(Request("close_ik", kIkClosePairs, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("close_ik", 60));
  const lcmt_wbp_result& ik = *bus_.Result("close_ik");
  EXPECT_EQ(ik.status, lcmt_wbp_result::STATUS_FAILED) << ik.message;
  ASSERT_EQ(ik.num_warnings, 1) << ik.message;
  EXPECT_EQ(ik.warnings[0].find("4 robot collision pairs are within their clearance at the "
                                "nominal posture: "),
            0u)
      << ik.warnings[0];
  EXPECT_NE(ik.message.find("; warning: " + ik.warnings[0]), std::string::npos) << ik.message;
}

// A re-plan on the bus: the walking trot, then the same trot with its goal moved by 10 %
// seeded from the first request's solved plan (warm_start_request_id): SOLVED, primal-dual (the
// structure is the same), in fewer iterations than the moved trot solved cold. The server keeps
// its last --kept-plans solved plans: an older id, an unknown one, an IK request that asks for a
// warm start and a plan of another robot are answered ERROR naming the field; `wbp request
// --warm-start-id` re-plans.
TEST_F(LcmServe, ReplansFromAKeptPlan) {
  StartServer({"--kept-plans", "2"});
  lcmt_wbp_plan_request first = Request("trot", kTrot, lcmt_wbp_plan_request::KIND_TRAJECTORY);
  Send(first);
  ASSERT_TRUE(bus_.WaitForResult("trot", 120));
  ASSERT_EQ(bus_.Result("trot")->status, lcmt_wbp_result::STATUS_SOLVED)
      << bus_.Result("trot")->message;

  lcmt_wbp_plan_request moved = first;
  auto replace = [&moved](const std::string& from, const std::string& to) {
    const std::size_t at = moved.spec_yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    moved.spec_yaml.replace(at, from.size(), to);
  };
  replace("velocity: [0.4, 0, 0]", "velocity: [0.44, 0, 0]");
  replace("stride: [0.125, 0, 0]", "stride: [0.1375, 0, 0]");
  moved.request_id = "moved-cold";
  Send(moved);
  ASSERT_TRUE(bus_.WaitForResult("moved-cold", 120));
  moved.request_id = "moved-warm";
  moved.warm_start_request_id = "trot";
  Send(moved);
  ASSERT_TRUE(bus_.WaitForResult("moved-warm", 120));
  const lcmt_wbp_result& cold = *bus_.Result("moved-cold");
  const lcmt_wbp_result& warm = *bus_.Result("moved-warm");
  ASSERT_EQ(cold.status, lcmt_wbp_result::STATUS_SOLVED) << cold.message;
  ASSERT_EQ(warm.status, lcmt_wbp_result::STATUS_SOLVED) << warm.message;
  EXPECT_EQ(cold.message.find("warm start"), std::string::npos) << cold.message;
  EXPECT_NE(warm.message.find("; warm start from 'trot' (primal-dual)"), std::string::npos)
      << warm.message;
  EXPECT_LT(warm.iterations, cold.iterations) << warm.message;
  for (const auto& r : warm.plan.residuals) EXPECT_TRUE(r.ok) << r.name << " " << r.scaled;

  // Two plans are kept ("moved-warm", "moved-cold"): "trot" is gone.
  lcmt_wbp_plan_request again = moved;
  again.request_id = "from-evicted";
  again.warm_start_request_id = "trot";
  Send(again);
  again.request_id = "from-unknown";
  again.warm_start_request_id = "no-such-request";
  Send(again);
  lcmt_wbp_plan_request ik = Request("ik-warm", kReach, lcmt_wbp_plan_request::KIND_IK);
  ik.warm_start_request_id = "moved-warm";
  Send(ik);
  lcmt_wbp_plan_request humanoid =
      Request("humanoid-warm", kClosePairs, lcmt_wbp_plan_request::KIND_TRAJECTORY);
  humanoid.warm_start_request_id = "moved-warm";
  Send(humanoid);
  for (const char* id : {"from-evicted", "from-unknown", "ik-warm", "humanoid-warm"}) {
    ASSERT_TRUE(bus_.WaitForResult(id, 60)) << id;
    EXPECT_EQ(bus_.Result(id)->status, lcmt_wbp_result::STATUS_ERROR) << id;
  }
  EXPECT_NE(bus_.Result("from-evicted")
                ->message.find("warm_start_request_id 'trot': no solved "
                               "trajectory plan of that request is kept "
                               "here (this server keeps its last 2"),
            std::string::npos)
      << bus_.Result("from-evicted")->message;
  EXPECT_NE(bus_.Result("from-unknown")->message.find("'no-such-request'"), std::string::npos);
  EXPECT_NE(bus_.Result("ik-warm")->message.find(
                "warm_start_request_id 'moved-warm': only trajectory requests take a warm start"),
            std::string::npos)
      << bus_.Result("ik-warm")->message;
  // A plan of another robot: refused before solving, naming the first coordinate that differs.
  EXPECT_NE(bus_.Result("humanoid-warm")
                ->message.find("warm_start_request_id 'moved-warm': q_names[7]: the plan has"),
            std::string::npos)
      << bus_.Result("humanoid-warm")->message;

  // The client: a re-plan from the kept "moved-warm", exit 0.
  // (written elsewhere than the example, so with the example's relative paths made absolute)
  std::string text = moved.spec_yaml;
  for (std::size_t at; (at = text.find("../../models/")) != std::string::npos;) {
    text.replace(at, 13, kSource + "/models/");
  }
  const fs::path spec = dir_ / "quadruped_walking_trot_moved.yaml";
  std::ofstream(spec) << text;
  const std::string out = (dir_ / "replan.json").string();
  Child client({kWbp, "request", spec.string(), "-o", out, "--timeout", "60", "--id", "client",
                "--warm-start-id", "moved-warm"},
               (dir_ / "request.log").string());
  EXPECT_EQ(client.Wait(90), 0) << client.Log() << client.Out();
  ASSERT_TRUE(bus_.WaitForResult("client", 10));
  EXPECT_NE(bus_.Result("client")->message.find("warm start from 'moved-warm'"), std::string::npos)
      << bus_.Result("client")->message;
}

TEST_F(LcmServe, ADeadlineTimesOut) {
  StartServer({"--workers", "1"});
  lcmt_wbp_plan_request late = LongRequest("late");
  late.deadline_seconds = 1.0;
  lcmt_wbp_plan_request queued = Request("queued-late", kReach, lcmt_wbp_plan_request::KIND_IK);
  queued.deadline_seconds = 0.5;
  Send(late);
  Send(queued);
  ASSERT_TRUE(bus_.WaitForResult("late", 60));
  ASSERT_TRUE(bus_.WaitForResult("queued-late", 10));
  EXPECT_EQ(bus_.Result("late")->status, lcmt_wbp_result::STATUS_TIMEOUT)
      << bus_.Result("late")->message;
  EXPECT_LT(bus_.Result("late")->solve_seconds, 30.0);
  EXPECT_EQ(bus_.Result("queued-late")->status, lcmt_wbp_result::STATUS_TIMEOUT);
  EXPECT_NE(bus_.Result("queued-late")->message.find("while queued"), std::string::npos);
}

// With one worker and a queue of one, a third request is answered busy at once; a queued
// request cancelled is answered cancelled.
TEST_F(LcmServe, AFullQueueAnswersBusy) {
  StartServer({"--workers", "1", "--queue-length", "1"});
  Send(LongRequest("running"));
  ASSERT_TRUE(bus_.WaitFor(
      [&] { return bus_.HasPhase("running", lcmt_wbp_progress::PHASE_WARM_START); }, 30));
  Send(Request("queued", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(
      bus_.WaitFor([&] { return bus_.HasPhase("queued", lcmt_wbp_progress::PHASE_QUEUED); }, 10));
  Send(Request("third", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("third", 10));
  EXPECT_EQ(bus_.Result("third")->status, lcmt_wbp_result::STATUS_BUSY);
  EXPECT_NE(bus_.Result("third")->message.find("busy"), std::string::npos);
  Cancel("queued");
  ASSERT_TRUE(bus_.WaitForResult("queued", 10));
  EXPECT_EQ(bus_.Result("queued")->status, lcmt_wbp_result::STATUS_CANCELLED);
  Cancel("running");
  ASSERT_TRUE(bus_.WaitForResult("running", 60));
  EXPECT_EQ(bus_.Result("running")->status, lcmt_wbp_result::STATUS_CANCELLED);
}

// SIGTERM: the running and the queued requests are all answered (cancelled), a last
// heartbeat says stopping, and the server exits 0.
TEST_F(LcmServe, SigtermAnswersEverything) {
  StartServer({"--workers", "1", "--queue-length", "4"});
  Send(LongRequest("a"));
  Send(Request("b", kReach, lcmt_wbp_plan_request::KIND_IK));
  Send(Request("c", kFlight, lcmt_wbp_plan_request::KIND_TRAJECTORY));
  ASSERT_TRUE(
      bus_.WaitFor([&] { return bus_.HasPhase("a", lcmt_wbp_progress::PHASE_SOLVING); }, 60));
  ASSERT_TRUE(bus_.HasPhase("c", lcmt_wbp_progress::PHASE_QUEUED));
  server_->Signal(SIGTERM);
  ASSERT_TRUE(
      bus_.WaitFor([&] { return bus_.Result("a") && bus_.Result("b") && bus_.Result("c"); }, 30));
  for (const char* id : {"a", "b", "c"}) {
    EXPECT_EQ(bus_.Result(id)->status, lcmt_wbp_result::STATUS_CANCELLED) << id;
    EXPECT_NE(bus_.Result(id)->message.find("stopping"), std::string::npos) << id;
  }
  EXPECT_EQ(server_->Wait(20), 0) << server_->Log();
  bus_.WaitFor([&] { return !bus_.status.empty() && bus_.status.back().stopping; }, 2);
  ASSERT_FALSE(bus_.status.empty());
  EXPECT_TRUE(bus_.status.back().stopping);
}

// A client that disappears mid-request (`wbp request` killed with SIGKILL while its trot is
// solving): the server finishes or stops that request on its own terms, answers it once (its
// heartbeat counts the request as solved, failed or cancelled; the answer itself, a plan of
// about 160 kB sent on WBP_RESULT and again on WBP_PLAN, may be dropped by a loaded receiver's
// socket buffer: docs/lcm.md "Large messages"), and goes on solving the next request.
TEST_F(LcmServe, AVanishedClientDoesNotStopTheServer) {
  StartServer({"--workers", "1"});
  {
    Child client({kWbp, "request", kTrot, "--max-seconds", "3", "--id", "vanishing"},
                 (dir_ / "request.log").string());
    ASSERT_TRUE(bus_.WaitFor(
        [&] { return bus_.HasPhase("vanishing", lcmt_wbp_progress::PHASE_SOLVING); }, 60));
    client.Signal(SIGKILL);
    EXPECT_EQ(client.Wait(10), -2);
  }
  auto finished = [&] {
    if (bus_.status.empty()) return false;
    const lcmt_wbp_server_status& s = bus_.status.back();
    return s.num_running == 0 && s.num_solved + s.num_failed + s.num_cancelled == 1;
  };
  ASSERT_TRUE(bus_.WaitFor(finished, 60)) << server_->Log();
  EXPECT_LE(bus_.CountResults("vanishing"), 1);
  Send(Request("next", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("next", 60));
  EXPECT_EQ(bus_.Result("next")->status, lcmt_wbp_result::STATUS_SOLVED)
      << bus_.Result("next")->message;
  EXPECT_EQ(server_->Wait(0.1), -1) << "the server exited:\n" << server_->Log();
}

// A flood: 100 requests at once to a server with one worker and a queue of 4. LCM is UDP: in a
// burst like this the kernel may drop datagrams at a full socket buffer, on the server's side
// (requests) or the client's (answers); a client that gets no answer retries (docs/lcm.md).
// What must hold: every request the server received is answered exactly once (its heartbeat
// counts: received = solved + rejected + failed + cancelled), the client never sees two
// answers for one request, every answer is solved or busy, the first ones are solved, and the
// server answers normally afterwards.
TEST_F(LcmServe, AFloodIsAnsweredRequestByRequest) {
  StartServer({"--workers", "1", "--queue-length", "4"});
  constexpr int kFlood = 100;
  for (int i = 0; i < kFlood; ++i) {
    Send(Request("flood-" + std::to_string(i), kReach, lcmt_wbp_plan_request::KIND_IK));
    bus_.lcm().handleTimeout(0);  // read answers as they come, so fewer are dropped
  }
  auto settled = [&] {
    if (bus_.status.empty()) return false;
    const lcmt_wbp_server_status& s = bus_.status.back();
    return s.num_received > 0 && s.queue_length == 0 && s.num_running == 0 &&
           s.num_received == s.num_solved + s.num_rejected + s.num_failed + s.num_cancelled;
  };
  ASSERT_TRUE(bus_.WaitFor(settled, 120)) << bus_.results.size() << " results seen";
  const lcmt_wbp_server_status status = bus_.status.back();
  EXPECT_LE(status.num_received, kFlood);
  EXPECT_GE(status.num_solved, 5);  // the one running and the four queued when the flood came
  EXPECT_EQ(status.num_failed + status.num_cancelled, 0);
  int seen = 0;
  for (int i = 0; i < kFlood; ++i) {
    const std::string id = "flood-" + std::to_string(i);
    EXPECT_LE(bus_.CountResults(id), 1) << id;
    const lcmt_wbp_result* result = bus_.Result(id);
    if (!result) continue;
    ++seen;
    EXPECT_TRUE(result->status == lcmt_wbp_result::STATUS_SOLVED ||
                result->status == lcmt_wbp_result::STATUS_BUSY)
        << id << ": " << result->message;
  }
  std::cout << "flood: server received " << status.num_received << " of " << kFlood << ", solved "
            << status.num_solved << ", rejected " << status.num_rejected << "; answers seen "
            << seen << "\n";
  EXPECT_LE(seen, status.num_received);
  for (int i = 0; i < 5; ++i) {
    const lcmt_wbp_result* first = bus_.Result("flood-" + std::to_string(i));
    if (first) {
      EXPECT_EQ(first->status, lcmt_wbp_result::STATUS_SOLVED) << first->message;
    }
  }
  Send(Request("after-flood", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("after-flood", 60));
  EXPECT_EQ(bus_.Result("after-flood")->status, lcmt_wbp_result::STATUS_SOLVED);
}

// A session logged with lcm-logger replays with lcm-logplayer into `wbp listen`.
TEST_F(LcmServe, ALoggedSessionReplaysIntoListen) {
  const std::string log = (dir_ / "session.lcmlog").string();
  Child logger({"/usr/bin/lcm-logger", "-f", "-q", log}, (dir_ / "logger.log").string());
  // lcm-logger says nothing when it is subscribed: give it a second.
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  StartServer();
  Send(Request("logged", kReach, lcmt_wbp_plan_request::KIND_IK));
  ASSERT_TRUE(bus_.WaitForResult("logged", 60));
  ASSERT_EQ(bus_.Result("logged")->status, lcmt_wbp_result::STATUS_SOLVED);
  bus_.WaitFor([&] { return false; }, 0.3);
  logger.Signal(SIGINT);
  logger.Wait(5);
  server_->Signal(SIGTERM);
  EXPECT_EQ(server_->Wait(20), 0);
  server_.reset();
  ASSERT_TRUE(fs::exists(log)) << logger.Log();

  Child listen({kWbp, "listen", "--timeout", "15", "--channel", "WBP_(REQUEST|RESULT)"},
               (dir_ / "listen.log").string());
  // Replay only once the listener is subscribed (it says so on stderr).
  const Clock::time_point ready_by = Clock::now() + std::chrono::seconds(20);
  while (Clock::now() < ready_by && listen.Log().find("listening") == std::string::npos) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(listen.Log().find("listening"), std::string::npos) << listen.Log();
  Child player({"/usr/bin/lcm-logplayer", "--speed=4", log}, (dir_ / "player.log").string());
  EXPECT_EQ(player.Wait(30), 0) << player.Log();
  // Stop the listener once it has printed the replayed result.
  const Clock::time_point end = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < end && listen.Out().find("status=solved") == std::string::npos) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  listen.Signal(SIGTERM);
  listen.Wait(5);
  const std::string out = listen.Out();
  EXPECT_NE(out.find("WBP_REQUEST lcmt_wbp_plan_request id=logged kind=ik spec=reach.yaml"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("WBP_RESULT lcmt_wbp_result id=logged status=solved"), std::string::npos)
      << out;
}

}  // namespace
}  // namespace wbp
