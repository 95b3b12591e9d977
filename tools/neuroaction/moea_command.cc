// `neuroaction moea solve`: runs one MOEA on one ZDT/DTLZ test problem,
// writes the final population as CSV and prints its quality as one JSON
// line.
//
//   neuroaction moea solve --problem zdt1|zdt2|zdt3|zdt4|zdt6|dtlz1..dtlz4
//       [--objectives M] [--variables N] --algorithm nsga2|nsga3|moead|moeadd|hype
//       --population P --generations G [--seed S] [--out FRONT.csv]
//
// Generations count Ask/Tell rounds including the initial population, so a
// run costs G * population evaluations (the spec's "population 50, 1000
// evaluations (20 generations)"). The population printed is the one the
// algorithm actually uses: the algorithm registry's rule, as in the
// coordinator (nsga2 and hype keep P; nsga3, moead and moeadd use the
// Das-Dennis set nearest P from below, 50 -> 45 for three objectives).
//
// CSV: header f1,...,fM,x1,...,xN, one row per population member, values in
// shortest round-trip form. JSON keys: problem, algorithm, objectives,
// variables, population, generations, evaluations, seed, non_dominated,
// igd, igd_plus (to the dense front sample of front_quality.h), hv (of the
// non-dominated members), hv_reference (1.1 x the true nadir: 1.1 per
// objective, 0.55 for DTLZ1), front_hv (of the whole true front) and
// hv_ratio = hv / front_hv.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"
#include "common/io/file.h"
#include "common/metrics/number_format.h"
#include "common/io/memory_limit.h"
#include "common/moea/algorithm_registry.h"
#include "common/moea/front_quality.h"
#include "common/moea/memory_estimate.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "nlohmann/json.hpp"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

namespace neuroaction::cli {
namespace {

constexpr char kUsage[] =
    "usage: neuroaction moea solve --problem P [--objectives M] [--variables N] --algorithm A "
    "--population P --generations G [--seed S] [--out FRONT.csv]";

constexpr int64_t kDefaultSeed = 1;

// kUsage and the registry's algorithms, one a line.
std::string Usage() {
  std::string usage = absl::StrCat(kUsage, "\nalgorithms:");
  for (const moea::AlgorithmEntry& algorithm : moea::Algorithms()) {
    absl::StrAppend(&usage, "\n  ", algorithm.name, ": ", algorithm.description,
                    algorithm.population_from_reference_set ? "; population: the Das-Dennis set nearest P from below"
                                                            : "");
  }
  return usage;
}

std::string PopulationCsv(const moea::ObjectiveMatrix& f, const moea::DecisionMatrix& x) {
  std::string csv;
  for (Eigen::Index k = 0; k < f.cols(); ++k) absl::StrAppend(&csv, k == 0 ? "" : ",", "f", k + 1);
  for (Eigen::Index j = 0; j < x.cols(); ++j) absl::StrAppend(&csv, ",x", j + 1);
  csv += "\n";
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (Eigen::Index k = 0; k < f.cols(); ++k) absl::StrAppend(&csv, k == 0 ? "" : ",", metrics::FormatNumber(f(i, k)));
    for (Eigen::Index j = 0; j < x.cols(); ++j) absl::StrAppend(&csv, ",", metrics::FormatNumber(x(i, j)));
    csv += "\n";
  }
  return csv;
}

absl::Status Solve() {
  const std::string problem_name = absl::GetFlag(FLAGS_problem);
  const std::string algorithm_name = absl::GetFlag(FLAGS_algorithm);
  const int population = absl::GetFlag(FLAGS_population);
  const int generations = absl::GetFlag(FLAGS_generations);
  const int64_t seed = absl::GetFlag(FLAGS_seed).value_or(kDefaultSeed);
  const std::string out = absl::GetFlag(FLAGS_out);
  if (problem_name.empty()) return absl::InvalidArgumentError("--problem is required");
  if (generations < 1) return absl::InvalidArgumentError(absl::StrCat("--generations is ", generations, ", expected >= 1"));
  if (seed < 0) return absl::InvalidArgumentError(absl::StrCat("--seed is ", seed, ", expected >= 0"));

  absl::StatusOr<std::unique_ptr<moea::TestProblem>> problem =
      moea::MakeTestProblem(problem_name, absl::GetFlag(FLAGS_objectives), absl::GetFlag(FLAGS_variables));
  if (!problem.ok()) return problem.status();
  if (population < 1) return absl::InvalidArgumentError(absl::StrCat("--population is ", population, ", expected >= 1"));
  const moea::MemoryEstimate memory =
      moea::PopulationRunMemory(population, (*problem)->NumVariables(), (*problem)->NumObjectives());
  if (absl::Status s = io::CheckMemoryEstimate(absl::StrCat("--population ", population, " with --variables ",
                                                            (*problem)->NumVariables()),
                                               memory.bytes, memory.breakdown);
      !s.ok()) {
    return s;
  }
  absl::StatusOr<std::unique_ptr<moea::Algorithm>> algorithm =
      moea::MakeAlgorithm(algorithm_name, moea::SetupFor(**problem, population, static_cast<uint64_t>(seed)));
  if (!algorithm.ok()) return algorithm.status();
  // Progress goes to stderr: stdout carries only the JSON line.
  spdlog::logger log("moea", std::make_shared<spdlog::sinks::stderr_color_sink_st>());
  log.info("moea solve: {} on {} (M = {}, n = {}), population {}, {} generations, seed {}", algorithm_name,
               (*problem)->Name(), (*problem)->NumObjectives(), (*problem)->NumVariables(),
               (*algorithm)->PopulationSize(), generations, seed);

  const int report_every = std::max(1, generations / 10);
  for (int g = 0; g < generations; g += report_every) {
    const int rounds = std::min(report_every, generations - g);
    if (absl::Status s = moea::RunGenerations(**algorithm, **problem, rounds); !s.ok()) return s;
    log.info("generation {}/{}", g + rounds, generations);
  }

  const moea::ObjectiveMatrix& f = (*algorithm)->PopulationObjectives();
  if (!out.empty()) {
    if (absl::Status s = io::WriteFile(out, PopulationCsv(f, (*algorithm)->PopulationDecisions())); !s.ok()) return s;
  }
  absl::StatusOr<Eigen::MatrixXd> igd_front = moea::IgdReferenceFront(**problem);
  if (!igd_front.ok()) return igd_front.status();
  absl::StatusOr<moea::FrontQuality> quality = moea::AssessFront(**problem, f, *igd_front);
  if (!quality.ok()) return quality.status();

  nlohmann::ordered_json line;
  line["problem"] = (*problem)->Name();
  line["algorithm"] = algorithm_name;
  line["objectives"] = (*problem)->NumObjectives();
  line["variables"] = (*problem)->NumVariables();
  line["population"] = (*algorithm)->PopulationSize();
  line["generations"] = generations;
  line["evaluations"] = (*algorithm)->EvaluationCount();
  line["seed"] = seed;
  line["non_dominated"] = quality->non_dominated;
  line["igd"] = quality->igd;
  line["igd_plus"] = quality->igd_plus;
  line["hv"] = quality->hypervolume;
  line["hv_reference"] = std::vector<double>(quality->reference.data(),
                                             quality->reference.data() + quality->reference.size());
  line["front_hv"] = quality->front_hypervolume;
  line["hv_ratio"] = quality->hypervolume / quality->front_hypervolume;
  std::printf("%s\n", line.dump().c_str());
  return absl::OkStatus();
}

}  // namespace

int RunMoeaCommand(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0] != "solve") {
    std::fprintf(stderr, "%s\n", Usage().c_str());
    return 2;
  }
  if (absl::Status s = Solve(); !s.ok()) {
    std::fprintf(stderr, "neuroaction moea solve: %s\n", std::string(s.message()).c_str());
    // The usage answers a missing flag; other errors name what is expected.
    if (absl::GetFlag(FLAGS_problem).empty()) std::fprintf(stderr, "%s\n", Usage().c_str());
    return s.code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  }
  return 0;
}

}  // namespace neuroaction::cli
