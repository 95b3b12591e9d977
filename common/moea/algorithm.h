// The ask/tell seam between an evolutionary algorithm and whoever evaluates
// its candidates. An algorithm never calls an evaluator, owns no threads and
// does no I/O, so a coordinator can farm each batch out to remote workers.
// All objectives are minimised.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/moea_state.pb.h"

namespace neuroaction::moea {

// Candidates as rows: decisions(i, j) is variable j of candidate i.
using DecisionMatrix = Eigen::MatrixXd;
// objectives(i, k) is objective k of candidate i.
using ObjectiveMatrix = Eigen::MatrixXd;

struct Bounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

// What every algorithm needs to know about the problem and the run; each
// algorithm's params struct holds one of these as `setup` (see algorithm_registry.h).
struct AlgorithmSetup {
  Bounds bounds;
  int num_objectives = 0;
  // Requested population; an algorithm tied to reference vectors may use the
  // nearest structured size instead (PopulationSize() tells).
  int population_size = 0;
  uint64_t seed = 0;
  // The first batch Ask returns, one candidate per row inside the bounds; it
  // must have PopulationSize() rows (checked by that Ask). Empty: the
  // algorithm draws PopulationSize() uniform random points. Either way the
  // algorithm's generator advances by the same uniform draws, so supplying
  // the population changes the initial batch and nothing else of the run.
  DecisionMatrix initial_population;
};

// Bounds well formed (see variation.h ValidateBounds), >= 1 objective,
// population >= 2, an initial population (when given) with one column per
// variable and every entry finite and inside the bounds.
absl::Status ValidateSetup(const AlgorithmSetup& setup);

// One evaluated batch handed back through Tell. constraint_violation is
// empty (unconstrained) or one value per candidate, 0 = feasible, larger =
// worse (constrained domination, Deb 2002).
struct Evaluations {
  ObjectiveMatrix objectives;
  Eigen::VectorXd constraint_violation;
};

// How Algorithm::Remeasure combines a member's new measurement with the
// earlier ones: keep only the new one, or the mean of all of them.
enum class Remeasurement { kReplace, kAverage };

class Algorithm {
 public:
  virtual ~Algorithm() = default;

  virtual std::string Name() const = 0;

  // Candidates to evaluate next. The first call returns the initial
  // population; later calls return offspring. Calling Ask twice without Tell
  // returns the same pending batch.
  virtual absl::StatusOr<DecisionMatrix> Ask() = 0;

  // Results for exactly the batch the last Ask returned, in the same order.
  // InvalidArgument for another batch, a wrong number of rows or objectives,
  // or non-finite values; FailedPrecondition when no batch is pending.
  virtual absl::Status Tell(const DecisionMatrix& candidates, const Evaluations& evaluations) = 0;

  // Between Ask and Tell: new measurements of the current population (row i
  // for member i of PopulationDecisions), for noisy objectives whose
  // survivors should not keep the values of one lucky measurement forever.
  // kReplace: a member's objectives and violation become the new values;
  // kAverage: the mean of every measurement since it entered the population
  // (told once, remeasured MeasurementCounts() - 1 times). The pending
  // batch's environmental selection compares the revised values.
  // FailedPrecondition without a pending batch; InvalidArgument as Tell for
  // a wrong shape or non-finite values.
  virtual absl::Status Remeasure(const Evaluations& measurements, Remeasurement rule) = 0;
  // How many measurements each member's values rest on: 1 for a member only
  // told, one more for every Remeasure since.
  virtual const std::vector<int>& MeasurementCounts() const = 0;

  // Current population (decisions and objectives), for reporting.
  virtual const DecisionMatrix& PopulationDecisions() const = 0;
  virtual const ObjectiveMatrix& PopulationObjectives() const = 0;
  // One value per member, 0 = feasible; zeros when no violations were given.
  virtual const Eigen::VectorXd& PopulationViolations() const = 0;

  // Number of candidates each Ask returns once initialised (may differ from the
  // requested population when it is tied to reference vectors).
  virtual int PopulationSize() const = 0;

  // Completed Tell calls (the initial population is generation 1) and the
  // candidates evaluated in them.
  virtual int64_t Generation() const = 0;
  virtual int64_t EvaluationCount() const = 0;

  // Everything needed to continue the run: restoring into a fresh object
  // built with the same params and continuing gives bit-identical batches
  // and populations. A pending (asked, not told) batch is included.
  virtual absl::Status SaveState(neuroaction::proto::AlgorithmState* state) const = 0;
  virtual absl::Status RestoreState(const neuroaction::proto::AlgorithmState& state) = 0;
};

}  // namespace neuroaction::moea
