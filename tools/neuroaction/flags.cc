#include "tools/neuroaction/flags.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::optional<int64_t>, seed, std::nullopt,
          "Integer seed (highway reset/bench/render, moea solve). Default depends on the subcommand.");
ABSL_FLAG(std::string, out, "", "Output file or directory.");
ABSL_FLAG(int, threads, 1, "Worker threads (highway bench).");
ABSL_FLAG(std::string, config, "", "highway-env config dict as a JSON file (highway reset/bench/render).");

ABSL_FLAG(std::string, scenario, "", "Golden-format scenario JSON file (highway replay).");
ABSL_FLAG(std::string, preset, "highway-v0", "Environment preset: highway-v0 or highway-fast-v0.");
ABSL_FLAG(std::string, policy, "",
          "Benchmark policy: idle (default), random or faster (highway bench); a policy file, .safetensors (drive).");
ABSL_FLAG(int, episodes, 100, "Number of episodes (highway bench).");
ABSL_FLAG(std::string, actions, "random",
          "Comma-separated actions 0..4, or 'random' (highway render).");

ABSL_FLAG(std::string, problem, "", "Test problem: zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1..dtlz4 (moea solve).");
ABSL_FLAG(int, objectives, 0, "Number of objectives; 0 = the problem's default (moea solve).");
ABSL_FLAG(int, variables, 0, "Number of decision variables; 0 = the problem's default (moea solve).");
ABSL_FLAG(std::string, algorithm, "nsga2", "Algorithm: nsga2, nsga3, moead, moeadd, hype (moea solve).");
ABSL_FLAG(int, population, 100, "Population size (moea solve).");
ABSL_FLAG(int, generations, 250, "Number of generations (moea solve).");

ABSL_FLAG(std::string, ref, "", "Reference point r1,r2,... (hv).");

ABSL_FLAG(std::string, suite, "", "Suite: paper, smoke, large or a suite file (experiment).");

ABSL_FLAG(std::string, a, "", "File with sample A, one number a line (stats).");
ABSL_FLAG(std::string, b, "", "File with sample B, one number a line (stats).");

ABSL_FLAG(std::string, compare_with, "",
          "Another study directory of the same problem at another budget: the report adds this study's test HV "
          "against that study's, per algorithm (budget.csv) (report).");

ABSL_FLAG(bool, knee, false, "Select the knee of the front (select).");
ABSL_FLAG(std::string, prefer, "",
          "Select by weights of normalised objectives, e.g. speed=0.7,right_lane=0.3 (select).");
ABSL_FLAG(std::string, max, "", "Keep only policies with these objectives at most, e.g. collision=0 (select).");
ABSL_FLAG(std::string, on, "test", "Objective set a choice is made on: test or train (select).");

ABSL_FLAG(std::string, seeds, "", "Episode seeds S1,S2,... to drive (drive).");
ABSL_FLAG(std::string, test_seeds, "",
          "Run directory whose test seeds, env and objectives to drive on (drive).");
ABSL_FLAG(std::string, render, "", "Directory for a frame strip of each driven episode, seed-<S>.png (drive).");
