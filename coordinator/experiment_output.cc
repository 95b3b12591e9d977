#include "coordinator/experiment_output.h"

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/io/file.h"
#include "common/metrics/number_format.h"
#include "common/policy/encoding.h"
#include "common/policy/layout.h"
#include "common/policy/policy_file.h"
#include "common/problem/objective_set.h"
#include "common/status/status_macros.h"

namespace neuroaction::coordinator {
namespace {

nlohmann::ordered_json Vector(const Eigen::VectorXd& values) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (Eigen::Index k = 0; k < values.size(); ++k) list.push_back(values[k]);
  return list;
}

std::string GenerationsCsv(const ExperimentResult& result) {
  std::string csv = "generation,evaluations,hv,front_size,seconds,episode_seeds\n";
  for (const GenerationRecord& record : result.history) {
    absl::StrAppend(&csv, record.generation, ",", record.evaluations, ",", metrics::FormatNumber(record.hypervolume),
                    ",", record.front_size, ",", metrics::FormatNumber(record.seconds), ",",
                    absl::StrJoin(record.episode_seeds, " "), "\n");
  }
  return csv;
}

std::string FrontCsv(const ExperimentSettings& settings, const ExperimentResult& result) {
  std::string csv = "id";
  for (const char* set : {"train", "test"}) {
    for (const std::string& name : problem::ColumnNamesOf(settings.objective_set)) {
      absl::StrAppend(&csv, ",", set, "_", name);
    }
  }
  csv += "\n";
  for (const FrontPolicy& member : result.front) {
    absl::StrAppend(&csv, member.id);
    for (const Eigen::VectorXd* values : {&member.train_objectives, &member.test_objectives}) {
      for (Eigen::Index k = 0; k < values->size(); ++k) absl::StrAppend(&csv, ",", metrics::FormatNumber((*values)[k]));
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace

absl::StatusOr<nlohmann::ordered_json> SummaryJson(const ExperimentSettings& settings, const ExperimentResult& result,
                                                   const nlohmann::ordered_json& baseline) {
  ASSIGN_OR_RETURN(const nlohmann::json config, ResolvedConfigJson(settings));
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const std::string& name : problem::ColumnNamesOf(settings.objective_set)) names.push_back(name);
  nlohmann::ordered_json front_train = nlohmann::ordered_json::array();
  nlohmann::ordered_json front_test = nlohmann::ordered_json::array();
  for (const FrontPolicy& member : result.front) {
    front_train.push_back(Vector(member.train_objectives));
    front_test.push_back(Vector(member.test_objectives));
  }
  // Keys in the documented order (ordered_json keeps insertion order).
  nlohmann::ordered_json summary = {
      {"algorithm", settings.algorithm},
      {"seed", settings.seed},
      {"evaluations", result.evaluations},
      {"training_episodes", result.training_episodes},
      {"generations", result.generations},
      {"population", result.population},
      {"objective_names", names},
      {"reference_point", Vector(settings.reference_point)},
      {"hv_train", result.hv_train},
      {"hv_test", result.hv_test},
      {"front_train", front_train},
      {"front_test", front_test},
      {"wall_seconds", result.wall_seconds},
      {"config", nlohmann::ordered_json(config)},
  };
  if (settings.objective_set != problem::ObjectiveSet::kPaper) {
    // Which of objective_names the MOEA minimised and which it held as hard
    // constraints (reference_point and the HVs are over the former).
    summary["objective_set"] = problem::ObjectiveSetName(settings.objective_set);
    summary["constraint_names"] = problem::ConstraintNamesOf(settings.objective_set);
  }
  if (!baseline.is_null()) summary["baseline"] = baseline;
  return summary;
}

absl::Status WriteExperimentOutput(const ExperimentSettings& settings, const ExperimentResult& result,
                                   const std::string& directory, const nlohmann::ordered_json& baseline) {
  const std::filesystem::path root(directory);
  const std::filesystem::path policies = root / "policies";
  ASSIGN_OR_RETURN(const nlohmann::ordered_json summary, SummaryJson(settings, result, baseline));
  std::error_code error;
  std::filesystem::create_directories(policies, error);
  if (error) {
    return absl::InternalError(absl::StrCat("cannot create output directory ", policies.string(), ": ",
                                            error.message()));
  }
  // summary.json marks a complete directory: gone before any file changes
  // (a resumed or repeated run), written again only after all of them.
  std::filesystem::remove(root / "summary.json", error);
  if (error) {
    return absl::PermissionDeniedError(
        absl::StrCat("cannot remove ", (root / "summary.json").string(), ": ", error.message()));
  }
  // A previous run into the same directory may have left a larger front.
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(policies, error)) {
    if (entry.path().extension() == ".safetensors") std::filesystem::remove(entry.path(), error);
  }
  for (const FrontPolicy& member : result.front) {
    ASSIGN_OR_RETURN(const policy::MlpPolicy decoded,
                     policy::DecodePolicy(settings.problem.architecture,
                                          std::span<const double>(member.decision.data(),
                                                                  static_cast<size_t>(member.decision.size()))));
    RETURN_IF_ERROR(
        policy::WritePolicyFile((policies / absl::StrCat(member.id, ".safetensors")).string(), decoded));
  }
  absl::StatusOr<policy::ParameterLayout> layout = policy::ParameterLayout::ForArchitecture(settings.problem.architecture);
  if (!layout.ok()) return layout.status();
  if (absl::Status s = io::WriteFile((root / "layout.json").string(), layout->ToJson() + "\n"); !s.ok()) return s;
  if (absl::Status s = io::WriteFile((root / "generations.csv").string(), GenerationsCsv(result)); !s.ok()) return s;
  if (absl::Status s = io::WriteFile((root / "front.csv").string(), FrontCsv(settings, result)); !s.ok()) return s;
  // summary.json last: its presence means the directory is complete.
  return io::WriteFile((root / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace neuroaction::coordinator
