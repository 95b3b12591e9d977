# wire: the one place that converts between the neuroaction.v1 messages
# (proto/v1/) and our own types, for the coordinator and the worker alike:
# the problem spec, decision vectors, episode outcomes,
# candidate results, and the checks every Evaluate request passes.
add_library(neuroaction_wire
  problem_spec_proto.cc
  episode_outcome_proto.cc
  candidate_proto.cc
  request_validation.cc
)
neuroaction_strict(neuroaction_wire)
target_include_directories(neuroaction_wire PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_wire
  PUBLIC neuroaction_problem neuroaction_proto_messages Eigen3::Eigen absl::status absl::statusor
  PRIVATE neuroaction_highway neuroaction_policy absl::strings)
