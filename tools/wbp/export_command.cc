// `wbp export`: writes a plan file's quantities as CSV files (planning/plan_csv.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "planning/plan_csv.h"
#include "planning/plan_io.h"
#include "tools/wbp/commands.h"

namespace wbp::cli {

void AddExportCommand(CLI::App& app) {
  struct ExportArguments {
    std::string plan_path;
    std::string csv_directory;
  };
  auto arguments = std::make_shared<ExportArguments>();
  CLI::App* command =
      app.add_subcommand("export", "write a plan file's quantities as CSV files, one per quantity");
  command->add_option("plan", arguments->plan_path, "plan file (JSON, docs/plan_format.md)")
      ->required();
  command->add_option("--csv", arguments->csv_directory, "folder to write the CSV files into")
      ->required();
  command->callback([arguments]() {
    const Plan plan = ReadPlanFile(arguments->plan_path);
    for (const std::string& path : ExportPlanCsv(plan, arguments->csv_directory)) {
      std::cout << "wrote " << path << "\n";
    }
  });
}

}  // namespace wbp::cli
