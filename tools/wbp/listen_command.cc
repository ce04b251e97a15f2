// `wbp listen`: prints one line per LCM message of the wbp types that arrives (the type found
// by its fingerprint, so any channel works), e.g. for watching a server or a replayed log.
// Once subscribed it prints "wbp listen: listening" on stderr.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "messaging/channels.h"
#include "messaging/decode_message.h"
#include "messaging/receiving_url.h"
#include "tools/wbp/commands.h"
#include "tools/wbp/finite_positive_number.h"
#include "wbp/lcmt_wbp_cancel.hpp"
#include "wbp/lcmt_wbp_plan.hpp"
#include "wbp/lcmt_wbp_plan_request.hpp"
#include "wbp/lcmt_wbp_progress.hpp"
#include "wbp/lcmt_wbp_result.hpp"
#include "wbp/lcmt_wbp_server_status.hpp"

namespace wbp::cli {
namespace {

struct ListenArguments {
  std::vector<std::string> channels;
  std::string url;
  std::string channel_prefix = kDefaultChannelPrefix;
  int count = 0;
  double timeout = 0.0;
};

const char* kStatusNames[] = {"solved", "failed", "cancelled", "busy", "error", "timeout"};

std::string Describe(const lcmt_wbp_plan_request& m) {
  std::ostringstream s;
  s << "lcmt_wbp_plan_request id=" << m.request_id
    << " kind=" << (m.kind == lcmt_wbp_plan_request::KIND_IK ? "ik" : "trajectory")
    << " spec=" << m.spec_name << " (" << m.spec_yaml.size() << " bytes) client=" << m.client_name;
  return s.str();
}
std::string Describe(const lcmt_wbp_cancel& m) {
  return "lcmt_wbp_cancel id=" + m.request_id + " client=" + m.client_name;
}
std::string Describe(const lcmt_wbp_progress& m) {
  static const char* phases[] = {"queued", "warm_start", "solving", "checking"};
  std::ostringstream s;
  s << "lcmt_wbp_progress id=" << m.request_id
    << " phase=" << (m.phase >= 0 && m.phase <= 3 ? phases[m.phase] : "?")
    << " iteration=" << m.iteration << " cost=" << m.cost
    << " worst_violation=" << m.worst_violation << " elapsed=" << m.elapsed_seconds;
  return s.str();
}
std::string Describe(const lcmt_wbp_plan& m) {
  std::ostringstream s;
  s << "lcmt_wbp_plan id=" << m.request_id << " model=" << m.model_name << " knots=" << m.num_knots
    << " contacts=" << m.num_contacts << " solved=" << (m.solved ? "true" : "false");
  if (m.num_knots > 0) s << " duration=" << m.knots.back().t - m.knots.front().t;
  return s.str();
}
std::string Describe(const lcmt_wbp_result& m) {
  std::ostringstream s;
  s << "lcmt_wbp_result id=" << m.request_id
    << " status=" << (m.status >= 0 && m.status <= 5 ? kStatusNames[m.status] : "?")
    << " iterations=" << m.iterations << " solve=" << m.solve_seconds << "s";
  if (m.plan.num_knots > 0) s << " knots=" << m.plan.num_knots;
  if (m.posture.num_samples > 0) s << " postures=" << m.posture.num_samples;
  if (m.num_warnings > 0) s << " warnings=" << m.num_warnings;
  s << " message=\"" << m.message << "\"";
  return s.str();
}
std::string Describe(const lcmt_wbp_server_status& m) {
  std::ostringstream s;
  s << "lcmt_wbp_server_status server=\"" << m.server_name << "\" version=" << m.version
    << " queue=" << m.queue_length << "/" << m.queue_capacity << " running=" << m.num_running
    << " solved=" << m.num_solved << " rejected=" << m.num_rejected
    << " stopping=" << (m.stopping ? "true" : "false");
  return s.str();
}

template <typename Message>
bool TryDescribe(const lcm::ReceiveBuffer* b, const char* name, std::string* line) {
  if (b->data_size < 8) return false;
  const auto* bytes = static_cast<const unsigned char*>(b->data);
  std::uint64_t hash = 0;
  for (int i = 0; i < 8; ++i) hash = (hash << 8) | bytes[i];
  if (hash != static_cast<std::uint64_t>(Message::getHash())) return false;
  Message m{};
  const std::string error = DecodeMessage(b->data, b->data_size, 0, name, &m);
  *line = error.empty() ? Describe(m) : error;
  return true;
}

class Printer {
 public:
  void On(const lcm::ReceiveBuffer* b, const std::string& channel) {
    std::string line;
    if (!TryDescribe<lcmt_wbp_plan_request>(b, "lcmt_wbp_plan_request", &line) &&
        !TryDescribe<lcmt_wbp_cancel>(b, "lcmt_wbp_cancel", &line) &&
        !TryDescribe<lcmt_wbp_progress>(b, "lcmt_wbp_progress", &line) &&
        !TryDescribe<lcmt_wbp_plan>(b, "lcmt_wbp_plan", &line) &&
        !TryDescribe<lcmt_wbp_result>(b, "lcmt_wbp_result", &line) &&
        !TryDescribe<lcmt_wbp_server_status>(b, "lcmt_wbp_server_status", &line)) {
      line = "unknown type, " + std::to_string(b->data_size) + " bytes";
    }
    std::printf("%s %s\n", channel.c_str(), line.c_str());
    std::fflush(stdout);
    ++count;
  }
  int count = 0;
};

void Run(const ListenArguments& a) {
  // A receive buffer for results and plans of hundreds of kB (messaging/receiving_url.h).
  lcm::LCM bus(ReceivingLcmUrl(a.url));
  if (!bus.good()) {
    throw std::runtime_error("cannot open the LCM bus (docs/lcm.md: multicast route)");
  }
  Printer printer;
  std::vector<std::string> channels = a.channels;
  if (channels.empty()) channels.push_back(a.channel_prefix + ".*");
  for (const std::string& channel : channels) {
    bus.subscribe(channel, &Printer::On, &printer)->setQueueCapacity(10000);
  }
  // Subscribed: say so on stderr, so that scripts can wait for it before publishing.
  std::fprintf(stderr, "wbp listen: listening\n");
  std::fflush(stderr);
  const auto start = std::chrono::steady_clock::now();
  while (a.count <= 0 || printer.count < a.count) {
    if (a.timeout > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            a.timeout) {
      break;
    }
    bus.handleTimeout(50);
  }
}

}  // namespace

void AddListenCommand(CLI::App& app) {
  auto a = std::make_shared<ListenArguments>();
  CLI::App* command = app.add_subcommand(
      "listen", "print one line per wbp LCM message (default: every channel WBP_.*)");
  command->add_option("--channel", a->channels, "channel or regular expression (repeatable)");
  command->add_option("--url", a->url,
                      "LCM URL (default: $LCM_DEFAULT_URL, else LCM's; udpm URLs get "
                      "recv_buf_size=4194304 unless they set it)");
  command->add_option("--channel-prefix", a->channel_prefix,
                      "listen to PREFIX.* when no --channel is given (default WBP_)");
  command->add_option("--count", a->count, "exit after N messages")->check(FinitePositiveNumber());
  command->add_option("--timeout", a->timeout, "exit after S seconds")
      ->check(FinitePositiveNumber());
  command->callback([a]() { Run(*a); });
}

}  // namespace wbp::cli
