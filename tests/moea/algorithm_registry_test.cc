// The algorithm registry: every name builds, the population follows the
// documented rule, overrides land on the published defaults exactly as
// building the params by hand, and the parameter table matches
// proto/experiment.proto's AlgorithmParameters.
#include "common/moea/algorithm_registry.h"

#include <memory>
#include <string>

#include "common/moea/hype.h"
#include "common/moea/moead.h"
#include "common/moea/nsga3.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "google/protobuf/descriptor.h"
#include "gtest/gtest.h"

namespace neuroaction::moea {
namespace {

using neuroaction::proto::AlgorithmParameters;

// The population after `generations` rounds on `problem`.
DecisionMatrix RunFor(Algorithm& algorithm, const TestProblem& problem, int generations) {
  EXPECT_TRUE(RunGenerations(algorithm, problem, generations).ok());
  return algorithm.PopulationDecisions();
}

TEST(AlgorithmRegistry, BuildsEveryNamedAlgorithmAndRejectsOthers) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  EXPECT_EQ(AlgorithmNames(), (std::vector<std::string>{"nsga2", "nsga3", "moead", "moeadd", "hype"}));
  for (const std::string& name : AlgorithmNames()) {
    absl::StatusOr<std::unique_ptr<Algorithm>> algorithm = MakeAlgorithm(name, SetupFor(*dtlz2, 30, 1));
    ASSERT_TRUE(algorithm.ok()) << name << ": " << algorithm.status();
    EXPECT_EQ((*algorithm)->Name(), name);
    ASSERT_NE(FindAlgorithm(name), nullptr);
    EXPECT_FALSE(FindAlgorithm(name)->description.empty());
  }
  EXPECT_EQ(FindAlgorithm("spea2"), nullptr);
  absl::Status unknown = MakeAlgorithm("spea2", SetupFor(*dtlz2, 30, 1)).status();
  EXPECT_EQ(unknown.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(unknown.message(), "unknown algorithm 'spea2', expected one of nsga2, nsga3, moead, moeadd, hype");
  EXPECT_EQ(MakeAlgorithm("nsga2", SetupFor(*dtlz2, 1, 1)).status().code(), absl::StatusCode::kInvalidArgument);
}

// PlatEMO's rule for nsga3, moead and moeadd; the request for nsga2 and hype.
TEST(AlgorithmRegistry, PopulationFollowsTheRule) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  for (const AlgorithmEntry& entry : Algorithms()) {
    for (const TestProblem* problem : {dtlz2.get(), zdt1.get()}) {
      for (int requested : {24, 50, 92}) {
        absl::StatusOr<std::unique_ptr<Algorithm>> algorithm =
            MakeAlgorithm(entry.name, SetupFor(*problem, requested, 1));
        ASSERT_TRUE(algorithm.ok()) << entry.name << ": " << algorithm.status();
        EXPECT_EQ((*algorithm)->PopulationSize(), *PopulationFor(entry, requested, problem->NumObjectives()))
            << entry.name << " " << problem->Name() << " " << requested;
      }
    }
  }
  EXPECT_EQ(*PopulationFor(*FindAlgorithm("nsga3"), 50, 3), 45);
  EXPECT_EQ(*PopulationFor(*FindAlgorithm("moeadd"), 92, 3), 91);
  EXPECT_EQ(*PopulationFor(*FindAlgorithm("nsga2"), 50, 3), 50);
  EXPECT_EQ(*PopulationFor(*FindAlgorithm("hype"), 92, 3), 92);
}

TEST(AlgorithmRegistry, OverridesReplaceThePublishedDefaultsOnly) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  const AlgorithmSetup setup = SetupFor(*dtlz2, 50, 7);

  AlgorithmParameters moead_overrides;
  moead_overrides.set_neighbourhood_size(5);
  moead_overrides.set_max_replacements(1);
  moead_overrides.set_crossover_distribution_index(10.0);
  MoeadParams moead_params;
  moead_params.setup = setup;
  moead_params.neighbourhood_size = 5;
  moead_params.max_replacements = 1;
  moead_params.crossover.distribution_index = 10.0;
  std::unique_ptr<Algorithm> by_name = *MakeAlgorithm("moead", setup, moead_overrides);
  std::unique_ptr<Moead> by_hand = *Moead::Create(moead_params);
  EXPECT_EQ(RunFor(*by_name, *dtlz2, 4), RunFor(*by_hand, *dtlz2, 4));

  // NSGA-III at the registry's N = 45 on the 45 Das-Dennis points.
  AlgorithmParameters nsga3_overrides;
  nsga3_overrides.set_mutation_probability(0.2);
  Nsga3Params nsga3_params;
  nsga3_params.setup = setup;
  nsga3_params.setup.population_size = 45;
  nsga3_params.mutation.probability = 0.2;
  by_name = *MakeAlgorithm("nsga3", setup, nsga3_overrides);
  std::unique_ptr<Nsga3> nsga3 = *Nsga3::Create(nsga3_params);
  EXPECT_EQ(nsga3->ReferenceDirections().rows(), 45);
  EXPECT_EQ(RunFor(*by_name, *dtlz2, 4), RunFor(*nsga3, *dtlz2, 4));

  AlgorithmParameters hype_overrides;
  hype_overrides.set_hype_samples(300);
  HypeParams hype_params;
  hype_params.setup = setup;
  hype_params.fitness.samples = 300;
  by_name = *MakeAlgorithm("hype", setup, hype_overrides);
  std::unique_ptr<Hype> hype = *Hype::Create(hype_params);
  EXPECT_EQ(RunFor(*by_name, *dtlz2, 3), RunFor(*hype, *dtlz2, 3));
}

TEST(AlgorithmRegistry, RejectsOverridesTheAlgorithmDoesNotTakeOrRejects) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  AlgorithmParameters overrides;
  overrides.set_neighbourhood_probability(0.5);
  absl::Status status = MakeAlgorithm("hype", SetupFor(*zdt1, 20, 1), overrides).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(),
            "algorithm_parameters.neighbourhood_probability applies only to moead, moeadd, not to algorithm hype");
  EXPECT_TRUE(MakeAlgorithm("moeadd", SetupFor(*zdt1, 20, 1), overrides).ok());

  AlgorithmParameters bad;
  bad.set_crossover_probability(1.5);
  EXPECT_EQ(MakeAlgorithm("nsga2", SetupFor(*zdt1, 20, 1), bad).status().code(), absl::StatusCode::kInvalidArgument);
}

// Each parameter named in the table is a field of AlgorithmParameters, and
// every field is taken by some algorithm.
TEST(AlgorithmRegistry, ParameterTableMatchesTheProto) {
  const google::protobuf::Descriptor* descriptor = AlgorithmParameters::descriptor();
  for (const std::string& name : VariationParameters()) {
    EXPECT_NE(descriptor->FindFieldByName(name), nullptr) << name;
    EXPECT_EQ(AlgorithmsTaking(name), AlgorithmNames()) << name;
  }
  for (const AlgorithmEntry& entry : Algorithms()) {
    for (const std::string& name : entry.specific_parameters) {
      EXPECT_NE(descriptor->FindFieldByName(name), nullptr) << entry.name << ": " << name;
    }
  }
  for (int i = 0; i < descriptor->field_count(); ++i) {
    EXPECT_FALSE(AlgorithmsTaking(descriptor->field(i)->name()).empty()) << descriptor->field(i)->name();
  }
  EXPECT_EQ(AlgorithmsTaking("neighbourhood_size"), (std::vector<std::string>{"moead", "moeadd"}));
  EXPECT_EQ(AlgorithmsTaking("max_replacements"), (std::vector<std::string>{"moead"}));
  EXPECT_EQ(AlgorithmsTaking("hype_samples"), (std::vector<std::string>{"hype"}));
}

}  // namespace
}  // namespace neuroaction::moea
