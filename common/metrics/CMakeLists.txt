# metrics layer: Pareto sorting, hypervolume, IGD/IGD+, knee points, sample
# statistics, and the text files of hv and stats (objective CSV, samples).
# Depends on Eigen, absl and io (excerpts of bad values) only.
add_library(neuroaction_metrics
  number_format.cc
  pareto.cc
  hypervolume.cc
  inverted_generational_distance.cc
  knee_point.cc
  sample_statistics.cc
  rank_sum_test.cc
  number_parse.cc
  objective_csv.cc
  sample_text.cc
)
neuroaction_strict(neuroaction_metrics)
target_include_directories(neuroaction_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_metrics PUBLIC Eigen3::Eigen absl::status absl::statusor absl::strings
  PRIVATE neuroaction_io)
