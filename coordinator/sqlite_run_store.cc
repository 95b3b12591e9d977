#include "coordinator/sqlite_run_store.h"

#include <filesystem>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec_hash.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"

namespace neuroaction::coordinator {
namespace {

// The schema (docs/run-store.md explains every column). The objective
// columns of evaluations are named after problem::kObjectiveNames.
std::string SchemaSql() {
  std::string objectives;
  for (std::string_view name : problem::kObjectiveNames) {
    absl::StrAppend(&objectives, std::string(name), " REAL NOT NULL, ");
  }
  return absl::StrCat(
      "CREATE TABLE run ("
      " id INTEGER PRIMARY KEY CHECK (id = 1),"
      " config TEXT NOT NULL,"
      " problem_hash TEXT NOT NULL,"
      " algorithm TEXT NOT NULL,"
      " seed TEXT NOT NULL,"
      " episodes_per_evaluation INTEGER NOT NULL,"
      " records_episodes INTEGER NOT NULL,"
      " population INTEGER,"
      " planned_generations INTEGER,"
      " state TEXT NOT NULL,"
      " message TEXT,"
      " front_size INTEGER,"
      " hv_train REAL,"
      " hv_test REAL,"
      " created_at TEXT NOT NULL,"
      " updated_at TEXT NOT NULL);"
      "CREATE TABLE checkpoint ("
      " id INTEGER PRIMARY KEY CHECK (id = 1),"
      " generation INTEGER NOT NULL,"
      " evaluations INTEGER NOT NULL,"
      " algorithm_state BLOB NOT NULL);"
      "CREATE TABLE generations ("
      " generation INTEGER PRIMARY KEY,"
      " evaluations INTEGER NOT NULL,"
      " hypervolume REAL NOT NULL,"
      " front_size INTEGER NOT NULL,"
      " seconds REAL NOT NULL,"
      " episode_seeds TEXT NOT NULL);"
      "CREATE TABLE workers ("
      " id INTEGER PRIMARY KEY,"
      " address TEXT NOT NULL UNIQUE);"
      "CREATE TABLE evaluations ("
      " candidate INTEGER PRIMARY KEY,"
      " generation INTEGER NOT NULL, ",
      objectives,
      " worker INTEGER REFERENCES workers (id));"
      "CREATE TABLE episodes ("
      " candidate INTEGER NOT NULL,"
      " episode INTEGER NOT NULL,"
      " seed INTEGER NOT NULL,"
      " steps INTEGER NOT NULL,"
      " high_speed REAL NOT NULL,"
      " right_lane REAL NOT NULL,"
      " collision REAL NOT NULL,"
      " on_road REAL NOT NULL,"
      " reward REAL NOT NULL,"
      " lane_changes INTEGER NOT NULL,"
      " crashed INTEGER NOT NULL,"
      " truncated INTEGER NOT NULL,"
      " PRIMARY KEY (candidate, episode)) WITHOUT ROWID;");
}

constexpr char kNow[] = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

// Byte-for-byte the same for the same state (protobuf maps otherwise
// serialise in an unspecified order), so equal runs store equal BLOBs.
absl::StatusOr<std::string> SerializeDeterministically(const neuroaction::proto::AlgorithmState& state) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    if (!state.SerializeToCodedStream(&coded)) {
      return absl::InternalError(absl::StrCat("cannot serialise the ", state.algorithm(), " state"));
    }
  }
  return bytes;
}

// The connection settings of every store: WAL (readers never block the
// commit, a commit is one sequential append) and synchronous=FULL (the WAL
// is synced at every commit, so a committed generation survives a power
// cut, at one fsync per generation; SQLite keeps run.sqlite whole itself, so
// it is not written through io::WriteFile). A live reader (a user's sqlite3, a
// test polling the store) can hold the lock briefly; wait for it instead of
// failing. The wait is set first: switching to WAL needs the exclusive lock,
// and a reader that opened the new file a moment earlier holds a shared one.
absl::Status Configure(SqliteDatabase& database) {
  if (absl::Status s = database.Execute("PRAGMA busy_timeout = 10000", "configuring the connection"); !s.ok()) {
    return s;
  }
  absl::StatusOr<SqliteStatement> journal = database.Prepare("PRAGMA journal_mode = WAL", "enabling WAL");
  if (!journal.ok()) return journal.status();
  absl::StatusOr<bool> row = journal->Step();
  if (!row.ok()) return row.status();
  if (!*row || journal->Text(0) != "wal") {
    return absl::FailedPreconditionError(
        absl::StrCat(database.path(), ": cannot use write-ahead logging (journal mode ",
                     *row ? journal->Text(0) : "unknown", "); is it on a file system without shared memory?"));
  }
  return database.Execute("PRAGMA synchronous = FULL", "configuring the connection");
}

absl::StatusOr<int64_t> QueryInt(SqliteDatabase& database, absl::string_view sql, absl::string_view what) {
  absl::StatusOr<SqliteStatement> statement = database.Prepare(sql, what);
  if (!statement.ok()) return statement.status();
  absl::StatusOr<bool> row = statement->Step();
  if (!row.ok()) return row.status();
  if (!*row) return absl::InternalError(absl::StrCat(database.path(), ": ", what, ": no result"));
  return statement->Int(0);
}

absl::StatusOr<std::vector<uint64_t>> ParseSeeds(const std::string& text, int64_t generation, const std::string& path) {
  std::vector<uint64_t> seeds;
  for (absl::string_view field : absl::StrSplit(text, ' ', absl::SkipEmpty())) {
    uint64_t seed = 0;
    if (!absl::SimpleAtoi(field, &seed)) {
      return absl::DataLossError(absl::StrCat(path, ": generation ", generation, " has episode seed '", field,
                                              "', expected an unsigned integer"));
    }
    seeds.push_back(seed);
  }
  return seeds;
}

// Binds values to parameters 1, 2, ... of `statement` and runs it.
class Row {
 public:
  explicit Row(SqliteStatement& statement) : statement_(statement) {}
  Row& Int(int64_t value) { return Add(statement_.BindInt(++index_, value)); }
  Row& Double(double value) { return Add(statement_.BindDouble(++index_, value)); }
  Row& Text(absl::string_view value) { return Add(statement_.BindText(++index_, value)); }
  Row& Blob(absl::string_view value) { return Add(statement_.BindBlob(++index_, value)); }
  Row& Null() { return Add(statement_.BindNull(++index_)); }
  absl::Status Run() { return status_.ok() ? statement_.Run() : status_; }

 private:
  Row& Add(absl::Status status) {
    if (status_.ok()) status_ = std::move(status);
    return *this;
  }
  SqliteStatement& statement_;
  int index_ = 0;
  absl::Status status_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<SqliteRunStore>> SqliteRunStore::Create(const std::string& path,
                                                                       const ExperimentSettings& settings,
                                                                       const RunStoreOptions& options) {
  absl::StatusOr<std::unique_ptr<SqliteDatabase>> database = SqliteDatabase::Open(path, SqliteDatabase::Mode::kCreate);
  if (!database.ok()) return database.status();
  absl::StatusOr<nlohmann::json> resolved = ResolvedConfigJson(settings);
  if (!resolved.ok()) return resolved.status();
  const std::string config = resolved->dump();
  absl::Status status = Configure(**database);
  if (status.ok()) {
    status = (*database)->Transaction("creating the run store", [&]() -> absl::Status {
      if (absl::Status s = (*database)->Execute(absl::StrCat(SchemaSql(), "PRAGMA application_id = ", kApplicationId,
                                                             "; PRAGMA user_version = ", kSchemaVersion, ";"),
                                                "creating the schema");
          !s.ok()) {
        return s;
      }
      absl::StatusOr<SqliteStatement> insert = (*database)->Prepare(
          absl::StrCat(
              "INSERT INTO run (id, config, problem_hash, algorithm, seed, episodes_per_evaluation, records_episodes, "
              "state, created_at, updated_at) VALUES (1, ?, ?, ?, ?, ?, ?, 'created', ",
              kNow, ", ", kNow, ")"),
          "recording the experiment");
      if (!insert.ok()) return insert.status();
      return Row(*insert)
          .Text(config)
          .Text(problem::ProblemSpecHash(settings.problem))
          .Text(settings.algorithm)
          .Text(absl::StrCat(settings.seed))
          .Int(settings.episodes_per_evaluation)
          .Int(options.record_episodes ? 1 : 0)
          .Run();
    });
  }
  if (!status.ok()) {
    // Leave no half-made store behind: a retry would find it and refuse.
    database->reset();
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::error_code ignored;  // what remains is reported by the next Create
      std::filesystem::remove(path + suffix, ignored);
    }
    return status;
  }
  return std::unique_ptr<SqliteRunStore>(new SqliteRunStore(*std::move(database), settings, options.record_episodes));
}

absl::StatusOr<std::unique_ptr<SqliteRunStore>> SqliteRunStore::Open(const std::string& path) {
  absl::StatusOr<std::unique_ptr<SqliteDatabase>> database =
      SqliteDatabase::Open(path, SqliteDatabase::Mode::kReadWrite);
  if (!database.ok()) return database.status();
  SqliteDatabase& db = **database;
  absl::StatusOr<int64_t> application = QueryInt(db, "PRAGMA application_id", "reading the application id");
  if (!application.ok()) return application.status();
  if (*application != kApplicationId) {
    return absl::FailedPreconditionError(absl::StrCat(path, ": not a NeuroAction run store (application_id ",
                                                      *application, ", expected ", kApplicationId, ")"));
  }
  absl::StatusOr<int64_t> version = QueryInt(db, "PRAGMA user_version", "reading the schema version");
  if (!version.ok()) return version.status();
  if (*version != kSchemaVersion) {
    return absl::FailedPreconditionError(absl::StrCat(path, ": run store schema version ", *version,
                                                      ", this coordinator reads version ", kSchemaVersion));
  }
  if (absl::Status s = Configure(db); !s.ok()) return s;

  absl::StatusOr<SqliteStatement> run =
      db.Prepare("SELECT config, records_episodes, problem_hash FROM run WHERE id = 1", "reading the experiment");
  if (!run.ok()) return run.status();
  absl::StatusOr<bool> row = run->Step();
  if (!row.ok()) return row.status();
  if (!*row) return absl::DataLossError(absl::StrCat(path, ": the run table is empty"));
  absl::StatusOr<neuroaction::proto::ExperimentConfig> config =
      ParseExperimentConfig(run->Text(0), absl::StrCat(path, " (run.config)"));
  if (!config.ok()) return absl::DataLossError(config.status().message());
  absl::StatusOr<ExperimentSettings> settings = ResolveExperimentConfig(*config);
  if (!settings.ok()) {
    return absl::DataLossError(absl::StrCat(path, " (run.config): ", settings.status().message()));
  }
  const bool records_episodes = run->Int(1) != 0;
  // The config is resolved again by this build; if its defaults or its
  // reading of a key changed since the run started, continuing would mix two
  // problems in one run.
  const std::string recorded_problem = run->Text(2);
  if (const std::string resolved_problem = problem::ProblemSpecHash(settings->problem);
      resolved_problem != recorded_problem) {
    return absl::FailedPreconditionError(absl::StrCat(
        path, ": the run was started on problem ", recorded_problem, " but this coordinator reads its config as problem ",
        resolved_problem, ": continue it with the NeuroAction version that started it"));
  }

  std::unique_ptr<SqliteRunStore> store(
      new SqliteRunStore(*std::move(database), *std::move(settings), records_episodes));
  absl::StatusOr<int64_t> committed = QueryInt(*store->database_, "SELECT COALESCE(MAX(generation), 0) FROM checkpoint",
                                               "reading the last committed generation");
  if (!committed.ok()) return committed.status();
  store->committed_generation_ = *committed;
  absl::StatusOr<SqliteStatement> workers =
      store->database_->Prepare("SELECT id, address FROM workers", "reading the workers");
  if (!workers.ok()) return workers.status();
  while (true) {
    absl::StatusOr<bool> worker = workers->Step();
    if (!worker.ok()) return worker.status();
    if (!*worker) break;
    store->workers_[workers->Text(1)] = workers->Int(0);
  }
  return store;
}

absl::Status SqliteRunStore::Start(const RunStart& start) {
  absl::StatusOr<SqliteStatement> update = database_->Prepare(
      absl::StrCat("UPDATE run SET population = ?, planned_generations = ?, state = 'running', message = NULL, "
                   "updated_at = ",
                   kNow, " WHERE id = 1"),
      "recording the start of the run");
  if (!update.ok()) return update.status();
  return Row(*update).Int(start.population).Int(start.planned_generations).Run();
}

absl::Status SqliteRunStore::CheckReport(const GenerationReport& report) const {
  const int64_t generation = report.record.generation;
  if (generation != committed_generation_ + 1) {
    return absl::FailedPreconditionError(absl::StrCat(path(), " holds generations 1 to ", committed_generation_,
                                                      ", cannot commit generation ", generation));
  }
  const problem::BatchEvaluation& evaluation = report.evaluation;
  const Eigen::Index rows = report.candidates.rows();
  if (evaluation.objectives.rows() != rows || evaluation.objectives.cols() != problem::kObjectiveCount) {
    return absl::InvalidArgumentError(absl::StrCat("generation ", generation, ": ", evaluation.objectives.rows(), " x ",
                                                   evaluation.objectives.cols(), " objectives for ", rows,
                                                   " candidates, expected ", rows, " x ", problem::kObjectiveCount));
  }
  if (report.first_candidate + rows != report.record.evaluations) {
    return absl::InvalidArgumentError(absl::StrCat("generation ", generation, ": candidates ", report.first_candidate,
                                                   " + ", rows, " do not end at the record's ",
                                                   report.record.evaluations, " evaluations"));
  }
  if (!evaluation.evaluated_by.empty() && static_cast<Eigen::Index>(evaluation.evaluated_by.size()) != rows) {
    return absl::InvalidArgumentError(absl::StrCat("generation ", generation, ": ", evaluation.evaluated_by.size(),
                                                   " evaluated_by entries for ", rows,
                                                   " candidates, expected one each or none"));
  }
  if (records_episodes_) {
    bool complete = static_cast<Eigen::Index>(evaluation.episodes.size()) == rows;
    for (size_t i = 0; complete && i < evaluation.episodes.size(); ++i) {
      complete = evaluation.episodes[i].size() == report.record.episode_seeds.size();
    }
    if (!complete) {
      return absl::FailedPreconditionError(
          absl::StrCat("generation ", generation, ": the store records episodes, but the evaluation does not hold ",
                       report.record.episode_seeds.size(), " episodes for each of its ", rows, " candidates"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<int64_t> SqliteRunStore::WorkerId(const std::string& address,
                                                 std::map<std::string, int64_t>& new_workers) {
  for (const std::map<std::string, int64_t>* known : {&workers_, &new_workers}) {
    if (auto it = known->find(address); it != known->end()) return it->second;
  }
  absl::StatusOr<SqliteStatement> insert =
      database_->Prepare("INSERT INTO workers (address) VALUES (?) RETURNING id", "recording a worker");
  if (!insert.ok()) return insert.status();
  if (absl::Status s = insert->BindText(1, address); !s.ok()) return s;
  absl::StatusOr<bool> row = insert->Step();
  if (!row.ok()) return row.status();
  if (!*row) return absl::InternalError(absl::StrCat(path(), ": recording worker ", address, " returned no id"));
  const int64_t id = insert->Int(0);
  if (absl::StatusOr<bool> done = insert->Step(); !done.ok()) return done.status();
  new_workers[address] = id;
  return id;
}

absl::Status SqliteRunStore::InsertGeneration(const GenerationReport& report, const std::string& state,
                                              std::map<std::string, int64_t>& new_workers) {
  const GenerationRecord& record = report.record;
  absl::StatusOr<SqliteStatement> generation = database_->Prepare(
      "INSERT INTO generations (generation, evaluations, hypervolume, front_size, seconds, episode_seeds) "
      "VALUES (?, ?, ?, ?, ?, ?)",
      "recording the generation");
  if (!generation.ok()) return generation.status();
  if (absl::Status s = Row(*generation)
                           .Int(record.generation)
                           .Int(record.evaluations)
                           .Double(record.hypervolume)
                           .Int(record.front_size)
                           .Double(record.seconds)
                           .Text(absl::StrJoin(record.episode_seeds, " "))
                           .Run();
      !s.ok()) {
    return s;
  }

  std::string columns;
  for (std::string_view name : problem::kObjectiveNames) absl::StrAppend(&columns, std::string(name), ", ");
  absl::StatusOr<SqliteStatement> evaluation = database_->Prepare(
      absl::StrCat("INSERT INTO evaluations (candidate, generation, ", columns, "worker) VALUES (?, ?, ?, ?, ?, ?)"),
      "recording an evaluation");
  if (!evaluation.ok()) return evaluation.status();
  absl::StatusOr<SqliteStatement> episode = database_->Prepare(
      "INSERT INTO episodes (candidate, episode, seed, steps, high_speed, right_lane, collision, on_road, reward, "
      "lane_changes, crashed, truncated) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      "recording an episode");
  if (!episode.ok()) return episode.status();

  const problem::BatchEvaluation& evaluated = report.evaluation;
  for (Eigen::Index i = 0; i < report.candidates.rows(); ++i) {
    const int64_t candidate = report.first_candidate + i;
    Row row(*evaluation);
    row.Int(candidate).Int(record.generation);
    for (Eigen::Index k = 0; k < evaluated.objectives.cols(); ++k) row.Double(evaluated.objectives(i, k));
    const std::string* worker = evaluated.evaluated_by.empty() ? nullptr : &evaluated.evaluated_by[i];
    if (worker == nullptr || worker->empty()) {
      row.Null();
    } else {
      absl::StatusOr<int64_t> id = WorkerId(*worker, new_workers);
      if (!id.ok()) return id.status();
      row.Int(*id);
    }
    if (absl::Status s = row.Run(); !s.ok()) return s;
    if (!records_episodes_) continue;
    const std::vector<problem::EpisodeOutcome>& outcomes = evaluated.episodes[static_cast<size_t>(i)];
    for (size_t j = 0; j < outcomes.size(); ++j) {
      const problem::EpisodeOutcome& e = outcomes[j];
      if (absl::Status s = Row(*episode)
                               .Int(candidate)
                               .Int(static_cast<int64_t>(j))
                               .Int(static_cast<int64_t>(e.seed))
                               .Int(e.steps)
                               .Double(e.high_speed)
                               .Double(e.right_lane)
                               .Double(e.collision)
                               .Double(e.on_road)
                               .Double(e.reward)
                               .Int(e.lane_changes)
                               .Int(e.crashed ? 1 : 0)
                               .Int(e.truncated ? 1 : 0)
                               .Run();
          !s.ok()) {
        return s;
      }
    }
  }

  absl::StatusOr<SqliteStatement> checkpoint = database_->Prepare(
      "INSERT OR REPLACE INTO checkpoint (id, generation, evaluations, algorithm_state) VALUES (1, ?, ?, ?)",
      "recording the checkpoint");
  if (!checkpoint.ok()) return checkpoint.status();
  if (absl::Status s = Row(*checkpoint).Int(record.generation).Int(record.evaluations).Blob(state).Run(); !s.ok()) {
    return s;
  }
  return database_->Execute(absl::StrCat("UPDATE run SET state = 'running', updated_at = ", kNow, " WHERE id = 1"),
                            "recording the progress");
}

absl::Status SqliteRunStore::CommitGeneration(const GenerationReport& report) {
  if (absl::Status s = CheckReport(report); !s.ok()) return s;
  absl::StatusOr<std::string> state = SerializeDeterministically(report.algorithm_state);
  if (!state.ok()) return state.status();
  std::map<std::string, int64_t> new_workers;
  if (absl::Status s = database_->Transaction(absl::StrCat("committing generation ", report.record.generation),
                                              [&]() { return InsertGeneration(report, *state, new_workers); });
      !s.ok()) {
    return s;
  }
  committed_generation_ = report.record.generation;
  workers_.merge(new_workers);
  return absl::OkStatus();
}

absl::StatusOr<std::optional<Checkpoint>> SqliteRunStore::LoadCheckpoint() {
  absl::StatusOr<SqliteStatement> latest = database_->Prepare(
      "SELECT generation, evaluations, algorithm_state FROM checkpoint WHERE id = 1", "reading the checkpoint");
  if (!latest.ok()) return latest.status();
  absl::StatusOr<bool> found = latest->Step();
  if (!found.ok()) return found.status();
  absl::StatusOr<int64_t> recorded = QueryInt(*database_, "SELECT COUNT(*) FROM generations", "counting generations");
  if (!recorded.ok()) return recorded.status();
  if (!*found) {
    if (*recorded != 0) {
      return absl::DataLossError(absl::StrCat(path(), ": ", *recorded, " generations but no checkpoint"));
    }
    return std::optional<Checkpoint>();
  }
  Checkpoint checkpoint;
  const int64_t generation = latest->Int(0);
  if (!checkpoint.algorithm_state.ParseFromString(latest->Blob(2))) {
    return absl::DataLossError(absl::StrCat(path(), ": the checkpoint of generation ", generation,
                                            " is not a neuroaction.proto.AlgorithmState"));
  }
  // The row's evaluations are the run's (re-evaluations of noise handling
  // included), the state's the candidates told to the algorithm: only the
  // generation is the same for both; the evaluations are checked against
  // the history below.
  if (checkpoint.algorithm_state.generation() != generation) {
    return absl::DataLossError(absl::StrCat(path(), ": the checkpoint row says generation ", generation,
                                            ", its algorithm state ", checkpoint.algorithm_state.generation()));
  }
  const int64_t evaluations = latest->Int(1);

  absl::StatusOr<SqliteStatement> history = database_->Prepare(
      "SELECT generation, evaluations, hypervolume, front_size, seconds, episode_seeds FROM generations "
      "ORDER BY generation",
      "reading the history");
  if (!history.ok()) return history.status();
  while (true) {
    absl::StatusOr<bool> row = history->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    GenerationRecord record;
    record.generation = history->Int(0);
    record.evaluations = history->Int(1);
    record.hypervolume = history->Double(2);
    record.front_size = static_cast<int>(history->Int(3));
    record.seconds = history->Double(4);
    absl::StatusOr<std::vector<uint64_t>> seeds = ParseSeeds(history->Text(5), record.generation, path());
    if (!seeds.ok()) return seeds.status();
    record.episode_seeds = *std::move(seeds);
    checkpoint.history.push_back(std::move(record));
  }
  const int64_t count = static_cast<int64_t>(checkpoint.history.size());
  if (count != generation || (count > 0 && checkpoint.history.back().generation != generation)) {
    return absl::DataLossError(absl::StrCat(path(), ": the checkpoint is after generation ", generation,
                                            ", the generations table holds ", count, " generations"));
  }
  if (count > 0 && checkpoint.history.back().evaluations != evaluations) {
    return absl::DataLossError(absl::StrCat(path(), ": the checkpoint row says ", evaluations,
                                            " evaluations, the generations table ",
                                            checkpoint.history.back().evaluations, " after generation ", generation));
  }
  return std::optional<Checkpoint>(std::move(checkpoint));
}

absl::Status SqliteRunStore::Finish(const RunEnd& outcome) {
  absl::StatusOr<SqliteStatement> update = database_->Prepare(
      absl::StrCat("UPDATE run SET state = ?, message = ?, front_size = ?, hv_train = ?, hv_test = ?, updated_at = ",
                   kNow, " WHERE id = 1"),
      "recording the end of the run");
  if (!update.ok()) return update.status();
  Row row(*update);
  if (outcome.status.ok()) {
    row.Text("finished").Null().Int(outcome.front_size).Double(outcome.hv_train).Double(outcome.hv_test);
  } else {
    row.Text("failed").Text(outcome.status.ToString()).Null().Null().Null();
  }
  return row.Run();
}

}  // namespace neuroaction::coordinator
