#include "coordinator/report/run_directory.h"

#include <charconv>
#include <filesystem>
#include <system_error>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/io/file.h"
#include "common/io/json_reader.h"
#include "common/problem/objectives.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/experiment_config.h"

namespace neuroaction::coordinator::report {
namespace {

namespace fs = std::filesystem;

absl::Status FieldError(const std::string& path, const std::string& field, const std::string& expected) {
  return absl::InvalidArgumentError(absl::StrCat(path, ": field \"", field, "\" ", expected));
}

absl::StatusOr<Eigen::MatrixXd> ReadFront(const nlohmann::json& summary, const std::string& path,
                                          const std::string& field, int columns) {
  const auto it = summary.find(field);
  if (it == summary.end() || !it->is_array()) return FieldError(path, field, "is missing or not a list");
  Eigen::MatrixXd front(static_cast<Eigen::Index>(it->size()), columns);
  for (size_t i = 0; i < it->size(); ++i) {
    const nlohmann::json& row = (*it)[i];
    if (!row.is_array() || row.size() != static_cast<size_t>(columns)) {
      return FieldError(path, absl::StrCat(field, "[", i, "]"),
                        absl::StrCat("is not a list of ", columns, " numbers (one per objective_names entry)"));
    }
    for (int k = 0; k < columns; ++k) {
      if (!row[static_cast<size_t>(k)].is_number()) {
        return FieldError(path, absl::StrCat(field, "[", i, "][", k, "]"), "is not a number");
      }
      front(static_cast<Eigen::Index>(i), k) = row[static_cast<size_t>(k)].get<double>();
    }
  }
  return front;
}

template <typename T>
absl::StatusOr<T> ReadNumber(const nlohmann::json& summary, const std::string& path, const std::string& field) {
  const auto it = summary.find(field);
  if (it == summary.end() || !it->is_number()) return FieldError(path, field, "is missing or not a number");
  return it->get<T>();
}

}  // namespace

absl::StatusOr<StoredRun> LoadRun(const std::string& directory) {
  const std::string path = (fs::path(directory) / "summary.json").string();
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    return absl::NotFoundError(absl::StrCat("run directory '", directory, "' does not exist"));
  }
  if (!fs::exists(path, error)) {
    return absl::NotFoundError(absl::StrCat("run directory '", directory,
                                            "' is incomplete: no summary.json (it is written last, so the run did "
                                            "not finish; rerun it to complete it)"));
  }
  absl::StatusOr<nlohmann::json> parsed = io::ReadJsonFile(path);
  if (!parsed.ok()) return parsed.status();
  const nlohmann::json summary = *std::move(parsed);
  if (!summary.is_object()) return absl::InvalidArgumentError(absl::StrCat(path, ": expected a JSON object"));

  StoredRun run;
  run.directory = directory;
  if (!summary.contains("algorithm") || !summary["algorithm"].is_string()) {
    return FieldError(path, "algorithm", "is missing or not a string");
  }
  run.algorithm = summary["algorithm"].get<std::string>();
  absl::StatusOr<uint64_t> seed = ReadNumber<uint64_t>(summary, path, "seed");
  absl::StatusOr<int64_t> evaluations = ReadNumber<int64_t>(summary, path, "evaluations");
  absl::StatusOr<int64_t> episodes = ReadNumber<int64_t>(summary, path, "training_episodes");
  absl::StatusOr<double> hv_train = ReadNumber<double>(summary, path, "hv_train");
  absl::StatusOr<double> hv_test = ReadNumber<double>(summary, path, "hv_test");
  for (const absl::Status& s : {seed.status(), evaluations.status(), episodes.status(), hv_train.status(),
                                hv_test.status()}) {
    if (!s.ok()) return s;
  }
  run.seed = *seed;
  run.evaluations = *evaluations;
  run.training_episodes = *episodes;
  run.hv_train = *hv_train;
  run.hv_test = *hv_test;
  // Runs written before objective sets existed have the paper's three.
  run.objective_names.assign(problem::kObjectiveNames.begin(), problem::kObjectiveNames.end());
  if (const auto names = summary.find("objective_names"); names != summary.end()) {
    if (!names->is_array() || names->empty() || names->size() > 16) {
      return FieldError(path, "objective_names", "is not a list of 1 to 16 names");
    }
    run.objective_names.clear();
    for (const nlohmann::json& name : *names) {
      if (!name.is_string()) return FieldError(path, "objective_names", "holds a value that is not a string");
      run.objective_names.push_back(name.get<std::string>());
    }
  }
  const int columns = static_cast<int>(run.objective_names.size());
  absl::StatusOr<Eigen::MatrixXd> train = ReadFront(summary, path, "front_train", columns);
  if (!train.ok()) return train.status();
  absl::StatusOr<Eigen::MatrixXd> test = ReadFront(summary, path, "front_test", columns);
  if (!test.ok()) return test.status();
  if (train->rows() != test->rows()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": front_train has ", train->rows(),
                                                   " entries but front_test has ", test->rows()));
  }
  run.front_train = *std::move(train);
  run.front_test = *std::move(test);
  const auto reference = summary.find("reference_point");
  if (reference == summary.end() || !reference->is_array() || reference->empty() ||
      reference->size() > static_cast<size_t>(columns)) {
    return FieldError(path, "reference_point",
                      absl::StrCat("is missing or not a list of 1 to ", columns, " numbers (the minimised objectives)"));
  }
  run.reference_point.resize(static_cast<Eigen::Index>(reference->size()));
  for (int k = 0; k < static_cast<int>(reference->size()); ++k) {
    if (!(*reference)[static_cast<size_t>(k)].is_number()) {
      return FieldError(path, "reference_point", "is not a list of numbers");
    }
    run.reference_point[k] = (*reference)[static_cast<size_t>(k)].get<double>();
  }
  if (!summary.contains("config") || !summary["config"].is_object()) {
    return FieldError(path, "config", "is missing or not an object");
  }
  run.config = summary["config"];
  return run;
}

absl::StatusOr<std::vector<GenerationPoint>> LoadGenerations(const std::string& directory) {
  const std::string path = (fs::path(directory) / "generations.csv").string();
  absl::StatusOr<std::string> text = io::ReadFile(path);
  if (!text.ok()) return text.status();
  const std::vector<absl::string_view> lines = absl::StrSplit(*text, '\n', absl::SkipWhitespace());
  if (lines.empty() || !absl::StartsWith(lines[0], "generation,evaluations,hv,")) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": expected the header generation,evaluations,hv,front_size,seconds,episode_seeds"));
  }
  std::vector<GenerationPoint> points;
  for (size_t line = 1; line < lines.size(); ++line) {
    const std::vector<absl::string_view> cells = absl::StrSplit(lines[line], ',');
    GenerationPoint point;
    if (cells.size() < 3 || !absl::SimpleAtoi(cells[0], &point.generation) ||
        !absl::SimpleAtoi(cells[1], &point.evaluations) || !absl::SimpleAtod(cells[2], &point.hv)) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, " line ", line + 1, ": '", lines[line], "' is not generation,evaluations,hv,..."));
    }
    points.push_back(point);
  }
  return points;
}

std::string PolicyPath(const StoredRun& run, int id) {
  return (fs::path(run.directory) / "policies" / absl::StrCat(id, ".safetensors")).string();
}

absl::StatusOr<RunProblem> LoadRunProblem(const StoredRun& run) {
  nlohmann::json config = run.config;
  config.erase("algorithm");
  config.erase("algorithm_parameters");
  const std::string source = (fs::path(run.directory) / "summary.json").string() + " config";
  absl::StatusOr<proto::ExperimentConfig> parsed = ParseExperimentConfig(config.dump(), source);
  if (!parsed.ok()) return parsed.status();
  absl::StatusOr<ExperimentSettings> settings = ResolveExperimentConfig(*parsed);
  if (!settings.ok()) return absl::InvalidArgumentError(absl::StrCat(source, ": ", settings.status().message()));
  RunProblem problem;
  problem.spec = settings->problem;
  problem.test_seeds = problem::TestSeeds(run.seed, settings->test_seeds);
  return problem;
}

}  // namespace neuroaction::coordinator::report
