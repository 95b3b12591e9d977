# policy layer: the evolved MLP (SB3 A2C MlpPolicy actor), its decision-vector
# encoding, SB3-like initialisation and safetensors export. Knows nothing of
# the simulator, the MOEAs or gRPC.
add_library(neuroaction_policy
  architecture.cc
  layout.cc
  mlp_policy.cc
  action_selection.cc
  encoding.cc
  bounds.cc
  initialization.cc
  safetensors.cc
  policy_file.cc
)
neuroaction_strict(neuroaction_policy)
target_include_directories(neuroaction_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_policy
  PUBLIC Eigen3::Eigen absl::status absl::statusor absl::strings neuroaction_random
  PRIVATE neuroaction_io nlohmann_json::nlohmann_json)

