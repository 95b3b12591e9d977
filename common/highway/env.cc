#include "common/highway/env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "common/highway/collision.h"
#include "common/highway/dynamics.h"
#include "common/highway/idm.h"
#include "common/highway/numerics.h"
#include "common/random/numpy_generator.h"

namespace neuroaction::highway {
namespace {

constexpr int kEgoIndex = 0;

// DiscreteMetaAction's action tables for its longitudinal/lateral settings.
std::vector<MetaAction> MetaActions(const ActionConfig& config) {
  if (config.longitudinal && config.lateral) {
    return {MetaAction::kLaneLeft, MetaAction::kIdle, MetaAction::kLaneRight, MetaAction::kFaster,
            MetaAction::kSlower};
  }
  if (config.longitudinal) return {MetaAction::kSlower, MetaAction::kIdle, MetaAction::kFaster};
  return {MetaAction::kLaneLeft, MetaAction::kIdle, MetaAction::kLaneRight};
}

// Vehicle.create_random's longitudinal offset behind the vehicle ahead.
double SpawnOffset(double spacing, double speed, int lanes_count) {
  const double default_spacing = 12 + 1.0 * speed;
  return spacing * default_spacing * std::exp(-5.0 / 40 * lanes_count);
}

}  // namespace

random::Result<Env> Env::Create(EnvConfig config) {
  if (random::Result<void> valid = ValidateConfig(config); !valid.ok()) {
    return random::Result<Env>::Error(valid.error());
  }
  return Env(std::move(config));
}

Env::Env(EnvConfig config)
    : config_(std::move(config)),
      road_(config_.lanes_count),
      actions_(MetaActions(config_.action)),
      observer_(config_.observation, road_.lanes_count()) {
  const int vehicles = config_.vehicles_count + 1;
  occupancy_.Reserve(road_, vehicles);
  order_.reserve(static_cast<size_t>(vehicles));
  order_x_.reserve(static_cast<size_t>(vehicles) + 1);
  scene_.vehicles.reserve(static_cast<size_t>(vehicles));
  collision_scratch_.pairs.reserve(static_cast<size_t>(vehicles) * 8);
  observation_.assign(static_cast<size_t>(observer_.rows() * observer_.columns()), 0.0f);
  result_.observation = observation_;
}

// Vehicle.create_random's placement (the shared part of ego and traffic):
// on `lane` at x0, lane heading, given speed, lane_index and
// target_lane_index from the closest lane.
Vehicle Env::SpawnOnLane(int lane_id, double x0, double speed) const {
  const StraightLane& lane = road_.lane(lane_id);
  const auto position = lane.Position(x0, 0);
  Vehicle v;
  v.x = position[0];
  v.y = position[1];
  v.heading = lane.heading;
  v.speed = speed;
  v.lane = road_.ClosestLane(v.x, v.y, v.heading);
  v.target_lane = v.lane;
  return v;
}

std::span<const float> Env::Reset(uint64_t seed) {
  random::NumpyGenerator rng = random::NumpyGenerator::FromSeed(seed);
  const int lanes = road_.lanes_count();
  Scene scene;
  scene.vehicles.reserve(static_cast<size_t>(config_.vehicles_count + 1));

  // The ego: Vehicle.create_random(speed=25, lane_id=initial_lane_id,
  // spacing=ego_spacing) on an empty road, then re-created as an MDPVehicle.
  {
    const int lane_id =
        config_.initial_lane_id ? *config_.initial_lane_id : static_cast<int>(rng.Choice(lanes).value());
    const double speed = 25;
    const double offset = SpawnOffset(config_.ego_spacing, speed, lanes);
    double x0 = 3 * offset;
    x0 += offset * rng.Uniform(0.9, 1.1);
    Vehicle ego = SpawnOnLane(lane_id, x0, speed);
    ego.is_ego = true;
    ego.speed_index = SpeedToIndex(speed, config_.action.target_speeds);
    ego.target_speed = config_.action.target_speeds[static_cast<size_t>(ego.speed_index)];
    scene.vehicles.push_back(ego);
  }
  // The others: IDMVehicle.create_random(spacing=1/vehicles_density) and
  // randomize_behavior, one after the other, each placed ahead of all so far.
  for (int n = 0; n < config_.vehicles_count; ++n) {
    const int lane_id = static_cast<int>(rng.Choice(lanes).value());
    const StraightLane& lane = road_.lane(lane_id);
    const double speed = rng.Uniform(0.7 * lane.speed_limit, 0.8 * lane.speed_limit);
    const double offset = SpawnOffset(1 / config_.vehicles_density, speed, lanes);
    double x0 = 0;
    for (size_t i = 0; i < scene.vehicles.size(); ++i) {
      const double s = lane.Local(scene.vehicles[i].x, scene.vehicles[i].y).longitudinal;
      if (i == 0 || s > x0) x0 = s;
    }
    x0 += offset * rng.Uniform(0.9, 1.1);
    Vehicle v = SpawnOnLane(lane_id, x0, speed);
    v.target_speed = speed;
    v.timer = PyMod((v.x + v.y) * kPi, IdmParams::kLaneChangeDelay);
    v.check_collisions = config_.other_vehicles_check_collisions;
    v.delta = rng.Uniform(IdmParams::kDeltaRangeLow, IdmParams::kDeltaRangeHigh);
    scene.vehicles.push_back(v);
  }
  scene.rng_state = rng.state();
  return LoadScene(std::move(scene));
}

std::span<const float> Env::LoadScene(Scene scene) {
  scene_ = std::move(scene);
  RefreshDerived();
  Observe();
  return observation_;
}

void Env::RefreshDerived() {
  for (Vehicle& v : scene_.vehicles) v.RefreshDirection();
  order_.resize(scene_.vehicles.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  SortOrder();
}

void Env::SortOrder() {
  // Insertion sort: between sub-steps vehicles barely move relative to each
  // other, so the previous order is almost sorted and this is linear. The
  // running maximum stays in registers, so an element already in place
  // costs one comparison with it. The x of each entry is kept alongside, for
  // the collision sweep.
  const Vehicle* vehicles = scene_.vehicles.data();
  int* order = order_.data();
  const size_t count = order_.size();
  // One more entry: +inf after the last, where the collision sweep stops.
  order_x_.resize(count + 1);
  double* order_x = order_x_.data();
  order_x[count] = std::numeric_limits<double>::infinity();
  if (count == 0) return;
  // Order by (x, index). With NaN every comparison is false, so such an
  // element stays where it is, as in the textbook insertion sort.
  const auto before = [](double x, int item, double x_other, int other) {
    return x < x_other || (x == x_other && item < other);
  };
  // order[i - 1], i.e. the maximum of the sorted prefix.
  int last = order[0];
  double last_x = vehicles[last].x;
  order_x[0] = last_x;
  for (size_t i = 1; i < count; ++i) {
    const int item = order[i];
    const double x = vehicles[item].x;
    if (!before(x, item, last_x, last)) {
      last = item;
      last_x = x;
      order_x[i] = x;
      continue;
    }
    size_t j = i;
    for (; j > 0 && before(x, item, order_x[j - 1], order[j - 1]); --j) {
      order[j] = order[j - 1];
      order_x[j] = order_x[j - 1];
    }
    order[j] = item;
    order_x[j] = x;
  }
}

void Env::SimulateSubstep(bool apply_meta_action, MetaAction meta_action) {
  std::vector<Vehicle>& vehicles = scene_.vehicles;
  if (apply_meta_action) {
    ApplyMetaAction(vehicles[kEgoIndex], meta_action, road_, config_.action.target_speeds);
  }
  // Road.act: nothing moves while vehicles decide, so one lane index serves
  // every neighbour query of this sub-step.
  occupancy_.Update(road_, vehicles, order_);
  const TrafficView view{road_, vehicles, occupancy_};
  // Deciding changes no vehicle's index, so the count is read once.
  const size_t count = vehicles.size();
  for (size_t i = 0; i < count; ++i) {
    if (vehicles[i].is_ego) {
      ControlledAct(vehicles[i], road_);
    } else {
      IdmAct(static_cast<int>(i), view);
    }
  }
  // Road.step: integrate every vehicle, then resolve collisions pairwise.
  const double dt = this->dt();
  double max_speed = 0;
  for (Vehicle& v : vehicles) {
    if (!v.is_ego) v.timer += dt;
    StepKinematics(v, dt, road_);
    max_speed = std::max(max_speed, v.speed);
  }
  SortOrder();
  HandleAllCollisions(vehicles, order_, order_x_, max_speed, dt, collision_scratch_);
}

random::Result<void> Env::CheckAction(int action) const {
  if (action >= 0 && action < num_actions()) return {};
  return random::Result<void>::Error("action " + std::to_string(action) + " is out of range: expected 0.." +
                                     std::to_string(num_actions() - 1));
}

const StepResult& Env::Step(int action) {
  if (action < 0 || action >= num_actions()) {
    std::fprintf(stderr, "neuroaction::highway::Env::Step: %s\n", CheckAction(action).error().c_str());
    std::abort();
  }
  scene_.time += 1.0 / config_.policy_frequency;
  const int frames = config_.FramesPerPolicyStep();
  const MetaAction meta_action = actions_[static_cast<size_t>(action)];
  for (int frame = 0; frame < frames; ++frame) {
    SimulateSubstep(scene_.steps % frames == 0, meta_action);
    ++scene_.steps;
    if (substep_observer_ != nullptr) substep_observer_(substep_context_, scene_, frame);
  }
  Observe();
  const Vehicle& ego = scene_.vehicles[kEgoIndex];
  result_.rewards = Rewards();
  const RewardComponents& r = result_.rewards;
  double reward = 0 + config_.collision_reward * r.collision;
  reward += config_.right_lane_reward * r.right_lane;
  reward += config_.high_speed_reward * r.high_speed;
  reward += 0 * r.on_road;  // highway-env has no on_road_reward config key: weight 0
  if (config_.normalize_reward) {
    reward = Lmap(reward, config_.collision_reward, config_.high_speed_reward + config_.right_lane_reward, 0, 1);
  }
  reward *= r.on_road;
  result_.reward = reward;
  result_.terminated = ego.crashed || (config_.offroad_terminal && !EgoOnRoad());
  result_.truncated = scene_.time >= config_.duration;
  result_.speed = ego.speed;
  result_.crashed = ego.crashed;
  result_.action = action;
  return result_;
}

bool Env::EgoOnRoad() const {
  const Vehicle& ego = scene_.vehicles[kEgoIndex];
  const StraightLane& lane = road_.lane(ego.lane);
  return lane.OnLane(lane.Local(ego.x, ego.y));
}

RewardComponents Env::Rewards() const {
  const Vehicle& ego = scene_.vehicles[kEgoIndex];
  RewardComponents r;
  r.collision = ego.crashed ? 1.0 : 0.0;
  r.right_lane = static_cast<double>(ego.target_lane) / std::max(road_.lanes_count() - 1, 1);
  const double forward_speed = ego.speed * ego.cos_heading;
  const double scaled_speed =
      Lmap(forward_speed, config_.reward_speed_range[0], config_.reward_speed_range[1], 0, 1);
  r.high_speed = Clip(scaled_speed, 0, 1);
  r.on_road = EgoOnRoad() ? 1.0 : 0.0;
  return r;
}

void Env::Observe() {
  observer_.Observe(road_, scene_.vehicles, kEgoIndex, observation_);
  result_.observation = observation_;
}

}  // namespace neuroaction::highway
