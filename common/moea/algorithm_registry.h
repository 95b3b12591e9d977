// The five MOEAs by name, in one table: what each is, which of
// proto/experiment.proto's AlgorithmParameters it takes, how it sizes its
// population, and how to build it with overrides on top of its published
// defaults. `neuroaction moea solve`, the coordinator and the experiment
// config's validation all read this table, so they cannot disagree.
//
// Population rule (PlatEMO's, N = |UniformPoint(N, M)|): nsga3, moead and
// moeadd use the Das-Dennis set nearest the request from below
// (UniformDirections: 50 -> 45, 92 -> 91 for 3 objectives); nsga2 and hype
// use the request as is. Algorithm::PopulationSize() of a built algorithm is
// the size used.
//
// Convention every algorithm header follows (nsga2.h, nsga3.h, moead.h,
// moeadd.h, hype.h), so the registry builds them uniformly:
//   struct <Name>Params { AlgorithmSetup setup; /* paper defaults */ ... };
//   class <Name> : public Algorithm {  // usually via PopulationAlgorithm
//    public:
//     static absl::StatusOr<std::unique_ptr<<Name>>> Create(const <Name>Params& params);
//   };
// with <Name> one of Nsga2, Nsga3, Moead, Moeadd, Hype.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/moea/algorithm.h"
#include "proto/experiment.pb.h"

namespace neuroaction::moea {

struct AlgorithmEntry {
  std::string name;         // e.g. "nsga3"
  std::string description;  // e.g. "NSGA-III (Deb & Jain 2014)"
  // True: the population is |UniformDirections(requested, M)| (the rule above).
  bool population_from_reference_set = false;
  // AlgorithmParameters fields it takes besides VariationParameters(), by
  // their proto names (e.g. "neighbourhood_size").
  std::vector<std::string> specific_parameters;
};

// Registry order: nsga2, nsga3, moead, moeadd, hype.
const std::vector<AlgorithmEntry>& Algorithms();
std::vector<std::string> AlgorithmNames();
// nullptr for a name not in the registry.
const AlgorithmEntry* FindAlgorithm(absl::string_view name);

// The AlgorithmParameters fields of the variation operators (SBX and
// polynomial mutation), which every algorithm takes.
const std::vector<std::string>& VariationParameters();
bool TakesParameter(const AlgorithmEntry& algorithm, absl::string_view parameter);
// Names of the algorithms that take `parameter`, in registry order.
std::vector<std::string> AlgorithmsTaking(absl::string_view parameter);

// The population `algorithm` runs with for `requested` and `num_objectives`.
absl::StatusOr<int> PopulationFor(const AlgorithmEntry& algorithm, int requested, int num_objectives);

// The algorithm `name` for `setup` (population_size is the request), with
// every field set in `overrides` replacing its published default.
// InvalidArgument for an unknown name, a bad setup, an override the
// algorithm does not take or a parameter value it rejects.
absl::StatusOr<std::unique_ptr<Algorithm>> MakeAlgorithm(
    absl::string_view name, const AlgorithmSetup& setup,
    const neuroaction::proto::AlgorithmParameters& overrides = neuroaction::proto::AlgorithmParameters());

}  // namespace neuroaction::moea
