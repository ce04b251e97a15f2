// `wbp publish PLAN.json`: broadcasts a plan file as lcmt_wbp_plan (default channel WBP_PLAN)
// for viewers and controllers, with its independent check (docs/lcm.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "messaging/plan_publisher.h"
#include "planning/plan_io.h"
#include "planning/plan_model.h"
#include "tools/wbp/commands.h"

namespace wbp::cli {
namespace {

struct PublishArguments {
  std::string plan_path;
  std::string url;
  std::string channel = "WBP_PLAN";
  std::string model_path;
  std::vector<std::string> package_path;
};

void Run(const PublishArguments& a) {
  const Plan plan = ReadPlanFile(a.plan_path);
  const LoadedPlanModel loaded = LoadPlanModel(plan, a.plan_path, a.model_path, a.package_path);
  if (!loaded.hash_matches) std::cerr << "wbp: warning: " << loaded.hash_message << "\n";
  PlanPublisher publisher(a.url, a.channel);
  const PlanCheckReport check = publisher.Publish(plan, loaded.model);
  std::cout << "published " << a.plan_path << " on " << a.channel << ": " << plan.num_knots()
            << " knots, " << (plan.solver.solved && check.ok() ? "solved" : "NOT solved")
            << ", independent check " << (check.ok() ? "passed" : "failed") << "\n";
}

}  // namespace

void AddPublishCommand(CLI::App& app) {
  auto a = std::make_shared<PublishArguments>();
  CLI::App* command = app.add_subcommand(
      "publish", "broadcast a plan file on LCM (lcmt_wbp_plan, default channel WBP_PLAN)");
  command->add_option("plan", a->plan_path, "plan file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--url", a->url, "LCM URL (default: LCM's)");
  command->add_option("--channel", a->channel, "channel (default WBP_PLAN)");
  command->add_option("--model", a->model_path, "URDF to use instead of the plan's");
  command->add_option("--package-path", a->package_path, "root for package:// URIs (repeatable)");
  command->callback([a]() { Run(*a); });
}

}  // namespace wbp::cli
