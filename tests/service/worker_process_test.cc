// neuroaction-worker as a real process on loopback: batches answered bit for
// bit as the embedded LocalEvaluator answers them, refusals with the right
// status codes (and the worker serving on after them), the standard health
// and reflection services, GetInfo, and a graceful SIGTERM.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/policy/architecture.h"
#include "common/problem/local/local_evaluator.h"
#include "common/wire/candidate_proto.h"
#include "common/problem/problem_spec_hash.h"
#include "common/wire/problem_spec_proto.h"
#include "google/protobuf/descriptor.pb.h"
#include "grpcpp/client_context.h"
#include "grpcpp/create_channel.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/support/channel_arguments.h"
#include "gtest/gtest.h"
#include "proto/v1/evaluation.grpc.pb.h"
#include "tests/problem/test_problem.h"
#include "tools/neuroaction-health/health_check.h"
#include "tests/service/reflection.grpc.pb.h"
#include "tests/service/worker_process.h"
#include "tests/support/binary_test.h"

namespace neuroaction::testing {
namespace {

using problem::ProblemSpec;

std::shared_ptr<grpc::Channel> Connect(const std::string& address) {
  grpc::ChannelArguments arguments;
  // Room to send requests over the worker's limit, to see it refuse them.
  arguments.SetMaxSendMessageSize(100 << 20);
  arguments.SetMaxReceiveMessageSize(100 << 20);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), arguments);
}

void SetDeadline(grpc::ClientContext& context, int seconds) {
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
}

// A request for `rows` of `decisions`, candidate i with id 100 + i on
// seeds_of(i); the problem included.
v1::EvaluateRequest MakeRequest(const ProblemSpec& spec, const Eigen::MatrixXd& decisions,
                                const std::function<std::vector<uint64_t>(int)>& seeds_of) {
  v1::EvaluateRequest request;
  request.set_protocol_version(v1::PROTOCOL_VERSION);
  request.set_problem_hash(problem::ProblemSpecHash(spec));
  *request.mutable_problem() = wire::ProblemSpecToProto(spec);
  for (int i = 0; i < decisions.rows(); ++i) wire::AddCandidate(100 + i, decisions, i, seeds_of(i), &request);
  return request;
}

class WorkerProcessTest : public BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    // A long --grace: the SIGTERM test's batch takes 20 s and more on a loaded
    // machine, and what it checks is that the batch is finished, not how long
    // the default grace is.
    address_ = worker_.Start(Path("worker.log"), {"--threads", "2", "--grace", "300"});
    ASSERT_FALSE(address_.empty()) << "the worker did not say where it listens:\n" << worker_.Stderr();
    channel_ = Connect(address_);
    stub_ = v1::Worker::NewStub(channel_);
  }

  grpc::Status Evaluate(const v1::EvaluateRequest& request, v1::EvaluateResponse* response) {
    grpc::ClientContext context;
    SetDeadline(context, 120);
    return stub_->Evaluate(&context, request, response);
  }

  // A small good batch still gets answered.
  void ExpectStillServing() {
    v1::EvaluateResponse response;
    const grpc::Status status = Evaluate(
        MakeRequest(spec_, problem::testing::UniformDecisions(1, dimension_, 1), [](int) {
          return std::vector<uint64_t>{1};
        }),
        &response);
    EXPECT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(response.results_size(), 1);
  }

  const ProblemSpec spec_ = problem::testing::DefaultSpec();
  const int64_t dimension_ = policy::ParameterCount(spec_.architecture);
  WorkerProcess worker_;
  std::string address_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Worker::Stub> stub_;
};

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), 24) == 0; }

TEST_F(WorkerProcessTest, BatchesAreAnsweredBitForBitAsTheLocalEvaluatorAnswersThem) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(6, dimension_, 5);
  // Two seed lists, interleaved: the worker groups candidates by seeds.
  const auto seeds_of = [](int i) { return i % 2 == 0 ? std::vector<uint64_t>{11, 12} : std::vector<uint64_t>{13}; };
  v1::EvaluateRequest request = MakeRequest(spec_, decisions, seeds_of);
  request.set_include_episodes(true);
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(response.results_size(), 6);
  EXPECT_GT(response.seconds(), 0);

  absl::StatusOr<std::unique_ptr<problem::LocalEvaluator>> local = problem::LocalEvaluator::Create(spec_, 1);
  ASSERT_TRUE(local.ok()) << local.status();
  std::vector<Eigen::Vector3d> expected;
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i);
    const Eigen::MatrixXd row = decisions.row(i);
    absl::StatusOr<problem::BatchEvaluation> embedded = (*local)->Evaluate(row, seeds_of(i), {.include_episodes = true});
    ASSERT_TRUE(embedded.ok()) << embedded.status();
    absl::StatusOr<wire::CandidateEvaluation> remote =
        wire::CandidateResultFromProto(response.results(i), request.candidates(i), true);
    ASSERT_TRUE(remote.ok()) << remote.status();
    expected.push_back(embedded->objectives.row(0).transpose());
    EXPECT_TRUE(SameBits(remote->objectives, expected.back()))
        << remote->objectives.transpose() << " vs " << expected.back().transpose();
    EXPECT_EQ(remote->episodes, embedded->episodes[0]);
  }

  // Again by hash alone (the worker cached the problem), without episodes.
  request.clear_problem();
  request.set_include_episodes(false);
  response.Clear();
  const grpc::Status again = Evaluate(request, &response);
  ASSERT_TRUE(again.ok()) << again.error_message();
  ASSERT_EQ(response.results_size(), 6);
  for (int i = 0; i < 6; ++i) {
    absl::StatusOr<wire::CandidateEvaluation> remote =
        wire::CandidateResultFromProto(response.results(i), request.candidates(i), false);
    ASSERT_TRUE(remote.ok()) << remote.status();
    EXPECT_TRUE(SameBits(remote->objectives, expected[static_cast<size_t>(i)]));
  }
}

TEST_F(WorkerProcessTest, ACandidateThatCannotBeEvaluatedGetsItsOwnError) {
  Eigen::MatrixXd decisions = problem::testing::UniformDecisions(3, dimension_, 6);
  decisions(1, 0) = 1e300;  // finite, so the request is well formed, but beyond float32: the decoder refuses it
  const auto seeds = [](int) { return std::vector<uint64_t>{31, 32}; };
  const v1::EvaluateRequest request = MakeRequest(spec_, decisions, seeds);
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(response.results_size(), 3);
  EXPECT_EQ(response.results(1).id(), 101u);
  EXPECT_EQ(response.results(1).error(), "decision vector value [0] is 1e+300; expected a finite float32 value");
  EXPECT_EQ(response.results(1).objectives_size(), 0);

  absl::StatusOr<std::unique_ptr<problem::LocalEvaluator>> local = problem::LocalEvaluator::Create(spec_, 1);
  ASSERT_TRUE(local.ok()) << local.status();
  for (int i : {0, 2}) {
    const Eigen::MatrixXd row = decisions.row(i);
    absl::StatusOr<problem::BatchEvaluation> embedded = (*local)->Evaluate(row, seeds(i), {});
    ASSERT_TRUE(embedded.ok()) << embedded.status();
    absl::StatusOr<wire::CandidateEvaluation> remote =
        wire::CandidateResultFromProto(response.results(i), request.candidates(i), false);
    ASSERT_TRUE(remote.ok()) << remote.status();
    EXPECT_TRUE(SameBits(remote->objectives, embedded->objectives.row(0).transpose()));
  }
}

TEST_F(WorkerProcessTest, OtherProtocolVersionOrProblemIsFailedPrecondition) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(1, dimension_, 2);
  const auto seeds = [](int) { return std::vector<uint64_t>{4}; };
  ProblemSpec other = spec_;
  other.scaling = problem::ObjectiveScaling::kWeighted;

  v1::EvaluateRequest version = MakeRequest(spec_, decisions, seeds);
  version.set_protocol_version(2);
  v1::EvaluateRequest mismatch = MakeRequest(spec_, decisions, seeds);
  mismatch.set_problem_hash(problem::ProblemSpecHash(other));
  v1::EvaluateRequest unknown = MakeRequest(other, decisions, seeds);
  unknown.clear_problem();

  const struct {
    const v1::EvaluateRequest* request;
    std::string message;
  } cases[] = {
      {&version, "protocol_version = 2: this worker speaks version 1"},
      {&mismatch, "problem_hash " + problem::ProblemSpecHash(other) + " does not match the problem sent, whose hash is " +
                      problem::ProblemSpecHash(spec_)},
      {&unknown, "problem_hash " + problem::ProblemSpecHash(other) + " is not known to this worker: resend with the problem"},
  };
  for (const auto& c : cases) {
    v1::EvaluateResponse response;
    const grpc::Status status = Evaluate(*c.request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << status.error_message();
    EXPECT_EQ(status.error_message(), c.message);
    EXPECT_EQ(response.results_size(), 0);
  }
  ExpectStillServing();
}

TEST_F(WorkerProcessTest, MalformedRequestsAreInvalidArgumentAndTheWorkerServesOn) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(2, dimension_, 3);
  const auto seeds = [](int) { return std::vector<uint64_t>{5, 6}; };
  const v1::EvaluateRequest good = MakeRequest(spec_, decisions, seeds);
  struct Case {
    std::string name;
    std::function<void(v1::EvaluateRequest&)> apply;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"wrong vector length", [](v1::EvaluateRequest& r) { r.mutable_candidates(1)->mutable_decision()->RemoveLast(); },
       "candidates[1] (id 101): decision has 2052 values, expected 2053 (the problem's parameter count)"},
      {"NaN", [](v1::EvaluateRequest& r) { r.mutable_candidates(0)->set_decision(7, std::nan("")); },
       "candidates[0] (id 100): decision[7] = nan, expected a finite number"},
      {"empty batch", [](v1::EvaluateRequest& r) { r.clear_candidates(); },
       "candidates is empty: expected a batch of at least one candidate"},
      {"no seeds", [](v1::EvaluateRequest& r) { r.mutable_candidates(1)->clear_episode_seeds(); },
       "candidates[1] (id 101): episode_seeds is empty, expected at least one seed"},
      {"too many candidates",  // counted before any vector is looked at
       [](v1::EvaluateRequest& r) {
         while (r.candidates_size() <= 1024) r.add_candidates()->add_episode_seeds(1);
       },
       "candidates: 1025 in one batch, over the limit of 1024"},
      {"oversized message",
       [](v1::EvaluateRequest& r) { r.mutable_candidates(0)->mutable_decision()->Resize(4500000, 0.5); },
       "request is 36016660 bytes, over the limit of 33554432: send smaller batches"},
      {"bad problem", [](v1::EvaluateRequest& r) { r.mutable_problem()->set_objective_scaling("log"); },
       "problem.objective_scaling = 'log': expected \"raw\" or \"weighted\""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    v1::EvaluateRequest request = good;
    c.apply(request);
    v1::EvaluateResponse response;
    const grpc::Status status = Evaluate(request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
    EXPECT_EQ(status.error_message(), c.message);
    ExpectStillServing();
  }
  // Beyond gRPC's own message cap (64 MiB) the transport refuses the bytes
  // before the service sees them; the worker serves on all the same.
  v1::EvaluateRequest huge = good;
  huge.mutable_candidates(0)->mutable_decision()->Resize(9000000, 0.5);
  v1::EvaluateResponse response;
  const grpc::Status status = Evaluate(huge, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  ExpectStillServing();
  EXPECT_NE(worker_.Stderr().find("refused Evaluate from"), std::string::npos) << worker_.Stderr();
}

TEST_F(WorkerProcessTest, GetInfoReportsProtocolAndThreads) {
  v1::WorkerInfo info;
  grpc::ClientContext context;
  SetDeadline(context, 10);
  ASSERT_TRUE(stub_->GetInfo(&context, v1::WorkerInfoRequest(), &info).ok());
  EXPECT_EQ(info.protocol_version(), static_cast<uint32_t>(v1::PROTOCOL_VERSION));
  EXPECT_EQ(info.threads(), 2);
  EXPECT_NE(info.worker_id(), "");
  EXPECT_NE(worker_.Stderr().find("worker " + info.worker_id() + " evaluating on 2 threads"), std::string::npos);
}

TEST_F(WorkerProcessTest, HealthServiceSaysServing) {
  absl::StatusOr<health::ServingStatus> status = health::CheckHealth(address_, "", absl::Seconds(10));
  ASSERT_TRUE(status.ok()) << status.status();
  EXPECT_EQ(*status, health::ServingStatus::kServing);
}

TEST_F(WorkerProcessTest, ReflectionListsTheServicesAndDescribesTheWorker) {
  namespace reflection = grpc::reflection::v1alpha;
  auto stub = reflection::ServerReflection::NewStub(channel_);
  grpc::ClientContext context;
  SetDeadline(context, 10);
  auto stream = stub->ServerReflectionInfo(&context);
  reflection::ServerReflectionRequest list;
  list.set_list_services("");
  ASSERT_TRUE(stream->Write(list));
  reflection::ServerReflectionResponse listed;
  ASSERT_TRUE(stream->Read(&listed));
  std::vector<std::string> services;
  for (const auto& service : listed.list_services_response().service()) services.push_back(service.name());
  for (const char* name : {"neuroaction.v1.Worker", "grpc.health.v1.Health", "grpc.reflection.v1alpha.ServerReflection"}) {
    EXPECT_NE(std::find(services.begin(), services.end(), name), services.end()) << name;
  }

  reflection::ServerReflectionRequest symbol;
  symbol.set_file_containing_symbol("neuroaction.v1.Worker");
  ASSERT_TRUE(stream->Write(symbol));
  reflection::ServerReflectionResponse described;
  ASSERT_TRUE(stream->Read(&described));
  stream->WritesDone();
  std::vector<std::string> methods;
  for (const std::string& bytes : described.file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    ASSERT_TRUE(file.ParseFromString(bytes));
    for (const auto& service : file.service()) {
      if (file.package() + "." + service.name() != "neuroaction.v1.Worker") continue;
      for (const auto& method : service.method()) methods.push_back(method.name() + ": " + method.input_type());
    }
  }
  EXPECT_EQ(methods, (std::vector<std::string>{"Evaluate: .neuroaction.v1.EvaluateRequest",
                                               "GetInfo: .neuroaction.v1.WorkerInfoRequest"}));
  EXPECT_TRUE(stream->Finish().ok());
}

TEST_F(WorkerProcessTest, SigtermFinishesTheBatchInFlightThenExitsZero) {
  // 8,000 episodes: seconds on two idle cores. SIGTERM goes once the worker
  // logs the batch's problem (inside its handler), not after a fixed sleep: on
  // a loaded machine the request may not have arrived 300 ms after the call,
  // and a shutdown cancels a call the server has not yet started.
#if defined(__SANITIZE_THREAD__)
  // ThreadSanitizer's worker runs an episode about ten times slower (8,000
  // took 155 s, past the call's 120 s deadline): one seed per candidate, 1,000
  // episodes, still far longer than the signal takes to arrive.
  const std::vector<uint64_t> seeds = {21};
#else
  const std::vector<uint64_t> seeds = {21, 22, 23, 24, 25, 26, 27, 28};
#endif
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(1000, dimension_, 8);
  const v1::EvaluateRequest request = MakeRequest(spec_, decisions, [&](int) { return seeds; });
  std::atomic<bool> done = false;
  v1::EvaluateResponse response;
  grpc::Status status;
  std::chrono::steady_clock::time_point answered;
  std::thread client([&] {
    status = Evaluate(request, &response);
    answered = std::chrono::steady_clock::now();
    done = true;
  });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (worker_.Stderr().find("new problem") == std::string::npos && !done &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto signalled = std::chrono::steady_clock::now();
  const bool in_flight = !done;
  worker_.Signal(SIGTERM);
  client.join();
  EXPECT_TRUE(in_flight) << "the batch was answered before SIGTERM; make it larger";
  EXPECT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.results_size(), 1000);
  EXPECT_GT(answered, signalled);
  EXPECT_EQ(worker_.WaitForExit(std::chrono::seconds(30)), std::optional<int>(0)) << worker_.Stderr();
  EXPECT_NE(worker_.Stderr().find("finishing in-flight batches"), std::string::npos) << worker_.Stderr();
}

// A coordinator cancels a batch another worker's copy answered first: the
// worker stops starting its episodes (so it is free for the next generation
// at once) and goes on serving.
TEST_F(WorkerProcessTest, ACancelledBatchStopsItsEpisodesAndTheWorkerServesOn) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(1000, dimension_, 9);
  const v1::EvaluateRequest request =
      MakeRequest(spec_, decisions, [](int) { return std::vector<uint64_t>{31, 32, 33, 34, 35, 36, 37, 38}; });
  grpc::ClientContext context;
  SetDeadline(context, 120);
  v1::EvaluateResponse response;
  grpc::Status status;
  std::thread client([&] { status = stub_->Evaluate(&context, request, &response); });
  // Cancelled once the worker runs it (it logs the problem inside its handler).
  EXPECT_TRUE(worker_.WaitForStderr("new problem", std::chrono::seconds(60))) << worker_.Stderr();
  context.TryCancel();
  client.join();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::CANCELLED) << status.error_message();
  ASSERT_TRUE(worker_.WaitForStderr("dropped a batch of 1000 candidates", std::chrono::seconds(60)))
      << worker_.Stderr();
  const std::string log = worker_.Stderr();
  const size_t after = log.find("abandoned by its caller after ");
  ASSERT_NE(after, std::string::npos) << log;
  const int ran = std::stoi(log.substr(after + std::string("abandoned by its caller after ").size()));
  EXPECT_LT(ran, 8000) << "every episode of the cancelled batch ran:\n" << log;
  EXPECT_NE(log.find("of 8000 episodes"), std::string::npos) << log;
  ExpectStillServing();
}

TEST_F(WorkerProcessTest, SigintWhenIdleExitsZero) {
  worker_.Signal(SIGINT);
  EXPECT_EQ(worker_.WaitForExit(std::chrono::seconds(30)), std::optional<int>(0)) << worker_.Stderr();
}

using WorkerFlagsTest = BinaryTest;

TEST_F(WorkerFlagsTest, HelpListsTheFlags) {
  const CommandResult result = RunBinary("neuroaction-worker", "--help");
  EXPECT_EQ(result.exit_code, 0);
  const std::string& help = result.out;
  for (const char* flag : {"--listen", "--threads", "--coordinator", "--advertise", "--grace"}) {
    EXPECT_NE(help.find(flag), std::string::npos) << flag << " missing from --help:\n" << help;
  }
}

TEST_F(WorkerFlagsTest, BadFlagsExitTwoNamingTheFlag) {
  const struct {
    std::string arguments;
    std::string message;
  } cases[] = {
      {"", "neuroaction-worker: --listen HOST:PORT is required (see --help)"},
      {"--listen 127.0.0.1", "neuroaction-worker: --listen: address '127.0.0.1': no port, expected HOST:PORT (see --help)"},
      {"--listen 127.0.0.1:0 --threads 2000", "neuroaction-worker: --threads = 2000: expected 0..1024 (see --help)"},
      {"--listen 127.0.0.1:0 stray", "neuroaction-worker: unexpected argument 'stray' (see --help)"},
      {"--listen 127.0.0.1:0 --threads two", std::string(NEUROACTION_BIN_DIR) +
                                                 "/neuroaction-worker: --threads=two: Illegal value 'two' specified "
                                                 "for flag --threads (see --help)"},
      {"--listen 127.0.0.1:0 --thread 2", std::string(NEUROACTION_BIN_DIR) +
                                              "/neuroaction-worker: unknown flag --thread (see --help)"},
  };
  for (const auto& c : cases) {
    const CommandResult result = RunBinary("neuroaction-worker", c.arguments);
    EXPECT_EQ(result.exit_code, 2) << c.arguments;
    EXPECT_EQ(result.err, c.message + "\n") << c.arguments;
  }
}

}  // namespace
}  // namespace neuroaction::testing
