// `wbp request SPEC.yaml`: sends an IK or trajectory request to `wbp serve` (the kind read from
// the spec: a trajectory spec has `knots`), draws a progress bar from the progress messages,
// writes the result and exits 0 only for a solved one (docs/lcm.md "wbp request" for the exit
// codes). Ctrl-C sends a cancel and waits briefly for the server's answer.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <string>

#include "messaging/channels.h"
#include "messaging/decode_message.h"
#include "messaging/plan_messages.h"
#include "messaging/receiving_url.h"
#include "planning/spec_fields.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/finite_positive_number.h"
#include "wbp/lcmt_wbp_cancel.hpp"
#include "wbp/lcmt_wbp_plan_request.hpp"
#include "wbp/lcmt_wbp_progress.hpp"
#include "wbp/lcmt_wbp_result.hpp"

namespace wbp::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Exit codes (docs/lcm.md).
constexpr int kExitSolved = 0;
constexpr int kExitFailed = 2;     // the server answered FAILED
constexpr int kExitRejected = 3;   // ERROR or BUSY
constexpr int kExitCancelled = 4;  // Ctrl-C, or the server cancelled it (shutdown)
constexpr int kExitTimeout = 5;    // --timeout passed, or the server's TIMEOUT

struct RequestArguments {
  std::string spec_path;
  std::string output_path;
  double timeout = 0.0;
  std::string url;
  std::string channel_prefix = kDefaultChannelPrefix;
  std::string solver;
  double tolerance = 0.0;
  double max_seconds = 0.0;
  double deadline = 0.0;
  std::string model_path;
  bool send_urdf = false;
  bool quiet = false;
  std::string request_id;
  std::string warm_start_id;
  bool no_directory = false;
};

std::atomic<bool> g_interrupted{false};
extern "C" void OnRequestInterrupt(int) { g_interrupted = true; }

const char* PhaseName(int phase) {
  switch (phase) {
    case lcmt_wbp_progress::PHASE_QUEUED:
      return "queued";
    case lcmt_wbp_progress::PHASE_WARM_START:
      return "warm start";
    case lcmt_wbp_progress::PHASE_SOLVING:
      return "solving";
    case lcmt_wbp_progress::PHASE_CHECKING:
      return "checking";
  }
  return "?";
}

// Receives the progress and the result of one request.
class Client {
 public:
  Client(const std::string& id, double tolerance, bool quiet)
      : id_(id),
        tolerance_(tolerance > 0 ? tolerance : 1e-6),
        quiet_(quiet),
        tty_(isatty(STDERR_FILENO) != 0) {}

  void OnProgress(const lcm::ReceiveBuffer* buffer, const std::string&) {
    lcmt_wbp_progress p{};
    if (!DecodeMessage(buffer->data, buffer->data_size, 0, "lcmt_wbp_progress", &p).empty() ||
        p.request_id != id_ || quiet_) {
      return;
    }
    // The bar: how far the worst violation has come from the first one seen down to the
    // tolerance, on a log scale.
    if (p.phase == lcmt_wbp_progress::PHASE_SOLVING && p.worst_violation > 0) {
      if (first_violation_ <= 0) first_violation_ = std::max(p.worst_violation, 10 * tolerance_);
    }
    double fraction = 0.0;
    if (p.phase == lcmt_wbp_progress::PHASE_CHECKING) {
      fraction = 1.0;
    } else if (first_violation_ > 0 && p.worst_violation > 0) {
      fraction = (std::log10(first_violation_) - std::log10(p.worst_violation)) /
                 (std::log10(first_violation_) - std::log10(tolerance_));
      fraction = std::clamp(fraction, 0.0, 1.0);
    }
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(std::lround(fraction * kWidth));
    char line[256];
    std::snprintf(line, sizeof(line), "[%s%s] %-10s it %5d  cost %-11.4g viol %-9.2e %7.2f s",
                  std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                  PhaseName(p.phase), p.iteration, p.cost, p.worst_violation, p.elapsed_seconds);
    if (tty_) {
      std::fprintf(stderr, "\r%s", line);
      drawn_ = true;
    } else if (p.phase != last_phase_ ||
               Clock::now() - last_line_ > std::chrono::milliseconds(1000)) {
      std::fprintf(stderr, "%s\n", line);
      last_line_ = Clock::now();
    }
    last_phase_ = p.phase;
    std::fflush(stderr);
  }

  void OnResult(const lcm::ReceiveBuffer* buffer, const std::string&) {
    lcmt_wbp_result r{};
    if (!DecodeMessage(buffer->data, buffer->data_size, 0, "lcmt_wbp_result", &r).empty() ||
        r.request_id != id_) {
      return;
    }
    result_ = std::move(r);
  }

  void EndBar() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }

  const std::optional<lcmt_wbp_result>& result() const { return result_; }

 private:
  std::string id_;
  double tolerance_;
  bool quiet_;
  bool tty_;
  bool drawn_ = false;
  int last_phase_ = -1;
  Clock::time_point last_line_{};
  double first_violation_ = 0.0;
  std::optional<lcmt_wbp_result> result_;
};

int Run(const RequestArguments& a) {
  const SpecFileText file = ReadSpecFile(a.spec_path, "spec");
  const YAML::Node root = ParseSpecRoot(file.text, a.spec_path, "a spec");
  lcmt_wbp_plan_request request{};
  request.utime = NowMicroseconds();
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = 0;
  request.client_name = std::string("wbp request@") + host + ":" + std::to_string(getpid());
  request.request_id = !a.request_id.empty()
                           ? a.request_id
                           : request.client_name + ":" + std::to_string(request.utime);
  request.kind =
      root["knots"] ? lcmt_wbp_plan_request::KIND_TRAJECTORY : lcmt_wbp_plan_request::KIND_IK;
  request.spec_yaml = file.text;
  request.spec_name = fs::path(a.spec_path).filename().string();
  if (!a.no_directory) request.spec_directory = fs::absolute(file.directory).lexically_normal();
  request.solver = a.solver;
  request.tolerance = a.tolerance;
  request.max_seconds = a.max_seconds;
  request.deadline_seconds = a.deadline;
  request.warm_start_request_id = a.warm_start_id;
  if (!a.model_path.empty()) {
    if (a.send_urdf) {
      std::ifstream in(a.model_path);
      if (!in) throw std::runtime_error(a.model_path + ": cannot read the URDF");
      request.model_urdf.assign(std::istreambuf_iterator<char>(in), {});
    } else {
      request.model_path = a.model_path;
    }
  }

  // A receive buffer for results and plans of hundreds of kB (messaging/receiving_url.h).
  lcm::LCM bus(ReceivingLcmUrl(a.url));
  if (!bus.good()) {
    throw std::runtime_error("cannot open the LCM bus (docs/lcm.md: multicast route)");
  }
  const PlannerChannels channels = PlannerChannels::WithPrefix(a.channel_prefix);
  Client client(request.request_id, a.tolerance, a.quiet);
  bus.subscribe(channels.progress, &Client::OnProgress, &client)->setQueueCapacity(1000);
  bus.subscribe(channels.result, &Client::OnResult, &client)->setQueueCapacity(100);
  g_interrupted = false;
  auto previous = std::signal(SIGINT, OnRequestInterrupt);
  if (bus.publish(channels.request, &request) != 0) {
    throw std::runtime_error("publishing the request on " + channels.request + " failed");
  }
  const Clock::time_point start = Clock::now();
  std::optional<Clock::time_point> cancel_sent;
  bool timed_out = false;
  auto send_cancel = [&]() {
    lcmt_wbp_cancel cancel{};
    cancel.utime = NowMicroseconds();
    cancel.request_id = request.request_id;
    cancel.client_name = request.client_name;
    bus.publish(channels.cancel, &cancel);
    cancel_sent = Clock::now();
  };
  while (!client.result()) {
    bus.handleTimeout(50);
    if (client.result()) break;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (!cancel_sent && g_interrupted) {
      client.EndBar();
      std::cerr << "wbp request: interrupted: sending a cancel for " << request.request_id << "\n";
      send_cancel();
    } else if (!cancel_sent && a.timeout > 0 && elapsed > a.timeout) {
      client.EndBar();
      std::cerr << "wbp request: no answer within " << a.timeout << " s: sending a cancel\n";
      timed_out = true;
      send_cancel();
    }
    if (cancel_sent && Clock::now() - *cancel_sent > std::chrono::seconds(3)) break;
  }
  std::signal(SIGINT, previous);
  client.EndBar();
  if (!client.result()) {
    std::cerr << "wbp: error: no answer from a server on " << channels.request
              << (timed_out ? " (timeout)" : " (interrupted)") << "\n";
    return timed_out ? kExitTimeout : kExitCancelled;
  }
  const lcmt_wbp_result& r = *client.result();
  static const char* kNames[] = {"solved", "failed", "cancelled", "busy", "error", "timeout"};
  const char* status = r.status >= 0 && r.status <= 5 ? kNames[r.status] : "unknown";
  std::printf("wbp request: %s: %s (queued %.3f s, solve %.3f s, %d iterations)%s%s\n",
              request.request_id.c_str(), status, r.queued_seconds, r.solve_seconds, r.iterations,
              r.message.empty() ? "" : ": ", r.message.c_str());
  if (!a.output_path.empty()) {
    const std::string& text = request.kind == lcmt_wbp_plan_request::KIND_TRAJECTORY
                                  ? r.plan.plan_json
                                  : (r.posture.solved ? r.posture.state_json : std::string());
    if (!text.empty()) {
      const std::string partial = a.output_path + ".part";
      {
        std::ofstream out(partial);
        out << text;
        if (!out) throw std::runtime_error(a.output_path + ": cannot write the result");
      }
      fs::rename(partial, a.output_path);
      std::printf("wrote %s%s\n", a.output_path.c_str(),
                  r.status == lcmt_wbp_result::STATUS_SOLVED ? "" : " (marked unsolved)");
    }
  }
  std::fflush(stdout);
  switch (r.status) {
    case lcmt_wbp_result::STATUS_SOLVED:
      return kExitSolved;
    case lcmt_wbp_result::STATUS_FAILED:
      return kExitFailed;
    case lcmt_wbp_result::STATUS_CANCELLED:
      return kExitCancelled;
    case lcmt_wbp_result::STATUS_TIMEOUT:
      return kExitTimeout;
    default:
      return kExitRejected;
  }
}

}  // namespace

void AddRequestCommand(CLI::App& app) {
  auto a = std::make_shared<RequestArguments>();
  CLI::App* command = app.add_subcommand(
      "request",
      "send an IK or trajectory spec to `wbp serve` and wait for the result; exit 0 solved, "
      "2 failed, 3 refused (error, busy), 4 cancelled, 5 timeout");
  command->add_option("spec", a->spec_path, "IK or trajectory spec (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", a->output_path,
                      "write the plan (JSON, also when unsolved) or the posture (when solved)");
  command->add_option("--timeout", a->timeout, "give up (and cancel) after S seconds")
      ->check(FinitePositiveNumber());
  command->add_option("--url", a->url,
                      "LCM URL (default: $LCM_DEFAULT_URL, else LCM's; udpm URLs get "
                      "recv_buf_size=4194304 unless they set it)");
  command->add_option("--channel-prefix", a->channel_prefix, "channel prefix (default WBP_)");
  command->add_option("--solver", a->solver, "solver backend (overrides the spec's)");
  command->add_option("--tolerance", a->tolerance, "feasibility tolerance (overrides the spec's)")
      ->check(FinitePositiveNumber());
  command->add_option("--max-seconds", a->max_seconds, "solve budget (overrides the spec's)")
      ->check(FinitePositiveNumber());
  command
      ->add_option("--deadline", a->deadline,
                   "the server gives up S seconds after it received the request")
      ->check(FinitePositiveNumber());
  command->add_option("--model", a->model_path, "URDF replacing the spec's model (a server path)");
  command->add_flag("--send-urdf", a->send_urdf,
                    "send the --model URDF's text instead of its path (no relative meshes)");
  command->add_flag("--no-directory", a->no_directory,
                    "do not send the spec's folder: the server resolves paths on its "
                    "--model-path");
  command->add_option("--id", a->request_id, "request id (default: client name and time)");
  command->add_option("--warm-start-id", a->warm_start_id,
                      "trajectory specs: re-plan from the solved plan of this earlier request "
                      "(its --id), kept by the server");
  command->add_flag("-q,--quiet", a->quiet, "no progress bar");
  command->callback([a]() {
    const int code = Run(*a);
    if (code != 0) std::exit(code);
  });
}

}  // namespace wbp::cli
