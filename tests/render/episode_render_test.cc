// RenderEpisode / RenderPolicyEpisode: one frame for the reset and one per
// step, stopping where the simulator's episode stops, a strip of all frames,
// and errors that name the path or value at fault.
#include "common/render/episode_render.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/highway/env.h"
#include "common/render/render_options.h"
#include "common/render/surface.h"
#include "gtest/gtest.h"
#include "tests/render/pixel_checks.h"

namespace neuroaction::render {
namespace {

namespace fs = std::filesystem;

int CountFrames(const std::string& dir) {
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    count += name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png";
  }
  return count;
}

// Steps taken by the simulator itself before the episode ends or the
// actions run out: the number of frames after the reset frame.
int StepsTaken(const highway::EnvConfig& config, uint64_t seed, const std::vector<int>& actions) {
  highway::Env env = highway::Env::Create(config).value();
  env.Reset(seed);
  int steps = 0;
  for (const int action : actions) {
    const highway::StepResult& result = env.Step(action);
    ++steps;
    if (result.terminated || result.truncated) break;
  }
  return steps;
}

void ExpectFramesAndStrip(const std::string& dir, int frames, const RenderOptions& options,
                          const StripOptions& strip_options = {}) {
  EXPECT_EQ(CountFrames(dir), frames);
  for (int i = 0; i < frames; ++i) {
    absl::StatusOr<SurfacePtr> frame = ReadPng(EpisodeFramePath(dir, i));
    ASSERT_TRUE(frame.ok()) << frame.status();
    EXPECT_EQ(cairo_image_surface_get_width(frame->get()), ImageWidth(options));
    EXPECT_EQ(cairo_image_surface_get_height(frame->get()), ImageHeight(options));
  }
  EXPECT_FALSE(fs::exists(EpisodeFramePath(dir, frames)));
  absl::StatusOr<SurfacePtr> strip = ReadPng(EpisodeStripPath(dir));
  ASSERT_TRUE(strip.ok()) << strip.status();
  // One column: every frame under its caption band, gaps between cells.
  EXPECT_EQ(cairo_image_surface_get_width(strip->get()), ImageWidth(options));
  EXPECT_EQ(cairo_image_surface_get_height(strip->get()),
            frames * (strip_options.caption_height + ImageHeight(options)) + (frames - 1) * strip_options.gap);
}

TEST(RenderEpisode, WritesOneFramePerStepPlusTheResetAndAStrip) {
  const std::string dir = testing::FreshDirectory("episode_three_steps");
  const std::vector<int> actions = {1, 3, 1};
  ASSERT_EQ(StepsTaken(highway::EnvConfig{}, 0, actions), 3) << "seed 0 survives three steps";
  const RenderOptions options;
  const absl::Status status = RenderEpisode(highway::EnvConfig{}, 0, actions, dir, options);
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_EQ(EpisodeFramePath(dir, 2), (fs::path(dir) / "frame_002.png").string());
  ExpectFramesAndStrip(dir, 4, options);
}

TEST(RenderEpisode, StopsWhenTheEpisodeTerminates) {
  const std::string dir = testing::FreshDirectory("episode_crash");
  // This drive crashes seed 0's ego before the actions run out.
  const std::vector<int> actions = {1, 3, 3, 0, 1, 2, 2, 1, 1, 1, 1, 1};
  const int steps = StepsTaken(highway::EnvConfig{}, 0, actions);
  ASSERT_LT(steps, static_cast<int>(actions.size()));
  RenderOptions options = RenderOptions::HighwayEnvViewer();
  ASSERT_TRUE(RenderEpisode(highway::EnvConfig{}, 0, actions, dir, options).ok());
  ExpectFramesAndStrip(dir, steps + 1, options);
}

TEST(RenderEpisode, StopsWhenTheEpisodeTruncates) {
  const std::string dir = testing::FreshDirectory("episode_truncated");
  highway::EnvConfig config;
  config.duration = 3;
  config.vehicles_count = 5;
  const std::vector<int> actions(10, 1);
  const int steps = StepsTaken(config, 4, actions);
  ASSERT_LT(steps, 10);
  StripOptions strip_options;
  strip_options.caption_height = 30;
  strip_options.gap = 0;
  const RenderOptions options;
  ASSERT_TRUE(RenderEpisode(config, 4, actions, dir, options, strip_options).ok());
  ExpectFramesAndStrip(dir, steps + 1, options, strip_options);
}

TEST(RenderPolicyEpisode, AsksThePolicyForEveryStepWithTheCurrentObservation) {
  const std::string dir = testing::FreshDirectory("episode_policy");
  highway::EnvConfig config;
  config.duration = 4;
  highway::Env reference = highway::Env::Create(config).value();
  const std::span<const float> reset = reference.Reset(7);
  const std::vector<float> expected_first(reset.begin(), reset.end());

  std::vector<std::vector<float>> seen;
  const ObservationPolicy policy = [&](std::span<const float> observation) {
    seen.emplace_back(observation.begin(), observation.end());
    return 1;  // IDLE
  };
  const RenderOptions options;
  ASSERT_TRUE(RenderPolicyEpisode(config, 7, policy, dir, options).ok());
  const int steps = StepsTaken(config, 7, std::vector<int>(100, 1));
  EXPECT_EQ(static_cast<int>(seen.size()), steps);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), expected_first);
  ASSERT_GE(seen.size(), 2u);
  const std::span<const float> stepped = reference.Step(1).observation;
  EXPECT_EQ(seen[1], std::vector<float>(stepped.begin(), stepped.end())) << "the second call sees the post-step "
                                                                            "observation";
  ExpectFramesAndStrip(dir, steps + 1, options);
}

TEST(RenderEpisode, RemovesStaleFramesButNothingElse) {
  const std::string dir = testing::FreshDirectory("episode_stale");
  fs::create_directories(dir);
  std::ofstream(EpisodeFramePath(dir, 50)) << "old";
  std::ofstream(dir + "/notes.txt") << "keep";
  ASSERT_TRUE(RenderEpisode(highway::EnvConfig{}, 0, {1}, dir).ok());
  EXPECT_FALSE(fs::exists(EpisodeFramePath(dir, 50)));
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));
  EXPECT_EQ(CountFrames(dir), 2);
}

TEST(RenderEpisode, AnEpisodeThatFailsLeavesNoStrip) {
  const std::string dir = testing::FreshDirectory("episode_failed");
  fs::create_directories(dir);
  std::ofstream(EpisodeStripPath(dir)) << "the strip of an earlier episode";
  const absl::Status status = RenderEpisode(highway::EnvConfig{}, 0, {1, 99}, dir);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  EXPECT_EQ(CountFrames(dir), 2);  // frames 0 and 1, whole; no strip beside them
  EXPECT_FALSE(fs::exists(EpisodeStripPath(dir)));
}

TEST(RenderEpisode, UnwritableDirectoryIsAnErrorNamingIt) {
  const std::string base = testing::FreshDirectory("episode_unwritable");
  fs::create_directories(base);
  const std::string file = base + "/a_file";
  std::ofstream(file) << "not a directory";
  // A directory cannot be created below a regular file (even by root).
  const std::string dir = file + "/frames";
  const absl::Status status = RenderEpisode(highway::EnvConfig{}, 0, {1, 1}, dir);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(std::string(status.message()).find(dir), std::string::npos) << status;
  EXPECT_FALSE(RenderEpisode(highway::EnvConfig{}, 0, {1}, file).ok()) << "out_dir is an existing file";
}

TEST(RenderEpisode, RejectsAnActionOutsideTheActionSpace) {
  const std::string dir = testing::FreshDirectory("episode_bad_action");
  const absl::Status status = RenderEpisode(highway::EnvConfig{}, 0, {1, 9}, dir);
  ASSERT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  EXPECT_NE(std::string(status.message()).find("action 9"), std::string::npos) << status;
  const absl::Status policy_status =
      RenderPolicyEpisode(highway::EnvConfig{}, 0, [](std::span<const float>) { return -1; }, dir);
  EXPECT_EQ(policy_status.code(), absl::StatusCode::kInvalidArgument) << policy_status;
}

TEST(RenderEpisode, RejectsAnInvalidConfig) {
  highway::EnvConfig config;
  config.lanes_count = 0;
  const absl::Status status = RenderEpisode(config, 0, {1}, testing::FreshDirectory("episode_bad_config"));
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
}

}  // namespace
}  // namespace neuroaction::render
