#pragma once
/// @file
/// The planner process on the LCM bus (`wbp serve`, docs/lcm.md): decodes requests and
/// cancels, queues requests, solves them on worker threads (IK specs and trajectory specs),
/// publishes progress, results, solved plans and a heartbeat. A result is SOLVED only if the
/// independent checker (planning/ik_check.h, planning/plan_check.h) accepts it.

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace wbp {

/// Options of PlanServer (the flags of `wbp serve`).
struct PlanServerOptions {
  std::string url;                              ///< "" = LCM's default URL
  std::string channel_prefix = "WBP_";          ///< channels: prefix + REQUEST, ...
  int workers = 1;                              ///< solver threads, >= 1
  int queue_length = 16;                        ///< queued (not running) requests, >= 0
  int kept_plans = 8;                           ///< solved plans kept for warm starts, >= 0
  std::vector<std::string> model_search_paths;  ///< folders; empty = the working folder
  double progress_interval = 0.1;               ///< s between progress messages of a request
  double status_interval = 1.0;                 ///< s between heartbeats
  std::size_t max_message_bytes = std::size_t{1} << 20;  ///< larger requests are refused
  bool allow_plugins = false;                            ///< let specs load plugin libraries
  bool allow_client_directories = true;                  ///< honour a request's spec_directory
  int log_level = 1;                                     ///< 0 errors, 1 requests, 2 debug
  std::string server_name;                               ///< "" = "wbp serve@<host>:<pid>"
};

/// The server. Construct, then Run until `stop` becomes true.
class PlanServer {
 public:
  /// Opens the bus. @throws std::runtime_error if it cannot be opened or an option is invalid.
  explicit PlanServer(const PlanServerOptions& options);
  ~PlanServer();
  PlanServer(const PlanServer&) = delete;
  PlanServer& operator=(const PlanServer&) = delete;

  /// Handles messages until `stop` is true, then cancels the queued and running requests,
  /// answers every one of them, publishes a last heartbeat (stopping = true) and returns.
  void Run(const std::atomic<bool>& stop);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbp
