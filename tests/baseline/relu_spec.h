// The problem the baseline tests train on: highway-v0 defaults with the
// paper's MORL-PG network, 25 -> 32 relu -> 32 relu -> 5.
#pragma once

#include "common/problem/problem_spec.h"

namespace neuroaction::baseline::testing {

inline problem::ProblemSpec ReluSpec() {
  problem::ProblemSpec spec;
  spec.architecture = problem::ArchitectureFor(spec.env, {32, 32}, policy::Activation::kRelu).value();
  return spec;
}

}  // namespace neuroaction::baseline::testing
