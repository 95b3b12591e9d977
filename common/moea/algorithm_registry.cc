#include "common/moea/algorithm_registry.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/moea/hype.h"
#include "common/moea/moead.h"
#include "common/moea/moeadd.h"
#include "common/moea/nsga2.h"
#include "common/moea/nsga3.h"
#include "common/moea/reference_directions.h"
#include "common/status/status_macros.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/message.h"

namespace neuroaction::moea {
namespace {

using neuroaction::proto::AlgorithmParameters;
using Builder = absl::StatusOr<std::unique_ptr<Algorithm>> (*)(const AlgorithmSetup&, const AlgorithmParameters&);

template <typename Params>
void ApplyVariation(const AlgorithmParameters& overrides, Params& params) {
  if (overrides.has_crossover_probability()) params.crossover.probability = overrides.crossover_probability();
  if (overrides.has_crossover_distribution_index()) {
    params.crossover.distribution_index = overrides.crossover_distribution_index();
  }
  if (overrides.has_mutation_probability()) params.mutation.probability = overrides.mutation_probability();
  if (overrides.has_mutation_distribution_index()) {
    params.mutation.distribution_index = overrides.mutation_distribution_index();
  }
}

// MOEA/D and MOEA/DD: T and delta.
template <typename Params>
void ApplyNeighbourhood(const AlgorithmParameters& overrides, Params& params) {
  if (overrides.has_neighbourhood_size()) params.neighbourhood_size = overrides.neighbourhood_size();
  if (overrides.has_neighbourhood_probability()) {
    params.neighbourhood_probability = overrides.neighbourhood_probability();
  }
}

// Every algorithm follows the <Name>Params{setup, ...} / <Name>::Create convention.
template <typename AlgorithmType, typename Params>
absl::StatusOr<std::unique_ptr<Algorithm>> Create(const Params& params) {
  ASSIGN_OR_RETURN(std::unique_ptr<AlgorithmType> algorithm, AlgorithmType::Create(params));
  return std::unique_ptr<Algorithm>(std::move(algorithm));
}

absl::StatusOr<std::unique_ptr<Algorithm>> BuildNsga2(const AlgorithmSetup& setup,
                                                      const AlgorithmParameters& overrides) {
  Nsga2Params params;
  params.setup = setup;
  ApplyVariation(overrides, params);
  return Create<Nsga2>(params);
}

// NSGA-III itself keeps any N (nsga3.h); the registry ties N to the
// reference points as PlatEMO does.
absl::StatusOr<std::unique_ptr<Algorithm>> BuildNsga3(const AlgorithmSetup& setup,
                                                      const AlgorithmParameters& overrides) {
  ASSIGN_OR_RETURN(Eigen::MatrixXd directions, UniformDirections(setup.population_size, setup.num_objectives));
  Nsga3Params params;
  params.setup = setup;
  params.setup.population_size = static_cast<int>(directions.rows());
  params.reference_directions = std::move(directions);
  ApplyVariation(overrides, params);
  return Create<Nsga3>(params);
}

// MOEA/D and MOEA/DD tie the population to their weight vectors themselves.
absl::StatusOr<std::unique_ptr<Algorithm>> BuildMoead(const AlgorithmSetup& setup,
                                                      const AlgorithmParameters& overrides) {
  MoeadParams params;
  params.setup = setup;
  ApplyVariation(overrides, params);
  ApplyNeighbourhood(overrides, params);
  if (overrides.has_max_replacements()) params.max_replacements = overrides.max_replacements();
  return Create<Moead>(params);
}

absl::StatusOr<std::unique_ptr<Algorithm>> BuildMoeadd(const AlgorithmSetup& setup,
                                                       const AlgorithmParameters& overrides) {
  MoeaddParams params;
  params.setup = setup;
  ApplyVariation(overrides, params);
  ApplyNeighbourhood(overrides, params);
  return Create<Moeadd>(params);
}

absl::StatusOr<std::unique_ptr<Algorithm>> BuildHype(const AlgorithmSetup& setup,
                                                     const AlgorithmParameters& overrides) {
  HypeParams params;
  params.setup = setup;
  ApplyVariation(overrides, params);
  if (overrides.has_hype_samples()) params.fitness.samples = overrides.hype_samples();
  return Create<Hype>(params);
}

struct Registration {
  AlgorithmEntry entry;
  Builder build;
};

const std::vector<Registration>& Registrations() {
  static const auto* const registrations = new std::vector<Registration>{
      {{"nsga2", "NSGA-II (Deb et al. 2002)", false, {}}, &BuildNsga2},
      {{"nsga3", "NSGA-III (Deb & Jain 2014)", true, {}}, &BuildNsga3},
      {{"moead", "MOEA/D (Zhang & Li 2007; Li & Zhang 2009)", true,
        {"neighbourhood_size", "neighbourhood_probability", "max_replacements"}},
       &BuildMoead},
      {{"moeadd", "MOEA/DD (Li, Deb, Zhang & Kwong 2015)", true, {"neighbourhood_size", "neighbourhood_probability"}},
       &BuildMoeadd},
      {{"hype", "HypE (Bader & Zitzler 2011)", false, {"hype_samples"}}, &BuildHype},
  };
  return *registrations;
}

const Registration* FindRegistration(absl::string_view name) {
  for (const Registration& registration : Registrations()) {
    if (registration.entry.name == name) return &registration;
  }
  return nullptr;
}

absl::Status CheckOverridesApply(const AlgorithmEntry& algorithm, const AlgorithmParameters& overrides) {
  std::vector<const google::protobuf::FieldDescriptor*> set_fields;
  overrides.GetReflection()->ListFields(overrides, &set_fields);
  for (const google::protobuf::FieldDescriptor* field : set_fields) {
    if (TakesParameter(algorithm, field->name())) continue;
    return absl::InvalidArgumentError(absl::StrCat("algorithm_parameters.", field->name(), " applies only to ",
                                                   absl::StrJoin(AlgorithmsTaking(field->name()), ", "),
                                                   ", not to algorithm ", algorithm.name));
  }
  return absl::OkStatus();
}

}  // namespace

const std::vector<AlgorithmEntry>& Algorithms() {
  static const auto* const entries = [] {
    auto* list = new std::vector<AlgorithmEntry>;
    for (const Registration& registration : Registrations()) list->push_back(registration.entry);
    return list;
  }();
  return *entries;
}

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const AlgorithmEntry& entry : Algorithms()) names.push_back(entry.name);
  return names;
}

const AlgorithmEntry* FindAlgorithm(absl::string_view name) {
  for (const AlgorithmEntry& entry : Algorithms()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

const std::vector<std::string>& VariationParameters() {
  static const auto* const names = new std::vector<std::string>{
      "crossover_probability", "crossover_distribution_index", "mutation_probability", "mutation_distribution_index"};
  return *names;
}

bool TakesParameter(const AlgorithmEntry& algorithm, absl::string_view parameter) {
  for (const std::string& name : VariationParameters()) {
    if (name == parameter) return true;
  }
  for (const std::string& name : algorithm.specific_parameters) {
    if (name == parameter) return true;
  }
  return false;
}

std::vector<std::string> AlgorithmsTaking(absl::string_view parameter) {
  std::vector<std::string> names;
  for (const AlgorithmEntry& entry : Algorithms()) {
    if (TakesParameter(entry, parameter)) names.push_back(entry.name);
  }
  return names;
}

absl::StatusOr<int> PopulationFor(const AlgorithmEntry& algorithm, int requested, int num_objectives) {
  if (!algorithm.population_from_reference_set) return requested;
  ASSIGN_OR_RETURN(const Eigen::MatrixXd directions, UniformDirections(requested, num_objectives));
  return static_cast<int>(directions.rows());
}

absl::StatusOr<std::unique_ptr<Algorithm>> MakeAlgorithm(absl::string_view name, const AlgorithmSetup& setup,
                                                         const AlgorithmParameters& overrides) {
  RETURN_IF_ERROR(ValidateSetup(setup));
  const Registration* registration = FindRegistration(name);
  if (registration == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown algorithm '", name, "', expected one of ", absl::StrJoin(AlgorithmNames(), ", ")));
  }
  RETURN_IF_ERROR(CheckOverridesApply(registration->entry, overrides));
  return registration->build(setup, overrides);
}

}  // namespace neuroaction::moea
