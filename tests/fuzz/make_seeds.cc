// Writes the binary seeds of two fuzz targets, made with the library's own
// writers so they are valid inputs the mutations start from:
//   safetensors_fuzzer/     a tiny policy file, one without metadata, a cut one
//   worker_request_fuzzer/  EvaluateRequests for a tiny problem (valid, with
//                           shared seeds, hash only, a wrong hash, a bad
//                           decision, another protocol version)
// Not part of the build (EXCLUDE_FROM_ALL); rerun by hand if a format changes:
//   cmake --build build --target fuzz_make_seeds && build/bin/fuzz_make_seeds tests/fuzz/corpus
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "common/policy/encoding.h"
#include "common/policy/policy_file.h"
#include "common/policy/safetensors.h"
#include "common/problem/problem_spec.h"
#include "common/problem/problem_spec_hash.h"
#include "common/wire/problem_spec_proto.h"
#include "proto/v1/evaluation.pb.h"

namespace {

using namespace neuroaction;

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out.flush()) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

// 2 lanes, 2 vehicles, 4 s at 5 Hz, 2 observed vehicles: 10 -> 4 tanh -> 5.
problem::ProblemSpec TinyProblem() {
  problem::ProblemSpec spec;
  spec.env.lanes_count = 2;
  spec.env.vehicles_count = 2;
  spec.env.duration = 4;
  spec.env.simulation_frequency = 5;
  spec.env.observation.vehicles_count = 2;
  spec.architecture = problem::ArchitectureFor(spec.env, {4}, policy::Activation::kTanh).value();
  return spec;
}

v1::Candidate MakeCandidate(uint64_t id, int64_t dimension, std::initializer_list<uint64_t> seeds) {
  v1::Candidate candidate;
  candidate.set_id(id);
  for (int64_t j = 0; j < dimension; ++j) candidate.add_decision(std::sin(static_cast<double>(id * 97 + j)));
  for (uint64_t seed : seeds) candidate.add_episode_seeds(seed);
  return candidate;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::string corpus = argv[1];
  const problem::ProblemSpec spec = TinyProblem();
  const int64_t dimension = policy::ParameterCount(spec.architecture);

  const std::string safetensors = corpus + "/safetensors_fuzzer/";
  std::vector<double> decision(static_cast<size_t>(dimension));
  for (size_t j = 0; j < decision.size(); ++j) decision[j] = std::cos(static_cast<double>(j));
  const policy::MlpPolicy policy = policy::DecodePolicy(spec.architecture, decision).value();
  const std::string file = policy::PolicyToSafetensors(policy).value();
  Write(safetensors + "policy.safetensors", file);
  Write(safetensors + "cut.safetensors", file.substr(0, file.size() - 7));
  policy::SafetensorsContents contents = policy::ParseSafetensors(file).value();
  contents.metadata.clear();
  Write(safetensors + "no_metadata.safetensors", policy::SerializeSafetensors(contents).value());
  policy::SafetensorsContents empty;
  Write(safetensors + "empty.safetensors", policy::SerializeSafetensors(empty).value());

  const std::string requests = corpus + "/worker_request_fuzzer/";
  v1::EvaluateRequest request;
  request.set_protocol_version(v1::PROTOCOL_VERSION);
  request.set_problem_hash(problem::ProblemSpecHash(spec));
  *request.mutable_problem() = wire::ProblemSpecToProto(spec);
  request.set_include_episodes(true);
  *request.add_candidates() = MakeCandidate(1, dimension, {11});
  *request.add_candidates() = MakeCandidate(2, dimension, {12});
  Write(requests + "valid.bin", request.SerializeAsString());

  v1::EvaluateRequest shared = request;
  shared.set_include_episodes(false);
  *shared.mutable_candidates(1) = MakeCandidate(2, dimension, {11});
  Write(requests + "shared_seeds.bin", shared.SerializeAsString());

  v1::EvaluateRequest hash_only = request;
  hash_only.clear_problem();
  Write(requests + "hash_only.bin", hash_only.SerializeAsString());

  v1::EvaluateRequest wrong_hash = request;
  wrong_hash.set_problem_hash("0123456789abcdef");
  Write(requests + "wrong_hash.bin", wrong_hash.SerializeAsString());

  v1::EvaluateRequest bad_decision = request;
  bad_decision.mutable_candidates(0)->set_decision(3, NAN);
  bad_decision.mutable_candidates(1)->add_decision(1.0);
  Write(requests + "bad_decision.bin", bad_decision.SerializeAsString());

  v1::EvaluateRequest old_version = request;
  old_version.set_protocol_version(7);
  Write(requests + "other_version.bin", old_version.SerializeAsString());
  std::printf("seeds written under %s\n", corpus.c_str());
  return 0;
}
