// Reading a stored run directory (the layout coordinator/experiment_output.h
// writes) back: summary.json, generations.csv and the policy files. Reports,
// `select` and `drive` work from these files alone, never from a live run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/problem/problem_spec.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator::report {

// One row of generations.csv.
struct GenerationPoint {
  int64_t generation = 0;
  int64_t evaluations = 0;
  double hv = 0;
};

struct StoredRun {
  std::string directory;
  std::string algorithm;  // summary.json "algorithm" (e.g. "nsga2", "morl-pg")
  uint64_t seed = 0;
  int64_t evaluations = 0;
  int64_t training_episodes = 0;
  // Names of the front's columns (summary.json objective_names: speed,
  // right_lane, collision, then lane_changes for the lane-changes set).
  std::vector<std::string> objective_names;
  // One value per minimised objective (the first reference_point.size()
  // columns; a constrained set's constraint columns come after them).
  Eigen::VectorXd reference_point;
  double hv_train = 0;
  double hv_test = 0;
  // Row i: policy i (policies/<i>.safetensors), columns objective_names.
  Eigen::MatrixXd front_train;
  Eigen::MatrixXd front_test;
  nlohmann::json config;  // summary.json "config", the resolved experiment config
};

// NotFound "run directory 'D' is incomplete: no summary.json (...)" when the
// summary is missing (it is written last, so the run did not finish);
// InvalidArgument naming the file and field for a malformed summary.
absl::StatusOr<StoredRun> LoadRun(const std::string& directory);

// generations.csv of the run, in file order.
absl::StatusOr<std::vector<GenerationPoint>> LoadGenerations(const std::string& directory);

// <directory>/policies/<id>.safetensors
std::string PolicyPath(const StoredRun& run, int id);

// What it takes to drive a run's policies again as the run scored them: the
// problem (env, objective scaling, action mode) from the stored config and
// the run's test seeds, TestSeeds(seed, test_seeds). The algorithm does not
// enter the problem, so a baseline run's config (algorithm "morl-pg") is
// resolved as a MOEA config without its algorithm.
struct RunProblem {
  problem::ProblemSpec spec;
  std::vector<uint64_t> test_seeds;
};
absl::StatusOr<RunProblem> LoadRunProblem(const StoredRun& run);

}  // namespace neuroaction::coordinator::report
