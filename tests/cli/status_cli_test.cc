// neuroaction-status's command line, run as a user runs it: --help lists the
// flags as typed with their defaults (exit 0), bad usage exits 2 naming the
// flag, a coordinator that does not answer exits 1.
#include <string>

#include "gtest/gtest.h"
#include "tests/support/binary_test.h"

namespace neuroaction {
namespace {

using testing::CommandResult;

class StatusCli : public testing::BinaryTest {
 protected:
  CommandResult Status(const std::string& arguments) const { return RunBinary("neuroaction-status", arguments); }
  const std::string binary_ = std::string(NEUROACTION_BIN_DIR) + "/neuroaction-status";
};

TEST_F(StatusCli, HelpListsTheFlagsWithDefaultsAndExitsZero) {
  const CommandResult help = Status("--help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_EQ(help.err, "");
  for (const char* flag : {"--coordinator=\"\"", "--json=false", "--watch=0", "--timeout=5"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag << " missing from --help:\n" << help.out;
  }
  EXPECT_EQ(help.out.find("--flagfile"), std::string::npos) << "absl's own flags are not ours:\n" << help.out;
}

// What a script reads must have been written: output that cannot be (a full
// disk, here /dev/full) is exit 1 with the reason, never 0.
TEST_F(StatusCli, OutputThatCannotBeWrittenIsAFailure) {
  const CommandResult help = Status("--help > /dev/full");
  EXPECT_EQ(help.exit_code, 1);
  EXPECT_EQ(help.err, "neuroaction-status: cannot write standard output: No space left on device\n");
}

TEST_F(StatusCli, BadUsageExitsTwoNamingTheFlag) {
  const struct {
    std::string arguments;
    std::string error;
  } cases[] = {
      {"--coordinatr 127.0.0.1:1", binary_ + ": unknown flag --coordinatr (see --help)"},
      {"--coordinator 127.0.0.1:1 --watch soon",
       binary_ + ": --watch=soon: Illegal value 'soon' specified for flag --watch (see --help)"},
      {"--coordinator", binary_ + ": --coordinator needs a value (see --help)"},
      {"", "neuroaction-status: --coordinator is required (the coordinator's --listen HOST:PORT) (see --help)"},
      {"--coordinator 127.0.0.1:1 --timeout 0", "neuroaction-status: --timeout = 0: expected seconds > 0 (see --help)"},
      {"--coordinator 127.0.0.1:1 stray", "neuroaction-status: unexpected argument 'stray' (see --help)"},
  };
  for (const auto& c : cases) {
    const CommandResult result = Status(c.arguments);
    EXPECT_EQ(result.exit_code, 2) << c.arguments;
    EXPECT_EQ(result.err, c.error + "\n") << c.arguments;
    EXPECT_EQ(result.out, "") << c.arguments;
  }
}

TEST_F(StatusCli, ACoordinatorThatDoesNotAnswerExitsOne) {
  // Port 1 on loopback: nothing listens there, the connection is refused.
  const CommandResult result = Status("--coordinator 127.0.0.1:1 --timeout 2");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err.rfind("neuroaction-status: cannot reach the coordinator at 127.0.0.1:1: ", 0), 0u) << result.err;
  EXPECT_EQ(result.out, "");
}

}  // namespace
}  // namespace neuroaction
