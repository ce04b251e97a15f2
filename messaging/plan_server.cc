#include "messaging/plan_server.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "messaging/channels.h"
#include "messaging/check_request.h"
#include "messaging/decode_message.h"
#include "messaging/plan_messages.h"
#include "planning/file_hash.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "planning/model_cache.h"
#include "planning/plan_check.h"
#include "planning/plan_model.h"
#include "planning/spec_fields.h"
#include "planning/trajectory_planner.h"
#include "planning/trajectory_spec.h"
#include "solvers/solver.h"
#include "wbp/lcmt_wbp_cancel.hpp"
#include "wbp/lcmt_wbp_plan_request.hpp"
#include "wbp/lcmt_wbp_progress.hpp"
#include "wbp/lcmt_wbp_result.hpp"
#include "wbp/lcmt_wbp_server_status.hpp"

#ifndef WBP_VERSION
#define WBP_VERSION "unknown"
#endif

namespace wbp {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Why a job stopped early.
enum CancelReason : int { kNotCancelled = 0, kByClient = 1, kByShutdown = 2, kByDeadline = 3 };

// IPOPT's default linear solver (MUMPS) keeps global state: solves that use it run one at a
// time (docs/lcm.md, `wbp serve`).
std::mutex g_ipopt_mutex;

// A request between its receipt and its answer.
struct Job {
  lcmt_wbp_plan_request request{};
  Clock::time_point received;
  Clock::time_point deadline = Clock::time_point::max();
  std::atomic<int> cancel{kNotCancelled};
  Clock::time_point last_progress{};
  int last_phase = -1;  ///< The phase of the last progress message (each new phase is sent).

  bool cancelled() const { return cancel.load() != kNotCancelled; }
  // Sets the reason (the first one wins); true if it was not cancelled before.
  bool Cancel(int reason) {
    int expected = kNotCancelled;
    return cancel.compare_exchange_strong(expected, reason);
  }
};

// A request refused before solving: status and message.
struct Refusal : std::runtime_error {
  explicit Refusal(const std::string& what) : std::runtime_error(what) {}
};

std::string DefaultServerName() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = 0;
  return std::string("wbp serve@") + host + ":" + std::to_string(getpid());
}

const char* StatusName(int status) {
  switch (status) {
    case lcmt_wbp_result::STATUS_SOLVED:
      return "solved";
    case lcmt_wbp_result::STATUS_FAILED:
      return "failed";
    case lcmt_wbp_result::STATUS_CANCELLED:
      return "cancelled";
    case lcmt_wbp_result::STATUS_BUSY:
      return "busy";
    case lcmt_wbp_result::STATUS_ERROR:
      return "error";
    case lcmt_wbp_result::STATUS_TIMEOUT:
      return "timeout";
  }
  return "?";
}

}  // namespace

class PlanServer::Impl {
 public:
  explicit Impl(const PlanServerOptions& options)
      : options_(options),
        channels_(PlannerChannels::WithPrefix(options.channel_prefix)),
        bus_(options.url),
        started_(Clock::now()) {
    if (!bus_.good()) {
      throw std::runtime_error("cannot open the LCM bus '" +
                               (options.url.empty() ? "(default)" : options.url) +
                               "': LCM needs a multicast route (docs/lcm.md); for one host use "
                               "udpm://239.255.76.67:7667?ttl=0");
    }
    if (options_.workers < 1) throw std::runtime_error("--workers must be >= 1");
    if (options_.queue_length < 0) throw std::runtime_error("--queue-length must be >= 0");
    if (options_.kept_plans < 0) throw std::runtime_error("--kept-plans must be >= 0");
    if (options_.model_search_paths.empty()) {
      options_.model_search_paths.push_back(fs::current_path().string());
    }
    for (std::string& path : options_.model_search_paths) {
      if (!fs::is_directory(path)) {
        throw std::runtime_error("model search path '" + path + "' is not a folder");
      }
      path = fs::absolute(path).lexically_normal().string();
    }
    if (options_.server_name.empty()) options_.server_name = DefaultServerName();
    temp_dir_ = (fs::temp_directory_path() / ("wbp-serve-" + std::to_string(getpid()))).string();
    lcm::Subscription* requests = bus_.subscribe(channels_.request, &Impl::OnRequest, this);
    requests->setQueueCapacity(1000);
    lcm::Subscription* cancels = bus_.subscribe(channels_.cancel, &Impl::OnCancel, this);
    cancels->setQueueCapacity(1000);
  }

  void Run(const std::atomic<bool>& stop) {
    Log(1, "listening on " + channels_.request + " (" + std::to_string(options_.workers) +
               " workers, queue " + std::to_string(options_.queue_length) + ", models from " +
               Join(options_.model_search_paths) + ")");
    for (int i = 0; i < options_.workers; ++i) workers_.emplace_back([this] { WorkerLoop(); });
    Clock::time_point next_status = Clock::now();
    while (!stop.load()) {
      bus_.handleTimeout(50);
      if (Clock::now() >= next_status) {
        PublishStatus(false);
        next_status = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(options_.status_interval));
      }
    }
    Shutdown();
  }

  ~Impl() {
    std::error_code ignored;
    fs::remove_all(temp_dir_, ignored);
  }

 private:
  // ---- Bus handlers (the LCM thread): decode, check, queue; never solve. ------------------
  void OnRequest(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    ++received_;
    auto job = std::make_shared<Job>();
    job->received = Clock::now();
    const std::string error =
        DecodeMessage(buffer->data, buffer->data_size, options_.max_message_bytes,
                      "lcmt_wbp_plan_request", &job->request);
    if (!error.empty()) {
      job->request = lcmt_wbp_plan_request{};  // nothing of it can be trusted: answer id ""
      Answer(*job, lcmt_wbp_result::STATUS_ERROR, "bad message on " + channel + ": " + error);
      return;
    }
    const lcmt_wbp_plan_request& r = job->request;
    std::string problem = CheckPlanRequest(r);
    if (!problem.empty()) {
      Answer(*job, lcmt_wbp_result::STATUS_ERROR, "bad request: " + problem);
      return;
    }
    if (r.deadline_seconds > 0.0) {
      job->deadline = job->received + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(r.deadline_seconds));
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      bool duplicate = running_.count(r.request_id) > 0;
      for (const auto& queued : queue_)
        duplicate = duplicate || queued->request.request_id == r.request_id;
      if (duplicate) {
        problem = "duplicate request_id '" + r.request_id + "' (queued or running)";
      } else if (static_cast<int>(queue_.size()) >= options_.queue_length + idle_workers_) {
        problem = "busy";  // idle workers take queued jobs at once: they do not count
      } else {
        Progress(*job, lcmt_wbp_progress::PHASE_QUEUED, nullptr, "", "", true);
        queue_.push_back(job);
      }
    }
    if (problem == "busy") {
      Answer(*job, lcmt_wbp_result::STATUS_BUSY,
             "busy: " + std::to_string(options_.queue_length) + " requests queued and " +
                 std::to_string(options_.workers) + " running");
      return;
    }
    if (!problem.empty()) {
      Answer(*job, lcmt_wbp_result::STATUS_ERROR, "bad request: " + problem);
      return;
    }
    Log(1, "request " + r.request_id + " from '" + r.client_name + "' queued");
    wake_.notify_one();
  }

  void OnCancel(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    lcmt_wbp_cancel cancel{};
    const std::string error = DecodeMessage(buffer->data, buffer->data_size,
                                            options_.max_message_bytes, "lcmt_wbp_cancel", &cancel);
    if (!error.empty()) {
      Job none;
      Answer(none, lcmt_wbp_result::STATUS_ERROR, "bad message on " + channel + ": " + error);
      return;
    }
    std::shared_ptr<Job> queued;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = queue_.begin(); it != queue_.end(); ++it) {
        if ((*it)->request.request_id == cancel.request_id) {
          queued = *it;
          queue_.erase(it);
          break;
        }
      }
      if (!queued) {
        const auto found = running_.find(cancel.request_id);
        if (found != running_.end()) {
          found->second->Cancel(kByClient);
          Log(1, "request " + cancel.request_id + " cancelled by '" + cancel.client_name +
                     "' while running");
          return;
        }
      }
    }
    if (queued) {
      queued->Cancel(kByClient);
      Answer(*queued, lcmt_wbp_result::STATUS_CANCELLED,
             "cancelled by '" + cancel.client_name + "' while queued");
    } else {
      Log(1, "cancel of unknown or finished request '" + cancel.request_id + "' ignored");
    }
  }

  // ---- Workers. -----------------------------------------------------------------------------
  void WorkerLoop() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ++idle_workers_;
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        --idle_workers_;
        if (stopping_) return;
        job = queue_.front();
        queue_.pop_front();
        running_[job->request.request_id] = job;
      }
      Solve(*job);
      std::lock_guard<std::mutex> lock(mutex_);
      running_.erase(job->request.request_id);
    }
  }

  void Solve(Job& job) {
    const Clock::time_point start = Clock::now();
    lcmt_wbp_result result{};
    result.status = lcmt_wbp_result::STATUS_FAILED;  // until a solve says otherwise
    result.message = "not solved";
    result.queued_seconds = Seconds(start - job.received);
    if (start > job.deadline) {
      Answer(job, lcmt_wbp_result::STATUS_TIMEOUT, "the deadline passed while queued", &result);
      return;
    }
    Progress(job, lcmt_wbp_progress::PHASE_WARM_START, nullptr, "", "", true);
    try {
      if (job.request.kind == lcmt_wbp_plan_request::KIND_IK) {
        SolveIkRequest(job, result);
      } else {
        SolveTrajectoryRequest(job, result);
      }
    } catch (const Refusal& e) {
      result.status = lcmt_wbp_result::STATUS_ERROR;
      result.message = e.what();
    } catch (const SpecError& e) {
      result.status = lcmt_wbp_result::STATUS_ERROR;
      result.message = std::string("bad spec: ") + e.what();
    } catch (const YAML::Exception& e) {
      result.status = lcmt_wbp_result::STATUS_ERROR;
      result.message = std::string("malformed YAML: ") + e.what();
    } catch (const std::exception& e) {
      result.status = lcmt_wbp_result::STATUS_ERROR;
      result.message = e.what();
    }
    result.solve_seconds = Seconds(Clock::now() - start);
    if (job.cancelled() && result.status != lcmt_wbp_result::STATUS_ERROR) {
      const int reason = job.cancel.load();
      result.status = reason == kByDeadline ? lcmt_wbp_result::STATUS_TIMEOUT
                                            : lcmt_wbp_result::STATUS_CANCELLED;
      result.message = reason == kByClient     ? "cancelled by the client"
                       : reason == kByShutdown ? "cancelled: the server is stopping"
                                               : "the deadline passed while solving";
    }
    Answer(job, result.status, result.message, &result);
  }

  // The folder a request's relative paths resolve against, and its spec text with the model
  // replaced when the request names one (docs/lcm.md "Paths in a request").
  std::pair<std::string, std::string> Resolve(const lcmt_wbp_plan_request& r,
                                              const std::string& spec_name) {
    YAML::Node root = ParseSpecRoot(r.spec_yaml, spec_name, "a spec");  // malformed YAML
    std::string yaml = r.spec_yaml;
    std::string model;
    if (!r.model_urdf.empty()) {
      fs::create_directories(temp_dir_);
      char hex[17];
      std::snprintf(hex, sizeof(hex), "%016llx",
                    static_cast<unsigned long long>(Fnv1a64(r.model_urdf)));
      const fs::path file = fs::path(temp_dir_) / (std::string("model-") + hex + ".urdf");
      if (!fs::exists(file)) {
        const fs::path partial = file.string() + ".part" + std::to_string(getpid());
        std::ofstream(partial) << r.model_urdf;
        fs::rename(partial, file);
      }
      model = file.string();
    } else if (!r.model_path.empty()) {
      model = r.model_path;
    } else if (root["model"] && root["model"].IsScalar()) {
      model = root["model"].Scalar();
    }
    if (!r.model_urdf.empty() || !r.model_path.empty()) {
      root["model"] = model;
      yaml = YAML::Dump(root) + "\n";
    }
    std::vector<std::string> folders;
    if (!r.spec_directory.empty() && options_.allow_client_directories) {
      folders.push_back(r.spec_directory);
    }
    folders.insert(folders.end(), options_.model_search_paths.begin(),
                   options_.model_search_paths.end());
    if (model.empty() || fs::path(model).is_absolute()) {
      if (!model.empty() && !fs::exists(model)) {
        throw Refusal("unknown model '" + model + "': no such file on the server");
      }
      for (const std::string& folder : folders) {
        if (fs::is_directory(folder)) return {folder, yaml};
      }
      return {options_.model_search_paths.front(), yaml};
    }
    for (const std::string& folder : folders) {
      if (fs::exists(fs::path(folder) / model)) return {folder, yaml};
    }
    throw Refusal("unknown model '" + model + "': not found relative to " + Join(folders));
  }

  ConstraintRegistry Registry(const std::vector<std::string>& plugins) {
    ConstraintRegistry registry;
    RegisterBuiltinConstraints(registry);
    if (!plugins.empty() && !options_.allow_plugins) {
      throw Refusal("the spec loads plugins (" + Join(plugins) +
                    "); wbp serve loads none unless started with --allow-plugins");
    }
    for (const std::string& plugin : plugins) registry.LoadPlugin(plugin);
    return registry;
  }

  std::string SpecName(const lcmt_wbp_plan_request& r) const {
    return r.spec_name.empty() ? "request " + r.request_id : r.spec_name;
  }

  // False once the job is cancelled or past its deadline (the solver then stops).
  bool KeepGoing(Job& job) {
    if (Clock::now() > job.deadline) job.Cancel(kByDeadline);
    return !job.cancelled();
  }

  // Takes the IPOPT lock while the job lives; false if the job was cancelled while waiting.
  bool LockIpopt(Job& job, std::unique_lock<std::mutex>& lock) {
    lock = std::unique_lock<std::mutex>(g_ipopt_mutex, std::defer_lock);
    while (!lock.try_lock()) {
      if (!KeepGoing(job)) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  void SolveIkRequest(Job& job, lcmt_wbp_result& result) {
    const lcmt_wbp_plan_request& r = job.request;
    if (!r.warm_start_request_id.empty()) {
      throw Refusal("warm_start_request_id '" + r.warm_start_request_id +
                    "': only trajectory requests take a warm start");
    }
    const std::string name = SpecName(r);
    const auto [directory, yaml] = Resolve(r, name);
    IkSpec spec = ParseIkSpec(yaml, name, directory, models_.Loader());
    if (!r.solver.empty()) {
      MakeSolver(r.solver);  // throws for an unknown name, listing the known ones
      spec.solver_name = r.solver;
    }
    if (r.tolerance > 0) spec.solver_options.feasibility_tolerance = r.tolerance;
    if (r.max_seconds > 0) {
      spec.solver_options.max_seconds = r.max_seconds;
      spec.restarts.max_seconds = r.max_seconds;
    }
    const ConstraintRegistry registry = Registry(spec.plugins);
    spec.solver_options.callback = [this, &job](const IterationInfo& info) {
      Progress(job, lcmt_wbp_progress::PHASE_SOLVING, &info, "ik", "", false);
      return KeepGoing(job);
    };
    std::unique_lock<std::mutex> ipopt;
    if (spec.solver_name.find("ipopt") != std::string::npos && !LockIpopt(job, ipopt)) return;
    std::unique_ptr<Solver> solver = MakeSolver(spec.solver_name, spec.solver_options);
    std::vector<std::string> warnings;
    const std::vector<IkSolution> solutions =
        SolveIkSequence(spec, registry, *solver, [&](const std::string& warning) {
          warnings.push_back(warning);
          Log(1, "request '" + r.request_id + "': warning: " + warning);
        });
    if (ipopt.owns_lock()) ipopt.unlock();
    Progress(job, lcmt_wbp_progress::PHASE_CHECKING, nullptr, "", "", true);
    bool solved =
        solutions.size() == spec.samples.size() || (spec.samples.empty() && solutions.size() == 1);
    std::string message;
    int iterations = 0;
    const double tolerance = spec.solver_options.feasibility_tolerance;
    for (const IkSolution& s : solutions) {
      iterations += s.result.iterations;
      // s.ok includes the independent check (CheckIkPosture) at the tolerance.
      const bool passed = s.ok && s.independently_checked && s.check.worst() <= tolerance;
      if (!passed && message.empty()) {
        std::ostringstream m;
        m << "posture " << s.knot << ": solver '" << ToString(s.result.status)
          << "', independent check worst " << s.check.worst() << " (tolerance " << tolerance << ")";
        for (const EntryCheck& e : s.check.entries) {
          if (e.checked && e.violation > tolerance) m << "; " << e.name << " " << e.violation;
        }
        message = m.str();
      }
      solved = solved && passed;
    }
    if (solved) message = "solved; independent check passed";
    for (const std::string& warning : warnings) message += "; warning: " + warning;
    result.warnings = warnings;
    result.num_warnings = static_cast<int32_t>(warnings.size());
    result.status = solved ? lcmt_wbp_result::STATUS_SOLVED : lcmt_wbp_result::STATUS_FAILED;
    result.message = message;
    result.iterations = iterations;
    result.posture = PostureToMessage(spec, solutions, solved, message);
  }

  void SolveTrajectoryRequest(Job& job, lcmt_wbp_result& result) {
    const lcmt_wbp_plan_request& r = job.request;
    const std::string name = SpecName(r);
    const auto [directory, yaml] = Resolve(r, name);
    const TrajectorySpec spec = ParseTrajectorySpec(yaml, name, directory, models_.Loader());
    if (!r.solver.empty()) MakeSolver(r.solver);  // throws for an unknown name
    const ConstraintRegistry registry = Registry(spec.plugins);
    PlannerOptions options;
    options.solver = r.solver;
    options.tolerance = r.tolerance;
    options.max_seconds = r.max_seconds;
    options.name_worst_row = true;
    options.progress = [this, &job](const PlanProgress& p) {
      Progress(job, lcmt_wbp_progress::PHASE_SOLVING, &p.iteration, p.stage, p.worst_row, false);
      return KeepGoing(job);
    };
    // A re-plan: the solved plan of an earlier request seeds this one (held here, so that a
    // newer plan may push it out of the kept ones meanwhile).
    const std::shared_ptr<const Plan> warm = KeptPlan(r.warm_start_request_id);
    if (warm) {
      const std::string mismatch = PlanCoordinatesMismatch(*warm, *spec.model);
      if (!mismatch.empty()) {
        throw Refusal("warm_start_request_id '" + r.warm_start_request_id + "': " + mismatch);
      }
    }
    options.warm_start = warm.get();
    const std::string backend = r.solver.empty() ? spec.solver_name : r.solver;
    std::unique_lock<std::mutex> ipopt;
    if (backend.find("ipopt") != std::string::npos && !LockIpopt(job, ipopt)) return;
    PlanResult planned = PlanTrajectory(spec, registry, options);
    if (ipopt.owns_lock()) ipopt.unlock();
    // The planner's verdict includes the checker; check once more here so that this server
    // never publishes SOLVED without its own call of the independent checker.
    Progress(job, lcmt_wbp_progress::PHASE_CHECKING, nullptr, "", "", true);
    PlanCheckOptions check_options;
    check_options.tolerance = planned.plan.tolerances.feasibility;
    const PlanCheckReport check = CheckPlan(planned.plan, *spec.model, check_options);
    const bool solved = planned.solved && check.ok();
    std::ostringstream message;
    if (solved) {
      message << "solved; independent check passed";
    } else if (!planned.failure.empty()) {
      message << planned.failure;
    } else {
      message << "the independent check failed";
    }
    if (const ResidualCategory* worst = check.worst()) {
      message << " (worst " << worst->name << " " << worst->scaled() << " " << worst->scaled_unit
              << " at knot " << worst->knot << ")";
    }
    if (warm) {
      message << "; warm start from '" << r.warm_start_request_id << "' ("
              << (planned.dual_warm_start ? "primal-dual" : "primal") << ")";
    }
    for (const std::string& warning : planned.warnings) {
      message << "; warning: " << warning;
      Log(1, "request '" + r.request_id + "': warning: " + warning);
    }
    result.warnings = planned.warnings;
    result.num_warnings = static_cast<int32_t>(result.warnings.size());
    planned.plan.solver.solved = solved;
    result.status = solved ? lcmt_wbp_result::STATUS_SOLVED : lcmt_wbp_result::STATUS_FAILED;
    result.message = message.str();
    result.iterations = planned.total_iterations;
    result.plan = PlanToMessage(planned.plan, *spec.model, &check, solved, message.str(), true);
    result.plan.request_id = r.request_id;
    if (solved) {
      Keep(r.request_id, std::move(planned.plan));
      Publish(channels_.plan, result.plan);
    }
  }

  // ---- Kept plans (warm starts of later requests). -----------------------------------------
  // The kept plan of request `id`; null for "" (a cold start). @throws Refusal if none is kept.
  std::shared_ptr<const Plan> KeptPlan(const std::string& id) {
    if (id.empty()) return nullptr;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [kept_id, plan] : kept_plans_) {
      if (kept_id == id) return plan;
    }
    throw Refusal("warm_start_request_id '" + id +
                  "': no solved trajectory plan of that request is kept here (this server keeps "
                  "its last " +
                  std::to_string(options_.kept_plans) + "; see wbp serve --kept-plans)");
  }

  void Keep(const std::string& id, Plan plan) {
    if (options_.kept_plans == 0) return;
    auto kept = std::make_shared<const Plan>(std::move(plan));
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = kept_plans_.begin(); it != kept_plans_.end(); ++it) {
      if (it->first == id) {
        kept_plans_.erase(it);
        break;
      }
    }
    kept_plans_.emplace_front(id, std::move(kept));
    while (static_cast<int>(kept_plans_.size()) > options_.kept_plans) kept_plans_.pop_back();
  }

  // ---- Publishing (any thread). ------------------------------------------------------------
  template <typename Message>
  void Publish(const std::string& channel, const Message& message) {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    if (bus_.publish(channel, &message) != 0) Log(0, "publishing on " + channel + " failed");
  }

  void Progress(Job& job, int phase, const IterationInfo* info, const std::string& stage,
                const std::string& worst_row, bool always) {
    const Clock::time_point now = Clock::now();
    // At most one message per progress_interval within a phase; the first of a phase always
    // goes out (a solve shorter than the interval still reports that it was solving).
    if (!always && phase == job.last_phase &&
        Seconds(now - job.last_progress) < options_.progress_interval)
      return;
    job.last_progress = now;
    job.last_phase = phase;
    lcmt_wbp_progress p{};
    p.utime = NowMicroseconds();
    p.request_id = job.request.request_id;
    p.phase = static_cast<int8_t>(phase);
    p.stage = stage;
    if (info) {
      p.iteration = info->iteration;
      p.cost = info->cost;
      p.worst_violation = info->max_violation;
    }
    p.worst_row = worst_row;
    p.elapsed_seconds = Seconds(now - job.received);
    Publish(channels_.progress, p);
  }

  // Publishes the one answer of a job (or of an unreadable message: empty request).
  void Answer(const Job& job, int status, const std::string& message,
              lcmt_wbp_result* filled = nullptr) {
    const std::string text = message;  // may refer into *filled, moved below
    lcmt_wbp_result result{};
    if (filled) result = std::move(*filled);
    result.utime = NowMicroseconds();
    result.request_id = job.request.request_id;
    result.client_name = job.request.client_name;
    result.kind = job.request.kind;
    result.status = static_cast<int8_t>(status);
    result.message = text;
    result.posture.request_id = job.request.request_id;
    result.plan.request_id = job.request.request_id;
    Publish(channels_.result, result);
    switch (status) {
      case lcmt_wbp_result::STATUS_SOLVED:
        ++solved_;
        break;
      case lcmt_wbp_result::STATUS_FAILED:
      case lcmt_wbp_result::STATUS_TIMEOUT:
        ++failed_;
        break;
      case lcmt_wbp_result::STATUS_CANCELLED:
        ++cancelled_;
        break;
      default:
        ++rejected_;
    }
    Log(1, "request " +
               (job.request.request_id.empty() ? std::string("(unreadable)")
                                               : job.request.request_id) +
               ": " + StatusName(status) + (text.empty() ? "" : ": " + text));
  }

  void PublishStatus(bool stopping) {
    lcmt_wbp_server_status s{};
    s.utime = NowMicroseconds();
    s.server_name = options_.server_name;
    s.version = WBP_VERSION;
    s.stopping = stopping;
    s.num_workers = options_.workers;
    s.queue_capacity = options_.queue_length;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      s.queue_length = static_cast<int>(queue_.size());
      for (const auto& [id, job] : running_) s.running_request_ids.push_back(id);
    }
    s.num_running = static_cast<int>(s.running_request_ids.size());
    s.num_received = received_.load();
    s.num_solved = solved_.load();
    s.num_failed = failed_.load();
    s.num_cancelled = cancelled_.load();
    s.num_rejected = rejected_.load();
    s.num_models_cached = static_cast<int>(models_.size());
    s.uptime_seconds = Seconds(Clock::now() - started_);
    Publish(channels_.status, s);
  }

  void Shutdown() {
    Log(1, "stopping: cancelling the queued and running requests");
    std::deque<std::shared_ptr<Job>> queued;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
      queued.swap(queue_);
      for (auto& [id, job] : running_) job->Cancel(kByShutdown);
    }
    wake_.notify_all();
    for (const auto& job : queued) {
      job->Cancel(kByShutdown);
      Answer(*job, lcmt_wbp_result::STATUS_CANCELLED, "cancelled: the server is stopping");
    }
    for (std::thread& worker : workers_) worker.join();
    workers_.clear();
    PublishStatus(true);
    Log(1, "stopped");
  }

  void Log(int level, const std::string& text) {
    if (level > options_.log_level) return;
    std::lock_guard<std::mutex> lock(log_mutex_);
    std::cerr << "wbp serve: " << text << "\n";
  }

  static std::string Join(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    return text;
  }

  PlanServerOptions options_;
  PlannerChannels channels_;
  lcm::LCM bus_;
  Clock::time_point started_;
  std::string temp_dir_;
  ModelCache models_;

  std::mutex mutex_;  // queue_, running_, stopping_, idle_workers_
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::map<std::string, std::shared_ptr<Job>> running_;
  // Solved trajectory plans by request id, newest first (at most options_.kept_plans).
  std::deque<std::pair<std::string, std::shared_ptr<const Plan>>> kept_plans_;
  bool stopping_ = false;
  int idle_workers_ = 0;
  std::vector<std::thread> workers_;

  std::mutex publish_mutex_;
  std::mutex log_mutex_;
  std::atomic<long> received_{0}, solved_{0}, failed_{0}, cancelled_{0}, rejected_{0};
};

PlanServer::PlanServer(const PlanServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
PlanServer::~PlanServer() = default;
void PlanServer::Run(const std::atomic<bool>& stop) { impl_->Run(stop); }

}  // namespace wbp
