// Two run directories compared file by file, as "bit-identical except
// timings" means for users: the same set of files with the same bytes, after
// the wall-clock fields are blanked (summary.json's wall_seconds and
// generations.csv's seconds column), and in run.sqlite the same rows in every
// table, timing columns aside and without saying which worker evaluated what
// (docs/run-store.md: the workers table and evaluations.worker).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/sqlite_rows.h"

namespace neuroaction::testing {

// Every regular file under `root`, as paths relative to it, sorted.
inline std::vector<std::string> RunFiles(const std::filesystem::path& root) {
  std::vector<std::string> files;
  if (!std::filesystem::exists(root)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.push_back(std::filesystem::relative(entry.path(), root).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The file's text with its timings blanked (see above).
inline std::string WithoutTimings(const std::string& name, const std::string& text) {
  if (name == "summary.json") {
    nlohmann::ordered_json summary = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (summary.is_discarded()) return text;
    if (summary.contains("wall_seconds")) summary["wall_seconds"] = nullptr;
    return summary.dump(1);
  }
  if (name == "generations.csv") {
    std::istringstream lines(text);
    std::string line;
    std::string header;
    std::getline(lines, header);
    // The column named "seconds".
    int seconds_column = -1;
    {
      std::istringstream fields(header);
      std::string field;
      for (int column = 0; std::getline(fields, field, ','); ++column) {
        if (field == "seconds") seconds_column = column;
      }
    }
    std::string out = header + "\n";
    while (std::getline(lines, line)) {
      std::istringstream fields(line);
      std::string field;
      for (int column = 0; std::getline(fields, field, ','); ++column) {
        out += (column > 0 ? "," : "") + (column == seconds_column ? std::string("-") : field);
      }
      out += "\n";
    }
    return out;
  }
  return text;
}

// The run store's rows that are the same for the same run, wherever it was
// evaluated (see above).
inline const std::vector<std::string>& RunStoreQueries() {
  static const std::vector<std::string> queries = {
      "SELECT config, algorithm, seed, episodes_per_evaluation, records_episodes, population, planned_generations, "
      "state, message, front_size, hv_train, hv_test FROM run",
      "SELECT * FROM checkpoint",
      "SELECT generation, evaluations, hypervolume, front_size, episode_seeds FROM generations ORDER BY 1",
      "SELECT candidate, generation, speed, right_lane, collision FROM evaluations ORDER BY 1",
      "SELECT * FROM episodes ORDER BY 1, 2",
  };
  return queries;
}

// `actual` holds the same run as `expected` (see above); or the same runs,
// for a directory of run directories (a suite's).
inline void ExpectSameRunDirectory(const std::filesystem::path& actual, const std::filesystem::path& expected) {
  const std::vector<std::string> files = RunFiles(expected);
  ASSERT_FALSE(files.empty()) << expected << " holds no files";
  ASSERT_EQ(RunFiles(actual), files) << actual << " vs " << expected;
  for (const std::string& file : files) {
    const std::string name = std::filesystem::path(file).filename().string();
    if (name == "run.sqlite") {
      for (const std::string& sql : RunStoreQueries()) {
        EXPECT_EQ(Rows(actual / file, sql), Rows(expected / file, sql))
            << sql << " differs between " << actual << " and " << expected;
      }
      continue;
    }
    EXPECT_EQ(WithoutTimings(name, ReadText(actual / file)), WithoutTimings(name, ReadText(expected / file)))
        << file << " differs between " << actual << " and " << expected;
  }
}

// How many workers evaluated the distributed run in `directory`, checking
// that its run store names the worker of every evaluation (-1: unreadable).
inline int64_t WorkersInRunStore(const std::filesystem::path& directory) {
  const std::filesystem::path store = directory / "run.sqlite";
  EXPECT_EQ(Rows(store, "SELECT COUNT(*) FROM evaluations WHERE worker IS NULL"), std::vector<std::string>{"i0|"})
      << store << ": evaluations without their worker";
  const std::vector<std::string> workers = Rows(store, "SELECT COUNT(DISTINCT worker) FROM evaluations");
  return workers.size() == 1 && workers[0].size() > 2 ? std::stoll(workers[0].substr(1)) : -1;
}

// Nothing lost, nothing counted twice, whatever happened to the workers: in
// the run store of the finished run in `directory` (without noise_handling),
// every planned generation g holds exactly the candidates (g-1)P .. gP-1 (P
// the run's population) and its generations row counts gP evaluations
// (docs/run-store.md).
inline void ExpectEveryCandidateOnce(const std::filesystem::path& directory) {
  const std::filesystem::path store = directory / "run.sqlite";
  const std::vector<std::string> run = Rows(store, "SELECT population, planned_generations FROM run");
  ASSERT_EQ(run.size(), 1u) << store;
  int64_t population = 0;
  int64_t generations = 0;
  ASSERT_EQ(std::sscanf(run[0].c_str(), "i%ld|i%ld|", &population, &generations), 2) << store << ": " << run[0];
  std::vector<std::string> candidates;
  std::vector<std::string> counts;
  for (int64_t g = 1; g <= generations; ++g) {
    const std::string p = std::to_string(population);
    candidates.push_back("i" + std::to_string(g) + "|i" + p + "|i" + p + "|i" + std::to_string((g - 1) * population) +
                         "|i" + std::to_string(g * population - 1) + "|");
    counts.push_back("i" + std::to_string(g) + "|i" + std::to_string(g * population) + "|");
  }
  EXPECT_EQ(Rows(store,
                 "SELECT generation, COUNT(*), COUNT(DISTINCT candidate), MIN(candidate), MAX(candidate) "
                 "FROM evaluations GROUP BY generation ORDER BY generation"),
            candidates)
      << store << ": generation, evaluations, distinct candidates, first and last candidate";
  EXPECT_EQ(Rows(store, "SELECT generation, evaluations FROM generations ORDER BY generation"), counts) << store;
}

}  // namespace neuroaction::testing
