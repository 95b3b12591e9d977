// RemoteEvaluator against real neuroaction-worker processes on loopback: the
// evaluator conformance suite (bit-identical to EvaluatePolicy, row order,
// empty batch, errors naming the row), and what it does when workers fail,
// vanish or never come.
#include "coordinator/remote_evaluator.h"

#include <signal.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_split.h"
#include "gtest/gtest.h"
#include "tests/support/ports.h"
#include "tests/problem/evaluator_conformance.h"
#include "tests/problem/test_problem.h"
#include "tests/support/child_process.h"

namespace neuroaction::coordinator {
namespace {

using neuroaction::testing::ChildProcess;
using problem::testing::DefaultSpec;
using problem::testing::UniformDecisions;

const std::string kBin = NEUROACTION_BIN_DIR;

// `count` worker processes of `threads` threads on free loopback ports,
// killed when this goes away.
class Workers {
 public:
  Workers(int count, int threads) {
    const int base = neuroaction::testing::FreePortRange(count);
    const std::string scratch = ::testing::TempDir();
    for (int i = 0; i < count; ++i) {
      const std::string address = "127.0.0.1:" + std::to_string(base + i);
      const std::string log = scratch + "/worker_" + std::to_string(::getpid()) + "_" + std::to_string(base + i);
      processes_.push_back(std::make_unique<ChildProcess>(
          std::vector<std::string>{kBin + "/neuroaction-worker", "--listen", address, "--threads",
                                   std::to_string(threads)},
          log + ".out", log + ".err"));
      addresses_.push_back(address);
      neuroaction::testing::WaitUntil([&] { return !neuroaction::testing::PortIsFree(base + i); },
                                      std::chrono::seconds(10));
    }
  }
  const std::vector<std::string>& addresses() const { return addresses_; }
  ChildProcess& process(int i) { return *processes_[static_cast<size_t>(i)]; }

 private:
  std::vector<std::unique_ptr<ChildProcess>> processes_;
  std::vector<std::string> addresses_;
};

// A RemoteEvaluator that owns its worker processes.
class EvaluatorWithWorkers final : public problem::Evaluator {
 public:
  EvaluatorWithWorkers(std::unique_ptr<Workers> workers, std::unique_ptr<RemoteEvaluator> remote)
      : workers_(std::move(workers)), remote_(std::move(remote)) {}
  const problem::ProblemSpec& spec() const override { return remote_->spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override {
    return remote_->Evaluate(decisions, seeds, options);
  }

 private:
  std::unique_ptr<Workers> workers_;  // outlives remote_'s calls: destroyed last
  std::unique_ptr<RemoteEvaluator> remote_;
};

template <int kWorkers, int kThreads>
struct RemoteEvaluatorOn {
  static absl::StatusOr<std::unique_ptr<problem::Evaluator>> Make(const problem::ProblemSpec& spec) {
    auto workers = std::make_unique<Workers>(kWorkers, kThreads);
    absl::StatusOr<std::unique_ptr<RemoteEvaluator>> remote = RemoteEvaluator::Create(spec, RemoteEvaluatorOptions{});
    if (!remote.ok()) return remote.status();
    for (const std::string& address : workers->addresses()) (*remote)->AddWorker(address, WorkerOrigin::kStatic);
    return std::unique_ptr<problem::Evaluator>(new EvaluatorWithWorkers(std::move(workers), *std::move(remote)));
  }
};

}  // namespace
}  // namespace neuroaction::coordinator

namespace neuroaction::problem::testing {
using RemoteEvaluators =
    ::testing::Types<coordinator::RemoteEvaluatorOn<1, 2>, coordinator::RemoteEvaluatorOn<3, 1>>;
INSTANTIATE_TYPED_TEST_SUITE_P(Remote, EvaluatorConformanceTest, RemoteEvaluators);
}  // namespace neuroaction::problem::testing

namespace neuroaction::coordinator {
namespace {

std::vector<problem::PolicyEvaluation> Reference(const Eigen::MatrixXd& batch, std::span<const uint64_t> seeds) {
  std::vector<problem::PolicyEvaluation> expected;
  for (Eigen::Index i = 0; i < batch.rows(); ++i) {
    const Eigen::VectorXd row = batch.row(i).transpose();
    expected.push_back(
        problem::EvaluatePolicy(DefaultSpec(), std::span<const double>(row.data(), static_cast<size_t>(row.size())),
                                seeds)
            .value());
  }
  return expected;
}

TEST(RemoteEvaluatorTest, AWorkerKilledDuringABatchLosesNothing) {
  Workers workers(2, 1);
  RemoteEvaluatorOptions options;
  options.worker_timeout_seconds = 20;
  std::unique_ptr<RemoteEvaluator> remote = RemoteEvaluator::Create(DefaultSpec(), options).value();
  for (const std::string& address : workers.addresses()) remote->AddWorker(address, WorkerOrigin::kStatic);
  const Eigen::MatrixXd batch = UniformDecisions(24, 2053, 17);
  const std::vector<uint64_t> seeds = {4, 9};
  std::thread killer([&] {
    // Once the first worker holds work, it dies.
    neuroaction::testing::WaitUntil(
        [&] {
          for (const v1::WorkerStatus& worker : remote->WorkerStatuses()) {
            if (worker.address() == workers.addresses()[0] && worker.in_flight() > 0) return true;
          }
          return false;
        },
        std::chrono::seconds(20));
    workers.process(0).Signal(SIGKILL);
  });
  absl::StatusOr<problem::BatchEvaluation> result = remote->Evaluate(batch, seeds, {});
  killer.join();
  ASSERT_TRUE(result.ok()) << result.status();
  const std::vector<problem::PolicyEvaluation> expected = Reference(batch, seeds);
  for (int i = 0; i < 24; ++i) {
    EXPECT_EQ(Eigen::Vector3d(result->objectives.row(i).transpose()), expected[static_cast<size_t>(i)].objectives)
        << "row " << i;
  }
  ASSERT_EQ(result->evaluated_by.size(), 24u);
  for (const std::string& by : result->evaluated_by) {
    EXPECT_TRUE(by == workers.addresses()[0] || by == workers.addresses()[1]) << by;
  }
  const std::vector<v1::WorkerStatus> statuses = remote->WorkerStatuses();
  int64_t completed = 0;
  for (const v1::WorkerStatus& worker : statuses) completed += worker.completed();
  EXPECT_EQ(completed, 24) << "every row counted once";
}

TEST(RemoteEvaluatorTest, WithNoWorkerItWaitsThenFailsNamingTheWorkers) {
  const int port = neuroaction::testing::FreePortRange(1);
  RemoteEvaluatorOptions options;
  options.worker_timeout_seconds = 1;
  std::unique_ptr<RemoteEvaluator> remote = RemoteEvaluator::Create(DefaultSpec(), options).value();
  const std::string address = "127.0.0.1:" + std::to_string(port);
  remote->AddWorker(address, WorkerOrigin::kStatic);
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<problem::BatchEvaluation> result =
      remote->Evaluate(UniformDecisions(2, 2053, 1), std::vector<uint64_t>{1}, {});
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kUnavailable);
  EXPECT_NE(result.status().message().find("no worker answered for 1 s"), std::string::npos) << result.status();
  EXPECT_NE(result.status().message().find(address + " failed"), std::string::npos) << result.status();
  EXPECT_GE(waited, 1.0);
  EXPECT_LT(waited, 5.0);
}

TEST(RemoteEvaluatorTest, AWorkerThatStartsLateIsUsed) {
  const int port = neuroaction::testing::FreePortRange(1);
  const std::string address = "127.0.0.1:" + std::to_string(port);
  RemoteEvaluatorOptions options;
  options.worker_timeout_seconds = 30;
  std::unique_ptr<RemoteEvaluator> remote = RemoteEvaluator::Create(DefaultSpec(), options).value();
  remote->AddWorker(address, WorkerOrigin::kStatic);
  std::unique_ptr<ChildProcess> late;
  std::thread starter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const std::string log = ::testing::TempDir() + "/late_worker_" + std::to_string(::getpid());
    late = std::make_unique<ChildProcess>(
        std::vector<std::string>{kBin + "/neuroaction-worker", "--listen", address, "--threads", "1"}, log + ".out",
        log + ".err");
  });
  const Eigen::MatrixXd batch = UniformDecisions(3, 2053, 2);
  const std::vector<uint64_t> seeds = {7};
  absl::StatusOr<problem::BatchEvaluation> result = remote->Evaluate(batch, seeds, {});
  starter.join();
  ASSERT_TRUE(result.ok()) << result.status();
  const std::vector<problem::PolicyEvaluation> expected = Reference(batch, seeds);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Eigen::Vector3d(result->objectives.row(i).transpose()), expected[static_cast<size_t>(i)].objectives);
  }
}

TEST(RemoteEvaluatorTest, StopEndsAWaitingEvaluateAndEveryLaterOne) {
  std::unique_ptr<RemoteEvaluator> remote = RemoteEvaluator::Create(DefaultSpec(), RemoteEvaluatorOptions{}).value();
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    remote->Stop("interrupted by SIGTERM");
  });
  absl::StatusOr<problem::BatchEvaluation> result =
      remote->Evaluate(UniformDecisions(2, 2053, 1), std::vector<uint64_t>{1}, {});
  stopper.join();
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(result.status().message(), "interrupted by SIGTERM");
  EXPECT_EQ(remote->Evaluate(UniformDecisions(1, 2053, 1), std::vector<uint64_t>{1}, {}).status().code(),
            absl::StatusCode::kCancelled);
}

TEST(RemoteEvaluatorTest, RefusesNonsenseOptions) {
  RemoteEvaluatorOptions options;
  options.batch_timeout_seconds = 0;
  absl::StatusOr<std::unique_ptr<RemoteEvaluator>> remote = RemoteEvaluator::Create(DefaultSpec(), options);
  ASSERT_FALSE(remote.ok());
  EXPECT_NE(remote.status().message().find("batch timeout 0 s"), std::string::npos) << remote.status();
}

}  // namespace
}  // namespace neuroaction::coordinator

namespace neuroaction::coordinator {
namespace {

// A row of many seeds (a front member's test re-evaluation) goes out as
// chunks of at most max_episodes_per_candidate seeds, spread over the
// workers; the joined result is EvaluatePolicy's on the whole list.
TEST(RemoteEvaluatorTest, ARowOfManySeedsIsSentAsChunks) {
  Workers workers(2, 1);
  const Eigen::MatrixXd batch = UniformDecisions(3, 2053, 31);
  std::vector<uint64_t> seeds;
  for (uint64_t seed = 0; seed < 25; ++seed) seeds.push_back(seed);
  const std::vector<problem::PolicyEvaluation> expected = Reference(batch, seeds);
  for (const int max_episodes : {10, 25}) {
    RemoteEvaluatorOptions options;
    options.max_episodes_per_candidate = max_episodes;
    std::unique_ptr<RemoteEvaluator> remote = RemoteEvaluator::Create(DefaultSpec(), options).value();
    for (const std::string& address : workers.addresses()) remote->AddWorker(address, WorkerOrigin::kStatic);
    absl::StatusOr<problem::BatchEvaluation> result = remote->Evaluate(batch, seeds, {});
    ASSERT_TRUE(result.ok()) << result.status();
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(Eigen::Vector3d(result->objectives.row(i).transpose()), expected[static_cast<size_t>(i)].objectives)
          << "row " << i << ", at most " << max_episodes << " episodes a candidate";
    }
    // 25 seeds: 3 chunks (8, 8, 9) a row at 10; whole rows at 25.
    const RemoteEvaluatorStats stats = remote->stats();
    EXPECT_GE(stats.rows, max_episodes == 10 ? 9 : 3) << "candidates answered (duplicates of late batches count too)";
    EXPECT_LE(stats.rows, max_episodes == 10 ? 18 : 6);
    for (const std::string& by : result->evaluated_by) {
      for (const std::string& address : std::vector<std::string>(absl::StrSplit(by, ','))) {
        EXPECT_TRUE(address == workers.addresses()[0] || address == workers.addresses()[1]) << by;
      }
    }
  }
  RemoteEvaluatorOptions none;
  none.max_episodes_per_candidate = 0;
  EXPECT_NE(RemoteEvaluator::Create(DefaultSpec(), none).status().message().find("max episodes per candidate 0"),
            std::string::npos);
}

}  // namespace
}  // namespace neuroaction::coordinator
