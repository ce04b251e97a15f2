// `wbp serve`: the planner process on the LCM bus (docs/lcm.md). Runs until SIGINT or SIGTERM,
// then answers every queued and running request (cancelled) and exits 0.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <string>
#include <vector>

#include "messaging/plan_server.h"
#include "tools/wbp/commands.h"

namespace wbp::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop = true; }

}  // namespace

void AddServeCommand(CLI::App& app) {
  auto options = std::make_shared<PlanServerOptions>();
  auto log_level = std::make_shared<std::string>("info");
  CLI::App* command = app.add_subcommand(
      "serve",
      "the planner process on LCM: solves IK and trajectory requests from WBP_REQUEST, "
      "publishes progress and results (docs/lcm.md); stop with SIGINT or SIGTERM");
  command->add_option("--url", options->url,
                      "LCM URL (default: $LCM_DEFAULT_URL, else udpm://239.255.76.67:7667; "
                      "append ?ttl=0 to keep the traffic on this host)");
  command->add_option("--channel-prefix", options->channel_prefix,
                      "prefix of every channel (default WBP_: WBP_REQUEST, WBP_CANCEL, "
                      "WBP_PROGRESS, WBP_RESULT, WBP_STATUS, WBP_PLAN)");
  command->add_option("--workers", options->workers, "solver threads (default 1)")
      ->check(CLI::Range(1, 64));
  command
      ->add_option("--queue-length", options->queue_length,
                   "requests waiting for a worker before new ones are answered busy (default 16)")
      ->check(CLI::Range(0, 100000));
  command
      ->add_option("--kept-plans", options->kept_plans,
                   "solved trajectory plans kept for requests' warm_start_request_id (default 8)")
      ->check(CLI::Range(0, 10000));
  command
      ->add_option("--model-path", options->model_search_paths,
                   "folder against which a request's relative paths resolve (repeatable, tried "
                   "in order after the request's own spec_directory; default: the working "
                   "folder)")
      ->check(CLI::ExistingDirectory);
  command
      ->add_option("--max-message-bytes", options->max_message_bytes,
                   "larger requests get an error status (default 1048576)")
      ->check(CLI::Range(64, 1 << 30));
  command
      ->add_option("--progress-interval", options->progress_interval,
                   "seconds between progress messages of one request (default 0.1)")
      ->check(CLI::Range(0.0, 3600.0));
  command
      ->add_option("--status-interval", options->status_interval,
                   "seconds between WBP_STATUS heartbeats (default 1)")
      ->check(CLI::Range(0.01, 3600.0));
  command->add_flag("--allow-plugins", options->allow_plugins,
                    "let specs load constraint plugin libraries (off: such a request is an "
                    "error; a plugin runs arbitrary code)");
  command->add_flag("!--ignore-client-directories", options->allow_client_directories,
                    "resolve relative paths against --model-path only, never against a "
                    "request's spec_directory");
  command->add_option("--log-level", *log_level, "error, info (default) or debug")
      ->check(CLI::IsMember({"error", "info", "debug"}));
  command->add_option("--name", options->server_name,
                      "server name in the heartbeat (default wbp serve@HOST:PID)");
  command->callback([options, log_level]() {
    options->log_level = *log_level == "error" ? 0 : *log_level == "info" ? 1 : 2;
    PlanServer server(*options);
    g_stop = false;
    std::signal(SIGINT, OnStopSignal);
    std::signal(SIGTERM, OnStopSignal);
    server.Run(g_stop);
  });
}

}  // namespace wbp::cli
