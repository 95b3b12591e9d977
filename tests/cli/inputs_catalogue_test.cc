// The catalogue of docs/inputs.md, one entry at a time, through the real
// binaries: each bad input is refused with exit code 2 and exactly its
// message (the memory refusals with this machine's limit, as the binary
// computes it), and nothing is written: the scratch directory, which is the
// working directory and holds every --out, is as it was.
#include <sys/stat.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "common/io/memory_limit.h"
#include "gtest/gtest.h"
#include "tests/support/binary_test.h"

namespace neuroaction {
namespace {

using testing::CommandResult;

class InputsCatalogue : public testing::BinaryTest {
 protected:
  // Runs `binary arguments` in the scratch directory, bounded by a timeout so
  // that a reader that blocks (on a FIFO, say) fails the test instead of
  // hanging it; what the directory held before is remembered for
  // ExpectRefused.
  CommandResult Run(const std::string& binary, const std::string& arguments) {
    before_ = Listing();
    return RunShell("cd " + dir_.string() + " && timeout 20 " + std::string(NEUROACTION_BIN_DIR) + "/" + binary +
                    " " + arguments);
  }

  // Exit code 2, exactly "<program>: <message>" on stderr, and nothing
  // written: the scratch directory (the working directory and every --out
  // of these tests) holds what it held before the run.
  void ExpectRefused(const CommandResult& run, const std::string& program, const std::string& message) const {
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.err, program + ": " + message + "\n");
    EXPECT_EQ(Listing(), before_) << "the refused run wrote files";
  }

  // Every path under the scratch directory but the runner's captures.
  std::set<std::string> Listing() const {
    std::set<std::string> paths;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name != ".stdout" && name != ".stderr") paths.insert(entry.path().string());
    }
    return paths;
  }

  // `neuroaction highway reset` with this config dict text.
  void ExpectConfigRefused(const std::string& config_text, const std::string& message) {
    Write("config.json", config_text);
    ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config config.json --out out.json"),
                  "neuroaction highway", "config.json: " + message);
  }

  // `neuroaction-coordinator` with this experiment config text and flags, on
  // one evaluation thread.
  void ExpectExperimentRefused(const std::string& config_text, const std::string& message,
                               const std::string& flags = "") {
    Write("experiment.json", config_text);
    ExpectRefused(
        Run("neuroaction-coordinator", "--config experiment.json --out run --local-workers 1 " + flags),
        "neuroaction-coordinator", message);
  }

  void ExpectReplayRefused(const std::string& scenario, const std::string& message) {
    ExpectRefused(Run("neuroaction", "highway replay --scenario " + scenario + " --out out.json"),
                  "neuroaction highway", message);
  }

  // A scenario whose config is `config_text`.
  void WriteScenarioWithConfig(const std::string& config_text) const {
    Write("scenario.json", "{\"config\": " + config_text + ", \"initial\": {\"vehicles\": []}, \"actions\": []}");
  }

  std::set<std::string> before_;
};

std::string Deep(size_t levels) { return std::string(levels, '[') + std::string(levels, ']'); }

// ", more than the <limit> this process may use": the end of every memory
// refusal on this machine.
std::string MoreThanTheLimit() {
  return ", more than the " + io::FormatBytes(static_cast<double>(io::MemoryLimitBytes())) + " this process may use";
}

// gzip of `size` spaces, deflated in 1 MiB pieces: a bomb of about 1/1000
// its size.
std::string GzipOfSpaces(size_t size) {
  z_stream stream{};
  EXPECT_EQ(deflateInit2(&stream, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY), Z_OK);
  const std::string chunk(size_t{1} << 20, ' ');
  std::string out;
  char buffer[1 << 16];
  for (size_t done = 0; done < size; done += chunk.size()) {
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(chunk.data()));
    stream.avail_in = static_cast<uInt>(chunk.size());
    const int flush = done + chunk.size() >= size ? Z_FINISH : Z_NO_FLUSH;
    do {
      stream.next_out = reinterpret_cast<Bytef*>(buffer);
      stream.avail_out = sizeof buffer;
      deflate(&stream, flush);
      out.append(buffer, sizeof buffer - stream.avail_out);
    } while (stream.avail_out == 0);
  }
  deflateEnd(&stream);
  return out;
}

// --- files: type, size, inflation ------------------------------------------

TEST_F(InputsCatalogue, ConfigDevZeroIsRefusedBeforeReading) {
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config /dev/zero --out out.json"), "neuroaction highway",
                "'/dev/zero' is a character device: expected a regular file");
}

TEST_F(InputsCatalogue, ConfigFifoIsRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(Path("config.fifo").c_str(), 0600), 0);
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config config.fifo --out out.json"),
                "neuroaction highway", "'config.fifo' is a FIFO (named pipe): expected a regular file");
}

TEST_F(InputsCatalogue, ConfigDirectoryIsRefused) {
  std::filesystem::create_directory(Path("configs"));
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config configs --out out.json"), "neuroaction highway",
                "'configs' is a directory: expected a regular file");
}

TEST_F(InputsCatalogue, ConfigAboveTheFileCapIsRefusedFromItsSize) {
  std::ofstream(Path("huge.json")) << "{";
  std::filesystem::resize_file(Path("huge.json"), (uint64_t{64} << 20) + 1);  // sparse: nothing is written to disk
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config huge.json --out out.json"), "neuroaction highway",
                "'huge.json' is 67108865 bytes: at most 67108864 are read");
}

TEST_F(InputsCatalogue, GzipBombScenarioStopsAtTheInflationCap) {
  const std::string bomb = GzipOfSpaces(size_t{256} << 20);
  ASSERT_LT(bomb.size(), size_t{1} << 20);  // small on disk
  Write("bomb.json.gz", bomb);
  ExpectReplayRefused("bomb.json.gz", "'bomb.json.gz' inflates to more than 67108864 bytes: at most 67108864 are read");
}

TEST_F(InputsCatalogue, TruncatedGzipScenarioIsNamed) {
  const std::string packed = GzipOfSpaces(size_t{4} << 20);
  Write("cut.json.gz", packed.substr(0, packed.size() / 2));
  ExpectReplayRefused("cut.json.gz", "truncated gzip file 'cut.json.gz'");
}

TEST_F(InputsCatalogue, ScenarioNamedGzButPlainIsRefused) {
  Write("plain.json.gz", "{}");
  ExpectReplayRefused("plain.json.gz", "'plain.json.gz' is not a gzip file (its name ends in .gz)");
}

TEST_F(InputsCatalogue, MissingScenarioIsNamed) {
  ExpectReplayRefused("none.json", "cannot open 'none.json': No such file or directory");
}

// --- JSON: depth, lengths, duplicates, syntax ------------------------------

TEST_F(InputsCatalogue, HundredThousandDeepConfigIsRefusedAtLevel65) {
  // The outer object is level 1: the 64th '[' (column 17 + 63) is level 65.
  ExpectConfigRefused("{\"observation\": " + Deep(100000) + "}",
                      "line 1, column 80: nesting deeper than 64 levels of arrays and objects");
}

TEST_F(InputsCatalogue, HundredThousandDeepValueInsideAScenarioConfigIsRefused) {
  WriteScenarioWithConfig("{\"lanes_count\": " + Deep(100000) + "}");
  ExpectReplayRefused("scenario.json", "scenario.json: line 1, column 90: nesting deeper than 64 levels of arrays and "
                                       "objects");
}

TEST_F(InputsCatalogue, HundredMegabyteStringIsRefusedFromTheFileSize) {
  {
    std::ofstream out(Path("config.json"), std::ios::binary);
    out << "{\"other_vehicles_type\": \"" << std::string(size_t{100} << 20, 'v') << "\"}";
  }
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --config config.json --out out.json"),
                "neuroaction highway", "'config.json' is 104857627 bytes: at most 67108864 are read");
}

TEST_F(InputsCatalogue, LongStringValueIsQuotedByItsFirst40Bytes) {
  ExpectConfigRefused("{\"other_vehicles_type\": \"" + std::string(size_t{2} << 20, 'v') + "\"}",
                      "line 1, column 2097178: a string of 2097152 bytes (\"" + std::string(40, 'v') +
                          "...\"): at most 1048576 are accepted");
}

TEST_F(InputsCatalogue, DuplicateKeysInAConfigAreAnError) {
  ExpectConfigRefused("{\"lanes_count\": 2,\n \"lanes_count\": 3}",
                      "line 2, column 14: duplicate key \"lanes_count\" (a key may appear once per object)");
}

TEST_F(InputsCatalogue, DuplicatePolicyKeysInAnExperimentConfigAreAnError) {
  ExpectExperimentRefused(R"({"policy": {"hidden_sizes": [8]}, "policy": {"hidden_sizes": [16]}})",
                          "experiment.json: line 1, column 42: duplicate key \"policy\" (a key may appear once per "
                          "object)");
}

TEST_F(InputsCatalogue, SyntaxErrorsGiveLineAndColumn) {
  ExpectConfigRefused("{\n  \"lanes_count\": 3,\n}",
                      "line 3, column 1: syntax error while parsing object key - unexpected '}'; expected string "
                      "literal");
}

TEST_F(InputsCatalogue, DeepValueInsideAnExperimentConfigIsRefused) {
  ExpectExperimentRefused("{\"env_config\": {\"lanes_count\": " + Deep(100000) + "}}",
                          "experiment.json: line 1, column 94: nesting deeper than 64 levels of arrays and objects");
}

TEST_F(InputsCatalogue, SuiteFileWithDuplicateKeysIsRefused) {
  Write("suite.json", "{\"runs\": 1, \"runs\": 2}");
  ExpectRefused(Run("neuroaction", "experiment --suite suite.json --out suite-out"), "neuroaction experiment",
                "suite.json: line 1, column 18: duplicate key \"runs\" (a key may appear once per object)");
}

// --- the highway-env config: every bound -----------------------------------

TEST_F(InputsCatalogue, UnboundedDurationIsRefused) {
  ExpectConfigRefused(R"({"duration": 1e9, "vehicles_count": 0})",
                      "config.duration: expected a number in (0, 3600], got 1000000000.0");
}

TEST_F(InputsCatalogue, SimulationFrequencyAboveTheBoundIsRefused) {
  ExpectConfigRefused(R"({"simulation_frequency": 100000})",
                      "config.simulation_frequency: expected an integer in [1, 1000], got 100000");
}

TEST_F(InputsCatalogue, PolicyFrequencyMustDivideTheSimulationFrequency) {
  ExpectConfigRefused(R"({"policy_frequency": 4})",
                      "config: simulation_frequency = 15 is not a multiple of policy_frequency = 4: expected the "
                      "policy period to be a whole number of simulation steps");
}

TEST_F(InputsCatalogue, LaneCountAboveTheBoundIsRefused) {
  ExpectConfigRefused(R"({"lanes_count": 101})", "config.lanes_count: expected an integer in [1, 100], got 101");
}

TEST_F(InputsCatalogue, VehicleCountAboveTheBoundIsRefused) {
  ExpectConfigRefused(R"({"vehicles_count": 1000000})",
                      "config.vehicles_count: expected an integer in [0, 1000], got 1000000");
}

TEST_F(InputsCatalogue, ObservedVehicleCountOfAMillionIsRefused) {
  ExpectConfigRefused(R"({"observation": {"vehicles_count": 1e6}})",
                      "config.observation.vehicles_count: expected an integer in [1, 1000], got 1000000.0");
}

TEST_F(InputsCatalogue, TooManyFeaturesAreRefused) {
  std::string features = "[";
  for (int i = 0; i < 65; ++i) features += std::string(i == 0 ? "" : ",") + "\"x\"";
  ExpectConfigRefused("{\"observation\": {\"features\": " + features + "]}}",
                      "config.observation.features: expected a list of 1 to 64 features, got " + features.substr(0, 40) + "...");
}

TEST_F(InputsCatalogue, TooManyTargetSpeedsAreRefused) {
  std::string speeds = "[";
  for (int i = 0; i < 101; ++i) speeds += std::string(i == 0 ? "" : ",") + std::to_string(i);
  ExpectConfigRefused("{\"action\": {\"target_speeds\": " + speeds + "]}}",
                      "config.action.target_speeds: expected a list of 1 to 100 speeds, got " + speeds.substr(0, 40) + "...");
}

TEST_F(InputsCatalogue, InitialLaneBeyondTheRoadIsRefused) {
  ExpectConfigRefused(R"({"lanes_count": 3, "initial_lane_id": 3})",
                      "config: initial_lane_id = 3: expected null or a lane id in 0..lanes_count-1");
}

TEST_F(InputsCatalogue, UnknownConfigKeyIsNamed) {
  ExpectConfigRefused(R"({"lane_count": 3})", "config.lane_count: unknown highway-v0 config key (value 3)");
}

TEST_F(InputsCatalogue, EnvConfigInsideAnExperimentConfigIsBoundedToo) {
  ExpectExperimentRefused(R"({"env_config": {"duration": 1e9, "vehicles_count": 0}})",
                          "config field env_config: config.duration: expected a number in (0, 3600], got 1000000000");
}

// --- flags, named as flags --------------------------------------------------

TEST_F(InputsCatalogue, UnknownPresetIsNamedAsTheFlag) {
  ExpectRefused(Run("neuroaction", "highway reset --seed 0 --preset highway-v9 --out out.json"), "neuroaction highway",
                "--preset=highway-v9: unknown preset, expected highway-v0 or highway-fast-v0");
}

TEST_F(InputsCatalogue, NegativeSeedIsNamedAsTheFlag) {
  ExpectRefused(Run("neuroaction", "highway reset --seed -1 --out out.json"), "neuroaction highway",
                "--seed=-1: expected a non-negative integer");
}

TEST_F(InputsCatalogue, BenchThreadsOutOfRangeAreRefused) {
  ExpectRefused(Run("neuroaction", "highway bench --threads 0 --episodes 1"), "neuroaction highway",
                "--threads=0: expected 1..1024");
}

TEST_F(InputsCatalogue, BenchPolicyOutsideTheActionSpaceIsRefused) {
  Write("config.json", R"({"action": {"longitudinal": false}})");
  ExpectRefused(Run("neuroaction", "highway bench --policy faster --episodes 1 --config config.json"),
                "neuroaction highway",
                "--policy=faster: action 3 is out of range: expected 0..2 (the config's action space)");
}

TEST_F(InputsCatalogue, RenderActionOutsideTheRangeIsQuotedShort) {
  ExpectRefused(Run("neuroaction", "highway render --seed 0 --actions 1," + std::string(100, '7') + " --out frames"),
                "neuroaction highway",
                "--actions: '" + std::string(40, '7') + "...' is not an action in 0..4 (or use --actions=random)");
}

TEST_F(InputsCatalogue, CoordinatorPopulationFlagIsNamedAsTheFlag) {
  ExpectExperimentRefused("{}", "--population=1: expected an integer in [2, 100000]", "--population 1");
}

TEST_F(InputsCatalogue, CoordinatorEvaluationsFlagIsNamedAsTheFlag) {
  ExpectExperimentRefused("{}",
                          "--evaluations=10: expected at least the population (50), the cost of the initial "
                          "generation",
                          "--evaluations 10");
}

TEST_F(InputsCatalogue, CoordinatorAlgorithmFlagIsNamedAsTheFlag) {
  ExpectExperimentRefused("{}", "--algorithm=\"nsga9\": expected one of nsga2, nsga3, moead, moeadd, hype", "--algorithm nsga9");
}

// The evaluation flags are checked before the run directory is made.
TEST_F(InputsCatalogue, CoordinatorWorkersWithAnEmptyEntryIsRefusedBeforeTheRunDirectory) {
  ExpectRefused(Run("neuroaction-coordinator", "--out run --workers 127.0.0.1:50051,,w:1"), "neuroaction-coordinator",
                "--workers '127.0.0.1:50051,,w:1' has an empty entry: expected HOST:PORT,HOST:PORT,... or "
                "dns:///NAME:PORT");
}

TEST_F(InputsCatalogue, CoordinatorRegisteredWorkersNeedListen) {
  ExpectRefused(Run("neuroaction-coordinator", "--out run --workers registered"), "neuroaction-coordinator",
                "--workers registered needs --listen HOST:PORT (where workers register)");
}

TEST_F(InputsCatalogue, CoordinatorBatchTimeoutMustBePositive) {
  ExpectRefused(Run("neuroaction-coordinator", "--out run --workers 127.0.0.1:50051 --batch-timeout 0"),
                "neuroaction-coordinator", "--batch-timeout = 0: expected seconds > 0");
}

TEST_F(InputsCatalogue, ExperimentLocalWorkersAndWorkersExcludeEachOther) {
  ExpectRefused(Run("neuroaction", "experiment --suite smoke --out suite --local-workers 2 --workers 127.0.0.1:50051"),
                "neuroaction experiment",
                "--local-workers and --workers exclude each other: evaluation runs either in this process or on "
                "workers");
}

TEST_F(InputsCatalogue, ConfigPopulationIsNamedAsTheConfigField) {
  ExpectExperimentRefused(R"({"population": 1})", "config field population = 1: expected an integer in [2, 100000]");
}

// --- memory estimates, refused before anything is allocated ----------------

TEST_F(InputsCatalogue, HugeHiddenLayersAreRefusedWithTheFigure) {
  ExpectExperimentRefused(
      R"({"policy": {"hidden_sizes": [4096, 4096, 4096, 4096, 4096]}})",
      "population 50 x dimension 67252229 (policy 25 -> 4096 tanh -> 4096 tanh -> 4096 tanh -> 4096 tanh -> 4096 tanh "
      "-> 5) on 1 thread needs an estimated 189 GB of memory (parents, offspring and their merged pool: 4 x 50 x 67252232 values x 8 "
      "bytes = 108 GB; their non-dominated sort: (2 x 50)^2 / 2 x 4 bytes = 20.0 kB; the loop's batch and saved state: "
      "3 x 50 x 67252229 x 8 bytes = 80.7 GB; 1 x (policy, activations, Env) = 269 MB)" +
          MoreThanTheLimit());
}

TEST_F(InputsCatalogue, TooManyHiddenLayersAreRefused) {
  ExpectExperimentRefused(R"({"policy": {"hidden_sizes": [1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]}})",
                          "config field policy.hidden_sizes = 17 layers: expected at most 16 hidden layers");
}

TEST_F(InputsCatalogue, CoordinatorPopulationOfAHundredThousandIsRefusedWithTheFigure) {
  ExpectExperimentRefused("{}",
                          "--population 100000 x dimension 2053 (policy 25 -> 32 tanh -> 32 tanh -> 5) on 1 thread "
                          "needs an estimated 91.5 GB of memory (parents, offspring and their merged pool: 4 x 100000 x 2056 "
                          "values x 8 bytes = 6.58 GB; their non-dominated sort: (2 x 100000)^2 / 2 x 4 bytes = 80.0 "
                          "GB; the loop's batch and saved state: 3 x 100000 x 2053 x 8 bytes = 4.93 GB; 1 x (policy, "
                          "activations, Env) = 34.7 kB)" +
                              MoreThanTheLimit(),
                          "--population 100000 --evaluations 100000");
}

TEST_F(InputsCatalogue, HypeSamplesAreBounded) {
  ExpectExperimentRefused(R"({"algorithm": "hype", "algorithm_parameters": {"hype_samples": 2000000000}})",
                          "config field algorithm_parameters.hype_samples = 2000000000: expected an integer in [1, "
                          "10000000]");
}

TEST_F(InputsCatalogue, MoeaSolveWithAHundredMillionVariablesIsRefused) {
  ExpectRefused(Run("neuroaction", "moea solve --problem zdt1 --variables 100000000 --out front.csv"),
                "neuroaction moea solve",
                "--population 100 with --variables 100000000 needs an estimated 320 GB of memory (parents, "
                "offspring and their merged pool: 4 x 100 x 100000002 values x 8 bytes = 320 GB; their "
                "non-dominated sort: (2 x 100)^2 / 2 x 4 bytes = 80.0 kB)" +
                    MoreThanTheLimit());
}

TEST_F(InputsCatalogue, MoeaSolveWithAPopulationOfAHundredThousandIsRefused) {
  ExpectRefused(Run("neuroaction", "moea solve --problem zdt1 --population 100000 --out front.csv"),
                "neuroaction moea solve",
                "--population 100000 with --variables 30 needs an estimated 80.1 GB of memory (parents, offspring "
                "and their merged pool: 4 x 100000 x 32 values x 8 bytes = 102 MB; their non-dominated sort: (2 x "
                "100000)^2 / 2 x 4 bytes = 80.0 GB)" +
                    MoreThanTheLimit());
}

// --- CSV readers of hv and stats --------------------------------------------

TEST_F(InputsCatalogue, HvNamesTheLineOfANonNumericCell) {
  Write("front.csv", "f1,f2\n0.5,0.5\n0.2," + std::string(100, 'x') + "\n");
  ExpectRefused(Run("neuroaction", "hv --ref 1,1 front.csv"), "neuroaction hv",
                "'front.csv' row 2 (line 3), column f2: '" + std::string(40, 'x') + "...' is not a finite number");
}

TEST_F(InputsCatalogue, HvRefusesTooManyObjectives) {
  Write("front.csv", "f1,f33\n0.5,0.5\n");
  ExpectRefused(Run("neuroaction", "hv --ref 1,1 front.csv"), "neuroaction hv",
                "'front.csv' header has column f33: at most f32 (exact hypervolume in more dimensions is out of "
                "reach)");
}

TEST_F(InputsCatalogue, HvRefusesTooManyRows) {
  std::string text = "f1,f2\n";
  for (int i = 0; i <= 1'000'000; ++i) text += "1,1\n";
  Write("front.csv", text);
  ExpectRefused(Run("neuroaction", "hv --ref 2,2 front.csv"), "neuroaction hv",
                "'front.csv' has more than 1000000 data rows (line 1000002): at most 1000000 are read");
}

TEST_F(InputsCatalogue, StatsNamesTheLineOfANonNumber) {
  Write("a.txt", "1\n2\n\nthree\n");
  Write("b.txt", "1\n");
  ExpectRefused(Run("neuroaction", "stats --a a.txt --b b.txt"), "neuroaction stats",
                "'a.txt' line 4: 'three' is not a finite number");
}

TEST_F(InputsCatalogue, StatsRefusesMoreThanAMillionNumbers) {
  std::string text;
  for (int i = 0; i <= 1'000'000; ++i) text += "1\n";
  Write("a.txt", text);
  ExpectRefused(Run("neuroaction", "stats --a a.txt --b a.txt"), "neuroaction stats",
                "'a.txt' line 1000001: more than 1000000 numbers; at most 1000000 are read");
}

TEST_F(InputsCatalogue, StatsRefusesADevice) {
  Write("b.txt", "1\n");
  ExpectRefused(Run("neuroaction", "stats --a /dev/zero --b b.txt"), "neuroaction stats",
                "'/dev/zero' is a character device: expected a regular file");
}

// --- policy files -------------------------------------------------------------

TEST_F(InputsCatalogue, SafetensorsHeaderLongerThanTheFileIsRefused) {
  std::string file(8, '\0');
  file[0] = static_cast<char>(0xff);
  file[1] = static_cast<char>(0xff);
  Write("policy.safetensors", file + "{}");
  ExpectRefused(Run("neuroaction", "drive --policy policy.safetensors --seeds 1 --render frames"),
                "neuroaction drive",
                "policy.safetensors: safetensors header length is 65535 bytes but only 2 bytes follow the length "
                "field (truncated or not a safetensors file)");
}

TEST_F(InputsCatalogue, SafetensorsDuplicateTensorNamesAreRefused) {
  const std::string header =
      R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})";
  std::string file(8, '\0');
  file[0] = static_cast<char>(header.size());
  Write("policy.safetensors", file + header + std::string(4, '\0'));
  ExpectRefused(Run("neuroaction", "drive --policy policy.safetensors --seeds 1 --render frames"),
                "neuroaction drive",
                "policy.safetensors: safetensors header: line 1, column 57: duplicate key \"a\" (a key may appear "
                "once per object)");
}

}  // namespace
}  // namespace neuroaction
