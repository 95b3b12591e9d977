// The highway-v0 environment: highway-env's HighwayEnv with a Kinematics
// observation and DiscreteMetaAction actions, as an RL user knows it:
// Reset(seed) -> observation, Step(action) -> observation, reward components,
// scalar reward, terminated, truncated, info. Deterministic, no global state;
// an Env owns its buffers, so stepping does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/highway/collision.h"
#include "common/highway/config.h"
#include "common/highway/controller.h"
#include "common/highway/lane_occupancy.h"
#include "common/highway/observation.h"
#include "common/highway/road.h"
#include "common/highway/scene.h"
#include "common/random/result.h"

namespace neuroaction::highway {

// info["rewards"] of highway-env, each in [0, 1].
struct RewardComponents {
  double collision = 0;   // ego crashed
  double right_lane = 0;  // target lane id / (lanes - 1)
  double high_speed = 0;  // forward speed mapped from reward_speed_range to [0, 1], clipped
  double on_road = 0;     // ego on its lane
};

struct StepResult {
  std::span<const float> observation;  // rows x features, row-major, float32
  RewardComponents rewards;
  double reward = 0;  // highway-env's scalar reward (weighted, normalised, times on_road)
  bool terminated = false;
  bool truncated = false;
  double speed = 0;  // info["speed"]
  bool crashed = false;  // info["crashed"]
  int action = 0;        // info["action"]
};

class Env {
 public:
  // An Env for `config`, or the error of ValidateConfig(config): there is no
  // half-built Env.
  static random::Result<Env> Create(EnvConfig config);

  const EnvConfig& config() const { return config_; }
  const Road& road() const { return road_; }
  const Scene& scene() const { return scene_; }
  int num_actions() const { return static_cast<int>(actions_.size()); }
  int observation_rows() const { return observer_.rows(); }
  int observation_columns() const { return observer_.columns(); }
  double dt() const { return 1.0 / config_.simulation_frequency; }

  // highway-env's reset(seed=seed): the scene drawn from
  // numpy.random.default_rng(seed) exactly as highway-env draws it.
  std::span<const float> Reset(uint64_t seed);

  // Replaces the scene (e.g. a golden file's `initial` record). Derived
  // fields (lanes, cached trigonometry) are recomputed from the state.
  std::span<const float> LoadScene(Scene scene);

  // Ok for an action in 0..num_actions()-1, else an error naming it and the
  // range (for actions that come from outside: a file, a flag).
  random::Result<void> CheckAction(int action) const;

  // One policy step: the meta-action at the first sub-step, then
  // simulation_frequency / policy_frequency sub-steps of Road.act + Road.step.
  // Precondition: CheckAction(action).ok(); an action outside the range is a
  // programming error and aborts with CheckAction's message.
  const StepResult& Step(int action);

  // Per-sub-step callback for debugging the integrator (nullptr to disable).
  using SubstepObserver = void (*)(void* context, const Scene& scene, int frame);
  void SetSubstepObserver(SubstepObserver observer, void* context) {
    substep_observer_ = observer;
    substep_context_ = context;
  }

  // The reward components of the current scene (highway-env's _rewards).
  RewardComponents Rewards() const;

  // Ego on its current lane (RoadObject.on_road).
  bool EgoOnRoad() const;

  std::span<const float> observation() const { return observation_; }

 private:
  // Precondition: ValidateConfig(config).ok().
  explicit Env(EnvConfig config);

  Vehicle SpawnOnLane(int lane_id, double x0, double speed) const;
  void RefreshDerived();
  void SortOrder();
  void SimulateSubstep(bool apply_meta_action, MetaAction meta_action);
  void Observe();

  EnvConfig config_;
  Road road_;
  Scene scene_;
  std::vector<MetaAction> actions_;
  KinematicsObserver observer_;
  LaneOccupancy occupancy_;
  std::vector<int> order_;  // vehicle indices sorted by (x, index)
  std::vector<double> order_x_;  // x of each vehicle of order_ as of the last SortOrder, then +inf
  CollisionScratch collision_scratch_;
  std::vector<float> observation_;
  StepResult result_;
  SubstepObserver substep_observer_ = nullptr;
  void* substep_context_ = nullptr;
};

}  // namespace neuroaction::highway
