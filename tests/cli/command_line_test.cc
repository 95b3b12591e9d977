#include "common/cli/command_line.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/reflection.h"
#include "absl/status/status.h"
#include "gtest/gtest.h"

ABSL_FLAG(int, local_workers, 0, "Evaluation threads");
ABSL_FLAG(std::string, tls_cert, "", "PEM certificate");
ABSL_FLAG(bool, overwrite, false, "Start afresh");
ABSL_FLAG(std::optional<uint64_t>, seed, std::nullopt, "Run seed");

namespace neuroaction::cli {
namespace {

// argv as ParseCommandLine receives it.
CommandLine Parse(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "prog");
  std::vector<char*> pointers;
  for (std::string& argument : arguments) pointers.push_back(argument.data());
  return ParseCommandLine(static_cast<int>(pointers.size()), pointers.data(), "prog [flags]");
}

class CommandLineTest : public ::testing::Test {
  absl::FlagSaver saver_;  // every test starts from the defaults
};

TEST_F(CommandLineTest, HyphenatedAndUnderscoredSpellingsSetTheSameFlag) {
  CommandLine parsed = Parse({"--local-workers=3", "--tls-cert", "a.pem", "run", "--seed=7"});
  EXPECT_FALSE(parsed.exit_code.has_value());
  EXPECT_EQ(absl::GetFlag(FLAGS_local_workers), 3);
  EXPECT_EQ(absl::GetFlag(FLAGS_tls_cert), "a.pem");
  EXPECT_EQ(absl::GetFlag(FLAGS_seed), std::optional<uint64_t>(7));
  EXPECT_EQ(parsed.positional, (std::vector<std::string>{"prog", "run"}));
  Parse({"--local_workers", "5"});
  EXPECT_EQ(absl::GetFlag(FLAGS_local_workers), 5);
}

TEST_F(CommandLineTest, BooleansTakeNoValueAndHaveNegations) {
  Parse({"--overwrite"});
  EXPECT_TRUE(absl::GetFlag(FLAGS_overwrite));
  Parse({"--no-overwrite"});
  EXPECT_FALSE(absl::GetFlag(FLAGS_overwrite));
  Parse({"--overwrite=true"});
  Parse({"--nooverwrite"});
  EXPECT_FALSE(absl::GetFlag(FLAGS_overwrite));
}

TEST_F(CommandLineTest, EverythingAfterDoubleDashIsPositional) {
  CommandLine parsed = Parse({"--", "--local-workers=3"});
  EXPECT_EQ(absl::GetFlag(FLAGS_local_workers), 0);
  EXPECT_EQ(parsed.positional, (std::vector<std::string>{"prog", "--local-workers=3"}));
}

TEST_F(CommandLineTest, BadFlagsExitWithTwoAndNameTheFlagAsTyped) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Parse({"--bogus-flag=1"}).exit_code, 2);
  EXPECT_EQ(Parse({"--local-workers=x"}).exit_code, 2);
  EXPECT_EQ(Parse({"--tls-cert"}).exit_code, 2);
  const std::string errors = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(errors.find("prog: unknown flag --bogus-flag (see --help)"), std::string::npos) << errors;
  EXPECT_NE(errors.find("prog: --local-workers=x: "), std::string::npos) << errors;
  EXPECT_EQ(errors.find("local_workers"), std::string::npos) << "absl's spelling leaked: " << errors;
  EXPECT_NE(errors.find("prog: --tls-cert needs a value"), std::string::npos) << errors;
}

TEST_F(CommandLineTest, HelpListsOurFlagsAsTypedWithDefaultsAndExitsZero) {
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(Parse({"--local-workers=3", "--help"}).exit_code, 0);
  const std::string help = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(help.rfind("prog [flags]\n", 0), 0u) << help;
  EXPECT_NE(help.find("  --local-workers=0\n      Evaluation threads\n"), std::string::npos) << help;
  EXPECT_NE(help.find("  --tls-cert=\"\"\n"), std::string::npos) << help;
  EXPECT_NE(help.find("  --seed=(unset)\n"), std::string::npos) << help;
  EXPECT_EQ(help.find("--flagfile"), std::string::npos) << "absl's built-in flags are not ours: " << help;
}

TEST(ExitCodeTest, BadInputIsTwoAFailureWhileRunningIsOne) {
  EXPECT_EQ(ExitCode(absl::OkStatus()), 0);
  EXPECT_EQ(ExitCode(absl::InvalidArgumentError("x")), 2);
  EXPECT_EQ(ExitCode(absl::NotFoundError("x")), 2);
  EXPECT_EQ(ExitCode(absl::AlreadyExistsError("x")), 2);
  EXPECT_EQ(ExitCode(absl::InternalError("x")), 1);
  EXPECT_EQ(ExitCode(absl::UnavailableError("x")), 1);
  EXPECT_EQ(ExitCode(absl::DeadlineExceededError("x")), 1);
}

}  // namespace
}  // namespace neuroaction::cli
