// Reproduces the published test-problem protocols for the MOEA library and
// prints measured figures beside the published ones.
//
//  DTLZ suite (Deb & Jain 2014, NSGA-III part I, Sec. VI-A / Table III):
//    M = 3, N = 92, 91 Das-Dennis reference points (H = 12), DTLZ1-4 with
//    n = M + k - 1 (k = 5, 10, 10, 10), generations 400 / 250 / 1000 / 600,
//    20 runs; IGD of the final non-dominated set to the 91 "targeted"
//    points (0.5 w for DTLZ1, w / |w| otherwise), best / median / worst.
//    Also the hypervolume as a fraction of the true front's (reference
//    point 1.1 per objective; 0.55 for DTLZ1).
//  ZDT suite (Deb et al. 2002, NSGA-II): N = 100, 250 generations (25000
//    evaluations), 30 variables (10 for ZDT4, ZDT6); hypervolume of the
//    final front as a fraction of the true front's at (1.1, 1.1).
//
// Usage: bench_moea [--suite dtlz|zdt|all] [--algorithm NAME] [--seeds S]
//                   [--problems dtlz1,zdt4,...] [--generations G]
//                   [--population N] [--moeadd_children 1|2]
//   --algorithm defaults to nsga3 for DTLZ and nsga2 for ZDT; any registry
//   name works (moead, moeadd, hype ...). NSGA-III runs with the paper's N
//   (92 for the DTLZ protocol, the smallest multiple of four above its 91
//   reference points), not the registry's PlatEMO rule (which would use 91). --generations overrides the
//   protocol's (0 = protocol). --population overrides the ZDT protocol's
//   N = 100 (the DTLZ protocol's N = 92 is tied to its 91 reference
//   points and stays); everything else about the protocol is unchanged.
//   --moeadd_children sets MoeaddParams::children_per_mating for
//   --algorithm moeadd (0 = the header's default); a generation then costs
//   that many times N evaluations.
//   Per-run lines go to stderr, the summary (Markdown) to stdout.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/metrics/hypervolume.h"
#include "common/metrics/inverted_generational_distance.h"
#include "common/metrics/sample_statistics.h"
#include "common/moea/algorithm_registry.h"
#include "common/moea/front_quality.h"
#include "common/moea/moeadd.h"
#include "common/moea/nsga3.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "common/moea/reference_directions.h"

ABSL_FLAG(std::string, suite, "all", "dtlz, zdt or all");
ABSL_FLAG(std::string, algorithm, "", "Algorithm name; empty = nsga3 for DTLZ, nsga2 for ZDT");
ABSL_FLAG(int, seeds, 20, "Independent runs per problem (seeds 1..S)");
ABSL_FLAG(std::string, problems, "", "Comma-separated subset of problems; empty = the whole suite");
ABSL_FLAG(int, generations, 0, "Generations per run; 0 = the protocol's");
ABSL_FLAG(int, population, 0, "ZDT population size N; 0 = the protocol's 100");
ABSL_FLAG(int, moeadd_children, 0, "MOEA/DD children per mating (1 or 2); 0 = the default of moeadd.h");

namespace {

using neuroaction::moea::Algorithm;
using neuroaction::moea::TestProblem;

struct Protocol {
  std::string problem;
  int generations;
  // Deb & Jain 2014 Table III (NSGA-III, M = 3) best / median / worst IGD; 0 = none.
  double published_best, published_median, published_worst;
};

struct Summary {
  std::vector<double> igd, hv_ratio, seconds;
};

double Median(const std::vector<double>& values) { return *neuroaction::metrics::Median(values); }

bool Wanted(const std::string& problem) {
  const std::string filter = absl::GetFlag(FLAGS_problems);
  if (filter.empty()) return true;
  for (absl::string_view p : absl::StrSplit(filter, ',')) {
    if (p == problem) return true;
  }
  return false;
}

template <typename AlgorithmType>
absl::StatusOr<std::unique_ptr<Algorithm>> Upcast(absl::StatusOr<std::unique_ptr<AlgorithmType>> algorithm) {
  if (!algorithm.ok()) return algorithm.status();
  return std::unique_ptr<Algorithm>(*std::move(algorithm));
}

// The registry's algorithm, except that NSGA-III keeps the paper's N and
// --moeadd_children reaches MOEA/DD.
absl::StatusOr<std::unique_ptr<Algorithm>> MakeProtocolAlgorithm(const std::string& algorithm_name,
                                                                 const neuroaction::moea::AlgorithmSetup& setup) {
  if (algorithm_name == "nsga3") {
    neuroaction::moea::Nsga3Params params;
    params.setup = setup;
    return Upcast(neuroaction::moea::Nsga3::Create(params));
  }
  if (const int children = absl::GetFlag(FLAGS_moeadd_children); algorithm_name == "moeadd" && children != 0) {
    neuroaction::moea::MoeaddParams params;
    params.setup = setup;
    params.children_per_mating = children;
    return Upcast(neuroaction::moea::Moeadd::Create(params));
  }
  return neuroaction::moea::MakeAlgorithm(algorithm_name, setup);
}

// One run; returns false (after printing why) on error.
bool RunOnce(const std::string& algorithm_name, const TestProblem& problem, int population, int generations,
             uint64_t seed, const Eigen::MatrixXd& igd_targets, Summary& summary) {
  const auto start = std::chrono::steady_clock::now();
  const neuroaction::moea::AlgorithmSetup setup = neuroaction::moea::SetupFor(problem, population, seed);
  absl::StatusOr<std::unique_ptr<Algorithm>> algorithm = MakeProtocolAlgorithm(algorithm_name, setup);
  if (!algorithm.ok()) {
    std::fprintf(stderr, "bench_moea: %s\n", std::string(algorithm.status().message()).c_str());
    return false;
  }
  if (absl::Status s = neuroaction::moea::RunGenerations(**algorithm, problem, generations); !s.ok()) {
    std::fprintf(stderr, "bench_moea: %s\n", std::string(s.message()).c_str());
    return false;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  absl::StatusOr<neuroaction::moea::FrontQuality> quality =
      neuroaction::moea::AssessFront(problem, (*algorithm)->PopulationObjectives(), igd_targets);
  if (!quality.ok()) {
    std::fprintf(stderr, "bench_moea: %s\n", std::string(quality.status().message()).c_str());
    return false;
  }
  const double ratio = quality->hypervolume / quality->front_hypervolume;
  summary.igd.push_back(quality->igd);
  summary.hv_ratio.push_back(ratio);
  summary.seconds.push_back(seconds);
  std::fprintf(stderr, "run %s %s seed=%llu gens=%d pop=%d igd=%.6e hv_ratio=%.6f nd=%d %.2fs\n",
               algorithm_name.c_str(), problem.Name().c_str(), static_cast<unsigned long long>(seed), generations,
               (*algorithm)->PopulationSize(), quality->igd, ratio, quality->non_dominated, seconds);
  return true;
}

int RunDtlz(const std::string& algorithm_name, int seeds, int generations_override) {
  const std::vector<Protocol> protocols = {
      {"dtlz1", 400, 4.880e-4, 1.308e-3, 4.880e-3},
      {"dtlz2", 250, 1.262e-3, 1.357e-3, 2.114e-3},
      {"dtlz3", 1000, 9.751e-4, 4.007e-3, 6.665e-3},
      {"dtlz4", 600, 2.915e-4, 5.970e-4, 4.286e-1},
  };
  const Eigen::MatrixXd directions = *neuroaction::moea::DasDennisDirections(12, 3);
  std::printf("\n### DTLZ, M = 3, N = 92, %d runs, %s\n\n", seeds, algorithm_name.c_str());
  std::printf("| problem | generations | IGD best | IGD median | IGD worst | published best / median / worst "
              "(Deb & Jain 2014, NSGA-III) | HV / HV(true front) median (min) | HV(91 targeted points) / HV(true front) "
              "| s per run |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Protocol& protocol : protocols) {
    if (!Wanted(protocol.problem)) continue;
    std::unique_ptr<TestProblem> problem = *neuroaction::moea::MakeTestProblem(protocol.problem, 3);
    const Eigen::MatrixXd targets = *problem->TargetedPoints(directions);
    const int generations = generations_override > 0 ? generations_override : protocol.generations;
    Summary summary;
    for (int seed = 1; seed <= seeds; ++seed) {
      if (!RunOnce(algorithm_name, *problem, 92, generations, static_cast<uint64_t>(seed), targets, summary)) return 1;
    }
    const Eigen::VectorXd reference = neuroaction::moea::HypervolumeReference(*problem);
    const double ceiling =
        *neuroaction::metrics::Hypervolume(targets, reference) / *problem->ParetoFrontHypervolume(reference);
    std::printf("| %s | %d | %.3e | %.3e | %.3e | %.3e / %.3e / %.3e | %.4f (%.4f) | %.4f | %.2f |\n",
                protocol.problem.c_str(), generations, *std::min_element(summary.igd.begin(), summary.igd.end()),
                Median(summary.igd), *std::max_element(summary.igd.begin(), summary.igd.end()),
                protocol.published_best, protocol.published_median, protocol.published_worst,
                Median(summary.hv_ratio), *std::min_element(summary.hv_ratio.begin(), summary.hv_ratio.end()), ceiling,
                Median(summary.seconds));
    std::fflush(stdout);
  }
  return 0;
}

int RunZdt(const std::string& algorithm_name, int seeds, int generations_override, int population_override) {
  const int generations = generations_override > 0 ? generations_override : 250;
  const int population = population_override > 0 ? population_override : 100;
  std::printf("\n### ZDT, N = %d, %d generations, %d runs, %s\n\n", population, generations, seeds,
              algorithm_name.c_str());
  std::printf("| problem | HV / HV(true front) median | min | max | %d optimal points evenly spaced in f1 / HV(true "
              "front) | median HV / HV(those %d points) | IGD median (1000-point front) | s per run |\n",
              population, population);
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string name : {"zdt1", "zdt2", "zdt3", "zdt4", "zdt6"}) {
    if (!Wanted(name)) continue;
    std::unique_ptr<TestProblem> problem = *neuroaction::moea::MakeTestProblem(name);
    const Eigen::MatrixXd front = *neuroaction::moea::IgdReferenceFront(*problem);
    Summary summary;
    for (int seed = 1; seed <= seeds; ++seed) {
      if (!RunOnce(algorithm_name, *problem, population, generations, static_cast<uint64_t>(seed), front, summary)) {
        return 1;
      }
    }
    // No N points can cover the continuous front: this is what N evenly
    // spaced optimal points achieve, a yardstick for the ratio (the
    // HV-optimal N-point placement does a little better).
    const Eigen::VectorXd reference = neuroaction::moea::HypervolumeReference(*problem);
    const double ceiling = *neuroaction::metrics::Hypervolume(*problem->ParetoFront(population), reference) /
                           *problem->ParetoFrontHypervolume(reference);
    std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.3e | %.2f |\n", name.c_str(), Median(summary.hv_ratio),
                *std::min_element(summary.hv_ratio.begin(), summary.hv_ratio.end()),
                *std::max_element(summary.hv_ratio.begin(), summary.hv_ratio.end()), ceiling,
                Median(summary.hv_ratio) / ceiling, Median(summary.igd), Median(summary.seconds));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  const std::string suite = absl::GetFlag(FLAGS_suite);
  const std::string algorithm = absl::GetFlag(FLAGS_algorithm);
  const int seeds = absl::GetFlag(FLAGS_seeds);
  const int generations = absl::GetFlag(FLAGS_generations);
  const int population = absl::GetFlag(FLAGS_population);
  if (seeds < 1 || population < 0 || population == 1 || (suite != "dtlz" && suite != "zdt" && suite != "all")) {
    std::fprintf(stderr, "usage: bench_moea [--suite dtlz|zdt|all] [--algorithm NAME] [--seeds S>=1] "
                         "[--problems a,b] [--generations G] [--population N>=2, ZDT only]\n");
    return 2;
  }
  if (suite != "zdt" && RunDtlz(algorithm.empty() ? "nsga3" : algorithm, seeds, generations) != 0) return 1;
  if (suite != "dtlz" && RunZdt(algorithm.empty() ? "nsga2" : algorithm, seeds, generations, population) != 0) return 1;
  return 0;
}
