// problem::Evaluator on worker processes over gRPC (neuroaction.v1.Worker):
// the distributed mode's drop-in for LocalEvaluator, so the generation loop
// runs unchanged and never sees the network.
//
// Each Evaluate call becomes a BatchScheduler job: workers with a free slot
// (WorkerPool) pull guided batches, every call carries a deadline, a batch
// whose call fails (error, deadline, lost connection, worker dropped) is sent
// to others, and a straggler's batch is duplicated near the end (first answer
// wins); a row with many seeds is cut into chunks of a few episodes. Since
// an evaluation is a pure function of (vector, seeds), the
// result is bit for bit what LocalEvaluator returns, whichever workers
// answered. With no ready worker the call waits, logging why, for
// worker_timeout_seconds at most, then fails (Unavailable) naming every
// worker's last error.
//
// Workers come and go through the WorkerRegistry interface (static list, DNS,
// registration: coordinator/worker_discovery.h, coordinator_service.h). A
// background thread probes new and failed workers (GetInfo: protocol
// version, threads) and drops registered workers whose heartbeats stopped.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "common/service/transport_security.h"
#include "coordinator/batch_scheduler.h"
#include "coordinator/worker_pool.h"
#include "coordinator/worker_registry.h"
#include "proto/v1/coordinator.pb.h"
#include "proto/v1/evaluation.pb.h"
#include "proto/v1/problem.pb.h"

namespace neuroaction::coordinator {

class WorkerClient;

struct RemoteEvaluatorOptions {
  SchedulerOptions scheduler;
  PoolOptions pool;
  // Deadline of one Evaluate call to a worker; a worker that has not
  // answered by then (hung, link down) is marked failed and its batch re-sent.
  double batch_timeout_seconds = 30;
  // Deadline of a GetInfo probe.
  double probe_timeout_seconds = 2;
  // How long an Evaluate call waits while no worker is ready before it fails.
  double worker_timeout_seconds = 60;
  // A row with more episode seeds than this (a front member's test
  // re-evaluation: 100) is sent as chunks of at most this many seeds, each a
  // candidate of its own (coordinator/episode_chunks.h), so the end of the
  // call waits for one short chunk rather than one long row.
  int max_episodes_per_candidate = 10;
  // TLS and token of the channels to workers; default: plaintext, no token.
  service::TransportSecurity security;
};

// Where the time of distributed evaluation goes (for benchmarks).
struct RemoteEvaluatorStats {
  int64_t batches = 0;          // answered calls
  int64_t rows = 0;             // rows in answered calls
  int64_t failed_batches = 0;   // calls that failed and were re-sent
  int64_t duplicate_batches = 0;
  double round_trip_seconds = 0;  // sum over answered calls, coordinator clock
  double worker_seconds = 0;      // sum of the workers' own time per answered call
  double encode_seconds = 0;      // building requests (serialisation is gRPC's, on send)
  double decode_seconds = 0;      // checking and converting answers
};

class RemoteEvaluator final : public problem::Evaluator, public WorkerRegistry {
 public:
  // The spec must pass problem::ValidateProblemSpec.
  static absl::StatusOr<std::unique_ptr<RemoteEvaluator>> Create(const problem::ProblemSpec& spec,
                                                                 const RemoteEvaluatorOptions& options);
  // Cancels every call still in flight and waits for them to end.
  ~RemoteEvaluator() override;
  RemoteEvaluator(const RemoteEvaluator&) = delete;
  RemoteEvaluator& operator=(const RemoteEvaluator&) = delete;

  const problem::ProblemSpec& spec() const override { return spec_; }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override;

  void AddWorker(const std::string& address, WorkerOrigin origin) override;
  void RemoveWorker(const std::string& address, WorkerOrigin origin, const std::string& reason) override;
  bool Heartbeat(const std::string& address) override;
  double heartbeat_interval_seconds() const override { return options_.pool.heartbeat_interval_seconds; }

  // The Evaluate in progress and every later one return Cancelled(reason);
  // their calls in flight are cancelled (the rows are simply not evaluated:
  // the generation loop commits nothing of an unfinished generation).
  void Stop(const std::string& reason);

  // Whether an Evaluate call is waiting for a worker right now.
  bool waiting_for_workers() const;
  std::vector<v1::WorkerStatus> WorkerStatuses() const;
  RemoteEvaluatorStats stats() const;

 private:
  struct Call;
  struct Job;

  RemoteEvaluator(const problem::ProblemSpec& spec, const RemoteEvaluatorOptions& options);

  void MaintenanceLoop();
  void StartProbes(const std::vector<std::string>& addresses);
  void OnProbeDone(const std::string& address, const absl::StatusOr<v1::WorkerInfo>& info);
  // Hands batches to every worker with a free slot (under mu_); the calls
  // are started by StartCalls without the lock.
  std::vector<std::shared_ptr<Call>> Dispatch(Job& job, Clock::time_point now);
  void StartCalls(const Job& job, const std::vector<std::shared_ptr<Call>>& calls);
  void OnCallDone(const std::shared_ptr<Call>& call, const absl::Status& status);
  // Under mu_; their batches go back to the queue, no worker is blamed.
  // Marks the calls `which` selects as cancelled by us (blameless) and cancels them.
  void CancelCallsWhere(const std::function<bool(const Call&)>& which);
  void CancelCalls(uint64_t job_id);  // 0 = every call
  void CancelCallsTo(const std::string& address);
  void CallReleased();  // takes mu_
  std::shared_ptr<WorkerClient> ClientFor(const std::string& address);  // under mu_

  const problem::ProblemSpec spec_;
  const RemoteEvaluatorOptions options_;
  const v1::ProblemSpec spec_proto_;
  const std::string spec_hash_;
  const int64_t dimension_;

  mutable std::mutex mu_;
  std::condition_variable changed_;
  WorkerPool pool_;
  std::map<std::string, std::shared_ptr<WorkerClient>> clients_;
  std::map<std::string, int> max_rows_;  // per worker, halved on RESOURCE_EXHAUSTED
  std::map<uint64_t, std::shared_ptr<Call>> calls_;
  int probes_in_flight_ = 0;
  int live_calls_ = 0;  // Call objects not yet destroyed
  Job* job_ = nullptr;  // the Evaluate in progress
  uint64_t next_job_id_ = 1;
  uint64_t next_call_id_ = 1;
  bool waiting_ = false;
  bool stopping_ = false;
  bool shutting_down_ = false;
  std::string stop_reason_;
  RemoteEvaluatorStats stats_;
  std::thread maintenance_;
};

}  // namespace neuroaction::coordinator
