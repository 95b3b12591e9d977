// What the deployment tests share: the small experiment they run, the check
// that a deployed run's front equals the embedded run's, and free ports.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"

namespace neuroaction::testing {

// Small enough for seconds of work, large enough for several generations.
inline constexpr char kDeploySmallRun[] = R"({"population": 10, "evaluations": 40, "seed": 3, "test_seeds": 5})";

inline const std::string kSourceDir = NEUROACTION_SOURCE_DIR;

// The run directories `deployed` and `embedded` hold the same result: fronts,
// hypervolumes, front.csv and the policies, bit for bit.
inline void ExpectSameResult(const std::filesystem::path& deployed, const std::filesystem::path& embedded) {
  ASSERT_TRUE(std::filesystem::exists(deployed / "summary.json")) << deployed;
  const nlohmann::json a = nlohmann::json::parse(ReadText(deployed / "summary.json"));
  const nlohmann::json b = nlohmann::json::parse(ReadText(embedded / "summary.json"));
  ASSERT_FALSE(b["front_train"].empty());
  EXPECT_EQ(a["front_train"], b["front_train"]);
  EXPECT_EQ(a["front_test"], b["front_test"]);
  EXPECT_EQ(a["hv_train"], b["hv_train"]);
  EXPECT_EQ(a["hv_test"], b["hv_test"]);
  EXPECT_EQ(a["evaluations"], b["evaluations"]);
  EXPECT_EQ(ReadText(deployed / "front.csv"), ReadText(embedded / "front.csv"));
  for (size_t i = 0; i < b["front_train"].size(); ++i) {
    const std::string policy = "policies/" + std::to_string(i) + ".safetensors";
    EXPECT_EQ(ReadText(deployed / policy), ReadText(embedded / policy)) << policy;
  }
}

// Why this build cannot run the distributed topology (a worker binary and a
// coordinator with --workers), or "" when it can.
inline std::string DistributedModeMissing() {
  const std::filesystem::path bin = NEUROACTION_BIN_DIR;
  if (!std::filesystem::exists(bin / "neuroaction-worker")) return "build/bin/neuroaction-worker is not built";
  const std::string coordinator = (bin / "neuroaction-coordinator").string();
  const std::string command = coordinator + " --help 2>&1; " + coordinator + " --helpfull 2>&1";
  std::string help;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) help.append(buffer, n);
    ::pclose(pipe);
  }
  // Our --help lists "--workers=..."; absl's own --helpfull "--workers (...".
  if (help.find("--workers=") == std::string::npos && help.find("--workers (") == std::string::npos) {
    return "neuroaction-coordinator has no --workers flag yet";
  }
  return "";
}

// True when a TCP listener could bind 127.0.0.1:port right now.
inline bool PortIsFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return free;
}

// The first of `count` consecutive free ports, searched from a start that
// differs between processes (so that tests running at once rarely collide);
// 0 if none is found.
inline int FreePortRange(int count) {
  const int start = 20000 + static_cast<int>(::getpid() % 2000) * 10;
  for (int base = start; base + count < 60000; base += count) {
    bool free = true;
    for (int port = base; port < base + count && free; ++port) free = PortIsFree(port);
    if (free) return base;
  }
  return 0;
}

}  // namespace neuroaction::testing
