# baseline layer: MORL-PG, the paper's policy-gradient baseline (REINFORCE on
# linearly scalarised rewards, backpropagation on Eigen, Adam). Trains the
# same MlpPolicy network the MOEAs evolve; the coordinator scores its front.
add_library(neuroaction_baseline
  policy_gradient.cc
  adam.cc
  reinforce.cc
  morl_pg.cc
)
neuroaction_strict(neuroaction_baseline)
target_include_directories(neuroaction_baseline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_baseline
  PUBLIC neuroaction_problem_local neuroaction_policy neuroaction_highway Eigen3::Eigen absl::status absl::statusor
  PRIVATE neuroaction_moea neuroaction_metrics absl::strings)
