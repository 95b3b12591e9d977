// The run store in one SQLite file, DIR/run.sqlite, in every mode (embedded
// and distributed). Its schema is a contract for users who query a run with
// `sqlite3`: see docs/run-store.md. One transaction per generation;
// write-ahead logging with synchronous=FULL, so that readers (sqlite3 on a
// live run) never block a commit and a committed generation survives a
// killed process and a power cut alike.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/run_store.h"
#include "coordinator/sqlite_database.h"

namespace neuroaction::coordinator {

inline constexpr char kRunStoreFileName[] = "run.sqlite";

struct RunStoreOptions {
  // Record every evaluation's per-episode outcomes (table episodes).
  bool record_episodes = false;
};

class SqliteRunStore final : public RunStore {
 public:
  // PRAGMA user_version of the schema this code writes and reads.
  // 2: episodes.lane_changes.
  static constexpr int kSchemaVersion = 3;
  // PRAGMA application_id of every run store ("NArs").
  static constexpr int kApplicationId = 0x4e417273;

  // A new store at `path` for `settings`. AlreadyExists when `path` exists
  // (a run is resumed with Open, never overwritten).
  static absl::StatusOr<std::unique_ptr<SqliteRunStore>> Create(const std::string& path,
                                                                const ExperimentSettings& settings,
                                                                const RunStoreOptions& options);
  // An existing store. NotFound when `path` does not exist;
  // FailedPrecondition for a database that is not a run store of
  // kSchemaVersion; DataLoss for a file that is not a database.
  static absl::StatusOr<std::unique_ptr<SqliteRunStore>> Open(const std::string& path);

  const std::string& path() const { return database_->path(); }

  const ExperimentSettings& settings() const override { return settings_; }
  bool records_episodes() const override { return records_episodes_; }
  int64_t committed_generation() const override { return committed_generation_; }

  absl::Status Start(const RunStart& start) override;
  absl::Status CommitGeneration(const GenerationReport& report) override;
  absl::StatusOr<std::optional<Checkpoint>> LoadCheckpoint() override;
  absl::Status Finish(const RunEnd& outcome) override;

 private:
  SqliteRunStore(std::unique_ptr<SqliteDatabase> database, ExperimentSettings settings, bool records_episodes)
      : database_(std::move(database)), settings_(std::move(settings)), records_episodes_(records_episodes) {}

  absl::Status CheckReport(const GenerationReport& report) const;
  absl::Status InsertGeneration(const GenerationReport& report, const std::string& state,
                                std::map<std::string, int64_t>& new_workers);
  // The workers-table id of `address`, inserting it when new (recorded in
  // `new_workers` until the transaction commits).
  absl::StatusOr<int64_t> WorkerId(const std::string& address, std::map<std::string, int64_t>& new_workers);

  std::unique_ptr<SqliteDatabase> database_;
  ExperimentSettings settings_;
  bool records_episodes_ = false;
  int64_t committed_generation_ = 0;
  std::map<std::string, int64_t> workers_;  // address -> id, as committed
};

}  // namespace neuroaction::coordinator
