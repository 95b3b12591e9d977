// An episode of highway-v0 rendered to a directory: frame_000.png (the reset
// scene), frame_001.png after the first step, ... until the episode
// terminates or truncates or the actions run out, plus strip.png, all frames
// in one frame strip (see frame_strip.h for its layout) captioned with the
// step, time, action and reward. strip.png is written last and an old one
// removed first (with the old frames), so it stands only beside the whole
// episode's frames.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/highway/config.h"
#include "common/render/frame_strip.h"
#include "common/render/render_options.h"

namespace neuroaction::render {

// Maps the Kinematics observation (rows x features, row-major) to an action.
using ObservationPolicy = std::function<int(std::span<const float> observation)>;

// out_dir/frame_<index, 3 digits or more>.png
std::string EpisodeFramePath(const std::string& out_dir, int index);
std::string EpisodeStripPath(const std::string& out_dir);

// Creates out_dir if needed and first deletes frame_<digits>.png files left
// there by an earlier, longer episode (nothing else). Errors name the path
// that could not be created or written; InvalidArgument for an invalid config,
// options or an action outside 0..num_actions-1.
absl::Status RenderEpisode(const highway::EnvConfig& config, uint64_t seed, const std::vector<int>& actions,
                           const std::string& out_dir, const RenderOptions& options = {},
                           const StripOptions& strip_options = {});

// As RenderEpisode, with each action chosen by `policy` from the current
// observation, until the episode terminates or truncates.
absl::Status RenderPolicyEpisode(const highway::EnvConfig& config, uint64_t seed, const ObservationPolicy& policy,
                                 const std::string& out_dir, const RenderOptions& options = {},
                                 const StripOptions& strip_options = {});

}  // namespace neuroaction::render
