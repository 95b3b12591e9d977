#include "coordinator/report/policy_drive.h"

#include <filesystem>
#include <random>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/highway/env.h"
#include "common/policy/architecture.h"
#include "common/policy/encoding.h"
#include "common/policy/policy_file.h"
#include "common/problem/seed_derivation.h"
#include "common/render/action_names.h"
#include "common/render/frame_strip.h"
#include "common/render/scene_renderer.h"
#include "common/render/surface.h"

namespace neuroaction::coordinator::report {

absl::StatusOr<policy::MlpPolicy> LoadPolicyFor(const std::string& path, const problem::ProblemSpec& spec) {
  absl::StatusOr<policy::MlpPolicy> loaded = policy::ReadPolicyFile(path);
  if (!loaded.ok()) return loaded.status();
  const policy::PolicyArchitecture& architecture = loaded->architecture();
  if (architecture.observation_size != spec.architecture.observation_size ||
      architecture.action_count != spec.architecture.action_count) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": policy ", policy::DescribeArchitecture(architecture), " takes ", architecture.observation_size,
        " inputs and has ", architecture.action_count, " actions; the environment gives ",
        spec.architecture.observation_size, " observation values and ", spec.architecture.action_count, " actions"));
  }
  return loaded;
}

absl::StatusOr<problem::PolicyEvaluation> DrivePolicy(const policy::MlpPolicy& policy, problem::ProblemSpec spec,
                                                      std::span<const uint64_t> seeds) {
  spec.architecture = policy.architecture();
  const Eigen::VectorXd decision = policy::EncodePolicy(policy);
  return problem::EvaluatePolicy(spec, std::span<const double>(decision.data(), static_cast<size_t>(decision.size())),
                                 seeds);
}

absl::Status RenderPolicyStrip(const policy::MlpPolicy& policy, const problem::ProblemSpec& spec, uint64_t seed,
                               int step_interval, int columns, const std::string& png_path) {
  if (step_interval < 1) return absl::InvalidArgumentError(absl::StrCat("step interval ", step_interval, ": expected >= 1"));
  const std::filesystem::path parent = std::filesystem::path(png_path).parent_path();
  std::error_code error;
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  if (error) return absl::FailedPreconditionError(absl::StrCat("cannot create '", parent.string(), "': ", error.message()));

  random::Result<highway::Env> created = highway::Env::Create(spec.env);
  if (!created.ok()) return absl::InvalidArgumentError(absl::StrCat("highway env: ", created.error()));
  highway::Env& env = created.value();
  const render::RenderOptions options;
  std::vector<render::SurfacePtr> frames;
  std::vector<std::string> captions;
  // The same action stream as problem::RunEpisode, so the strip shows the scored episode.
  std::mt19937_64 action_rng(problem::DeriveSeed(seed, problem::SeedStream::kActionSampling, 0, 0));
  std::span<const float> observation = env.Reset(seed);
  {
    render::FrameAnnotation annotation;
    annotation.policy_step = 0;
    absl::StatusOr<render::SurfacePtr> frame = render::RenderScene(env.scene(), env.road(), options, annotation);
    if (!frame.ok()) return frame.status();
    frames.push_back(*std::move(frame));
    captions.push_back(absl::StrFormat("step 0  \xc2\xb7  reset, seed %d", seed));
  }
  for (int step = 1;; ++step) {
    absl::StatusOr<int> action =
        spec.stochastic_actions ? policy.SampleAction(observation, action_rng) : policy.Act(observation);
    if (!action.ok()) return action.status();
    if (random::Result<void> valid = env.CheckAction(*action); !valid.ok()) {
      return absl::InternalError(absl::StrCat("highway env at step ", step, ": ", valid.error()));
    }
    const highway::StepResult& result = env.Step(*action);
    observation = result.observation;
    const bool last = result.terminated || result.truncated;
    if (step % step_interval == 0 || last) {
      render::FrameAnnotation annotation;
      annotation.policy_step = step;
      annotation.action_name = render::ActionName(spec.env.action, *action);
      annotation.rewards = result.rewards;
      annotation.reward = result.reward;
      absl::StatusOr<render::SurfacePtr> frame = render::RenderScene(env.scene(), env.road(), options, annotation);
      if (!frame.ok()) return frame.status();
      frames.push_back(*std::move(frame));
      std::string caption = absl::StrFormat("step %d  \xc2\xb7  t = %.0f s  \xc2\xb7  %s  \xc2\xb7  %.1f m/s", step,
                                            env.scene().time, annotation.action_name, result.speed);
      if (result.crashed) absl::StrAppend(&caption, "  \xc2\xb7  CRASHED");
      captions.push_back(caption);
    }
    if (last) break;
  }
  std::vector<cairo_surface_t*> views;
  for (const render::SurfacePtr& frame : frames) views.push_back(frame.get());
  render::StripOptions strip_options;
  strip_options.columns = columns;
  absl::StatusOr<render::SurfacePtr> strip = render::ComposeFrameStrip(views, captions, strip_options);
  if (!strip.ok()) return strip.status();
  return render::WritePng(strip->get(), png_path);
}

}  // namespace neuroaction::coordinator::report
