// deploy/Dockerfile and deploy/docker-compose.yml with real containers:
// podman with runc and netavark, the base image made offline by
// deploy/podman/setup.sh (cached in the build tree), the image's "prebuilt"
// target holding this build's binaries. Skipped, saying why, where podman
// cannot run a container.
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "gtest/gtest.h"
#include "tests/deploy/deploy_support.h"
#include "tests/support/binary_test.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::CommandResult;
using neuroaction::testing::kSourceDir;

class ContainerTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    if (::geteuid() != 0) GTEST_SKIP() << "the offline base image (debootstrap) and rootful podman need root";
    for (const char* tool : {"podman", "podman-compose", "debootstrap", "runc", "strip"}) {
      if (RunShell(std::string("command -v ") + tool).exit_code != 0) {
        GTEST_SKIP() << tool << " is not installed (deploy/install-deps.sh installs the container tools)";
      }
    }
    const CommandResult setup = RunShell(kSourceDir + "/deploy/podman/setup.sh " + NEUROACTION_PODMAN_STATE_DIR);
    ASSERT_EQ(setup.exit_code, 0) << setup.err;
    std::istringstream exports(setup.out);
    for (std::string line; std::getline(exports, line);) podman_env_ += line + "; ";
    const CommandResult smoke = Podman("podman run --rm --network none $BASE_IMAGE true");
    if (smoke.exit_code != 0) GTEST_SKIP() << "podman cannot run a container here: " << smoke.err;

    // The image: the runtime stage with this build's binaries, stripped.
    const fs::path prebuilt = Path("prebuilt");
    fs::create_directories(prebuilt);
    for (const char* binary : {"neuroaction-coordinator", "neuroaction-worker", "neuroaction-status", "neuroaction-health"}) {
      const fs::path built = fs::path(NEUROACTION_BIN_DIR) / binary;
      if (!fs::exists(built)) continue;
      ASSERT_EQ(RunShell("strip -o " + (prebuilt / binary).string() + " " + built.string()).exit_code, 0) << binary;
    }
    // The runtime stage (apt-get of the runtime libraries) is tagged, so its
    // layers stay cached when the test's own image is removed.
    const std::string build = "podman build -q -f " + kSourceDir + "/deploy/Dockerfile --build-arg BASE_IMAGE=$BASE_IMAGE ";
    const CommandResult runtime = Podman(build + "--target runtime-base -t localhost/neuroaction-runtime-base:test " + kSourceDir);
    ASSERT_EQ(runtime.exit_code, 0) << runtime.err;
    image_ = "localhost/neuroaction:test-" + std::to_string(::getpid());
    const CommandResult built =
        Podman(build + "--target prebuilt --build-context prebuilt=" + prebuilt.string() + " -t " + image_ + " " + kSourceDir);
    ASSERT_EQ(built.exit_code, 0) << built.err;
    built_ = true;
  }

  void TearDown() override {
    if (built_) {
      EXPECT_EQ(Podman("podman rmi " + image_).exit_code, 0);
    }
    BinaryTest::TearDown();
  }

  // A command with CONTAINERS_CONF and BASE_IMAGE from deploy/podman/setup.sh.
  CommandResult Podman(const std::string& command) const { return RunShell(podman_env_ + command); }

  std::string podman_env_;
  std::string image_;
  bool built_ = false;
};

TEST_F(ContainerTest, TheImagesEmbeddedCoordinatorGivesTheHostsFront) {
  const std::string config = Write("small.json", neuroaction::testing::kDeploySmallRun);
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + config + " --out " + Path("embedded"));
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  // The run directory on a volume the image's unprivileged user writes to.
  const std::string volume = "neuroaction-test-" + std::to_string(::getpid());
  const CommandResult run = Podman("timeout 120 podman run --rm -v " + config +
                                   ":/etc/neuroaction/experiment.json:ro -v " + volume + ":/runs " + image_ +
                                   " neuroaction-coordinator --config /etc/neuroaction/experiment.json --out /runs/x");
  const CommandResult mountpoint = Podman("podman volume inspect --format '{{.Mountpoint}}' " + volume);
  ASSERT_EQ(mountpoint.exit_code, 0) << mountpoint.err;
  const fs::path data = mountpoint.out.substr(0, mountpoint.out.find('\n'));
  if (run.exit_code == 0) {
    fs::copy(data / "x", Path("container"), fs::copy_options::recursive);
    EXPECT_EQ(fs::status(data / "x").permissions() & fs::perms::owner_write, fs::perms::owner_write);
  }
  EXPECT_EQ(Podman("podman volume rm " + volume).exit_code, 0);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  neuroaction::testing::ExpectSameResult(Path("container"), Path("embedded"));
}

}  // namespace
