// Fixture for tests that run the project's real binaries (build/bin) as a
// user would: a scratch directory per test, and a runner that captures the
// exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gtest/gtest.h"

namespace neuroaction::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs a shell command line, capturing its stdout and stderr through files
// in `scratch` (named after the calling thread, so threads may run at once).
inline CommandResult RunShellIn(const std::filesystem::path& scratch, const std::string& command_line) {
  const std::string stem = (scratch / ".command-").string() + std::to_string(::gettid());
  const std::string out = stem + ".stdout";
  const std::string err = stem + ".stderr";
  const std::string command = "{ " + command_line + " ; } >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadText(out);
  result.err = ReadText(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

class BinaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("neuroaction_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes `contents` to a file in the scratch directory and returns its path.
  std::string Write(const std::string& name, const std::string& contents) const {
    std::ofstream(Path(name), std::ios::binary) << contents;
    return Path(name);
  }

  // Runs build/bin/<binary> with `arguments` (a shell word list).
  CommandResult RunBinary(const std::string& binary, const std::string& arguments) const {
    return RunShell(std::string(NEUROACTION_BIN_DIR) + "/" + binary + " " + arguments);
  }

  // Runs a shell command line, capturing its stdout and stderr.
  CommandResult RunShell(const std::string& command_line) const { return RunShellIn(dir_, command_line); }

  // The `neuroaction` command-line tool.
  CommandResult RunTool(const std::string& arguments) const { return RunBinary("neuroaction", arguments); }

  std::filesystem::path dir_;
};

}  // namespace neuroaction::testing
