// The seam between the generation loop and whoever rolls out the episodes:
// a batch of decision vectors and the episode seeds in, one objective vector
// per decision vector out, in input order. Implementations: LocalEvaluator
// (threads in this process, common/problem/local/) and the coordinator's
// remote evaluator (gRPC workers). Every implementation must return exactly
// what EvaluatePolicy returns for each row, so results never depend on where
// or how parallel they ran; tests/problem/evaluator_conformance.h holds every
// implementation to that contract.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/problem/episode_outcome.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::problem {

struct BatchOptions {
  // Return every row's per-episode outcomes in BatchEvaluation::episodes.
  // Off by default: the generation loop only needs the objectives, and a
  // remote evaluator would otherwise ship them over the network.
  bool include_episodes = false;
};

struct BatchEvaluation {
  // objectives(i, k): objective k (kObjectiveNames[k]) of decision row i.
  Eigen::MatrixXd objectives;
  // With BatchOptions::include_episodes, episodes[i][j] is decision row i on
  // seeds[j]; empty otherwise.
  std::vector<std::vector<EpisodeOutcome>> episodes;
  // Who evaluated row i (e.g. a worker's address), when the evaluator tracks
  // it; empty otherwise. Not part of the result proper: it may differ between
  // two evaluations of the same batch.
  std::vector<std::string> evaluated_by;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;

  // The problem every batch is evaluated on.
  virtual const ProblemSpec& spec() const = 0;

  // Every row of `decisions` (one decision vector each, spec().architecture's
  // parameter count columns) on every seed. A batch with zero rows gives an
  // empty result. Errors: no seeds, a wrong column count, or the first row
  // (in row order) that cannot be evaluated, named by its index
  // ("decision row 3: ...").
  virtual absl::StatusOr<BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                   const BatchOptions& options) = 0;
};

}  // namespace neuroaction::problem
