// Common machinery of population-based MOEAs behind the ask/tell seam:
// the pending-batch protocol, validation of every Tell, the generation and
// evaluation counters, the random source and the population, and saving /
// restoring all of that. A concrete algorithm supplies how offspring are
// made and how an evaluated batch enters the population, plus any extra
// state of its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/moea/algorithm.h"
#include "common/moea/rng.h"
#include "proto/moea_state.pb.h"

namespace neuroaction::moea {

class PopulationAlgorithm : public Algorithm {
 public:
  absl::StatusOr<DecisionMatrix> Ask() final;
  absl::Status Tell(const DecisionMatrix& candidates, const Evaluations& evaluations) final;
  absl::Status Remeasure(const Evaluations& measurements, Remeasurement rule) final;
  const std::vector<int>& MeasurementCounts() const final { return measurement_counts_; }

  const DecisionMatrix& PopulationDecisions() const final { return decisions_; }
  const ObjectiveMatrix& PopulationObjectives() const final { return objectives_; }
  // Zeros when no constraint violations were ever given.
  const Eigen::VectorXd& PopulationViolations() const final { return violations_; }

  int64_t Generation() const final { return generation_; }
  int64_t EvaluationCount() const final { return evaluations_; }

  absl::Status SaveState(neuroaction::proto::AlgorithmState* state) const final;
  absl::Status RestoreState(const neuroaction::proto::AlgorithmState& state) final;

 protected:
  // `setup` must have passed ValidateSetup.
  explicit PopulationAlgorithm(const AlgorithmSetup& setup);

  // Offspring of the current population.
  virtual absl::StatusOr<DecisionMatrix> OffspringBatch() = 0;
  // Merges an evaluated, validated batch (violations are zeros when none
  // were given) through the population writers below. For the first batch
  // the population is still empty.
  virtual absl::Status Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                   const Eigen::VectorXd& violations) = 0;
  // Algorithm-specific state beyond the population, rng and counters.
  virtual void SaveExtraState(neuroaction::proto::AlgorithmState& /*state*/) const {}
  virtual absl::Status RestoreExtraState(const neuroaction::proto::AlgorithmState& /*state*/) {
    return absl::OkStatus();
  }
  // After Remeasure revised the population's objectives: brings state
  // derived from them up to date (MOEA/DD's subregions).
  virtual void ObjectivesRevised() {}

  // The (mu + lambda) pool of elitist environmental selection: the current
  // population followed by the evaluated candidates, with what Remeasure
  // keeps per member (a candidate: one measurement, its values as sums).
  struct SelectionPool {
    DecisionMatrix decisions;
    ObjectiveMatrix objectives;
    Eigen::VectorXd violations;
    std::vector<int> measurement_counts;
    ObjectiveMatrix objective_sums;
    Eigen::VectorXd violation_sums;
  };
  SelectionPool PoolWithPopulation(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                   const Eigen::VectorXd& violations) const;
  // The population writers. KeepSurvivors replaces the population with the
  // pool's rows `survivors`, in that order; AdoptBatch makes a batch the
  // population as it is; ReplaceMember overwrites member `member` with row
  // `row` of a batch.
  void KeepSurvivors(const SelectionPool& pool, const std::vector<int>& survivors);
  void AdoptBatch(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                  const Eigen::VectorXd& violations);
  void ReplaceMember(Eigen::Index member, const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                     const Eigen::VectorXd& violations, Eigen::Index row);

  const AlgorithmSetup& setup() const { return setup_; }
  Rng& rng() { return rng_; }
  bool initialized() const { return generation_ > 0; }

 private:
  // setup().initial_population, or uniform random points.
  absl::StatusOr<DecisionMatrix> InitialBatch();
  // The violations of `evaluations` for `rows` rows (zeros when none were
  // given) after checking them and the objectives as Tell documents;
  // `what` names the rows in errors ("candidate", "member").
  absl::StatusOr<Eigen::VectorXd> CheckedViolations(const Evaluations& evaluations, Eigen::Index rows,
                                                    const char* what) const;
  // Every member measured once: its values are its sums.
  void ResetMeasurements();

  DecisionMatrix decisions_;
  ObjectiveMatrix objectives_;
  Eigen::VectorXd violations_;
  // Per member: measurements taken and their sums (objectives_ and
  // violations_ are the sums over the counts under kAverage). Saved only
  // once some member was remeasured, so a run without Remeasure keeps the
  // state it always had.
  std::vector<int> measurement_counts_;
  ObjectiveMatrix objective_sums_;
  Eigen::VectorXd violation_sums_;
  AlgorithmSetup setup_;
  Rng rng_;
  int64_t generation_ = 0;
  int64_t evaluations_ = 0;
  bool has_pending_ = false;
  DecisionMatrix pending_;
};

}  // namespace neuroaction::moea
