#include "coordinator/experiment_suite.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/io/file.h"
#include "common/problem/local/local_evaluator.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

namespace fs = std::filesystem;

// Counts what goes through the evaluator the suite is given.
struct Usage {
  std::vector<std::string> architectures;  // one per evaluator made
  int64_t episodes = 0;
};

class CountingEvaluator final : public problem::Evaluator {
 public:
  CountingEvaluator(std::unique_ptr<problem::LocalEvaluator> inner, Usage& usage)
      : inner_(std::move(inner)), usage_(usage) {}
  const problem::ProblemSpec& spec() const override { return inner_->spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override {
    usage_.episodes += decisions.rows() * static_cast<int64_t>(seeds.size());
    return inner_->Evaluate(decisions, seeds, options);
  }

 private:
  std::unique_ptr<problem::LocalEvaluator> inner_;
  Usage& usage_;
};

// Lets `calls` batches through, then fails as a lost cluster would.
class FailingEvaluator final : public problem::Evaluator {
 public:
  FailingEvaluator(std::unique_ptr<problem::LocalEvaluator> inner, int calls) : inner_(std::move(inner)), calls_(calls) {}
  const problem::ProblemSpec& spec() const override { return inner_->spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override {
    if (calls_-- <= 0) return absl::UnavailableError("no live worker");
    return inner_->Evaluate(decisions, seeds, options);
  }

 private:
  std::unique_ptr<problem::LocalEvaluator> inner_;
  int calls_;
};

constexpr char kTinySuite[] = R"({"name": "tiny", "seed": 7, "runs": 2, "algorithms": ["nsga2"],
  "experiment": {"population": 4, "evaluations": 8, "test_seeds": 2},
  "baseline": {"weight_vectors": 3, "batch_episodes": 2}})";

class ExperimentSuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest runs the tests of this file in parallel.
    directory_ = fs::path(::testing::TempDir()) /
                 (std::string("experiment_suite_test.") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  absl::Status Run(const Suite& suite, Usage& usage, std::vector<SuiteProgress>& progress) {
    SuiteOptions options;
    options.training_threads = 2;
    options.make_evaluator = [&usage](const problem::ProblemSpec& spec)
        -> absl::StatusOr<std::unique_ptr<problem::Evaluator>> {
      usage.architectures.push_back(policy::DescribeArchitecture(spec.architecture));
      return std::unique_ptr<problem::Evaluator>(
          new CountingEvaluator(problem::LocalEvaluator::Create(spec, 2).value(), usage));
    };
    options.on_progress = [&progress](const SuiteProgress& p) { progress.push_back(p); };
    return RunSuite(suite, directory_.string(), options);
  }

  absl::Status RunFailingAfter(const Suite& suite, int calls) {
    SuiteOptions options;
    options.make_evaluator = [calls](const problem::ProblemSpec& spec)
        -> absl::StatusOr<std::unique_ptr<problem::Evaluator>> {
      return std::unique_ptr<problem::Evaluator>(new FailingEvaluator(problem::LocalEvaluator::Create(spec, 2).value(), calls));
    };
    return RunSuite(suite, directory_.string(), options);
  }

  std::string Summary(const std::string& run) const {
    return io::ReadFile((directory_ / run / "summary.json").string()).value();
  }

  fs::path directory_;
};

TEST_F(ExperimentSuiteTest, RunsEveryRunThroughTheGivenEvaluatorsAndResumes) {
  const Suite suite = ParseSuite(kTinySuite, "tiny.json", "tiny").value();
  Usage usage;
  std::vector<SuiteProgress> progress;
  ASSERT_TRUE(Run(suite, usage, progress).ok());

  // Round by round: nsga2 then the baseline, for k = 0, 1.
  ASSERT_EQ(progress.size(), 4u);
  const std::vector<std::string> order = {"runs/nsga2/seed-0", "baseline/morl-pg/seed-0", "runs/nsga2/seed-1",
                                          "baseline/morl-pg/seed-1"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(progress[i].run, order[i]);
    EXPECT_EQ(progress[i].finished, static_cast<int>(i) + 1);
    EXPECT_EQ(progress[i].total, 4);
    EXPECT_FALSE(progress[i].skipped);
    const nlohmann::json summary = nlohmann::json::parse(Summary(order[i]));
    EXPECT_EQ(summary["seed"], 7 + i / 2);
    EXPECT_EQ(summary["hv_train"], progress[i].hv_train);
    EXPECT_TRUE(fs::exists(directory_ / order[i] / "policies" / "0.safetensors"));
  }
  EXPECT_EQ(progress.back().eta_seconds, 0.0);
  EXPECT_GT(progress.front().eta_seconds, 0.0);
  EXPECT_EQ(usage.architectures, (std::vector<std::string>{"25 -> 32 tanh -> 32 tanh -> 5", "25 -> 32 relu -> 32 relu -> 5",
                                                            "25 -> 32 tanh -> 32 tanh -> 5", "25 -> 32 relu -> 32 relu -> 5"}));
  // All scoring goes through the evaluators: per MOEA run 8 evaluations x 2
  // episodes, per baseline run 3 policies x 2 scoring episodes (training
  // rolls out locally), plus every front member on the 2 test seeds.
  int64_t front_members = 0;
  for (const std::string& run : order) front_members += nlohmann::json::parse(Summary(run))["front_test"].size();
  EXPECT_EQ(usage.episodes, 2 * 16 + 2 * 6 + 2 * front_members);

  // Rerunning keeps and skips every complete run.
  const std::string baseline_summary = Summary(order[1]);
  Usage again;
  std::vector<SuiteProgress> skipped;
  ASSERT_TRUE(Run(suite, again, skipped).ok());
  ASSERT_EQ(skipped.size(), 4u);
  for (const SuiteProgress& p : skipped) EXPECT_TRUE(p.skipped) << p.run;
  EXPECT_TRUE(again.architectures.empty());
  EXPECT_EQ(Summary(order[1]), baseline_summary);

  // An interrupted suite (a run without summary.json) redoes only that run,
  // bit for bit.
  const std::string interrupted = Summary(order[2]);
  fs::remove(directory_ / order[2] / "summary.json");
  Usage resumed;
  std::vector<SuiteProgress> resumed_progress;
  ASSERT_TRUE(Run(suite, resumed, resumed_progress).ok());
  EXPECT_EQ(resumed.architectures.size(), 1u);
  EXPECT_FALSE(resumed_progress[2].skipped);
  const nlohmann::json before = nlohmann::json::parse(interrupted);
  const nlohmann::json after = nlohmann::json::parse(Summary(order[2]));
  EXPECT_EQ(after["front_train"], before["front_train"]);
  EXPECT_EQ(after["front_test"], before["front_test"]);
}

// Each MOEA run is an ordinary run directory with its run store, so a suite
// cut short in the middle of a run continues that run from its last
// committed generation and ends with the files of an uninterrupted suite.
TEST_F(ExperimentSuiteTest, ARunCutShortContinuesFromItsLastCommittedGeneration) {
  nlohmann::json config = nlohmann::json::parse(kTinySuite);
  config.erase("baseline");
  config["runs"] = 1;
  config["experiment"]["evaluations"] = 12;  // 3 generations of 4
  const Suite suite = ParseSuite(config.dump(), "tiny.json", "tiny").value();
  Usage whole_usage;
  std::vector<SuiteProgress> progress;
  ASSERT_TRUE(Run(suite, whole_usage, progress).ok());
  const std::string run = "runs/nsga2/seed-0";
  const std::string whole = Summary(run);
  EXPECT_TRUE(fs::exists(directory_ / run / "run.sqlite"));
  EXPECT_FALSE(fs::exists(directory_ / run / "run.lock"));  // released when the run ended
  fs::remove_all(directory_);

  // Two generations pass, the third's batch fails: the suite stops, naming the run.
  const absl::Status cut = RunFailingAfter(suite, 2);
  EXPECT_EQ(cut.code(), absl::StatusCode::kUnavailable);
  EXPECT_NE(cut.message().find(run + ": "), std::string::npos) << cut;
  EXPECT_FALSE(fs::exists(directory_ / run / "summary.json"));

  Usage resumed_usage;
  ASSERT_TRUE(Run(suite, resumed_usage, progress).ok());
  EXPECT_EQ(resumed_usage.episodes,
            whole_usage.episodes - 2 * 8);  // generations 1 and 2 (8 candidates x 2 episodes) are not redone
  const nlohmann::json a = nlohmann::json::parse(whole), b = nlohmann::json::parse(Summary(run));
  for (const char* key : {"front_train", "front_test", "hv_train", "hv_test", "evaluations"}) {
    EXPECT_EQ(b[key], a[key]) << key;
  }
}

TEST_F(ExperimentSuiteTest, RefusesToMixStudiesInOneDirectory) {
  const Suite suite = ParseSuite(kTinySuite, "tiny.json", "tiny").value();
  Usage usage;
  std::vector<SuiteProgress> progress;
  ASSERT_TRUE(Run(suite, usage, progress).ok());

  nlohmann::json other = nlohmann::json::parse(kTinySuite);
  other["experiment"]["test_seeds"] = 3;
  const Suite changed = ParseSuite(other.dump(), "tiny.json", "tiny").value();
  const absl::Status status = Run(changed, usage, progress);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(status.message(), (directory_ / "suite.json").string() +
                                  " describes another suite than 'tiny'; use another output directory");

  // A complete run whose config is not the suite's is not silently kept.
  const fs::path summary_path = directory_ / "runs/nsga2/seed-1/summary.json";
  nlohmann::json summary = nlohmann::json::parse(io::ReadFile(summary_path.string()).value());
  summary["config"]["evaluations"] = 12;
  ASSERT_TRUE(io::WriteFile(summary_path.string(), summary.dump()).ok());
  EXPECT_EQ(Run(suite, usage, progress).message(),
            (directory_ / "runs/nsga2/seed-1").string() +
                " holds a complete run with other settings than this suite's; use another output directory or "
                "delete that run");
}

}  // namespace
}  // namespace neuroaction::coordinator
