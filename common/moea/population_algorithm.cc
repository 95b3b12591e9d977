#include "common/moea/population_algorithm.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/moea/state.h"
#include "common/moea/variation.h"

namespace neuroaction::moea {

PopulationAlgorithm::PopulationAlgorithm(const AlgorithmSetup& setup)
    : decisions_(0, setup.bounds.lower.size()),
      objectives_(0, setup.num_objectives),
      objective_sums_(0, setup.num_objectives),
      setup_(setup),
      rng_(setup.seed) {}

absl::StatusOr<DecisionMatrix> PopulationAlgorithm::InitialBatch() {
  const DecisionMatrix& given = setup_.initial_population;
  if (given.size() == 0) return UniformRandomPopulation(PopulationSize(), setup_.bounds, rng_);
  if (given.rows() != PopulationSize()) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": initial population has ", given.rows(),
                                                   " candidates, expected the population size ", PopulationSize()));
  }
  // Skip the uniform draws the given population replaces (one Uniform01
  // each, see UniformRandomPopulation): the offspring stream then does not
  // depend on where the initial population came from.
  rng_.Discard(static_cast<unsigned long long>(given.size()));
  return given;
}

absl::StatusOr<DecisionMatrix> PopulationAlgorithm::Ask() {
  if (has_pending_) return pending_;
  absl::StatusOr<DecisionMatrix> batch = initialized() ? OffspringBatch() : InitialBatch();
  if (!batch.ok()) return batch.status();
  pending_ = *std::move(batch);
  has_pending_ = true;
  return pending_;
}

absl::StatusOr<Eigen::VectorXd> PopulationAlgorithm::CheckedViolations(const Evaluations& evaluations,
                                                                     Eigen::Index rows, const char* what) const {
  const ObjectiveMatrix& f = evaluations.objectives;
  if (f.rows() != rows) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": got ", f.rows(), " objective rows for ",
                                                   absl::string_view(what) == "candidate" ? "a batch" : "a population",
                                                   " of ", rows, " ", what, "s"));
  }
  if (f.cols() != setup_.num_objectives) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": got ", f.cols(), " objectives per ", what,
                                                   ", expected ", setup_.num_objectives));
  }
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (Eigen::Index k = 0; k < f.cols(); ++k) {
      if (!std::isfinite(f(i, k))) {
        return absl::InvalidArgumentError(absl::StrCat(Name(), ": objective ", k, " of ", what, " ", i, " is ",
                                                       f(i, k), ", expected a finite value"));
      }
    }
  }
  if (evaluations.constraint_violation.size() == 0) return Eigen::VectorXd::Zero(f.rows());
  if (evaluations.constraint_violation.size() != f.rows()) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": got ", evaluations.constraint_violation.size(),
                                                   " constraint violations for ", f.rows(), " ", what,
                                                   "s, expected one each or none"));
  }
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double v = evaluations.constraint_violation[i];
    if (!(v >= 0.0) || !std::isfinite(v)) {
      return absl::InvalidArgumentError(absl::StrCat(Name(), ": constraint violation of ", what, " ", i, " is ", v,
                                                     ", expected a finite value >= 0"));
    }
  }
  return evaluations.constraint_violation;
}

absl::Status PopulationAlgorithm::Tell(const DecisionMatrix& candidates, const Evaluations& evaluations) {
  if (!has_pending_) return absl::FailedPreconditionError(absl::StrCat(Name(), ": Tell without a pending Ask"));
  if (candidates.rows() != pending_.rows() || candidates.cols() != pending_.cols()) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": told a batch of ", candidates.rows(), " x ",
                                                   candidates.cols(), ", expected the asked batch of ",
                                                   pending_.rows(), " x ", pending_.cols()));
  }
  if (candidates != pending_) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": told candidates differ from the asked batch"));
  }
  absl::StatusOr<Eigen::VectorXd> violations = CheckedViolations(evaluations, pending_.rows(), "candidate");
  if (!violations.ok()) return violations.status();
  if (absl::Status s = Incorporate(pending_, evaluations.objectives, *violations); !s.ok()) return s;
  evaluations_ += pending_.rows();
  ++generation_;
  has_pending_ = false;
  pending_.resize(0, 0);
  return absl::OkStatus();
}

absl::Status PopulationAlgorithm::Remeasure(const Evaluations& measurements, Remeasurement rule) {
  if (!has_pending_) return absl::FailedPreconditionError(absl::StrCat(Name(), ": Remeasure without a pending Ask"));
  absl::StatusOr<Eigen::VectorXd> violations = CheckedViolations(measurements, decisions_.rows(), "member");
  if (!violations.ok()) return violations.status();
  const ObjectiveMatrix& f = measurements.objectives;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const int count = ++measurement_counts_[static_cast<size_t>(i)];
    objective_sums_.row(i) += f.row(i);
    violation_sums_[i] += (*violations)[i];
    if (rule == Remeasurement::kReplace) {
      objectives_.row(i) = f.row(i);
      violations_[i] = (*violations)[i];
    } else {
      objectives_.row(i) = objective_sums_.row(i) / count;
      violations_[i] = violation_sums_[i] / count;
    }
  }
  ObjectivesRevised();
  return absl::OkStatus();
}

void PopulationAlgorithm::ResetMeasurements() {
  measurement_counts_.assign(static_cast<size_t>(objectives_.rows()), 1);
  objective_sums_ = objectives_;
  violation_sums_ = violations_;
}

absl::Status PopulationAlgorithm::SaveState(neuroaction::proto::AlgorithmState* state) const {
  if (state == nullptr) return absl::InvalidArgumentError("SaveState: state is null");
  state->Clear();
  state->set_algorithm(Name());
  state->set_generation(generation_);
  state->set_evaluations(evaluations_);
  state->set_rng_state(rng_.SerializeState());
  if (has_pending_) ToProto(pending_, state->mutable_pending());
  PutMatrix(*state, "decisions", decisions_);
  PutMatrix(*state, "objectives", objectives_);
  PutVector(*state, "violations", violations_);
  if (std::any_of(measurement_counts_.begin(), measurement_counts_.end(), [](int n) { return n != 1; })) {
    PutIntegers(*state, "measurement_counts", measurement_counts_);
    PutMatrix(*state, "objective_sums", objective_sums_);
    PutVector(*state, "violation_sums", violation_sums_);
  }
  SaveExtraState(*state);
  return absl::OkStatus();
}

absl::Status PopulationAlgorithm::RestoreState(const neuroaction::proto::AlgorithmState& state) {
  if (absl::Status s = CheckAlgorithmName(state, Name()); !s.ok()) return s;
  absl::StatusOr<Eigen::MatrixXd> decisions = GetMatrix(state, "decisions");
  absl::StatusOr<Eigen::MatrixXd> objectives = GetMatrix(state, "objectives");
  absl::StatusOr<Eigen::VectorXd> violations = GetVector(state, "violations");
  for (const absl::Status& s : {decisions.status(), objectives.status(), violations.status()}) {
    if (!s.ok()) return s;
  }
  const Eigen::Index variables = setup_.bounds.lower.size();
  if ((decisions->rows() > 0 && decisions->cols() != variables) ||
      (objectives->rows() > 0 && objectives->cols() != setup_.num_objectives) ||
      decisions->rows() != objectives->rows() || violations->size() != decisions->rows()) {
    return absl::InvalidArgumentError(absl::StrCat(
        Name(), ": saved population is ", decisions->rows(), " x ", decisions->cols(), " decisions, ",
        objectives->rows(), " x ", objectives->cols(), " objectives, ", violations->size(),
        " violations; this instance has ", variables, " variables and ", setup_.num_objectives, " objectives"));
  }
  DecisionMatrix pending;
  if (state.has_pending()) {
    absl::StatusOr<Eigen::MatrixXd> p = FromProto(state.pending());
    if (!p.ok()) return p.status();
    if (p->cols() != variables) {
      return absl::InvalidArgumentError(
          absl::StrCat(Name(), ": saved pending batch has ", p->cols(), " variables, expected ", variables));
    }
    pending = *std::move(p);
  }
  if (state.generation() < 0 || state.evaluations() < 0) {
    return absl::InvalidArgumentError(absl::StrCat(Name(), ": saved counters are negative"));
  }
  // Absent: no member was remeasured (or the state predates Remeasure).
  std::vector<int> counts(static_cast<size_t>(objectives->rows()), 1);
  ObjectiveMatrix objective_sums = *objectives;
  Eigen::VectorXd violation_sums = *violations;
  if (state.integer_vectors().contains("measurement_counts")) {
    absl::StatusOr<std::vector<int>> saved_counts = GetIntegers(state, "measurement_counts");
    absl::StatusOr<Eigen::MatrixXd> saved_objective_sums = GetMatrix(state, "objective_sums");
    absl::StatusOr<Eigen::VectorXd> saved_violation_sums = GetVector(state, "violation_sums");
    for (const absl::Status& s :
         {saved_counts.status(), saved_objective_sums.status(), saved_violation_sums.status()}) {
      if (!s.ok()) return s;
    }
    if (static_cast<Eigen::Index>(saved_counts->size()) != objectives->rows() ||
        saved_objective_sums->rows() != objectives->rows() || saved_objective_sums->cols() != objectives->cols() ||
        saved_violation_sums->size() != objectives->rows() ||
        std::any_of(saved_counts->begin(), saved_counts->end(), [](int n) { return n < 1; })) {
      return absl::InvalidArgumentError(absl::StrCat(
          Name(), ": saved measurements are ", saved_counts->size(), " counts (each >= 1 expected), ",
          saved_objective_sums->rows(), " x ", saved_objective_sums->cols(), " objective sums and ",
          saved_violation_sums->size(), " violation sums for a population of ", objectives->rows(), " x ",
          objectives->cols(), " objectives"));
    }
    counts = *std::move(saved_counts);
    objective_sums = *std::move(saved_objective_sums);
    violation_sums = *std::move(saved_violation_sums);
  }
  Rng rng(0);
  if (absl::Status s = rng.RestoreState(state.rng_state()); !s.ok()) return s;

  // Commit only after everything parsed, so a failed restore leaves this
  // object as it was (except for what RestoreExtraState changes).
  const DecisionMatrix old_decisions = decisions_;
  const ObjectiveMatrix old_objectives = objectives_;
  const Eigen::VectorXd old_violations = violations_;
  decisions_ = *std::move(decisions);
  objectives_ = *std::move(objectives);
  violations_ = *std::move(violations);
  if (absl::Status s = RestoreExtraState(state); !s.ok()) {
    decisions_ = old_decisions;
    objectives_ = old_objectives;
    violations_ = old_violations;
    return s;
  }
  measurement_counts_ = std::move(counts);
  objective_sums_ = std::move(objective_sums);
  violation_sums_ = std::move(violation_sums);
  rng_ = rng;
  generation_ = state.generation();
  evaluations_ = state.evaluations();
  has_pending_ = state.has_pending();
  pending_ = std::move(pending);
  return absl::OkStatus();
}

PopulationAlgorithm::SelectionPool PopulationAlgorithm::PoolWithPopulation(const DecisionMatrix& candidates,
                                                                           const ObjectiveMatrix& objectives,
                                                                           const Eigen::VectorXd& violations) const {
  SelectionPool pool;
  pool.decisions.resize(decisions_.rows() + candidates.rows(), candidates.cols());
  pool.objectives.resize(objectives_.rows() + objectives.rows(), objectives.cols());
  pool.violations.resize(violations_.size() + violations.size());
  pool.decisions << decisions_, candidates;
  pool.objectives << objectives_, objectives;
  pool.violations << violations_, violations;
  pool.measurement_counts = measurement_counts_;
  pool.measurement_counts.resize(measurement_counts_.size() + static_cast<size_t>(candidates.rows()), 1);
  pool.objective_sums.resize(pool.objectives.rows(), pool.objectives.cols());
  pool.objective_sums << objective_sums_, objectives;
  pool.violation_sums.resize(pool.violations.size());
  pool.violation_sums << violation_sums_, violations;
  return pool;
}

void PopulationAlgorithm::AdoptBatch(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                     const Eigen::VectorXd& violations) {
  decisions_ = candidates;
  objectives_ = objectives;
  violations_ = violations;
  ResetMeasurements();
}

void PopulationAlgorithm::ReplaceMember(Eigen::Index member, const DecisionMatrix& candidates,
                                        const ObjectiveMatrix& objectives, const Eigen::VectorXd& violations,
                                        Eigen::Index row) {
  decisions_.row(member) = candidates.row(row);
  objectives_.row(member) = objectives.row(row);
  violations_[member] = violations[row];
  measurement_counts_[static_cast<size_t>(member)] = 1;
  objective_sums_.row(member) = objectives.row(row);
  violation_sums_[member] = violations[row];
}

void PopulationAlgorithm::KeepSurvivors(const SelectionPool& pool, const std::vector<int>& survivors) {
  const Eigen::Index size = static_cast<Eigen::Index>(survivors.size());
  decisions_.resize(size, pool.decisions.cols());
  objectives_.resize(size, pool.objectives.cols());
  violations_.resize(size);
  measurement_counts_.resize(static_cast<size_t>(size));
  objective_sums_.resize(size, pool.objective_sums.cols());
  violation_sums_.resize(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    const int source = survivors[static_cast<size_t>(i)];
    decisions_.row(i) = pool.decisions.row(source);
    objectives_.row(i) = pool.objectives.row(source);
    violations_[i] = pool.violations[source];
    measurement_counts_[static_cast<size_t>(i)] = pool.measurement_counts[static_cast<size_t>(source)];
    objective_sums_.row(i) = pool.objective_sums.row(source);
    violation_sums_[i] = pool.violation_sums[source];
  }
}

}  // namespace neuroaction::moea
