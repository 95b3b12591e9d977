#include "common/render/episode_render.h"

#include <filesystem>
#include <optional>
#include <regex>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/highway/env.h"
#include "common/render/action_names.h"
#include "common/render/scene_renderer.h"
#include "common/render/surface.h"

namespace neuroaction::render {
namespace {

namespace fs = std::filesystem;

// The action for the step after `step` policy steps, or nullopt to stop.
using ActionSource = std::function<std::optional<int>(std::span<const float> observation, int step)>;

absl::Status PrepareDirectory(const std::string& out_dir) {
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error || !fs::is_directory(out_dir, error)) {
    return absl::FailedPreconditionError(absl::StrCat("cannot create output directory '", out_dir,
                                                      "': ", error ? error.message() : "not a directory"));
  }
  // strip.png is written last: gone first, so that it stands only beside
  // the complete set of frames it shows.
  fs::remove(EpisodeStripPath(out_dir), error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot remove the old strip '", EpisodeStripPath(out_dir), "': ", error.message()));
  }
  static const std::regex kFrameName("frame_[0-9]+\\.png");
  for (const fs::directory_entry& entry : fs::directory_iterator(out_dir, error)) {
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), kFrameName)) {
      fs::remove(entry.path(), error);
      if (error) {
        return absl::FailedPreconditionError(
            absl::StrCat("cannot remove stale frame '", entry.path().string(), "': ", error.message()));
      }
    }
  }
  if (error) {
    return absl::FailedPreconditionError(absl::StrCat("cannot list output directory '", out_dir, "': ", error.message()));
  }
  return absl::OkStatus();
}

absl::Status RenderEpisodeFrames(const highway::EnvConfig& config, uint64_t seed, const ActionSource& next_action,
                                 const std::string& out_dir, const RenderOptions& options,
                                 const StripOptions& strip_options) {
  if (absl::Status status = ValidateRenderOptions(options); !status.ok()) return status;
  random::Result<highway::Env> created = highway::Env::Create(config);
  if (!created.ok()) return absl::InvalidArgumentError(absl::StrCat("invalid highway config: ", created.error()));
  highway::Env& env = created.value();
  if (absl::Status status = PrepareDirectory(out_dir); !status.ok()) return status;

  std::vector<SurfacePtr> frames;
  std::vector<std::string> captions;
  const auto add_frame = [&](const FrameAnnotation& annotation, const std::string& caption) -> absl::Status {
    absl::StatusOr<SurfacePtr> frame = RenderScene(env.scene(), env.road(), options, annotation);
    if (!frame.ok()) return frame.status();
    const std::string path = EpisodeFramePath(out_dir, static_cast<int>(frames.size()));
    if (absl::Status status = WritePng(frame->get(), path); !status.ok()) return status;
    frames.push_back(*std::move(frame));
    captions.push_back(caption);
    return absl::OkStatus();
  };

  std::span<const float> observation = env.Reset(seed);
  FrameAnnotation initial;
  initial.policy_step = 0;
  if (absl::Status status = add_frame(initial, absl::StrFormat("step 0  \xc2\xb7  t = %.1f s  \xc2\xb7  reset, seed %d",
                                                               env.scene().time, seed));
      !status.ok()) {
    return status;
  }
  for (int step = 0;; ++step) {
    const std::optional<int> action = next_action(observation, step);
    if (!action) break;
    if (*action < 0 || *action >= env.num_actions()) {
      return absl::InvalidArgumentError(absl::StrCat("action ", *action, " at step ", step, ": expected 0..",
                                                     env.num_actions() - 1));
    }
    const highway::StepResult& result = env.Step(*action);
    observation = result.observation;
    FrameAnnotation annotation;
    annotation.policy_step = step + 1;
    annotation.action_name = ActionName(config.action, *action);
    annotation.rewards = result.rewards;
    annotation.reward = result.reward;
    std::string caption = absl::StrFormat("step %d  \xc2\xb7  t = %.1f s  \xc2\xb7  %s  \xc2\xb7  reward %.3f", step + 1,
                                          env.scene().time, annotation.action_name, result.reward);
    if (result.crashed) absl::StrAppend(&caption, "  \xc2\xb7  CRASHED");
    if (result.terminated) absl::StrAppend(&caption, "  \xc2\xb7  terminated");
    if (result.truncated) absl::StrAppend(&caption, "  \xc2\xb7  truncated");
    if (absl::Status status = add_frame(annotation, caption); !status.ok()) return status;
    if (result.terminated || result.truncated) break;
  }

  std::vector<cairo_surface_t*> views;
  views.reserve(frames.size());
  for (const SurfacePtr& frame : frames) views.push_back(frame.get());
  absl::StatusOr<SurfacePtr> strip = ComposeFrameStrip(views, captions, strip_options);
  if (!strip.ok()) return strip.status();
  return WritePng(strip->get(), EpisodeStripPath(out_dir));
}

}  // namespace

std::string EpisodeFramePath(const std::string& out_dir, int index) {
  return (fs::path(out_dir) / absl::StrFormat("frame_%03d.png", index)).string();
}

std::string EpisodeStripPath(const std::string& out_dir) { return (fs::path(out_dir) / "strip.png").string(); }

absl::Status RenderEpisode(const highway::EnvConfig& config, uint64_t seed, const std::vector<int>& actions,
                           const std::string& out_dir, const RenderOptions& options,
                           const StripOptions& strip_options) {
  return RenderEpisodeFrames(
      config, seed,
      [&actions](std::span<const float>, int step) -> std::optional<int> {
        if (step >= static_cast<int>(actions.size())) return std::nullopt;
        return actions[static_cast<size_t>(step)];
      },
      out_dir, options, strip_options);
}

absl::Status RenderPolicyEpisode(const highway::EnvConfig& config, uint64_t seed, const ObservationPolicy& policy,
                                 const std::string& out_dir, const RenderOptions& options,
                                 const StripOptions& strip_options) {
  if (!policy) return absl::InvalidArgumentError("RenderPolicyEpisode needs a policy, got an empty function");
  return RenderEpisodeFrames(
      config, seed, [&policy](std::span<const float> observation, int) -> std::optional<int> { return policy(observation); },
      out_dir, options, strip_options);
}

}  // namespace neuroaction::render
