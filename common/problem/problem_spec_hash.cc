#include "common/problem/problem_spec_hash.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "common/highway/config.h"
#include "common/policy/architecture.h"
#include "common/problem/objectives.h"

namespace neuroaction::problem {
namespace {

// Appends the canonical encodings of problem_spec_hash.h.
class CanonicalWriter {
 public:
  void U32(uint32_t value) {
    for (int byte = 0; byte < 4; ++byte) bytes_.push_back(static_cast<char>((value >> (8 * byte)) & 0xff));
  }
  void I32(int32_t value) { U32(static_cast<uint32_t>(value)); }
  void F64(double value) {
    const uint64_t bits = std::bit_cast<uint64_t>(value);
    for (int byte = 0; byte < 8; ++byte) bytes_.push_back(static_cast<char>((bits >> (8 * byte)) & 0xff));
  }
  void Bool(bool value) { bytes_.push_back(value ? 1 : 0); }
  void Str(std::string_view value) {
    U32(static_cast<uint32_t>(value.size()));
    bytes_.append(value);
  }
  void Count(size_t count) { U32(static_cast<uint32_t>(count)); }
  void Range(const std::optional<highway::FeatureRange>& range) {
    Bool(range.has_value());
    if (range) {
      F64(range->low);
      F64(range->high);
    }
  }

  std::string Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

}  // namespace

std::string CanonicalProblemSpecBytes(const ProblemSpec& spec) {
  CanonicalWriter out;
  out.Str("neuroaction.ProblemSpec/1");
  const highway::EnvConfig& env = spec.env;
  out.I32(env.simulation_frequency);
  out.I32(env.policy_frequency);
  out.I32(env.lanes_count);
  out.I32(env.vehicles_count);
  out.Bool(env.initial_lane_id.has_value());
  if (env.initial_lane_id) out.I32(*env.initial_lane_id);
  out.F64(env.duration);
  out.F64(env.ego_spacing);
  out.F64(env.vehicles_density);
  out.F64(env.collision_reward);
  out.F64(env.right_lane_reward);
  out.F64(env.high_speed_reward);
  out.F64(env.lane_change_reward);
  out.F64(env.reward_speed_range[0]);
  out.F64(env.reward_speed_range[1]);
  out.Bool(env.normalize_reward);
  out.Bool(env.offroad_terminal);
  out.Bool(env.other_vehicles_check_collisions);

  const highway::ObservationConfig& observation = env.observation;
  out.I32(observation.vehicles_count);
  out.Count(observation.features.size());
  for (highway::Feature feature : observation.features) out.Str(highway::FeatureName(feature));
  out.Range(observation.x_range);
  out.Range(observation.y_range);
  out.Range(observation.vx_range);
  out.Range(observation.vy_range);
  out.Bool(observation.absolute);
  out.Bool(observation.normalize);
  out.Bool(observation.clip);
  out.Bool(observation.see_behind);
  out.Bool(observation.observe_intentions);

  out.Count(env.action.target_speeds.size());
  for (double speed : env.action.target_speeds) out.F64(speed);
  out.Bool(env.action.longitudinal);
  out.Bool(env.action.lateral);

  out.I32(spec.architecture.observation_size);
  out.Count(spec.architecture.hidden_sizes.size());
  for (int size : spec.architecture.hidden_sizes) out.I32(size);
  out.Str(policy::ActivationName(spec.architecture.activation));
  out.I32(spec.architecture.action_count);

  out.Str(ObjectiveScalingName(spec.scaling));
  out.Bool(spec.stochastic_actions);
  return out.Take();
}

std::string ProblemSpecHash(const ProblemSpec& spec) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (char byte : CanonicalProblemSpecBytes(spec)) {
    hash ^= static_cast<uint8_t>(byte);
    hash *= 0x100000001b3ull;
  }
  char text[8 + 16 + 1];
  std::snprintf(text, sizeof(text), "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

absl::Status CheckSameProblem(const ProblemSpec& expected, const ProblemSpec& evaluated, absl::string_view context) {
  const std::string expected_hash = ProblemSpecHash(expected);
  const std::string evaluated_hash = ProblemSpecHash(evaluated);
  if (expected_hash == evaluated_hash) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(context, ": the evaluator's problem ", evaluated_hash,
                                                 " differs from the run's ", expected_hash));
}

}  // namespace neuroaction::problem
