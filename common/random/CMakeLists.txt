# random layer: a bit-exact port of the parts of numpy.random that
# highway-env's reset uses, and the portable uniform and Gaussian draws
# (portable_random.h) of the MOEAs and policies. Standard library only,
# because the simulator (std + Eigen + random) links it.
add_library(neuroaction_random
  uint128.cc
  seed_sequence.cc
  pcg64_state.cc
  pcg64.cc
  numpy_generator.cc)
neuroaction_strict(neuroaction_random)
target_include_directories(neuroaction_random PUBLIC ${PROJECT_SOURCE_DIR})
