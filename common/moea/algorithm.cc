#include "common/moea/algorithm.h"

#include "absl/strings/str_cat.h"
#include "common/moea/variation.h"

namespace neuroaction::moea {

absl::Status ValidateSetup(const AlgorithmSetup& setup) {
  if (absl::Status s = ValidateBounds(setup.bounds); !s.ok()) return s;
  if (setup.num_objectives < 1) {
    return absl::InvalidArgumentError(absl::StrCat("num_objectives is ", setup.num_objectives, ", expected >= 1"));
  }
  if (setup.population_size < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("population size is ", setup.population_size, ", expected >= 2"));
  }
  const DecisionMatrix& initial = setup.initial_population;
  if (initial.size() == 0) return absl::OkStatus();
  if (initial.cols() != setup.bounds.lower.size()) {
    return absl::InvalidArgumentError(absl::StrCat("initial population has ", initial.cols(),
                                                   " variables per candidate, expected ", setup.bounds.lower.size()));
  }
  for (Eigen::Index i = 0; i < initial.rows(); ++i) {
    for (Eigen::Index j = 0; j < initial.cols(); ++j) {
      const double x = initial(i, j);
      if (!(x >= setup.bounds.lower[j] && x <= setup.bounds.upper[j])) {
        return absl::InvalidArgumentError(absl::StrCat("initial population: variable ", j, " of candidate ", i,
                                                       " is ", x, ", expected a value in [", setup.bounds.lower[j],
                                                       ", ", setup.bounds.upper[j], "]"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace neuroaction::moea
