// The `wbp` command: one subcommand per file, registered here.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"wbp: whole-body motion planning with centroidal dynamics and full kinematics"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "wbp: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
