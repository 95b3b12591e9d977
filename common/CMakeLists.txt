# The libraries, one folder per layer; a folder only includes folders above
# it in this list:
#   io, random, metrics, policy   (ground floor: std, Eigen, abseil)
#   highway (simulator: std, Eigen, random), moea (metrics, proto messages)
#   problem (highway, policy), scenario (highway), render (highway)
#   problem/local (the episode runner and thread-pool evaluator)
#   baseline (problem, policy, highway, moea's Das-Dennis weights): MORL-PG
#   wire (neuroaction.v1 messages <-> problem types)
add_subdirectory(io)
add_subdirectory(random)
add_subdirectory(metrics)
add_subdirectory(policy)
add_subdirectory(highway)
add_subdirectory(moea)
add_subdirectory(scenario)
add_subdirectory(render)
add_subdirectory(problem)
add_subdirectory(baseline)
add_subdirectory(wire)
