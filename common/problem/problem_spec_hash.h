// The content hash that names a problem on the wire (EvaluateRequest's
// problem_hash) and in the run store: two specs have the same hash exactly
// when they are the same problem. It is computed over a canonical encoding we
// define here, field by field, never over protobuf's serialisation (whose
// byte order the protobuf docs leave unspecified), so it is stable across
// protobuf versions, languages and machines.
//
// Canonical encoding, version 1 (all integers little-endian):
//   str  = u32 byte length, then the UTF-8 bytes
//   i32  = 4 bytes two's complement;  f64 = the 8 bytes of the IEEE-754 bits
//          (so -0 and +0 differ, as they can in the simulator)
//   bool = 1 byte, 0 or 1;  list<T> = u32 count, then each T
//   opt<T> = 1 byte 0 (unset), or 1 followed by T
//   range = f64 low, f64 high
// and the spec, in this order:
//   str "neuroaction.ProblemSpec/1"
//   env: i32 simulation_frequency, i32 policy_frequency, i32 lanes_count,
//        i32 vehicles_count, opt<i32> initial_lane_id, f64 duration,
//        f64 ego_spacing, f64 vehicles_density, f64 collision_reward,
//        f64 right_lane_reward, f64 high_speed_reward, f64 lane_change_reward,
//        f64 reward_speed_range[0], f64 reward_speed_range[1],
//        bool normalize_reward, bool offroad_terminal,
//        bool other_vehicles_check_collisions,
//        observation: i32 vehicles_count, list<str> features (highway-env
//          names), opt<range> x_range, y_range, vx_range, vy_range,
//          bool absolute, normalize, clip, see_behind, observe_intentions,
//        action: list<f64> target_speeds, bool longitudinal, bool lateral
//   architecture: i32 observation_size, list<i32> hidden_sizes,
//        str activation ("tanh"/"relu"), i32 action_count
//   str objective_scaling ("raw"/"weighted"), bool stochastic_actions
// The hash is FNV-1a 64 (offset basis 0xcbf29ce484222325, prime
// 0x100000001b3) of those bytes, written "fnv1a64:" + 16 lowercase hex digits.
// A new field of ProblemSpec must be appended here and bump the version.
#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::problem {

// The canonical encoding above.
std::string CanonicalProblemSpecBytes(const ProblemSpec& spec);

// "fnv1a64:0123456789abcdef".
std::string ProblemSpecHash(const ProblemSpec& spec);

// OK when `evaluated` is the same problem as `expected` (equal hashes), else
// INVALID_ARGUMENT "<context>: the evaluator's problem <hash> differs from the
// run's <hash>": the one comparison of problems, so an evaluator (local or
// remote) can never score a run on another problem unnoticed.
absl::Status CheckSameProblem(const ProblemSpec& expected, const ProblemSpec& evaluated, absl::string_view context);

}  // namespace neuroaction::problem
