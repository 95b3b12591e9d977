#include "coordinator/report/study_plots.h"

#include <spawn.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/str_replace.h"
#include "common/io/file.h"
#include "common/metrics/number_format.h"
#include "common/metrics/sample_statistics.h"

extern char** environ;

namespace neuroaction::coordinator::report {
namespace {

namespace fs = std::filesystem;

constexpr char kPalette[] = "#1b6ca8 #d1495b #edae49 #00798c #66a182 #8e6c8a #30343f";

std::string Color(size_t index) {
  const std::vector<std::string> colors = absl::StrSplit(kPalette, ' ');
  return colors[index % colors.size()];
}

std::string Quoted(const std::string& text) { return absl::StrCat("\"", absl::StrReplaceAll(text, {{"\"", "\\\""}}), "\""); }

// Set by RunGnuplot: the PNG goes to gnuplot's standard output instead of
// the file a script names when it is run by hand.
constexpr char kPngToStdout[] = "neuroaction_png_to_stdout";

// The start of the script of figure `name`: drawn to ../<name>.png (the
// report directory) when run by hand in plots/.
std::string Preamble(const std::string& name, int width, int height) {
  return absl::StrCat("set terminal pngcairo size ", width, ",", height, " enhanced font 'DejaVu Sans,11'\n",
                      "if (!exists(\"", kPngToStdout, "\")) set output ", Quoted(absl::StrCat("../", name, ".png")),
                      "\n", "set encoding utf8\n", "set key outside right top\n", "set grid lc rgb '#dddddd'\n",
                      "set border lc rgb '#555555'\n");
}

// plots/<name>.gp, drawn to <name>.png in the report directory.
absl::Status WriteAndPlot(const std::string& plots_dir, const std::string& name, const std::string& script) {
  const std::string script_name = absl::StrCat(name, ".gp");
  if (absl::Status s = io::WriteFile((fs::path(plots_dir) / script_name).string(), script); !s.ok()) return s;
  return RunGnuplot(plots_dir, script_name, (fs::path(plots_dir).parent_path() / absl::StrCat(name, ".png")).string());
}

// A descriptor of an anonymous in-memory file for a child's output.
absl::StatusOr<int> MemoryFile(const char* name) {
  const int fd = ::memfd_create(name, MFD_CLOEXEC);
  if (fd < 0) return absl::InternalError(absl::StrCat("cannot create a memory file for gnuplot: ", std::strerror(errno)));
  return fd;
}

// Everything written to memory file `fd`, which is closed.
absl::StatusOr<std::string> TakeContents(int fd) {
  std::string contents;
  char buffer[1 << 16];
  ssize_t n = 0;
  while ((n = ::pread(fd, buffer, sizeof buffer, static_cast<off_t>(contents.size()))) > 0) {
    contents.append(buffer, static_cast<size_t>(n));
  }
  const int error = errno;
  ::close(fd);
  if (n < 0) return absl::InternalError(absl::StrCat("cannot read gnuplot's output: ", std::strerror(error)));
  return contents;
}

absl::StatusOr<std::string> PlotsDirectory(const std::string& report_dir) {
  const fs::path plots = fs::path(report_dir) / "plots";
  std::error_code error;
  fs::create_directories(plots, error);
  if (error) return absl::FailedPreconditionError(absl::StrCat("cannot create '", plots.string(), "': ", error.message()));
  return plots.string();
}

std::string Num(double value) { return metrics::FormatNumber(value); }

}  // namespace

absl::Status RunGnuplot(const std::string& directory, const std::string& script, const std::string& png) {
  // gnuplot runs in the plots directory (its scripts name files relative to
  // it), with no shell in between, so no path is ever interpreted. Its PNG
  // (standard output) and messages (standard error) go to memory, then to
  // their files through io::WriteFile like every file the report writes.
  absl::StatusOr<int> image = MemoryFile("gnuplot-png");
  if (!image.ok()) return image.status();
  absl::StatusOr<int> messages = MemoryFile("gnuplot-log");
  if (!messages.ok()) {
    ::close(*image);
    return messages.status();
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, directory.c_str());
  posix_spawn_file_actions_adddup2(&actions, *image, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, *messages, STDERR_FILENO);
  std::vector<std::string> argv_text = {"gnuplot", "-e", absl::StrCat(kPngToStdout, " = 1"), script};
  std::vector<char*> argv;
  for (std::string& text : argv_text) argv.push_back(text.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  int waited = 0;
  if (spawned == 0) {
    while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
  }
  const int wait_error = errno;
  absl::StatusOr<std::string> drawn = TakeContents(*image);
  absl::StatusOr<std::string> log = TakeContents(*messages);
  if (spawned == ENOENT) {
    return absl::FailedPreconditionError(
        "gnuplot is not installed (apt-get install gnuplot-nox; deploy/install-deps.sh installs it)");
  }
  if (spawned != 0) return absl::InternalError(absl::StrCat("cannot start gnuplot: ", std::strerror(spawned)));
  if (waited < 0) return absl::InternalError(absl::StrCat("waiting for gnuplot: ", std::strerror(wait_error)));
  if (!drawn.ok()) return drawn.status();
  if (!log.ok()) return log.status();
  if (absl::Status s = io::WriteFile((fs::path(directory) / (script + ".log")).string(), *log); !s.ok()) return s;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return absl::InternalError(absl::StrCat("gnuplot ", script, " in ", directory,
                                            " failed: ", log->empty() ? "(no output)" : *log));
  }
  return io::WriteFile(png, *drawn);
}

absl::StatusOr<Figure> PlotHypervolumeHistory(const Study& study, const std::string& report_dir) {
  absl::StatusOr<std::string> plots = PlotsDirectory(report_dir);
  if (!plots.ok()) return plots.status();
  std::string script = Preamble("hv_over_evaluations", 900, 520);
  absl::StrAppend(&script, "set xlabel 'evaluations'\nset ylabel 'hypervolume of the population front (training)'\n",
                  "set style fill transparent solid 0.18 noborder\n");
  std::vector<std::string> commands;
  size_t index = 0;
  for (const RunGroup& group : study.algorithms) {
    std::vector<std::vector<GenerationPoint>> histories;
    size_t rows = SIZE_MAX;
    for (const StoredRun& run : group.runs) {
      absl::StatusOr<std::vector<GenerationPoint>> history = LoadGenerations(run.directory);
      if (!history.ok()) return history.status();
      rows = std::min(rows, history->size());
      histories.push_back(*std::move(history));
    }
    if (histories.empty() || rows == 0) continue;
    std::string data = "# evaluations median q1 q3\n";
    for (size_t r = 0; r < rows; ++r) {
      std::vector<double> values;
      for (const auto& history : histories) values.push_back(history[r].hv);
      absl::StatusOr<double> median = metrics::Median(values);
      absl::StatusOr<double> q1 = metrics::Quantile(values, 0.25);
      absl::StatusOr<double> q3 = metrics::Quantile(values, 0.75);
      if (!median.ok() || !q1.ok() || !q3.ok()) return absl::InternalError("hypervolume history statistics failed");
      absl::StrAppend(&data, histories[0][r].evaluations, " ", Num(*median), " ", Num(*q1), " ", Num(*q3), "\n");
    }
    const std::string data_file = absl::StrCat("hv_", group.name, ".dat");
    if (absl::Status s = io::WriteFile((fs::path(*plots) / data_file).string(), data); !s.ok()) return s;
    const std::string title = group.name == group.algorithm ? DisplayName(group.algorithm) : group.name;
    commands.push_back(absl::StrCat(Quoted(data_file), " using 1:3:4 with filledcurves lc rgb '", Color(index),
                                    "' notitle"));
    commands.push_back(absl::StrCat(Quoted(data_file), " using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb '",
                                    Color(index), "' title ", Quoted(title)));
    ++index;
  }
  if (commands.empty()) return absl::NotFoundError("no generations.csv rows to plot");
  absl::StrAppend(&script, "plot ", absl::StrJoin(commands, ", \\\n     "), "\n");
  if (absl::Status s = WriteAndPlot(*plots, "hv_over_evaluations", script); !s.ok()) return s;
  return Figure{"hv_over_evaluations.png", "Hypervolume over evaluations",
                "Median over runs (line) and interquartile range (band) of the hypervolume of each generation's "
                "population front on its training seeds, per algorithm."};
}

absl::StatusOr<Figure> PlotDispersion(const std::vector<Table1Row>& rows, const std::string& report_dir) {
  absl::StatusOr<std::string> plots = PlotsDirectory(report_dir);
  if (!plots.ok()) return plots.status();
  std::string data = "# algorithm iqr/median(train) iqr/median(test)\n";
  for (const Table1Row& row : rows) {
    absl::StrAppend(&data, Quoted(row.display), " ", Num(row.train.median != 0 ? row.train.iqr / row.train.median : 0),
                    " ", Num(row.test.median != 0 ? row.test.iqr / row.test.median : 0), "\n");
  }
  if (absl::Status s = io::WriteFile((fs::path(*plots) / "dispersion.dat").string(), data); !s.ok()) return s;
  std::string script = Preamble("dispersion", 820, 460);
  absl::StrAppend(&script, "set style data histograms\nset style histogram clustered gap 1\n",
                  "set style fill solid 0.85 border -1\nset boxwidth 0.9\nset yrange [0:*]\n",
                  "set ylabel 'IQR / median of hypervolume'\n",
                  "plot 'dispersion.dat' using 2:xtic(1) title 'training seeds' lc rgb '", Color(0), "', \\\n",
                  "     '' using 3 title 'test seeds' lc rgb '", Color(1), "'\n");
  if (absl::Status s = WriteAndPlot(*plots, "dispersion", script); !s.ok()) return s;
  return Figure{"dispersion.png", "Normalised dispersion (paper Fig. 2)",
                "Interquartile range of the runs' hypervolume divided by its median, per algorithm, on the training "
                "and on the held-out test seeds."};
}

absl::StatusOr<Figure> PlotBudgetComparison(const BudgetComparison& comparison, const std::string& report_dir) {
  absl::StatusOr<std::string> plots = PlotsDirectory(report_dir);
  if (!plots.ok()) return plots.status();
  // One data block (gnuplot index) per group and side: the runs' hv_test.
  std::string data = "# hv_test per run; blocks: group 1 this study, group 1 compared, group 2 this study, ...\n";
  std::vector<std::string> tics, commands;
  const auto side_title = [](const char* which, const std::vector<BudgetComparisonRow>& rows, bool study) {
    std::set<double> budgets;
    for (const BudgetComparisonRow& row : rows) budgets.insert(study ? row.study.evaluations : row.compared.evaluations);
    return budgets.size() == 1 ? absl::StrCat(which, " (", EvaluationCount(*budgets.begin()), " evaluations / run)")
                               : std::string(which);
  };
  const std::string titles[2] = {side_title("this study", comparison.rows, true),
                                 side_title(comparison.compared_directory.c_str(), comparison.rows, false)};
  for (size_t g = 0; g < comparison.rows.size(); ++g) {
    const BudgetComparisonRow& row = comparison.rows[g];
    tics.push_back(absl::StrCat(Quoted(row.display), " ", g + 1));
    const BudgetSide* sides[2] = {&row.study, &row.compared};
    for (size_t side = 0; side < 2; ++side) {
      for (const double value : sides[side]->hv_test) absl::StrAppend(&data, Num(value), "\n");
      data += "\n\n";
      const std::string x = absl::StrCat("(", Num(static_cast<double>(g + 1) + (side == 0 ? 0.2 : -0.2)), ")");
      const size_t block = 2 * g + side;
      commands.push_back(absl::StrCat("'budget_hv_test.dat' index ", block, " using ", x,
                                      ":1 with boxplot lc rgb '", Color(side), "' ",
                                      g == 0 ? absl::StrCat("title ", Quoted(titles[side])) : "notitle"));
      commands.push_back(absl::StrCat("'budget_hv_test.dat' index ", block, " using ", x,
                                      ":1 with points pt 7 ps 0.8 lc rgb '#222222' notitle"));
    }
  }
  if (commands.empty()) return absl::NotFoundError("no compared groups to plot");
  if (absl::Status s = io::WriteFile((fs::path(*plots) / "budget_hv_test.dat").string(), data); !s.ok()) return s;
  std::string script = Preamble("budget_hv_test", 900, 520);
  absl::StrAppend(&script, "set key below\nset style fill solid 0.35 border -1\nset style boxplot nooutliers\n",
                  "set boxwidth 0.3\n",
                  "set xrange [0.4:", comparison.rows.size() + 0.6, "]\nset xtics (", absl::StrJoin(tics, ", "),
                  ")\nset ylabel 'hypervolume on the test seeds'\n", "plot ", absl::StrJoin(commands, ", \\\n     "),
                  "\n");
  if (absl::Status s = WriteAndPlot(*plots, "budget_hv_test", script); !s.ok()) return s;
  return Figure{"budget_hv_test.png", "Test hypervolume at both budgets",
                absl::StrCat("Each run's hypervolume on the held-out test seeds (points) and their box (median, "
                             "quartiles, whiskers to the extremes) per algorithm: ", titles[0], " and ", titles[1],
                             ".")};
}

absl::StatusOr<std::vector<Figure>> PlotFronts(const Study& study, const std::string& report_dir) {
  absl::StatusOr<std::string> plots = PlotsDirectory(report_dir);
  if (!plots.ok()) return plots.status();
  std::vector<std::string> commands_3d, commands_2d;
  size_t index = 0;
  for (const RunGroup& group : study.algorithms) {
    if (group.runs.empty()) continue;
    std::vector<const StoredRun*> runs;
    for (const StoredRun& run : group.runs) runs.push_back(&run);
    const StoredRun& best = BestRun(runs, ObjectiveSet::kTest);
    std::string data = absl::StrCat("# ", best.directory, ": speed reward, right-lane reward, collision (training)\n");
    for (Eigen::Index i = 0; i < best.front_train.rows(); ++i) {
      absl::StrAppend(&data, Num(0.0 - best.front_train(i, 0)), " ", Num(0.0 - best.front_train(i, 1)), " ",
                      Num(best.front_train(i, 2)), "\n");
    }
    const std::string data_file = absl::StrCat("front_", group.name, ".dat");
    if (absl::Status s = io::WriteFile((fs::path(*plots) / data_file).string(), data); !s.ok()) return s;
    const std::string title = absl::StrCat(group.name == group.algorithm ? DisplayName(group.algorithm) : group.name,
                                           " (", fs::path(best.directory).filename().string(), ")");
    commands_3d.push_back(absl::StrCat(Quoted(data_file), " using 1:2:3 with points pt 7 ps 1.1 lc rgb '", Color(index),
                                       "' title ", Quoted(title)));
    commands_2d.push_back(absl::StrCat(Quoted(data_file), " using 1:2 with points pt 7 ps 1.1 lc rgb '", Color(index),
                                       "' title ", Quoted(title)));
    ++index;
  }
  if (commands_3d.empty()) return absl::NotFoundError("no fronts to plot");
  std::string script_3d = Preamble("fronts_3d", 900, 640);
  absl::StrAppend(&script_3d, "set xlabel 'speed reward (sum of high\\_speed)'\n",
                  "set ylabel 'right-lane reward (sum)'\nset zlabel 'collision' rotate parallel\n",
                  "set view 62, 38\nset ticslevel 0\n", "splot ", absl::StrJoin(commands_3d, ", \\\n      "), "\n");
  if (absl::Status s = WriteAndPlot(*plots, "fronts_3d", script_3d); !s.ok()) return s;
  std::string script_2d = Preamble("fronts_speed_right_lane", 900, 560);
  absl::StrAppend(&script_2d, "set xlabel 'speed reward (sum of high\\_speed)'\n",
                  "set ylabel 'right-lane reward (sum)'\n", "plot ", absl::StrJoin(commands_2d, ", \\\n     "), "\n");
  if (absl::Status s = WriteAndPlot(*plots, "fronts_speed_right_lane", script_2d); !s.ok()) return s;
  return std::vector<Figure>{
      {"fronts_3d.png", "Pareto fronts in 3-D (paper Fig. 3)",
       "The front of each algorithm's best run (largest test hypervolume), training objectives shown as rewards: "
       "summed high_speed and right_lane rewards per episode (higher is better) and the collision rate (lower is "
       "better)."},
      {"fronts_speed_right_lane.png", "Speed vs right lane",
       "The same fronts projected on the speed and right-lane rewards."}};
}

}  // namespace neuroaction::coordinator::report
