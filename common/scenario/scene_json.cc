#include "common/scenario/scene_json.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/io/json_reader.h"
#include "common/random/uint128.h"
#include "common/scenario/config_json.h"
#include "common/scenario/json_fields.h"

namespace neuroaction::scenario {
namespace {

using highway::Vehicle;
using nlohmann::json;

#define NA_ASSIGN_OR_RETURN(lhs, expr)        \
  auto lhs##_or = (expr);                     \
  if (!lhs##_or.ok()) return lhs##_or.status(); \
  auto lhs = *std::move(lhs##_or)

json LaneIndex(int id) { return json::array({"0", "1", id}); }

absl::StatusOr<int> ReadLaneIndex(const Field& field, int lanes_count) {
  if (absl::Status s = field.ExpectArray(3); !s.ok()) return field.Error("[\"0\", \"1\", lane id]");
  absl::StatusOr<std::string> from = field.Element(0)->String();
  absl::StatusOr<std::string> to = field.Element(1)->String();
  absl::StatusOr<int64_t> id = field.Element(2)->Integer();
  if (!from.ok() || !to.ok() || *from != "0" || *to != "1" || !id.ok() || *id < 0 || *id >= lanes_count) {
    return field.Error(absl::StrCat("[\"0\", \"1\", k] with k in 0..", lanes_count - 1));
  }
  return static_cast<int>(*id);
}

absl::StatusOr<std::array<double, 2>> ReadPair(const Field& field) {
  if (absl::Status s = field.ExpectArray(2); !s.ok()) return field.Error("[x, y] (two numbers)");
  absl::StatusOr<double> a = field.Element(0)->Number();
  absl::StatusOr<double> b = field.Element(1)->Number();
  if (!a.ok() || !b.ok()) return field.Error("[x, y] (two numbers)");
  return std::array<double, 2>{*a, *b};
}

absl::StatusOr<Vehicle> ReadVehicle(const Field& record, const highway::EnvConfig& config, size_t index) {
  if (absl::Status s = record.ExpectObject(); !s.ok()) return s;
  Vehicle v;
  NA_ASSIGN_OR_RETURN(is_ego_field, record.Member("is_ego"));
  NA_ASSIGN_OR_RETURN(is_ego, is_ego_field.Boolean());
  if (is_ego != (index == 0)) {
    return record.Error(index == 0 ? "the ego first (is_ego true)" : "a non-ego vehicle (only vehicle 0 is the ego)");
  }
  v.is_ego = is_ego;
  NA_ASSIGN_OR_RETURN(position_field, record.Member("position"));
  NA_ASSIGN_OR_RETURN(position, ReadPair(position_field));
  v.x = position[0];
  v.y = position[1];
  NA_ASSIGN_OR_RETURN(heading_field, record.Member("heading"));
  NA_ASSIGN_OR_RETURN(heading, heading_field.Number());
  v.heading = heading;
  NA_ASSIGN_OR_RETURN(speed_field, record.Member("speed"));
  NA_ASSIGN_OR_RETURN(speed, speed_field.Number());
  v.speed = speed;
  NA_ASSIGN_OR_RETURN(target_speed_field, record.Member("target_speed"));
  NA_ASSIGN_OR_RETURN(target_speed, target_speed_field.Number());
  v.target_speed = target_speed;
  NA_ASSIGN_OR_RETURN(lane_field, record.Member("lane_index"));
  NA_ASSIGN_OR_RETURN(lane, ReadLaneIndex(lane_field, config.lanes_count));
  v.lane = lane;
  NA_ASSIGN_OR_RETURN(target_lane_field, record.Member("target_lane_index"));
  NA_ASSIGN_OR_RETURN(target_lane, ReadLaneIndex(target_lane_field, config.lanes_count));
  v.target_lane = target_lane;
  NA_ASSIGN_OR_RETURN(crashed_field, record.Member("crashed"));
  NA_ASSIGN_OR_RETURN(crashed, crashed_field.Boolean());
  v.crashed = crashed;
  if (record.Has("hit")) {
    NA_ASSIGN_OR_RETURN(hit_field, record.Member("hit"));
    NA_ASSIGN_OR_RETURN(hit, hit_field.Boolean());
    v.hit = hit;
  }
  if (record.Has("impact") && !record.value["impact"].is_null()) {
    NA_ASSIGN_OR_RETURN(impact, ReadPair(*record.Member("impact")));
    v.has_impact = true;
    v.impact_x = impact[0];
    v.impact_y = impact[1];
  }
  if (record.Has("action")) {
    NA_ASSIGN_OR_RETURN(action, record.Member("action"));
    NA_ASSIGN_OR_RETURN(steering_field, action.Member("steering"));
    NA_ASSIGN_OR_RETURN(steering, steering_field.Number());
    NA_ASSIGN_OR_RETURN(acceleration_field, action.Member("acceleration"));
    NA_ASSIGN_OR_RETURN(acceleration, acceleration_field.Number());
    v.steering = steering;
    v.acceleration = acceleration;
    v.action_set = !(action.value["steering"].is_number_integer() && action.value["acceleration"].is_number_integer());
  }
  if (record.Has("check_collisions")) {
    NA_ASSIGN_OR_RETURN(check_field, record.Member("check_collisions"));
    NA_ASSIGN_OR_RETURN(check, check_field.Boolean());
    v.check_collisions = check;
  }
  if (is_ego) {
    NA_ASSIGN_OR_RETURN(speed_index_field, record.Member("speed_index"));
    NA_ASSIGN_OR_RETURN(speed_index, speed_index_field.Integer());
    if (speed_index < 0 || speed_index >= static_cast<int64_t>(config.action.target_speeds.size())) {
      return speed_index_field.Error(
          absl::StrCat("an index into target_speeds (0..", config.action.target_speeds.size() - 1, ")"));
    }
    v.speed_index = static_cast<int>(speed_index);
  } else {
    NA_ASSIGN_OR_RETURN(timer_field, record.Member("timer"));
    NA_ASSIGN_OR_RETURN(timer, timer_field.Number());
    v.timer = timer;
    NA_ASSIGN_OR_RETURN(idm, record.Member("idm_params"));
    NA_ASSIGN_OR_RETURN(delta_field, idm.Member("DELTA"));
    NA_ASSIGN_OR_RETURN(delta, delta_field.Number());
    v.delta = delta;
    if (record.Has("enable_lane_change")) {
      NA_ASSIGN_OR_RETURN(enable_field, record.Member("enable_lane_change"));
      NA_ASSIGN_OR_RETURN(enable, enable_field.Boolean());
      v.enable_lane_change = enable;
    }
  }
  return v;
}

json ActionRecord(const Vehicle& v) {
  if (!v.action_set) return {{"steering", 0}, {"acceleration", 0}};
  return {{"steering", v.steering}, {"acceleration", v.acceleration}};
}

json ImpactRecord(const Vehicle& v) {
  return v.has_impact ? json::array({v.impact_x, v.impact_y}) : json(nullptr);
}

json ObservationRecord(const highway::Env& env, std::span<const float> observation) {
  json rows = json::array();
  const int columns = env.observation_columns();
  for (int r = 0; r < env.observation_rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < columns; ++c) row.push_back(static_cast<double>(observation[static_cast<size_t>(r * columns + c)]));
    rows.push_back(row);
  }
  return rows;
}

json RewardsRecord(const highway::RewardComponents& r) {
  return {{"collision_reward", r.collision},
          {"right_lane_reward", r.right_lane},
          {"high_speed_reward", r.high_speed},
          {"on_road_reward", r.on_road}};
}

json FullVehicleRecord(const Vehicle& v, size_t id, const highway::EnvConfig& config) {
  using highway::IdmParams;
  using highway::VehicleParams;
  json record = {
      {"id", id},
      {"class", v.is_ego ? "MDPVehicle" : "IDMVehicle"},
      {"class_path", v.is_ego ? "highway_env.vehicle.controller.MDPVehicle" : "highway_env.vehicle.behavior.IDMVehicle"},
      {"is_ego", v.is_ego},
      {"lane_index", LaneIndex(v.lane)},
      {"position", {v.x, v.y}},
      {"heading", v.heading},
      {"speed", v.speed},
      {"target_speed", v.target_speed},
      {"target_lane_index", LaneIndex(v.target_lane)},
      {"route", nullptr},
      {"crashed", v.crashed},
      {"hit", v.hit},
      {"impact", ImpactRecord(v)},
      {"action", ActionRecord(v)},
      {"check_collisions", v.check_collisions},
      {"collidable", true},
      {"solid", true},
      {"diagonal", std::sqrt(VehicleParams::kLength * VehicleParams::kLength +
                             VehicleParams::kWidth * VehicleParams::kWidth)},
      {"vehicle_params",
       {{"LENGTH", VehicleParams::kLength},
        {"WIDTH", VehicleParams::kWidth},
        {"MAX_SPEED", VehicleParams::kMaxSpeed},
        {"MIN_SPEED", VehicleParams::kMinSpeed}}},
      {"controller_params",
       {{"TAU_ACC", VehicleParams::kTauAcc},
        {"TAU_HEADING", VehicleParams::kTauHeading},
        {"TAU_LATERAL", VehicleParams::kTauLateral},
        {"TAU_PURSUIT", VehicleParams::kTauPursuit},
        {"KP_A", VehicleParams::kKpA},
        {"KP_HEADING", VehicleParams::kKpHeading},
        {"KP_LATERAL", VehicleParams::kKpLateral},
        {"MAX_STEERING_ANGLE", VehicleParams::kMaxSteeringAngle},
        {"DELTA_SPEED", static_cast<int>(VehicleParams::kDeltaSpeed)}}},
  };
  if (v.is_ego) {
    record["target_speeds"] = config.action.target_speeds;
    record["speed_index"] = v.speed_index;
    record["instance_overrides"] = json::array();
  } else {
    record["timer"] = v.timer;
    record["enable_lane_change"] = v.enable_lane_change;
    record["idm_params"] = {{"ACC_MAX", IdmParams::kAccMax},
                            {"COMFORT_ACC_MAX", IdmParams::kComfortAccMax},
                            {"COMFORT_ACC_MIN", IdmParams::kComfortAccMin},
                            {"DISTANCE_WANTED", IdmParams::kDistanceWanted},
                            {"TIME_WANTED", IdmParams::kTimeWanted},
                            {"DELTA", v.delta},
                            {"DELTA_RANGE", {IdmParams::kDeltaRangeLow, IdmParams::kDeltaRangeHigh}},
                            {"POLITENESS", IdmParams::kPoliteness},
                            {"LANE_CHANGE_MIN_ACC_GAIN", IdmParams::kLaneChangeMinAccGain},
                            {"LANE_CHANGE_MAX_BRAKING_IMPOSED", IdmParams::kLaneChangeMaxBrakingImposed},
                            {"LANE_CHANGE_DELAY", IdmParams::kLaneChangeDelay}};
    record["instance_overrides"] = json::array({"DELTA"});
  }
  return record;
}

json RoadRecord(const highway::Road& road) {
  json lanes = json::array();
  for (int id = 0; id < road.lanes_count(); ++id) {
    const highway::StraightLane& lane = road.lane(id);
    lanes.push_back({{"lane_index", LaneIndex(id)},
                     {"class", "StraightLane"},
                     {"start", lane.start},
                     {"end", lane.end},
                     {"width", static_cast<int>(lane.width)},
                     {"line_types", {static_cast<int>(lane.line_types[0]), static_cast<int>(lane.line_types[1])}},
                     {"speed_limit", static_cast<int>(lane.speed_limit)},
                     {"forbidden", false},
                     {"priority", 0},
                     {"length", lane.length},
                     {"heading", lane.heading},
                     {"direction", lane.direction},
                     {"direction_lateral", lane.direction_lateral},
                     {"VEHICLE_LENGTH", static_cast<int>(highway::StraightLane::kVehicleLength)}});
  }
  return {{"lanes", lanes},
          {"line_type_codes", {{"NONE", 0}, {"STRIPED", 1}, {"CONTINUOUS", 2}, {"CONTINUOUS_LINE", 3}}},
          {"objects", json::array()},
          {"record_history", false},
          {"neighbour_vehicles_connected_lanes", false}};
}

}  // namespace

absl::StatusOr<highway::Scene> SceneFromInitialRecord(const json& initial, const highway::EnvConfig& config) {
  const Field root{initial, "initial"};
  NA_ASSIGN_OR_RETURN(vehicles, root.Member("vehicles"));
  if (absl::Status s = vehicles.ExpectArray(); !s.ok()) return s;
  if (vehicles.value.empty()) return vehicles.Error("at least the ego vehicle");
  highway::Scene scene;
  for (size_t i = 0; i < vehicles.value.size(); ++i) {
    NA_ASSIGN_OR_RETURN(vehicle, ReadVehicle(*vehicles.Element(i), config, i));
    if (!vehicle.is_ego) vehicle.check_collisions = vehicle.check_collisions && config.other_vehicles_check_collisions;
    scene.vehicles.push_back(vehicle);
  }
  if (root.Has("time")) {
    NA_ASSIGN_OR_RETURN(time_field, root.Member("time"));
    NA_ASSIGN_OR_RETURN(time, time_field.Number());
    scene.time = time;
  }
  if (root.Has("sim_steps")) {
    NA_ASSIGN_OR_RETURN(steps_field, root.Member("sim_steps"));
    NA_ASSIGN_OR_RETURN(steps, steps_field.Integer());
    scene.steps = steps;
  }
  if (root.Has("env_rng_state_after_reset")) {
    NA_ASSIGN_OR_RETURN(rng, root.Member("env_rng_state_after_reset"));
    NA_ASSIGN_OR_RETURN(state_text_field, rng.Member("state"));
    NA_ASSIGN_OR_RETURN(state_text, state_text_field.String());
    NA_ASSIGN_OR_RETURN(inc_text_field, rng.Member("inc"));
    NA_ASSIGN_OR_RETURN(inc_text, inc_text_field.String());
    NA_ASSIGN_OR_RETURN(has_uint32_field, rng.Member("has_uint32"));
    NA_ASSIGN_OR_RETURN(has_uint32, has_uint32_field.Integer());
    NA_ASSIGN_OR_RETURN(uinteger_field, rng.Member("uinteger"));
    NA_ASSIGN_OR_RETURN(uinteger, uinteger_field.Integer());
    const auto state = random::ParsePythonHex(state_text);
    const auto inc = random::ParsePythonHex(inc_text);
    if (!state || !inc) return rng.Error("PCG64 state and inc as hex strings");
    scene.rng_state = random::Pcg64State{*state, *inc, has_uint32 != 0, static_cast<uint32_t>(uinteger)};
  }
  return scene;
}

json InitialRecord(const highway::Env& env) {
  const highway::Scene& scene = env.scene();
  json vehicles = json::array();
  for (size_t i = 0; i < scene.vehicles.size(); ++i) {
    vehicles.push_back(FullVehicleRecord(scene.vehicles[i], i, env.config()));
  }
  const highway::Vehicle& ego = scene.vehicles[0];
  json record = {
      {"road", RoadRecord(env.road())},
      {"vehicles", vehicles},
      {"ego_index", 0},
      {"observation", ObservationRecord(env, env.observation())},
      {"info", {{"speed", ego.speed}, {"crashed", ego.crashed}, {"action", nullptr}, {"rewards", RewardsRecord(env.Rewards())}}},
      // highway-env's reset sets env.time to the integer 0; it becomes a float at the first step.
      {"time", scene.steps == 0 && scene.time == 0 ? json(0) : json(scene.time)},
      {"sim_steps", scene.steps},
  };
  if (scene.rng_state) {
    const random::Pcg64StateText text = random::FormatPcg64State(*scene.rng_state);
    record["env_rng_state_after_reset"] = {{"bit_generator", "PCG64"},
                                           {"state", text.state},
                                           {"inc", text.inc},
                                           {"has_uint32", text.has_uint32},
                                           {"uinteger", text.uinteger}};
  }
  return record;
}

json VehicleStepRecord(const Vehicle& v) {
  json record = {{"position", {v.x, v.y}},
                 {"heading", v.heading},
                 {"speed", v.speed},
                 {"lane_index", LaneIndex(v.lane)},
                 {"target_lane_index", LaneIndex(v.target_lane)},
                 {"target_speed", v.target_speed},
                 {"crashed", v.crashed},
                 {"action", ActionRecord(v)},
                 {"impact", ImpactRecord(v)}};
  if (v.is_ego) {
    record["speed_index"] = v.speed_index;
  } else {
    record["timer"] = v.timer;
  }
  return record;
}

json StepRecord(const highway::Env& env, const highway::StepResult& result, int t) {
  json vehicles = json::array();
  for (const Vehicle& v : env.scene().vehicles) vehicles.push_back(VehicleStepRecord(v));
  return {{"t", t},
          {"action", result.action},
          {"observation", ObservationRecord(env, result.observation)},
          {"reward", result.reward},
          {"info",
           {{"speed", result.speed},
            {"crashed", result.crashed},
            {"action", result.action},
            {"rewards", RewardsRecord(result.rewards)}}},
          {"terminated", result.terminated},
          {"truncated", result.truncated},
          {"time", env.scene().time},
          {"sim_steps", env.scene().steps},
          {"vehicles", vehicles}};
}

absl::StatusOr<Scenario> LoadScenario(const std::string& path) {
  NA_ASSIGN_OR_RETURN(text, io::ReadFile(path));
  return ParseScenario(text, path);
}

absl::StatusOr<Scenario> ParseScenario(absl::string_view text, const std::string& path) {
  NA_ASSIGN_OR_RETURN(document, io::ParseJson(text, path));
  const Field root{document, ""};
  if (absl::Status s = root.ExpectObject(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": expected a scenario object"));
  }
  Scenario scenario;
  auto with_path = [&path](const absl::Status& status) {
    return absl::Status(status.code(), absl::StrCat(path, ": ", status.message()));
  };
  absl::StatusOr<Field> config_field = root.Member("config");
  if (!config_field.ok()) return with_path(config_field.status());
  absl::StatusOr<highway::EnvConfig> config = ParseEnvConfig(config_field->value);
  if (!config.ok()) return with_path(config.status());
  scenario.config = *config;
  absl::StatusOr<Field> initial = root.Member("initial");
  if (!initial.ok()) return with_path(initial.status());
  absl::StatusOr<highway::Scene> scene = SceneFromInitialRecord(initial->value, scenario.config);
  if (!scene.ok()) return with_path(scene.status());
  scenario.initial = *std::move(scene);
  absl::StatusOr<Field> actions = root.Member("actions");
  if (!actions.ok()) return with_path(actions.status());
  if (absl::Status s = actions->ExpectArray(); !s.ok()) return with_path(s);
  for (size_t i = 0; i < actions->value.size(); ++i) {
    const Field element = *actions->Element(i);
    absl::StatusOr<int64_t> action = element.Integer();
    if (!action.ok() || *action < 0 || *action > 4) return with_path(element.Error("an action in 0..4"));
    scenario.actions.push_back(static_cast<int>(*action));
  }
  scenario.document = std::move(document);
  return scenario;
}

absl::StatusOr<json> Replay(const Scenario& scenario) {
  random::Result<highway::Env> created = highway::Env::Create(scenario.config);
  if (!created.ok()) return absl::InvalidArgumentError(absl::StrCat("config: ", created.error()));
  highway::Env& env = created.value();
  env.LoadScene(scenario.initial);
  json steps = json::array();
  for (size_t t = 0; t < scenario.actions.size(); ++t) {
    if (random::Result<void> valid = env.CheckAction(scenario.actions[t]); !valid.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("actions[", t, "]: ", valid.error()));
    }
    const highway::StepResult& result = env.Step(scenario.actions[t]);
    // Like gymnasium, stepping past the end of an episode is the caller's
    // choice; golden files stop at terminated/truncated anyway.
    steps.push_back(StepRecord(env, result, static_cast<int>(t)));
  }
  return json{{"steps", steps}};
}

}  // namespace neuroaction::scenario
