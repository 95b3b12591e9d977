// ProblemSpec <-> v1::ProblemSpec: an exact round trip of every field, the
// content hash's sensitivity to each of them, and the named errors of the
// way in.
#include "common/wire/problem_spec_proto.h"

#include <functional>
#include <string>
#include <vector>

#include "common/problem/problem_spec_hash.h"
#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::wire {
namespace {

using problem::CanonicalProblemSpecBytes;
using problem::ProblemSpec;
using problem::ProblemSpecHash;
using problem::testing::DefaultSpec;

// Round-trips through bytes on the wire, as a worker receives it.
absl::StatusOr<ProblemSpec> ThroughTheWire(const ProblemSpec& spec) {
  std::string bytes;
  EXPECT_TRUE(ProblemSpecToProto(spec).SerializeToString(&bytes));
  v1::ProblemSpec received;
  EXPECT_TRUE(received.ParseFromString(bytes));
  return ProblemSpecFromProto(received);
}

struct Mutation {
  std::string field;
  std::function<void(ProblemSpec&)> apply;
};

// One change per field of ProblemSpec (every EnvConfig key included), each
// leaving a valid spec.
std::vector<Mutation> EveryField() {
  using highway::Feature;
  return {
      {"simulation_frequency", [](ProblemSpec& s) { s.env.simulation_frequency = 10; }},
      {"policy_frequency", [](ProblemSpec& s) { s.env.policy_frequency = 5; }},
      {"lanes_count", [](ProblemSpec& s) { s.env.lanes_count = 3; }},
      {"vehicles_count", [](ProblemSpec& s) { s.env.vehicles_count = 20; }},
      {"initial_lane_id", [](ProblemSpec& s) { s.env.initial_lane_id = 0; }},
      {"duration", [](ProblemSpec& s) { s.env.duration = 30.5; }},
      {"ego_spacing", [](ProblemSpec& s) { s.env.ego_spacing = 1.5; }},
      {"vehicles_density", [](ProblemSpec& s) { s.env.vehicles_density = 1.25; }},
      {"collision_reward", [](ProblemSpec& s) { s.env.collision_reward = -2; }},
      {"right_lane_reward", [](ProblemSpec& s) { s.env.right_lane_reward = 0.2; }},
      {"high_speed_reward", [](ProblemSpec& s) { s.env.high_speed_reward = 0.5; }},
      {"lane_change_reward", [](ProblemSpec& s) { s.env.lane_change_reward = -0.0; }},
      {"reward_speed_range[0]", [](ProblemSpec& s) { s.env.reward_speed_range[0] = 19.999999999999996; }},
      {"reward_speed_range[1]", [](ProblemSpec& s) { s.env.reward_speed_range[1] = 31; }},
      {"normalize_reward", [](ProblemSpec& s) { s.env.normalize_reward = false; }},
      {"offroad_terminal", [](ProblemSpec& s) { s.env.offroad_terminal = true; }},
      {"other_vehicles_check_collisions", [](ProblemSpec& s) { s.env.other_vehicles_check_collisions = false; }},
      {"observation.vehicles_count",
       [](ProblemSpec& s) {
         s.env.observation.vehicles_count = 7;
         s.architecture.observation_size = 35;
       }},
      {"observation.features",
       [](ProblemSpec& s) { s.env.observation.features = {Feature::kPresence, Feature::kX, Feature::kY, Feature::kVx,
                                                          Feature::kCosH}; }},
      {"observation.x_range", [](ProblemSpec& s) { s.env.observation.x_range = highway::FeatureRange{-90, 100}; }},
      {"observation.y_range", [](ProblemSpec& s) { s.env.observation.y_range = highway::FeatureRange{-12, 12}; }},
      {"observation.vx_range", [](ProblemSpec& s) { s.env.observation.vx_range = highway::FeatureRange{-40, 40}; }},
      {"observation.vy_range", [](ProblemSpec& s) { s.env.observation.vy_range = highway::FeatureRange{-41, 40}; }},
      {"observation.absolute", [](ProblemSpec& s) { s.env.observation.absolute = true; }},
      {"observation.normalize", [](ProblemSpec& s) { s.env.observation.normalize = false; }},
      {"observation.clip", [](ProblemSpec& s) { s.env.observation.clip = false; }},
      {"observation.see_behind", [](ProblemSpec& s) { s.env.observation.see_behind = true; }},
      {"observation.observe_intentions", [](ProblemSpec& s) { s.env.observation.observe_intentions = true; }},
      {"action.target_speeds", [](ProblemSpec& s) { s.env.action.target_speeds = {18, 24, 30}; }},
      {"action.longitudinal",
       [](ProblemSpec& s) {
         s.env.action.longitudinal = false;
         s.architecture.action_count = 3;
       }},
      {"action.lateral",
       [](ProblemSpec& s) {
         s.env.action.lateral = false;
         s.architecture.action_count = 3;
       }},
      {"architecture.hidden_sizes", [](ProblemSpec& s) { s.architecture.hidden_sizes = {32, 33}; }},
      {"architecture.activation", [](ProblemSpec& s) { s.architecture.activation = policy::Activation::kRelu; }},
      {"objective_scaling", [](ProblemSpec& s) { s.scaling = problem::ObjectiveScaling::kWeighted; }},
      {"stochastic_actions", [](ProblemSpec& s) { s.stochastic_actions = true; }},
  };
}

TEST(ProblemSpecProto, EveryFieldSurvivesTheWireAndChangesTheHash) {
  const ProblemSpec base = DefaultSpec();
  const std::string base_hash = ProblemSpecHash(base);
  std::vector<std::string> hashes = {base_hash};
  for (const Mutation& mutation : EveryField()) {
    SCOPED_TRACE(mutation.field);
    ProblemSpec spec = base;
    mutation.apply(spec);
    ASSERT_TRUE(problem::ValidateProblemSpec(spec).ok()) << problem::ValidateProblemSpec(spec);
    absl::StatusOr<ProblemSpec> received = ThroughTheWire(spec);
    ASSERT_TRUE(received.ok()) << received.status();
    EXPECT_EQ(CanonicalProblemSpecBytes(*received), CanonicalProblemSpecBytes(spec));
    EXPECT_EQ(problem::ProblemSpecToJson(*received), problem::ProblemSpecToJson(spec));
    const std::string hash = ProblemSpecHash(spec);
    EXPECT_EQ(ProblemSpecHash(*received), hash);
    for (const std::string& other : hashes) EXPECT_NE(hash, other) << "hash collides with an earlier mutation";
    hashes.push_back(hash);
  }
}

TEST(ProblemSpecProto, UnsetOptionalsStayUnset) {
  ProblemSpec spec = DefaultSpec();
  ASSERT_FALSE(spec.env.initial_lane_id.has_value());
  const v1::ProblemSpec message = ProblemSpecToProto(spec);
  EXPECT_FALSE(message.env().has_initial_lane_id());
  EXPECT_FALSE(message.env().observation().has_x_range());
  absl::StatusOr<ProblemSpec> received = ThroughTheWire(spec);
  ASSERT_TRUE(received.ok()) << received.status();
  EXPECT_FALSE(received->env.initial_lane_id.has_value());
  EXPECT_FALSE(received->env.observation.x_range.has_value());
  EXPECT_FALSE(received->env.observation.vy_range.has_value());

  // Lane 0 is a value, not "unset".
  spec.env.initial_lane_id = 0;
  received = ThroughTheWire(spec);
  ASSERT_TRUE(received.ok()) << received.status();
  EXPECT_EQ(received->env.initial_lane_id, std::optional<int>(0));
}

struct BadMessage {
  std::string name;
  std::function<void(v1::ProblemSpec&)> apply;
  std::string error;
};

TEST(ProblemSpecProto, BadMessagesNameTheField) {
  const std::vector<BadMessage> cases = {
      {"no env", [](v1::ProblemSpec& m) { m.clear_env(); },
       "problem.env is missing: expected the whole problem spec, every sub-message set"},
      {"no observation", [](v1::ProblemSpec& m) { m.mutable_env()->clear_observation(); },
       "problem.env.observation is missing: expected the whole problem spec, every sub-message set"},
      {"no action", [](v1::ProblemSpec& m) { m.mutable_env()->clear_action(); },
       "problem.env.action is missing: expected the whole problem spec, every sub-message set"},
      {"no architecture", [](v1::ProblemSpec& m) { m.clear_architecture(); },
       "problem.architecture is missing: expected the whole problem spec, every sub-message set"},
      {"unknown feature", [](v1::ProblemSpec& m) { m.mutable_env()->mutable_observation()->set_features(2, "speed"); },
       "problem.env.observation.features[2] = 'speed': expected a highway-env Kinematics feature name"},
      {"activation", [](v1::ProblemSpec& m) { m.mutable_architecture()->set_activation("sigmoid"); },
       "problem.architecture.activation = 'sigmoid': expected \"tanh\" or \"relu\""},
      {"scaling", [](v1::ProblemSpec& m) { m.set_objective_scaling("log"); },
       "problem.objective_scaling = 'log': expected \"raw\" or \"weighted\""},
      {"speed range length", [](v1::ProblemSpec& m) { m.mutable_env()->add_reward_speed_range(40); },
       "problem.env.reward_speed_range has 3 values: expected two, [low, high]"},
      {"NaN duration", [](v1::ProblemSpec& m) { m.mutable_env()->set_duration(std::nan("")); },
       "problem.env.duration = nan: expected a finite number"},
      {"infinite reward", [](v1::ProblemSpec& m) { m.mutable_env()->set_collision_reward(-HUGE_VAL); },
       "problem.env.collision_reward = -inf: expected a finite number"},
      {"infinite range",
       [](v1::ProblemSpec& m) { m.mutable_env()->mutable_observation()->mutable_vx_range()->set_high(HUGE_VAL); },
       "problem.env.observation.vx_range.high = inf: expected a finite number"},
      {"NaN target speed", [](v1::ProblemSpec& m) { m.mutable_env()->mutable_action()->set_target_speeds(1, std::nan("")); },
       "problem.env.action.target_speeds[1] = nan: expected a finite number"},
      {"negative duration", [](v1::ProblemSpec& m) { m.mutable_env()->set_duration(-1); },
       "problem: env config: duration = -1: expected a number of seconds in (0, 3600]"},
      {"architecture does not fit",
       [](v1::ProblemSpec& m) { m.mutable_architecture()->set_observation_size(24); },
       "problem: policy architecture 24 -> 32 tanh -> 32 tanh -> 5 does not fit the env: expected 25 inputs "
       "(vehicles x features) and 5 actions"},
  };
  for (const BadMessage& bad : cases) {
    SCOPED_TRACE(bad.name);
    v1::ProblemSpec message = ProblemSpecToProto(DefaultSpec());
    bad.apply(message);
    absl::StatusOr<ProblemSpec> spec = ProblemSpecFromProto(message);
    ASSERT_FALSE(spec.ok());
    EXPECT_EQ(spec.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_EQ(spec.status().message(), bad.error);
  }
}

}  // namespace
}  // namespace neuroaction::wire
