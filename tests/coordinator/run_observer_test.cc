// The generation loop's seams for a run store and a status service: what
// observers see of every generation, and a run resumed from any generation's
// checkpoint ending exactly as the uninterrupted run does.
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/problem/local/local_evaluator.h"
#include "coordinator/checkpoint.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/generation_loop.h"
#include "coordinator/run_observer.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

ExperimentSettings Settings(const std::string& json) {
  return ResolveExperimentConfig(ParseExperimentConfig(json, "test").value()).value();
}

// Keeps a copy of everything it is told.
class RecordingObserver : public RunObserver {
 public:
  struct Generation {
    GenerationRecord record;
    neuroaction::proto::AlgorithmState state;
    int64_t first_candidate = 0;
    Eigen::MatrixXd candidates;
    Eigen::MatrixXd population_objectives;
    problem::BatchEvaluation evaluation;
  };

  explicit RecordingObserver(bool episodes = false, int64_t fail_at = 0) : episodes_(episodes), fail_at_(fail_at) {}

  bool wants_episodes() const override { return episodes_; }
  absl::Status OnRunStarted(const RunStart& start) override {
    starts.push_back(start);
    return absl::OkStatus();
  }
  absl::Status OnGeneration(const GenerationReport& report) override {
    if (report.record.generation == fail_at_) return absl::DataLossError("disk full");
    generations.push_back(Generation{report.record, report.algorithm_state, report.first_candidate,
                                     report.candidates, report.population_objectives, report.evaluation});
    return absl::OkStatus();
  }
  absl::Status OnRunFinished(const RunEnd& outcome) override {
    outcomes.push_back(outcome);
    return absl::OkStatus();
  }

  // The checkpoint after generation g.
  Checkpoint After(int64_t g) const {
    Checkpoint checkpoint;
    checkpoint.algorithm_state = generations[static_cast<size_t>(g - 1)].state;
    for (int64_t i = 0; i < g; ++i) checkpoint.history.push_back(generations[static_cast<size_t>(i)].record);
    return checkpoint;
  }

  std::vector<RunStart> starts;
  std::vector<Generation> generations;
  std::vector<RunEnd> outcomes;

 private:
  bool episodes_;
  int64_t fail_at_;
};

// The history without its timings.
std::vector<GenerationRecord> Untimed(std::vector<GenerationRecord> history) {
  for (GenerationRecord& record : history) record.seconds = 0;
  return history;
}

void ExpectSameRun(const ExperimentResult& a, const ExperimentResult& b) {
  ASSERT_EQ(a.front.size(), b.front.size());
  for (size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].decision, b.front[i].decision) << "front member " << i;
    EXPECT_EQ(a.front[i].train_objectives, b.front[i].train_objectives) << "front member " << i;
    EXPECT_EQ(a.front[i].test_objectives, b.front[i].test_objectives) << "front member " << i;
  }
  EXPECT_EQ(a.hv_train, b.hv_train);
  EXPECT_EQ(a.hv_test, b.hv_test);
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(Untimed(a.history), Untimed(b.history));
}

TEST(RunObserverTest, SeesEveryGenerationWithWhatItEvaluatedAndTheStateToContinue) {
  const ExperimentSettings settings = Settings(R"({"population": 6, "evaluations": 24, "seed": 2, "test_seeds": 3})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  RecordingObserver plain;
  RecordingObserver with_episodes(/*episodes=*/true);
  const ExperimentResult result =
      RunExperiment(settings, *evaluator, RunOptions{.observers = {&plain, &with_episodes}}).value();

  for (const RecordingObserver* observer : {&plain, &with_episodes}) {
    ASSERT_EQ(observer->starts.size(), 1u);
    EXPECT_EQ(observer->starts[0].population, 6);
    EXPECT_EQ(observer->starts[0].planned_generations, 4);
    EXPECT_EQ(observer->starts[0].completed_generations, 0);
    ASSERT_EQ(observer->generations.size(), 4u);
    for (int64_t g = 1; g <= 4; ++g) {
      const RecordingObserver::Generation& seen = observer->generations[static_cast<size_t>(g - 1)];
      EXPECT_EQ(seen.record, result.history[static_cast<size_t>(g - 1)]);
      EXPECT_EQ(seen.first_candidate, 6 * (g - 1));
      EXPECT_EQ(seen.state.generation(), g);
      EXPECT_EQ(seen.state.evaluations(), 6 * g);
      ASSERT_EQ(seen.candidates.rows(), 6);
      // Exactly what the evaluator gives for the batch on the generation's seeds.
      EXPECT_EQ(seen.evaluation.objectives,
                evaluator->Evaluate(seen.candidates, seen.record.episode_seeds, {})->objectives);
      EXPECT_EQ(seen.population_objectives.rows(), 6);
    }
    ASSERT_EQ(observer->outcomes.size(), 1u);
    EXPECT_TRUE(observer->outcomes[0].status.ok());
    EXPECT_EQ(observer->outcomes[0].generations, 4);
    EXPECT_EQ(observer->outcomes[0].evaluations, 24);
    EXPECT_EQ(observer->outcomes[0].hv_train, result.hv_train);
    EXPECT_EQ(observer->outcomes[0].hv_test, result.hv_test);
    EXPECT_EQ(observer->outcomes[0].front_size, static_cast<int>(result.front.size()));
  }
  // Episodes only because one observer asked; both see them then.
  for (const RecordingObserver::Generation& seen : with_episodes.generations) {
    ASSERT_EQ(seen.evaluation.episodes.size(), 6u);
    for (const std::vector<problem::EpisodeOutcome>& row : seen.evaluation.episodes) {
      ASSERT_EQ(row.size(), 2u);
      EXPECT_EQ(row[0].seed, seen.record.episode_seeds[0]);
      EXPECT_EQ(row[1].seed, seen.record.episode_seeds[1]);
    }
  }

  RecordingObserver alone;
  ASSERT_TRUE(RunExperiment(settings, *evaluator, RunOptions{.observers = {&alone}}).ok());
  for (const RecordingObserver::Generation& seen : alone.generations) EXPECT_TRUE(seen.evaluation.episodes.empty());
}

TEST(RunObserverTest, AnObserversErrorStopsTheRunAndIsReportedAsItsEnd) {
  const ExperimentSettings settings = Settings(R"({"population": 6, "evaluations": 24, "test_seeds": 3})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 1).value();
  RecordingObserver failing(/*episodes=*/false, /*fail_at=*/2);
  RecordingObserver watching;
  const absl::Status status =
      RunExperiment(settings, *evaluator, RunOptions{.observers = {&failing, &watching}}).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(status.message(), "generation 2: disk full");
  EXPECT_EQ(failing.generations.size(), 1u);
  EXPECT_EQ(watching.generations.size(), 1u);  // the loop stopped before telling it generation 2
  for (const RecordingObserver* observer : {&failing, &watching}) {
    ASSERT_EQ(observer->outcomes.size(), 1u);
    EXPECT_EQ(observer->outcomes[0].status, status);
    EXPECT_EQ(observer->outcomes[0].generations, 1);
  }
}

// An algorithm, and a noise handling whose survivors' counts and sums the
// checkpoint must carry.
using ResumeCase = std::tuple<std::string, std::string>;
class ResumeTest : public ::testing::TestWithParam<ResumeCase> {};

TEST_P(ResumeTest, FromAnyGenerationEndsAsTheUninterruptedRun) {
  const auto& [algorithm, noise_handling] = GetParam();
  const ExperimentSettings settings = Settings(
      absl::StrCat(R"({"algorithm": ")", algorithm, R"(", "population": 6, "evaluations": 42, "seed": 7,
                       "test_seeds": 3, "noise_handling": ")", noise_handling, R"("})"));
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  RecordingObserver uninterrupted;
  const ExperimentResult whole = RunExperiment(settings, *evaluator, RunOptions{.observers = {&uninterrupted}}).value();
  const int64_t generations = static_cast<int64_t>(uninterrupted.generations.size());
  ASSERT_GE(generations, 3);

  for (int64_t g = 1; g <= generations; ++g) {
    // Through bytes, as the run store keeps it.
    Checkpoint checkpoint = uninterrupted.After(g);
    std::string bytes;
    ASSERT_TRUE(checkpoint.algorithm_state.SerializeToString(&bytes));
    ASSERT_TRUE(checkpoint.algorithm_state.ParseFromString(bytes));

    RecordingObserver resumed_observer;
    const ExperimentResult resumed =
        RunExperiment(settings, *evaluator, RunOptions{.observers = {&resumed_observer}, .resume_from = &checkpoint})
            .value();
    SCOPED_TRACE(absl::StrCat("resumed after generation ", g));
    ExpectSameRun(whole, resumed);
    ASSERT_EQ(resumed_observer.starts.size(), 1u);
    EXPECT_EQ(resumed_observer.starts[0].completed_generations, g);
    // Only the generations after the checkpoint run again, with the same candidates.
    ASSERT_EQ(static_cast<int64_t>(resumed_observer.generations.size()), generations - g);
    for (size_t i = 0; i < resumed_observer.generations.size(); ++i) {
      const RecordingObserver::Generation& again = resumed_observer.generations[i];
      const RecordingObserver::Generation& first = uninterrupted.generations[static_cast<size_t>(g) + i];
      EXPECT_EQ(again.first_candidate, first.first_candidate);
      EXPECT_EQ(again.candidates, first.candidates);
      EXPECT_EQ(again.evaluation.objectives, first.evaluation.objectives);
    }
  }
}

std::string CaseName(const ::testing::TestParamInfo<ResumeCase>& info) {
  return absl::StrCat(std::get<0>(info.param), "_", std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, ResumeTest,
                         ::testing::Combine(::testing::Values("nsga2", "nsga3", "moead", "moeadd", "hype"),
                                            ::testing::Values("none", "average")),
                         CaseName);
INSTANTIATE_TEST_SUITE_P(Reevaluate, ResumeTest, ::testing::Values(ResumeCase{"nsga2", "reevaluate"}), CaseName);

TEST(ResumeTest, RefusesACheckpointOfAnotherRun) {
  const ExperimentSettings settings = Settings(R"({"population": 6, "evaluations": 24, "seed": 3})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 1).value();
  RecordingObserver observer;
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, *evaluator).value();
  loop->AddObserver(observer);
  ASSERT_TRUE(loop->RunGeneration().ok());
  ASSERT_TRUE(loop->RunGeneration().ok());
  const Checkpoint good = observer.After(2);
  ASSERT_TRUE(GenerationLoop::Resume(settings, *evaluator, good).ok());

  auto refusal = [&](const ExperimentSettings& s, const Checkpoint& checkpoint) {
    return std::string(GenerationLoop::Resume(s, *evaluator, checkpoint).status().message());
  };
  Checkpoint short_history = good;
  short_history.history.pop_back();
  EXPECT_EQ(refusal(settings, short_history),
            "resume: the algorithm state is after generation 2, the history has 1 generations");

  ExperimentSettings other_seed = settings;
  other_seed.seed = 4;
  EXPECT_EQ(refusal(other_seed, good),
            "resume: history entry 0 (generation 1, 6 evaluations) is not generation 1 of this run (6 evaluations, "
            "episode seeds of run seed 4)");

  ExperimentSettings small_budget = settings;
  small_budget.evaluations = 6;
  EXPECT_EQ(refusal(small_budget, good), "resume: the history has 2 generations, the budget 1");

  ExperimentSettings other_algorithm = settings;
  other_algorithm.algorithm = "hype";
  EXPECT_EQ(refusal(other_algorithm, good), "resume: state was saved by 'nsga2', cannot restore it into 'hype'");
}

}  // namespace
}  // namespace neuroaction::coordinator
