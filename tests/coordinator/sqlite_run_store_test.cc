// The SQLite run store, one operation at a time: what each writes (read back
// with plain SQL, as a user of sqlite3 would), what each refuses, and that a
// generation is committed whole or not at all.
#include "coordinator/sqlite_run_store.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/policy/architecture.h"
#include "common/problem/problem_spec_hash.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/sqlite_database.h"
#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kSeed = std::numeric_limits<uint64_t>::max();  // does not fit SQLite's signed INTEGER

ExperimentSettings Settings() {
  neuroaction::proto::ExperimentConfig config =
      ParseExperimentConfig(R"({"population": 3, "evaluations": 12, "test_seeds": 2})", "test").value();
  config.set_seed(kSeed);
  return ResolveExperimentConfig(config).value();
}

// Everything a report refers to, owned in one place.
struct Generation {
  GenerationRecord record;
  Eigen::MatrixXd candidates;
  problem::BatchEvaluation evaluation;
  neuroaction::proto::AlgorithmState state;
  int64_t first_candidate = 0;

  GenerationReport Report() const {
    return GenerationReport{.record = record,
                            .population_decisions = candidates,
                            .population_objectives = evaluation.objectives,
                            .algorithm_state = state,
                            .first_candidate = first_candidate,
                            .candidates = candidates,
                            .evaluation = evaluation};
  }
};

// Generation g of a run with population 3: objectives that only survive a
// bit-exact round trip, and an algorithm state with a map (whose bytes
// depend on serialisation order unless it is deterministic).
Generation MakeGeneration(const ExperimentSettings& settings, int64_t g, std::vector<std::string> evaluated_by = {},
                          bool episodes = false) {
  Generation generation;
  generation.record.generation = g;
  generation.record.evaluations = 3 * g;
  generation.record.hypervolume = 1.0 / 3.0 * static_cast<double>(g);
  generation.record.front_size = static_cast<int>(g);
  generation.record.seconds = 0.1 * static_cast<double>(g);
  generation.record.episode_seeds = problem::TrainingSeeds(settings.seed, g, settings.episodes_per_evaluation);
  generation.first_candidate = 3 * (g - 1);
  generation.candidates = Eigen::MatrixXd::Constant(3, policy::ParameterCount(settings.problem.architecture),
                                                    0.25 * static_cast<double>(g));
  generation.evaluation.objectives.resize(3, 3);
  generation.evaluation.objectives << -1.0 / 7.0, 4.9e-324, 1.0,               //
      -std::numeric_limits<double>::max(), 0.1 * static_cast<double>(g), 0.0,  //
      -2.0 / 3.0, -0.0, 0.5;
  generation.evaluation.evaluated_by = std::move(evaluated_by);
  if (episodes) {
    for (int i = 0; i < 3; ++i) {
      std::vector<problem::EpisodeOutcome> row;
      for (size_t j = 0; j < generation.record.episode_seeds.size(); ++j) {
        problem::EpisodeOutcome e;
        e.seed = generation.record.episode_seeds[j];
        e.steps = 40 - i;
        e.high_speed = 1.0 / (3.0 + static_cast<double>(i));
        e.right_lane = 0.7;
        e.collision = i == 1 ? 1.0 : 0.0;
        e.on_road = 39.0;
        e.reward = 17.0 / 9.0;
        e.lane_changes = i + 2;
        e.crashed = i == 1;
        e.truncated = i != 1;
        row.push_back(e);
      }
      generation.evaluation.episodes.push_back(std::move(row));
    }
  }
  generation.state.set_algorithm("nsga2");
  generation.state.set_generation(g);
  generation.state.set_evaluations(3 * g);
  generation.state.set_rng_state("12345 678");
  for (const char* name : {"b", "a", "c"}) (*generation.state.mutable_reals())[name] = static_cast<double>(g);
  return generation;
}

class SqliteRunStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / absl::StrCat("neuroaction_run_store_", info->name(), "_", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / kRunStoreFileName).string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<SqliteRunStore> Create(bool episodes = false) {
    absl::StatusOr<std::unique_ptr<SqliteRunStore>> store =
        SqliteRunStore::Create(path_, settings_, RunStoreOptions{.record_episodes = episodes});
    EXPECT_TRUE(store.ok()) << store.status();
    return store.ok() ? *std::move(store) : nullptr;
  }

  // The rows of `sql`, each column as text (NULL as "NULL"), as sqlite3 shows them.
  std::vector<std::vector<std::string>> Query(const std::string& sql, int columns) {
    std::unique_ptr<SqliteDatabase> db = SqliteDatabase::Open(path_, SqliteDatabase::Mode::kReadOnly).value();
    SqliteStatement statement = db->Prepare(sql, "test query").value();
    std::vector<std::vector<std::string>> rows;
    while (statement.Step().value()) {
      std::vector<std::string> row;
      for (int c = 0; c < columns; ++c) row.push_back(statement.IsNull(c) ? "NULL" : statement.Text(c));
      rows.push_back(std::move(row));
    }
    return rows;
  }
  int64_t Count(const std::string& table) { return std::stoll(Query("SELECT COUNT(*) FROM " + table, 1)[0][0]); }

  // Runs statements on a second connection (what a user's sqlite3 would do).
  void Execute(const std::string& sql) {
    std::unique_ptr<SqliteDatabase> db = SqliteDatabase::Open(path_, SqliteDatabase::Mode::kReadWrite).value();
    ASSERT_TRUE(db->Execute(sql, "test statement").ok());
  }

  fs::path dir_;
  std::string path_;
  ExperimentSettings settings_ = Settings();
};

TEST_F(SqliteRunStoreTest, CreateRecordsTheExperimentAndRefusesToOverwriteARun) {
  std::unique_ptr<SqliteRunStore> store = Create();
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(store->committed_generation(), 0);
  EXPECT_FALSE(store->LoadCheckpoint().value().has_value());
  EXPECT_EQ(Query("SELECT algorithm, seed, episodes_per_evaluation, records_episodes, state, population FROM run", 6),
            (std::vector<std::vector<std::string>>{{"nsga2", "18446744073709551615", "2", "0", "created", "NULL"}}));
  EXPECT_EQ(Query("PRAGMA journal_mode", 1)[0][0], "wal");

  const absl::Status again = SqliteRunStore::Create(path_, settings_, {}).status();
  EXPECT_EQ(again.code(), absl::StatusCode::kAlreadyExists);
  EXPECT_EQ(std::string(again.message()), absl::StrCat(path_, " exists already"));
  EXPECT_EQ(Count("run"), 1);  // the refused Create left the store alone
}

TEST_F(SqliteRunStoreTest, OpenGivesBackTheExperimentItWasCreatedFor) {
  ASSERT_NE(Create(/*episodes=*/true), nullptr);
  std::unique_ptr<SqliteRunStore> opened = SqliteRunStore::Open(path_).value();
  EXPECT_EQ(ResolvedConfigJson(opened->settings()).value(), ResolvedConfigJson(settings_).value());
  EXPECT_EQ(opened->settings().seed, kSeed);
  EXPECT_TRUE(opened->records_episodes());
  EXPECT_EQ(opened->committed_generation(), 0);
}

TEST_F(SqliteRunStoreTest, OpenRefusesWhatIsNotARunStoreOfThisVersion) {
  const absl::Status missing = SqliteRunStore::Open(path_).status();
  EXPECT_EQ(missing.code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(std::string(missing.message()), absl::StrCat(path_, " does not exist"));

  std::ofstream(path_) << "generation,evaluations\n1,50\n";
  const absl::Status text = SqliteRunStore::Open(path_).status();
  EXPECT_EQ(text.code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(text.message().find("file is not a database"), absl::string_view::npos) << text;
  fs::remove(path_);

  ASSERT_TRUE(SqliteDatabase::Open(path_, SqliteDatabase::Mode::kCreate)
                  .value()
                  ->Execute("CREATE TABLE t (x); PRAGMA application_id = 7", "test")
                  .ok());
  const absl::Status foreign = SqliteRunStore::Open(path_).status();
  EXPECT_EQ(foreign.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(std::string(foreign.message()),
            absl::StrCat(path_, ": not a NeuroAction run store (application_id 7, expected 1312911987)"));
  fs::remove(path_);

  ASSERT_NE(Create(), nullptr);
  Execute("PRAGMA user_version = 4");
  const absl::Status newer = SqliteRunStore::Open(path_).status();
  EXPECT_EQ(newer.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(std::string(newer.message()),
            absl::StrCat(path_, ": run store schema version 4, this coordinator reads version 3"));
}

// A run is continued only on the problem it started on: the store keeps the
// problem's content hash, and a config this build resolves to another
// problem (changed defaults, another reading of a key) is refused.
TEST_F(SqliteRunStoreTest, OpenRefusesARunWhoseConfigNowResolvesToAnotherProblem) {
  ASSERT_NE(Create(), nullptr);
  EXPECT_EQ(Query("SELECT problem_hash FROM run", 1)[0][0], problem::ProblemSpecHash(settings_.problem));
  Execute("UPDATE run SET problem_hash = 'fnv1a64:0000000000000000'");
  const absl::Status changed = SqliteRunStore::Open(path_).status();
  EXPECT_EQ(changed.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(std::string(changed.message()),
            absl::StrCat(path_, ": the run was started on problem fnv1a64:0000000000000000 but this coordinator reads "
                                "its config as problem ",
                         problem::ProblemSpecHash(settings_.problem),
                         ": continue it with the NeuroAction version that started it"));
}

TEST_F(SqliteRunStoreTest, StartRecordsThePopulationAndThePlannedGenerations) {
  std::unique_ptr<SqliteRunStore> store = Create();
  ASSERT_TRUE(store->Start(RunStart{.algorithm = "nsga2", .population = 3, .planned_generations = 4}).ok());
  EXPECT_EQ(Query("SELECT population, planned_generations, state FROM run", 3),
            (std::vector<std::vector<std::string>>{{"3", "4", "running"}}));
}

TEST_F(SqliteRunStoreTest, CommitGenerationRecordsEveryEvaluationBitForBit) {
  std::unique_ptr<SqliteRunStore> store = Create();
  const Generation first = MakeGeneration(settings_, 1, {"10.0.0.1:50051", "10.0.0.2:50051", "10.0.0.1:50051"});
  const Generation second = MakeGeneration(settings_, 2);  // evaluated in process: no worker
  ASSERT_TRUE(store->CommitGeneration(first.Report()).ok());
  ASSERT_TRUE(store->CommitGeneration(second.Report()).ok());
  EXPECT_EQ(store->committed_generation(), 2);

  EXPECT_EQ(Query("SELECT e.candidate, e.generation, w.address FROM evaluations e LEFT JOIN workers w "
                  "ON w.id = e.worker ORDER BY candidate",
                  3),
            (std::vector<std::vector<std::string>>{{"0", "1", "10.0.0.1:50051"},
                                                   {"1", "1", "10.0.0.2:50051"},
                                                   {"2", "1", "10.0.0.1:50051"},
                                                   {"3", "2", "NULL"},
                                                   {"4", "2", "NULL"},
                                                   {"5", "2", "NULL"}}));
  EXPECT_EQ(Count("workers"), 2);
  EXPECT_EQ(Count("episodes"), 0);  // not asked for
  EXPECT_EQ(Query("SELECT generation, evaluations, front_size, episode_seeds FROM generations", 4),
            (std::vector<std::vector<std::string>>{{"1", "3", "1", absl::StrJoin(first.record.episode_seeds, " ")},
                                                   {"2", "6", "2", absl::StrJoin(second.record.episode_seeds, " ")}}));

  // The objectives come back as the very doubles that went in (-0.0 as 0.0:
  // SQLite stores integral REALs as integers).
  std::unique_ptr<SqliteDatabase> db = SqliteDatabase::Open(path_, SqliteDatabase::Mode::kReadOnly).value();
  SqliteStatement objectives =
      db->Prepare("SELECT speed, right_lane, collision FROM evaluations ORDER BY candidate", "test").value();
  for (const Generation* generation : {&first, &second}) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(objectives.Step().value());
      for (int k = 0; k < 3; ++k) {
        const double stored = objectives.Double(k);
        const double given = generation->evaluation.objectives(i, k);
        EXPECT_EQ(stored, given) << "candidate " << i << " objective " << k;
      }
    }
  }
}

TEST_F(SqliteRunStoreTest, CommitGenerationRecordsEpisodesWhenAsked) {
  std::unique_ptr<SqliteRunStore> store = Create(/*episodes=*/true);
  const Generation first = MakeGeneration(settings_, 1, {}, /*episodes=*/true);
  ASSERT_TRUE(store->CommitGeneration(first.Report()).ok());
  ASSERT_EQ(Count("episodes"), 6);  // 3 candidates x 2 episodes
  EXPECT_EQ(Query("SELECT candidate, episode, seed, steps, collision, lane_changes, crashed, truncated FROM episodes "
                  "WHERE candidate = 1 ORDER BY episode",
                  8),
            (std::vector<std::vector<std::string>>{
                {"1", "0", std::to_string(first.record.episode_seeds[0]), "39", "1.0", "3", "1", "0"},
                {"1", "1", std::to_string(first.record.episode_seeds[1]), "39", "1.0", "3", "1", "0"}}));

  // A store that records episodes refuses an evaluation without them.
  const absl::Status without = store->CommitGeneration(MakeGeneration(settings_, 2).Report());
  EXPECT_EQ(without.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(without.message(),
            "generation 2: the store records episodes, but the evaluation does not hold 2 episodes for each of its 3 "
            "candidates");
}

TEST_F(SqliteRunStoreTest, CommitGenerationRefusesAnotherGenerationOrADisagreeingReport) {
  std::unique_ptr<SqliteRunStore> store = Create();
  const absl::Status skipped = store->CommitGeneration(MakeGeneration(settings_, 2).Report());
  EXPECT_EQ(skipped.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(skipped.message(), absl::StrCat(path_, " holds generations 1 to 0, cannot commit generation 2"));

  const Generation short_workers = MakeGeneration(settings_, 1, {"10.0.0.1:50051"});
  const absl::Status workers = store->CommitGeneration(short_workers.Report());
  EXPECT_EQ(workers.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(workers.message(), "generation 1: 1 evaluated_by entries for 3 candidates, expected one each or none");

  Generation shifted = MakeGeneration(settings_, 1);
  shifted.first_candidate = 1;
  EXPECT_EQ(store->CommitGeneration(shifted.Report()).message(),
            "generation 1: candidates 1 + 3 do not end at the record's 3 evaluations");

  EXPECT_EQ(Count("generations") + Count("evaluations") + Count("checkpoint"), 0);
  EXPECT_TRUE(store->CommitGeneration(MakeGeneration(settings_, 1).Report()).ok());
}

TEST_F(SqliteRunStoreTest, AGenerationIsCommittedWholeOrNotAtAll) {
  std::unique_ptr<SqliteRunStore> store = Create();
  // The checkpoint is written last; make it fail after everything else went in.
  Execute("CREATE TRIGGER refuse BEFORE INSERT ON checkpoint BEGIN SELECT RAISE(ABORT, 'disk on fire'); END");
  const Generation first = MakeGeneration(settings_, 1, {"10.0.0.1:50051", "10.0.0.1:50051", "10.0.0.3:50051"});
  const absl::Status failed = store->CommitGeneration(first.Report());
  EXPECT_FALSE(failed.ok());
  EXPECT_NE(failed.message().find("recording the checkpoint: disk on fire"), absl::string_view::npos) << failed;
  EXPECT_EQ(store->committed_generation(), 0);
  EXPECT_EQ(Count("generations") + Count("evaluations") + Count("workers") + Count("checkpoint"), 0);

  Execute("DROP TRIGGER refuse");
  ASSERT_TRUE(store->CommitGeneration(first.Report()).ok());
  EXPECT_EQ(Count("workers"), 2);  // the rolled-back worker ids were not kept
  EXPECT_EQ(Query("SELECT COUNT(*) FROM evaluations e JOIN workers w ON w.id = e.worker", 1)[0][0], "3");
}

TEST_F(SqliteRunStoreTest, LoadCheckpointGivesTheLastCommittedGenerationAfterReopening) {
  const Generation first = MakeGeneration(settings_, 1, {"10.0.0.1:50051", "10.0.0.2:50051", "10.0.0.1:50051"});
  const Generation second = MakeGeneration(settings_, 2);
  {
    std::unique_ptr<SqliteRunStore> store = Create();
    ASSERT_TRUE(store->CommitGeneration(first.Report()).ok());
    ASSERT_TRUE(store->CommitGeneration(second.Report()).ok());
  }
  std::unique_ptr<SqliteRunStore> store = SqliteRunStore::Open(path_).value();
  EXPECT_EQ(store->committed_generation(), 2);
  const std::optional<Checkpoint> checkpoint = store->LoadCheckpoint().value();
  ASSERT_TRUE(checkpoint.has_value());
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(checkpoint->algorithm_state, second.state));
  EXPECT_EQ(checkpoint->history, (std::vector<GenerationRecord>{first.record, second.record}));

  // The workers known before reopening keep their ids.
  ASSERT_TRUE(
      store->CommitGeneration(MakeGeneration(settings_, 3, {"10.0.0.2:50051", "", "10.0.0.4:50051"}).Report()).ok());
  EXPECT_EQ(Query("SELECT id, address FROM workers ORDER BY id", 2),
            (std::vector<std::vector<std::string>>{
                {"1", "10.0.0.1:50051"}, {"2", "10.0.0.2:50051"}, {"3", "10.0.0.4:50051"}}));
  EXPECT_EQ(Query("SELECT worker FROM evaluations WHERE generation = 3 ORDER BY candidate", 1),
            (std::vector<std::vector<std::string>>{{"2"}, {"NULL"}, {"3"}}));
}

TEST_F(SqliteRunStoreTest, LoadCheckpointRefusesAHistoryThatDisagreesWithTheCheckpoint) {
  std::unique_ptr<SqliteRunStore> store = Create();
  ASSERT_TRUE(store->CommitGeneration(MakeGeneration(settings_, 1).Report()).ok());
  ASSERT_TRUE(store->CommitGeneration(MakeGeneration(settings_, 2).Report()).ok());
  Execute("DELETE FROM generations WHERE generation = 1");
  const absl::Status gap = store->LoadCheckpoint().status();
  EXPECT_EQ(gap.code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(gap.message(),
            absl::StrCat(path_, ": the checkpoint is after generation 2, the generations table holds 1 generations"));

  Execute("UPDATE checkpoint SET algorithm_state = x'ff'");
  EXPECT_EQ(store->LoadCheckpoint().status().message(),
            absl::StrCat(path_, ": the checkpoint of generation 2 is not a neuroaction.proto.AlgorithmState"));
}

TEST_F(SqliteRunStoreTest, LoadCheckpointTakesTheRunsEvaluationsFromTheHistory) {
  std::unique_ptr<SqliteRunStore> store = Create();
  ASSERT_TRUE(store->CommitGeneration(MakeGeneration(settings_, 1).Report()).ok());
  ASSERT_TRUE(store->CommitGeneration(MakeGeneration(settings_, 2).Report()).ok());
  Execute("UPDATE checkpoint SET evaluations = 7");
  EXPECT_EQ(store->LoadCheckpoint().status().message(),
            absl::StrCat(path_, ": the checkpoint row says 7 evaluations, the generations table 6 after generation 2"));
  // With noise handling the run counts its re-evaluations, the algorithm
  // state only the candidates told to the algorithm.
  Execute("UPDATE checkpoint SET evaluations = 9; UPDATE generations SET evaluations = 9 WHERE generation = 2");
  const std::optional<Checkpoint> checkpoint = store->LoadCheckpoint().value();
  ASSERT_TRUE(checkpoint.has_value());
  EXPECT_EQ(checkpoint->history.back().evaluations, 9);
  EXPECT_EQ(checkpoint->algorithm_state.evaluations(), 6);
}

TEST_F(SqliteRunStoreTest, FinishRecordsHowTheRunEnded) {
  std::unique_ptr<SqliteRunStore> store = Create();
  ASSERT_TRUE(store
                  ->Finish(RunEnd{
                      .status = absl::UnavailableError("no live worker for 600 s"), .generations = 3, .evaluations = 9})
                  .ok());
  EXPECT_EQ(Query("SELECT state, message, hv_train FROM run", 3),
            (std::vector<std::vector<std::string>>{{"failed", "UNAVAILABLE: no live worker for 600 s", "NULL"}}));

  // Resumed and finished after all.
  ASSERT_TRUE(store
                  ->Finish(RunEnd{.status = absl::OkStatus(),
                                  .generations = 4,
                                  .evaluations = 12,
                                  .front_size = 2,
                                  .hv_train = 0.5,
                                  .hv_test = 0.25})
                  .ok());
  EXPECT_EQ(Query("SELECT state, message, front_size, hv_train, hv_test FROM run", 5),
            (std::vector<std::vector<std::string>>{{"finished", "NULL", "2", "0.5", "0.25"}}));
}

}  // namespace
}  // namespace neuroaction::coordinator
