// The `wbp` command: one subcommand per file, registered here.
//
// Adding a subcommand `wbp foo`:
//   1. write tools/wbp/foo_command.cc defining `void AddFooCommand(CLI::App& app)` in namespace
//      wbp::cli: it calls app.add_subcommand("foo", "one-line description"), declares its
//      arguments (tools/wbp/model_arguments.h has the shared MODEL/--fixed-base/--frames/
//      --package-path ones) and sets a callback that does the work;
//   2. declare it in tools/wbp/commands.h and call it below;
//   3. add foo_command.cc to tools/wbp/CMakeLists.txt.
// A callback reports failure by throwing (std::exception): main prints ONE line
// "wbp: error: <what()>" on stderr (control characters escaped: always one line) and exits
// with 1. Results go to stdout; warnings to stderr as
// "wbp: warning: ...". Exit 0 on success.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "core/util/text.h"
#include "tools/wbp/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"wbp: whole-body motion planning with centroidal dynamics and full kinematics"};
  app.require_subcommand(1);
  wbp::cli::AddModelInfoCommand(app);
  wbp::cli::AddKinematicsCommand(app);
  wbp::cli::AddIkCommand(app);
  wbp::cli::AddCheckCommand(app);
  wbp::cli::AddExportCommand(app);
  wbp::cli::AddPlanCommand(app);
  wbp::cli::AddViewCommand(app);
#ifdef WBP_WITH_LCM
  wbp::cli::AddServeCommand(app);
  wbp::cli::AddRequestCommand(app);
  wbp::cli::AddPublishCommand(app);
  wbp::cli::AddListenCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    // Every usage error exits 1 like any other failure (CLI11's own codes, 105 for a missing
    // file, would collide with nothing documented and mean nothing to a caller).
    std::cerr << "wbp: error: " << wbp::OneLine(e.what()) << " (see 'wbp --help')\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "wbp: error: " << wbp::OneLine(e.what()) << "\n";
    return 1;
  }
  return 0;
}
