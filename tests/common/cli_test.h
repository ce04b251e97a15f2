#pragma once
/// @file
/// A gtest fixture for command-line tests: a scratch folder per test, and Run() that executes
/// the `wbp` binary (WBP_EXE, defined by the test's CMake target) with stdout and stderr
/// captured.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wbp::testing {

/// What one run of the command printed and returned.
struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Fixture with a scratch folder `dir_` (removed after the test).
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wbp_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static std::string ReadAll(const std::filesystem::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }

  /// Runs `wbp <arguments>` (already shell-quoted where needed).
  CliResult Run(const std::string& arguments) {
    const std::filesystem::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string command = std::string("'") + WBP_EXE + "' " + arguments + " > '" +
                                out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = ReadAll(out);
    result.err = ReadAll(err);
    return result;
  }

  std::filesystem::path dir_;
};

}  // namespace wbp::testing
