#pragma once
/// @file
/// The subcommands of `wbp`. Each lives in its own <name>_command.cc and registers itself on the
/// top-level app through one function, called from main.cc.

namespace CLI {
class App;
}  // namespace CLI

namespace wbp::cli {

/// `wbp model-info MODEL.urdf`: bodies, joints, frames, sizes, mass and loader warnings.
void AddModelInfoCommand(CLI::App& app);

/// `wbp kinematics MODEL.urdf STATE.json`: CoM, centroidal momentum and frame poses as JSON.
void AddKinematicsCommand(CLI::App& app);

/// `wbp ik SPEC.yaml [-o posture.json]`: solves an IK spec and prints the violation report.
void AddIkCommand(CLI::App& app);

/// `wbp check PLAN.json [--tolerance T] [--model URDF] [--json]`: the independent plan check.
void AddCheckCommand(CLI::App& app);

/// `wbp export PLAN.json --csv DIR`: one CSV file per quantity of a plan.
void AddExportCommand(CLI::App& app);
/// `wbp plan SPEC -o PLAN.json`: plans a trajectory (tools/wbp/plan_command.cc).
void AddPlanCommand(CLI::App& app);
/// `wbp view PLAN.json -o plan.html` (or a posture with --model): the HTML viewer page.
void AddViewCommand(CLI::App& app);

/// `wbp serve`: the planner process on LCM (tools/wbp/serve_command.cc, docs/lcm.md).
void AddServeCommand(CLI::App& app);
/// `wbp request SPEC.yaml`: sends a request to `wbp serve` and waits for the result.
void AddRequestCommand(CLI::App& app);
/// `wbp publish PLAN.json`: broadcasts a plan file on LCM.
void AddPublishCommand(CLI::App& app);
/// `wbp listen`: prints one line per wbp LCM message.
void AddListenCommand(CLI::App& app);

}  // namespace wbp::cli
