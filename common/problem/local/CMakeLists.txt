# The local machinery of the problem layer: decoding a decision vector into
# its policy and rolling it out in the simulator (EvaluatePolicy), and the
# thread-pool LocalEvaluator that does so for whole batches in this process
# (the embedded mode, and what a worker runs for each request).
add_library(neuroaction_problem_local
  policy_evaluation.cc
  thread_pool.cc
  local_evaluator.cc
)
neuroaction_strict(neuroaction_problem_local)
target_include_directories(neuroaction_problem_local PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_problem_local
  PUBLIC neuroaction_problem neuroaction_highway neuroaction_policy Eigen3::Eigen absl::status absl::statusor
    Threads::Threads
  PRIVATE absl::strings)
