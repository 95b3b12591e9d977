// What the deployment tests share: the small experiment they run and the
// check that a deployed run's front equals the embedded run's (free ports:
// tests/support/ports.h).
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/ports.h"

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

}  // namespace neuroaction::testing
