// What the wire adds per candidate, next to what evaluating it costs: building
// and serialising an Evaluate request of N candidates of the paper's policy
// (2053 doubles each, 2 seeds), the worker's parse, checks and matrix, the
// reply's round trip, and one candidate's evaluation on 2 seeds.
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "common/policy/architecture.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/wire/candidate_proto.h"
#include "common/problem/problem_spec_hash.h"
#include "common/wire/problem_spec_proto.h"
#include "common/wire/request_validation.h"
#include "tests/problem/test_problem.h"

namespace {

namespace problem = neuroaction::problem;
namespace v1 = neuroaction::v1;
namespace wire = neuroaction::wire;

const problem::ProblemSpec& Spec() {
  static const problem::ProblemSpec spec = problem::testing::DefaultSpec();
  return spec;
}

int64_t Dimension() { return neuroaction::policy::ParameterCount(Spec().architecture); }

const std::vector<uint64_t> kSeeds = {1, 2};

v1::EvaluateRequest Request(const Eigen::MatrixXd& decisions) {
  v1::EvaluateRequest request;
  request.set_protocol_version(v1::PROTOCOL_VERSION);
  request.set_problem_hash(problem::ProblemSpecHash(Spec()));
  *request.mutable_problem() = wire::ProblemSpecToProto(Spec());
  for (int i = 0; i < decisions.rows(); ++i) wire::AddCandidate(static_cast<uint64_t>(i), decisions, i, kSeeds, &request);
  return request;
}

// Coordinator side: hash, spec, candidates, bytes.
void BM_EncodeRequest(benchmark::State& state) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(static_cast<int>(state.range(0)), Dimension(), 1);
  std::string bytes;
  for (auto _ : state) {
    Request(decisions).SerializeToString(&bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["bytes_per_candidate"] = static_cast<double>(bytes.size()) / static_cast<double>(state.range(0));
}
BENCHMARK(BM_EncodeRequest)->Arg(1)->Arg(100);

// Worker side: parse, the problem from its message and its hash, the checks,
// the decision matrix for LocalEvaluator.
void BM_DecodeRequest(benchmark::State& state) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(static_cast<int>(state.range(0)), Dimension(), 1);
  std::string bytes;
  Request(decisions).SerializeToString(&bytes);
  for (auto _ : state) {
    v1::EvaluateRequest request;
    request.ParseFromString(bytes);
    const problem::ProblemSpec spec = *wire::ProblemSpecFromProto(request.problem());
    benchmark::DoNotOptimize(problem::ProblemSpecHash(spec));
    benchmark::DoNotOptimize(wire::ValidateBatchShape(request, wire::RequestLimits{}));
    benchmark::DoNotOptimize(wire::ValidateDecisions(request, Dimension()));
    std::vector<const v1::Candidate*> candidates;
    for (const v1::Candidate& candidate : request.candidates()) candidates.push_back(&candidate);
    benchmark::DoNotOptimize(wire::DecisionMatrix(candidates, Dimension()).data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DecodeRequest)->Arg(1)->Arg(100);

// The reply: objectives and episodes out on the worker, checked back in on
// the coordinator.
void BM_ResponseRoundTrip(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const v1::EvaluateRequest request = Request(problem::testing::UniformDecisions(count, Dimension(), 1));
  const std::vector<problem::EpisodeOutcome> episodes = {
      {.seed = 1, .steps = 40, .high_speed = 20.5, .right_lane = 10.25, .on_road = 40, .reward = 30, .truncated = true},
      {.seed = 2, .steps = 12, .high_speed = 4.5, .collision = 1, .on_road = 12, .reward = 5, .crashed = true}};
  std::string bytes;
  for (auto _ : state) {
    v1::EvaluateResponse response;
    for (int i = 0; i < count; ++i) {
      *response.add_results() = wire::CandidateResultToProto(static_cast<uint64_t>(i), Eigen::Vector3d(-20, -10, 0.5), episodes);
    }
    response.SerializeToString(&bytes);
    v1::EvaluateResponse received;
    received.ParseFromString(bytes);
    for (int i = 0; i < count; ++i) {
      benchmark::DoNotOptimize(wire::CandidateResultFromProto(received.results(i), request.candidates(i), true));
    }
  }
  state.SetItemsProcessed(state.iterations() * count);
}
BENCHMARK(BM_ResponseRoundTrip)->Arg(100);

// For scale: one candidate of the paper's run (two episodes), what the
// worker does between decoding and replying.
void BM_EvaluateCandidate(benchmark::State& state) {
  const Eigen::MatrixXd decisions = problem::testing::UniformDecisions(1, Dimension(), 1);
  const Eigen::VectorXd row = decisions.row(0).transpose();
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem::EvaluatePolicy(Spec(), std::span<const double>(row.data(), row.size()), kSeeds));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EvaluateCandidate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
