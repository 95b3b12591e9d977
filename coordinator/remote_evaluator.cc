#include "coordinator/remote_evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/policy/encoding.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec_hash.h"
#include "common/wire/candidate_proto.h"
#include "common/wire/problem_spec_proto.h"
#include "common/wire/request_validation.h"
#include "coordinator/episode_chunks.h"
#include "coordinator/log_text.h"
#include "coordinator/worker_client.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

// How often a waiting Evaluate says again that it is waiting, and after how
// long it says so first.
constexpr double kWaitingLogSeconds = 10;
constexpr double kQuietWaitSeconds = 1;
// The maintenance thread looks at heartbeats at least this often.
constexpr double kMaintenanceSeconds = 0.25;

std::string Describe(const absl::Status& status) {
  return absl::StrCat(absl::StatusCodeToString(status.code()), ": ", status.message());
}

}  // namespace

// One Evaluate call in progress. The scheduler's rows are the job's items:
// the decision rows, or with chunks, the chunks of their seeds.
struct RemoteEvaluator::Job {
  uint64_t id = 0;
  const Eigen::MatrixXd* decisions = nullptr;
  std::span<const uint64_t> seeds;
  std::vector<EpisodeChunk> chunks;  // empty: item i is row i on every seed
  // Asked of the workers: the caller's wish, and always with chunks (the
  // coordinator joins their episodes).
  bool include_episodes = false;
  int episodes_per_item = 0;  // at most
  BatchScheduler scheduler;
  Job(uint64_t id, const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds, bool include_episodes,
      std::vector<EpisodeChunk> chunks, const SchedulerOptions& options)
      : id(id),
        decisions(&decisions),
        seeds(seeds),
        chunks(std::move(chunks)),
        include_episodes(include_episodes || !this->chunks.empty()),
        episodes_per_item(this->chunks.empty() ? static_cast<int>(seeds.size()) : MaxChunkSeeds(this->chunks)),
        scheduler(this->chunks.empty() ? decisions.rows() : static_cast<int64_t>(this->chunks.size()),
                  episodes_per_item, options) {}

  static int MaxChunkSeeds(const std::vector<EpisodeChunk>& chunks) {
    size_t most = 0;
    for (const EpisodeChunk& chunk : chunks) most = std::max(most, chunk.seeds);
    return static_cast<int>(most);
  }

  // Adds item `item` to the request: its row's decision vector, its seeds.
  void AddItem(int64_t item, v1::EvaluateRequest* request) const {
    if (chunks.empty()) {
      wire::AddCandidate(static_cast<uint64_t>(item), *decisions, item, seeds, request);
      return;
    }
    const EpisodeChunk& chunk = chunks[static_cast<size_t>(item)];
    wire::AddCandidate(static_cast<uint64_t>(item), *decisions, chunk.row, seeds.subspan(chunk.first_seed, chunk.seeds),
                       request);
  }
};

// One batch sent to one worker.
struct RemoteEvaluator::Call {
  // Declared first, so destroyed last: once it reports, the call's
  // ClientContext, which holds a reference to the channel, is gone.
  struct Release {
    RemoteEvaluator* owner;
    ~Release() { owner->CallReleased(); }
  };
  explicit Call(RemoteEvaluator* owner) : release{owner} {}
  Release release;

  uint64_t id = 0;
  uint64_t job = 0;
  BatchScheduler::Batch batch;
  std::string address;
  // Owned by clients_. A gRPC channel must never be destroyed on one of
  // gRPC's callback threads (its last reference joins those threads), so the
  // evaluator keeps every channel until all calls are released
  // (live_calls_) and destroys them on its own thread.
  WorkerClient* client = nullptr;
  bool with_problem = false;
  bool cancelled = false;  // by us: blameless
  Clock::time_point sent{};
  EvaluateRpc rpc;
};

absl::StatusOr<std::unique_ptr<RemoteEvaluator>> RemoteEvaluator::Create(const problem::ProblemSpec& spec,
                                                                         const RemoteEvaluatorOptions& options) {
  if (absl::Status status = problem::ValidateProblemSpec(spec); !status.ok()) return status;
  if (!(options.batch_timeout_seconds > 0) || !(options.probe_timeout_seconds > 0) ||
      !(options.worker_timeout_seconds >= 0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "remote evaluator: batch timeout ", options.batch_timeout_seconds, " s, probe timeout ",
        options.probe_timeout_seconds, " s, worker timeout ", options.worker_timeout_seconds,
        " s: expected positive timeouts (the worker timeout may be 0)"));
  }
  if (options.pool.queue_depth < 1 || options.scheduler.max_batch_rows < 1 ||
      !(options.scheduler.guided_factor >= 1) || options.max_episodes_per_candidate < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "remote evaluator: queue depth ", options.pool.queue_depth, ", max batch rows ",
        options.scheduler.max_batch_rows, ", guided factor ", options.scheduler.guided_factor,
        ", max episodes per candidate ", options.max_episodes_per_candidate, ": expected at least 1 each"));
  }
  return std::unique_ptr<RemoteEvaluator>(new RemoteEvaluator(spec, options));
}

RemoteEvaluator::RemoteEvaluator(const problem::ProblemSpec& spec, const RemoteEvaluatorOptions& options)
    : spec_(spec),
      options_(options),
      spec_proto_(wire::ProblemSpecToProto(spec)),
      spec_hash_(problem::ProblemSpecHash(spec)),
      dimension_(policy::ParameterCount(spec.architecture)),
      pool_(options.pool),
      maintenance_([this] { MaintenanceLoop(); }) {}

RemoteEvaluator::~RemoteEvaluator() {
  {
    std::unique_lock lock(mu_);
    shutting_down_ = true;
    stopping_ = true;
    if (stop_reason_.empty()) stop_reason_ = "the remote evaluator is shutting down";
    changed_.notify_all();
  }
  maintenance_.join();
  std::unique_lock lock(mu_);
  CancelCalls(0);
  // Callbacks end by notifying under mu_, so once the counts are zero no
  // callback touches this object any more, and the channels (clients_) are
  // destroyed on this thread.
  changed_.wait(lock, [this] { return calls_.empty() && live_calls_ == 0 && probes_in_flight_ == 0; });
}

void RemoteEvaluator::CallReleased() {
  std::lock_guard lock(mu_);
  --live_calls_;
  changed_.notify_all();
}

void RemoteEvaluator::AddWorker(const std::string& address, WorkerOrigin origin) {
  std::lock_guard lock(mu_);
  if (pool_.Add(address, origin, Clock::now())) changed_.notify_all();
}

void RemoteEvaluator::RemoveWorker(const std::string& address, WorkerOrigin origin, const std::string& reason) {
  std::lock_guard lock(mu_);
  if (!pool_.Remove(address, origin, reason)) return;
  CancelCallsTo(address);
  changed_.notify_all();
}

bool RemoteEvaluator::Heartbeat(const std::string& address) {
  std::lock_guard lock(mu_);
  return pool_.Heartbeat(address, Clock::now());
}

void RemoteEvaluator::Stop(const std::string& reason) {
  std::lock_guard lock(mu_);
  if (stopping_) return;
  stopping_ = true;
  stop_reason_ = reason;
  CancelCalls(0);
  changed_.notify_all();
}

bool RemoteEvaluator::waiting_for_workers() const {
  std::lock_guard lock(mu_);
  return waiting_;
}

std::vector<v1::WorkerStatus> RemoteEvaluator::WorkerStatuses() const {
  std::lock_guard lock(mu_);
  return pool_.Status(Clock::now());
}

RemoteEvaluatorStats RemoteEvaluator::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

std::shared_ptr<WorkerClient> RemoteEvaluator::ClientFor(const std::string& address) {
  std::shared_ptr<WorkerClient>& client = clients_[address];
  if (!client) client = std::make_shared<WorkerClient>(address, options_.security);
  return client;
}

void RemoteEvaluator::CancelCallsWhere(const std::function<bool(const Call&)>& which) {
  for (auto& [id, call] : calls_) {
    if (!which(*call)) continue;
    call->cancelled = true;
    call->rpc.Cancel();
  }
}

void RemoteEvaluator::CancelCalls(uint64_t job_id) {
  CancelCallsWhere([job_id](const Call& call) { return job_id == 0 || call.job == job_id; });
}

void RemoteEvaluator::CancelCallsTo(const std::string& address) {
  CancelCallsWhere([&address](const Call& call) { return call.address == address; });
}

void RemoteEvaluator::MaintenanceLoop() {
  std::unique_lock lock(mu_);
  while (!shutting_down_) {
    const Clock::time_point now = Clock::now();
    for (const std::string& address : pool_.ExpireHeartbeats(now)) {
      CancelCallsTo(address);
      changed_.notify_all();
    }
    std::vector<std::string> probes = pool_.TakeProbes(now);
    if (!probes.empty()) {
      probes_in_flight_ += static_cast<int>(probes.size());
      std::vector<std::pair<std::string, std::shared_ptr<WorkerClient>>> targets;
      for (const std::string& address : probes) targets.emplace_back(address, ClientFor(address));
      lock.unlock();
      for (auto& [address, client] : targets) {
        client->GetInfo(options_.probe_timeout_seconds,
                        [this, address](absl::StatusOr<v1::WorkerInfo> info) { OnProbeDone(address, info); });
      }
      lock.lock();
      continue;
    }
    Clock::time_point wake = now + FromSeconds(kMaintenanceSeconds);
    if (std::optional<Clock::time_point> retry = pool_.NextRetry(); retry && *retry < wake) wake = *retry;
    changed_.wait_until(lock, wake);
  }
}

void RemoteEvaluator::OnProbeDone(const std::string& address, const absl::StatusOr<v1::WorkerInfo>& info) {
  std::lock_guard lock(mu_);
  const Clock::time_point now = Clock::now();
  if (!info.ok()) {
    pool_.ProbeFailed(address, Describe(info.status()), now);
  } else if (absl::Status version = wire::CheckProtocolVersion(info->protocol_version()); !version.ok()) {
    pool_.Refuse(address, absl::StrCat("GetInfo says protocol version ", info->protocol_version(), ", expected ",
                                       static_cast<int>(v1::PROTOCOL_VERSION)),
                 now);
  } else {
    pool_.ProbeSucceeded(address, info->worker_id(), info->threads(), now);
  }
  --probes_in_flight_;
  changed_.notify_all();
}

std::vector<std::shared_ptr<RemoteEvaluator::Call>> RemoteEvaluator::Dispatch(Job& job, Clock::time_point now) {
  std::vector<std::shared_ptr<Call>> started;
  const int live_threads = pool_.LiveThreads();
  double fallback_seconds_per_episode = 0;  // for workers without an estimate of their own
  for (const Worker* worker : pool_.WithFreeSlots()) {
    fallback_seconds_per_episode = std::max(fallback_seconds_per_episode, worker->seconds_per_episode);
  }
  // Round by round, one batch per worker with a free slot, so that every
  // worker has its first batch before any gets its second.
  const std::vector<const Worker*> free = pool_.WithFreeSlots();
  std::vector<bool> full(free.size(), false);
  for (bool gave = true; gave;) {
    gave = false;
    for (size_t w = 0; w < free.size(); ++w) {
      const Worker& worker = *free[w];
      if (full[w] || worker.batches_in_flight >= pool_.options().queue_depth) continue;
      const auto cap = max_rows_.find(worker.address);
      const int max_rows = cap == max_rows_.end() ? options_.scheduler.max_batch_rows : cap->second;
      const double seconds_per_row =
          (worker.seconds_per_episode > 0 ? worker.seconds_per_episode : fallback_seconds_per_episode) *
          job.episodes_per_item;
      std::optional<BatchScheduler::Batch> batch =
          job.scheduler.Next(worker.address, worker.threads, live_threads, seconds_per_row, max_rows, now);
      if (!batch) {
        full[w] = true;
        continue;
      }
      auto call = std::make_shared<Call>(this);
      ++live_calls_;
      call->id = next_call_id_++;
      call->job = job.id;
      call->batch = *std::move(batch);
      call->address = worker.address;
      call->client = ClientFor(worker.address).get();
      call->with_problem = !worker.knows_problem;
      call->sent = now;
      if (call->batch.duplicate) {
        ++stats_.duplicate_batches;
        if (call->batch.of_queued) {
          spdlog::info("batch {} ({}) waits behind others; a copy goes to idle {}", call->batch.id,
                       Counted(static_cast<int64_t>(call->batch.rows.size()), "candidate"), worker.address);
        } else {
          spdlog::info("batch {} ({}) is late; a copy goes to {}", call->batch.id,
                       Counted(static_cast<int64_t>(call->batch.rows.size()), "candidate"), worker.address);
        }
      }
      // Counts the batch in worker.batches_in_flight.
      pool_.BatchSent(worker.address, static_cast<int64_t>(call->batch.rows.size()));
      calls_.emplace(call->id, call);
      started.push_back(std::move(call));
      gave = true;
    }
  }
  return started;
}

void RemoteEvaluator::StartCalls(const Job& job, const std::vector<std::shared_ptr<Call>>& calls) {
  for (const std::shared_ptr<Call>& call : calls) {
    const Clock::time_point begin = Clock::now();
    v1::EvaluateRequest& request = call->rpc.request;
    request.set_protocol_version(v1::PROTOCOL_VERSION);
    request.set_problem_hash(spec_hash_);
    if (call->with_problem) *request.mutable_problem() = spec_proto_;
    request.set_include_episodes(job.include_episodes);
    request.mutable_candidates()->Reserve(static_cast<int>(call->batch.rows.size()));
    for (int64_t item : call->batch.rows) job.AddItem(item, &request);
    const double encode = Seconds(Clock::now() - begin);
    {
      std::lock_guard lock(mu_);
      stats_.encode_seconds += encode;
    }
    call->client->Evaluate(call->rpc, options_.batch_timeout_seconds,
                           [this, call](absl::Status status) { OnCallDone(call, status); });
  }
}

void RemoteEvaluator::OnCallDone(const std::shared_ptr<Call>& call, const absl::Status& status) {
  std::lock_guard lock(mu_);
  const Clock::time_point now = Clock::now();
  const double seconds = Seconds(now - call->sent);
  const auto rows = static_cast<int64_t>(call->batch.rows.size());
  Job* job = job_ != nullptr && job_->id == call->job && job_->scheduler.in_flight(call->batch.id) ? job_ : nullptr;

  absl::Status outcome = status;
  std::vector<RowResult> results;
  if (outcome.ok()) {
    const Clock::time_point begin = Clock::now();
    const v1::EvaluateResponse& response = call->rpc.response;
    if (response.results_size() != call->rpc.request.candidates_size()) {
      outcome = absl::DataLossError(absl::StrCat("answered ", response.results_size(), " results for ",
                                                 call->rpc.request.candidates_size(), " candidates"));
    }
    for (int k = 0; outcome.ok() && k < response.results_size(); ++k) {
      absl::StatusOr<wire::CandidateEvaluation> evaluation = wire::CandidateResultFromProto(
          response.results(k), call->rpc.request.candidates(k), call->rpc.request.include_episodes());
      RowResult& result = results.emplace_back();
      result.evaluated_by = call->address;
      if (evaluation.ok()) {
        result.objectives = evaluation->objectives;
        result.episodes = std::move(evaluation->episodes);
      } else if (evaluation.status().code() == absl::StatusCode::kInternal) {
        // The worker could not evaluate this candidate: as deterministic as
        // a result, so it is the row's outcome, not the worker's fault.
        result.error = std::string(evaluation.status().message());
      } else {
        outcome = absl::DataLossError(absl::StrCat("result ", k, ": ", evaluation.status().message()));
      }
    }
    stats_.decode_seconds += Seconds(Clock::now() - begin);
    if (outcome.ok()) {
      const int64_t used = job != nullptr ? job->scheduler.Answer(call->batch.id, std::move(results)) : 0;
      int64_t episodes = 0;
      for (const v1::Candidate& candidate : call->rpc.request.candidates()) episodes += candidate.episode_seeds_size();
      pool_.BatchAnswered(call->address, rows, episodes, used, seconds, now);
      if (call->with_problem) pool_.SetKnowsProblem(call->address, true);
      ++stats_.batches;
      stats_.rows += rows;
      stats_.round_trip_seconds += seconds;
      stats_.worker_seconds += response.seconds();
    }
  }

  if (!outcome.ok()) {
    const std::string reason =
        absl::StrCat(Describe(outcome), " after ", absl::SixDigits(seconds), " s");
    bool blameless = call->cancelled;
    if (!call->cancelled) {
      switch (outcome.code()) {
        case absl::StatusCode::kFailedPrecondition:
          if (!call->with_problem) {
            // It does not have the problem cached (a new process): resend with it.
            blameless = true;
            pool_.SetKnowsProblem(call->address, false);
            spdlog::info("worker {} does not know problem {}; resending with the problem", call->address,
                         spec_hash_);
            break;
          }
          [[fallthrough]];
        case absl::StatusCode::kInvalidArgument:
        case absl::StatusCode::kUnimplemented:
          blameless = true;
          pool_.Refuse(call->address, Describe(outcome), now);
          break;
        case absl::StatusCode::kResourceExhausted: {
          int& cap = max_rows_.try_emplace(call->address, options_.scheduler.max_batch_rows).first->second;
          cap = std::max(1, std::min(cap, static_cast<int>(rows)) / 2);
          blameless = true;
          spdlog::warn("worker {} refused a batch of {} as too large ({}); batches for it now hold at most {}",
                       call->address, Counted(rows, "candidate"), std::string(outcome.message()), cap);
          break;
        }
        default:
          break;
      }
    }
    pool_.BatchFailed(call->address, rows, reason, blameless, now);
    if (!blameless) ++stats_.failed_batches;
    if (job != nullptr) {
      const int64_t requeued = job->scheduler.Fail(call->batch.id);
      if (!call->cancelled) {
        // With nothing requeued every row is answered or on another worker
        // (a copy for an idle worker or a straggler's); the failure is still
        // the worker's, and users read the log for it.
        const std::string next =
            requeued == 0   ? "copies on other workers cover it"
            : requeued == 1 ? "its candidate goes to other workers"
                            : absl::StrCat("its ", requeued, " candidates go to other workers");
        spdlog::warn("batch {} ({}) on {} failed ({}); {}", call->batch.id, Counted(rows, "candidate"),
                     call->address, reason, next);
      }
    }
  }
  calls_.erase(call->id);
  changed_.notify_all();
}

absl::StatusOr<problem::BatchEvaluation> RemoteEvaluator::Evaluate(const Eigen::MatrixXd& decisions,
                                                                   std::span<const uint64_t> seeds,
                                                                   const problem::BatchOptions& options) {
  if (seeds.empty()) return absl::InvalidArgumentError("Evaluate: no episode seeds, expected at least one");
  if (decisions.rows() > 0 && decisions.cols() != dimension_) {
    return absl::InvalidArgumentError(absl::StrCat("Evaluate: decision vectors have ", decisions.cols(),
                                                   " columns, expected ", dimension_, " (",
                                                   policy::DescribeArchitecture(spec_.architecture), ")"));
  }
  // What a worker would refuse is refused here, before anything is sent,
  // with the row's name and LocalEvaluator's words (decoding a row takes
  // microseconds).
  for (Eigen::Index i = 0; i < decisions.rows(); ++i) {
    const Eigen::VectorXd row = decisions.row(i).transpose();
    absl::StatusOr<policy::MlpPolicy> decoded = policy::DecodePolicy(
        spec_.architecture, std::span<const double>(row.data(), static_cast<size_t>(row.size())));
    if (!decoded.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("decision row ", i, ": ", decoded.status().message()));
    }
  }
  problem::BatchEvaluation evaluation;
  evaluation.objectives.resize(decisions.rows(), problem::kObjectiveCount);
  if (decisions.rows() == 0) return evaluation;

  std::unique_lock lock(mu_);
  if (stopping_) return absl::CancelledError(stop_reason_);
  std::vector<EpisodeChunk> chunks;
  if (seeds.size() > static_cast<size_t>(options_.max_episodes_per_candidate)) {
    chunks = CutIntoChunks(decisions.rows(), seeds.size(), static_cast<size_t>(options_.max_episodes_per_candidate));
  }
  Job job(next_job_id_++, decisions, seeds, options.include_episodes, std::move(chunks), options_.scheduler);
  job_ = &job;
  // When the run began to wait for a worker (waiting_ says whether it does).
  Clock::time_point waiting_since{};
  Clock::time_point last_waiting_log{};
  absl::Status failure;
  while (!job.scheduler.done()) {
    if (stopping_) {
      failure = absl::CancelledError(stop_reason_);
      break;
    }
    Clock::time_point now = Clock::now();
    if (!pool_.AnyReady()) {
      if (!waiting_) {
        waiting_since = now;
        waiting_ = true;
      }
      const double waited = Seconds(now - waiting_since);
      if (waited >= options_.worker_timeout_seconds) {
        failure = absl::UnavailableError(absl::StrCat("no worker answered for ", options_.worker_timeout_seconds,
                                                      " s (the worker timeout): ", pool_.DescribeNotReady()));
        break;
      }
      // Quiet for the first moments: workers named at start-up are still
      // being probed.
      if (waited >= kQuietWaitSeconds &&
          (last_waiting_log == Clock::time_point{} || Seconds(now - last_waiting_log) >= kWaitingLogSeconds)) {
        spdlog::warn("{} for workers ({:.0f} of {} s; {} of {} candidates of this batch to go): {}",
                     last_waiting_log == Clock::time_point{} ? "waiting" : "still waiting", waited,
                     options_.worker_timeout_seconds, decisions.rows() - job.scheduler.done_rows(), decisions.rows(),
                     pool_.DescribeNotReady());
        last_waiting_log = now;
      }
    } else if (waiting_) {
      if (last_waiting_log != Clock::time_point{}) {
        spdlog::info("a worker is ready again after {:.1f} s of waiting", Seconds(now - waiting_since));
      }
      last_waiting_log = Clock::time_point{};
      waiting_ = false;
    }

    if (std::vector<std::shared_ptr<Call>> calls = Dispatch(job, now); !calls.empty()) {
      lock.unlock();
      StartCalls(job, calls);
      calls.clear();  // may release finished calls, which takes mu_
      lock.lock();
      continue;
    }
    Clock::time_point wake = now + FromSeconds(1.0);
    if (std::optional<Clock::time_point> straggler = job.scheduler.next_straggler_time(now); straggler) {
      wake = std::min(wake, *straggler);
    }
    if (waiting_) {
      wake = std::min(wake, waiting_since + FromSeconds(options_.worker_timeout_seconds));
      if (const Clock::time_point quiet_end = waiting_since + FromSeconds(kQuietWaitSeconds); quiet_end > now) {
        wake = std::min(wake, quiet_end);
      }
    }
    changed_.wait_until(lock, wake);
  }
  waiting_ = false;
  job_ = nullptr;
  // What is still in flight for this job only holds rows that another copy
  // answered first: cancelled (blameless), so that those workers drop the
  // rest of it and start on the next generation's batches instead. Not a
  // late one: its deadline tells a frozen worker from a slow one, and until
  // then the batch keeps such a worker's slots, so it gets no new batch.
  if (failure.ok()) {
    const Clock::time_point now = Clock::now();
    CancelCallsWhere(
        [&](const Call& call) { return call.job == job.id && !job.scheduler.overdue(call.batch.id, now); });
  } else {
    CancelCalls(job.id);
    // The calls' callbacks still refer to the job's scheduler through
    // job_ only, which no longer points here; they may finish later.
    return failure;
  }
  std::vector<RowResult> joined;
  if (!job.chunks.empty()) {
    joined = JoinChunks(job.chunks, job.scheduler.results(), decisions.rows(),
                        problem::ObjectiveWeights(spec_.scaling, spec_.env));
  }
  const std::vector<RowResult>& results = job.chunks.empty() ? job.scheduler.results() : joined;
  for (size_t i = 0; i < results.size(); ++i) {
    if (!results[i].error.empty()) {
      return absl::InternalError(absl::StrCat("decision row ", i, ": ", results[i].error, " (evaluated by worker ",
                                              results[i].evaluated_by, ")"));
    }
  }
  if (options.include_episodes) evaluation.episodes.resize(results.size());
  evaluation.evaluated_by.resize(results.size());
  for (size_t i = 0; i < results.size(); ++i) {
    evaluation.objectives.row(static_cast<Eigen::Index>(i)) = results[i].objectives.transpose();
    if (options.include_episodes) evaluation.episodes[i] = results[i].episodes;
    evaluation.evaluated_by[i] = results[i].evaluated_by;
  }
  return evaluation;
}

}  // namespace neuroaction::coordinator
