// deploy/Dockerfile and deploy/docker-compose.yml with real containers:
// podman with runc and netavark, the base image made offline by
// deploy/podman/setup.sh (cached in the build tree), the image's "prebuilt"
// target holding this build's binaries. Skipped, saying why, where podman
// cannot run a container.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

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
#ifdef __SANITIZE_ADDRESS__
    // The image's slim runtime stage has the runtime libraries of a normal
    // build, not libasan/libubsan: sanitizer binaries cannot start in it.
    GTEST_SKIP() << "the image copies this build's binaries, and ASan/UBSan binaries need libasan, which the slim "
                    "runtime image does not have (run the container tests in a normal build)";
#endif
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

// The compose cluster as a user brings it up: the coordinator finds the three
// worker replicas by their service name (aardvark-dns answers "worker" with
// every replica's address) and the run equals the embedded one.
class ComposeTest : public ContainerTest {
 protected:
  void SetUp() override {
    if (const std::string missing = neuroaction::testing::DistributedModeMissing(); !missing.empty()) {
      BinaryTest::SetUp();
      GTEST_SKIP() << missing;
    }
    ContainerTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    project_ = "natest" + std::to_string(::getpid());
    compose_ = "podman-compose -f " + kSourceDir + "/deploy/docker-compose.yml -p " + project_ + " ";
  }

  void TearDown() override {
    if (!project_.empty()) {
      Podman(compose_ + "down -t 0 -v");
      Podman("podman network rm -f " + project_ + "_default");
      EXPECT_EQ(Podman("podman ps -aq --filter label=io.podman.compose.project=" + project_).out, "")
          << "containers left behind";
      EXPECT_NE(Podman("podman network exists " + project_ + "_default").exit_code, 0) << "network left behind";
      EXPECT_NE(Podman("podman volume exists " + project_ + "_runs").exit_code, 0) << "volume left behind";
    }
    ContainerTest::TearDown();
  }

  // The containers' one-line answer to a podman command, trailing newline removed.
  std::string Line(const std::string& command) const {
    std::string out = Podman(command).out;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  }

  std::string project_;
  std::string compose_;
};

TEST_F(ComposeTest, ThreeWorkerReplicasFoundByServiceNameGiveTheEmbeddedFront) {
  const std::string config = Write("small.json", neuroaction::testing::kDeploySmallRun);
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + config + " --out " + Path("embedded"));
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  const int status_port = neuroaction::testing::FreePortRange(1);
  const std::string variables = "NEUROACTION_IMAGE=" + image_ + " NEUROACTION_CONFIG=" + config +
                                " NEUROACTION_RUN=compose NEUROACTION_STATUS_PORT=" + std::to_string(status_port) + " ";
  // podman-compose exits 0 whatever happened to the containers: podman is asked.
  const CommandResult up = Podman(variables + compose_ + "up -d");
  const std::string coordinator = project_ + "_coordinator_1";
  const std::string exit_code = Line("timeout 180 podman wait " + coordinator);
  const std::string log = Podman("podman logs " + coordinator).err;
  ASSERT_EQ(exit_code, "0") << up.out << up.err << "\n" << log;

  // Three running workers, all of them the answer to the service name, all of
  // them used by the coordinator.
  std::vector<std::string> worker_addresses;
  std::string workers;
  for (int i = 1; i <= 3; ++i) workers += " " + project_ + "_worker_" + std::to_string(i);
  std::istringstream states(Podman(
      "podman inspect --format '{{.State.Status}} {{range .NetworkSettings.Networks}}{{.IPAddress}}{{end}}'" + workers).out);
  for (std::string state, address; states >> state >> address;) {
    EXPECT_EQ(state, "running") << address;
    EXPECT_NE(log.find(address + ":50051"), std::string::npos) << "the coordinator never named " << address << "\n" << log;
    worker_addresses.push_back(address);
  }
  EXPECT_EQ(worker_addresses.size(), 3u);
  std::vector<std::string> resolved;
  std::istringstream answer(Podman("podman exec " + project_ + "_worker_1 getent ahostsv4 worker").out);
  for (std::string line; std::getline(answer, line);) {
    const std::string address = line.substr(0, line.find(' '));
    if (std::find(resolved.begin(), resolved.end(), address) == resolved.end()) resolved.push_back(address);
  }
  std::sort(resolved.begin(), resolved.end());
  std::sort(worker_addresses.begin(), worker_addresses.end());
  EXPECT_EQ(resolved, worker_addresses);
  // The compose file's health check, run now (podman schedules it with systemd
  // timers, which a machine without systemd lacks).
  const CommandResult health = Podman("podman healthcheck run " + project_ + "_worker_1");
  EXPECT_EQ(health.exit_code, 0) << health.out << health.err;

  ASSERT_EQ(Podman("podman cp " + coordinator + ":/runs/compose " + Path("compose")).exit_code, 0);
  neuroaction::testing::ExpectSameResult(Path("compose"), Path("embedded"));
}

}  // namespace
