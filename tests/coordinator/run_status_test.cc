// What neuroaction-status shows of a run: the state machine
// (waiting_for_workers / running / finished / failed), the progress fields
// and when a generation counts as checkpointed.
#include "coordinator/run_status.h"

#include <chrono>
#include <string>
#include <thread>
#include <utility>

#include "absl/status/status.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

RunStart Start(const std::string& algorithm, int population, int64_t planned, int64_t completed = 0) {
  RunStart start;
  start.algorithm = algorithm;
  start.population = population;
  start.planned_generations = planned;
  start.completed_generations = completed;
  start.completed_evaluations = completed * population;  // no noise handling
  return start;
}

RunEnd End(absl::Status status) {
  RunEnd end;
  end.status = std::move(status);
  return end;
}

// What the loop reports of generation `generation` (the board reads only the record).
class Generation {
 public:
  Generation(int64_t generation, int64_t evaluations, double hypervolume, int front_size) {
    record_.generation = generation;
    record_.evaluations = evaluations;
    record_.hypervolume = hypervolume;
    record_.front_size = front_size;
  }
  GenerationReport Report() const {
    return GenerationReport{.record = record_,
                            .population_decisions = empty_,
                            .population_objectives = empty_,
                            .algorithm_state = state_,
                            .first_candidate = 0,
                            .candidates = empty_,
                            .evaluation = evaluation_};
  }

 private:
  GenerationRecord record_;
  Eigen::MatrixXd empty_;
  neuroaction::proto::AlgorithmState state_;
  problem::BatchEvaluation evaluation_;
};

TEST(RunStatusBoard, FollowsARunFromWaitingToFinished) {
  RunStatusBoard board("run-7", "nsga2", 200, /*checkpointed=*/true);
  v1::RunStatus status = board.Snapshot(/*waiting_for_workers=*/true);
  EXPECT_EQ(status.run_id(), "run-7");
  EXPECT_EQ(status.state(), "waiting_for_workers");
  EXPECT_EQ(status.evaluations_budget(), 200);
  EXPECT_EQ(board.Snapshot(false).state(), "running");

  ASSERT_TRUE(board.OnRunStarted(Start("nsga2", 50, 4)).ok());
  status = board.Snapshot(false);
  EXPECT_EQ(status.generations(), 4);
  EXPECT_EQ(status.generation(), 0);
  EXPECT_EQ(status.evaluations(), 0);

  ASSERT_TRUE(board.OnGeneration(Generation(1, 50, 12.5, 3).Report()).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(board.OnGeneration(Generation(2, 100, 20.25, 5).Report()).ok());
  status = board.Snapshot(false);
  EXPECT_EQ(status.state(), "running");
  EXPECT_EQ(status.generation(), 2);
  EXPECT_EQ(status.evaluations(), 100);
  EXPECT_EQ(status.hypervolume(), 20.25);
  EXPECT_EQ(status.front_size(), 5);
  EXPECT_EQ(status.checkpoint_generation(), 2);  // the store committed it before the board saw it
  // Two generations to go at the pace of the one measured here (>= 20 ms).
  EXPECT_GE(status.eta_seconds(), 2 * 0.020);
  EXPECT_LT(status.eta_seconds(), 60);

  ASSERT_TRUE(board.OnRunFinished(End(absl::OkStatus())).ok());
  status = board.Snapshot(/*waiting_for_workers=*/true);  // finished wins over waiting
  EXPECT_EQ(status.state(), "finished");
  EXPECT_EQ(status.eta_seconds(), 0);
  // A failure reported after the end (e.g. writing the output) does not undo it.
  board.Fail("late");
  EXPECT_EQ(board.Snapshot(false).state(), "finished");
}

TEST(RunStatusBoard, AFailedRunSaysWhy) {
  RunStatusBoard board("r", "moead", 100, /*checkpointed=*/true);
  ASSERT_TRUE(board.OnRunFinished(End(absl::UnavailableError("no live worker for 60 s"))).ok());
  const v1::RunStatus status = board.Snapshot(/*waiting_for_workers=*/true);
  EXPECT_EQ(status.state(), "failed");
  EXPECT_EQ(status.error(), "no live worker for 60 s");
}

TEST(RunStatusBoard, ARunWithoutAStoreReportsNoCheckpoint) {
  RunStatusBoard board("r", "hype", 100, /*checkpointed=*/false);
  ASSERT_TRUE(board.OnRunStarted(Start("hype", 10, 10)).ok());
  ASSERT_TRUE(board.OnGeneration(Generation(1, 10, 1.0, 1).Report()).ok());
  EXPECT_EQ(board.Snapshot(false).checkpoint_generation(), 0);
  EXPECT_EQ(board.Snapshot(false).eta_seconds(), 0);  // one generation seen: no pace yet
}

// A resumed run starts where its checkpoint is; the ETA is measured in this
// process only (the earlier generations ran in another).
TEST(RunStatusBoard, AResumedRunStartsAtItsCheckpoint) {
  RunStatusBoard board("r", "nsga2", 500, /*checkpointed=*/true);
  ASSERT_TRUE(board.OnRunStarted(Start("nsga2", 50, 10, /*completed=*/6)).ok());
  const v1::RunStatus status = board.Snapshot(false);
  EXPECT_EQ(status.generation(), 6);
  EXPECT_EQ(status.checkpoint_generation(), 6);
  EXPECT_EQ(status.generations(), 10);
  EXPECT_EQ(status.evaluations(), 300);
  ASSERT_TRUE(board.OnGeneration(Generation(7, 350, 3.0, 2).Report()).ok());
  EXPECT_EQ(board.Snapshot(false).eta_seconds(), 0);
}

}  // namespace
}  // namespace neuroaction::coordinator
