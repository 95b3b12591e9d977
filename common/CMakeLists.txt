# The libraries, one folder per layer; a folder only includes folders above
# it in this list (each line names what it uses besides std):
#   status    abseil (Status macros)
#   io        abseil, nlohmann_json, zlib (files, bounded JSON, gzip)
#   random    nothing else (the portable generators and draws)
#   metrics   Eigen, abseil, io (hypervolume, indicators, statistics, the hv/stats text files)
#   policy    random, io (safetensors files), Eigen, abseil
#   highway   random, Eigen (the simulator)
#   moea      metrics, random, io, status, proto messages
#   scenario  highway, io, random (env config JSON, scenario files)
#   render    highway, cairo
#   problem   highway, policy, scenario (the spec, objectives, seeds, hash,
#             the Evaluator interface)
#   problem/local  problem, highway, policy (episode runner, thread pool,
#             LocalEvaluator)
#   baseline  problem/local, moea, metrics, policy, highway (MORL-PG)
#   wire      problem, policy, highway, proto messages (neuroaction.v1 <->
#             problem types)
#   service   wire, problem/local, policy, proto services, gRPC (the servers,
#             the worker service, registration)
#   cli       absl flags (command-line plumbing every binary shares)
add_subdirectory(status)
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
add_subdirectory(service)
add_subdirectory(cli)
