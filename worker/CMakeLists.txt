# worker: neuroaction-worker, a stateless gRPC evaluation worker. This folder
# holds only the binary's flags, wiring and signal handling; the service it
# serves (neuroaction.v1.Worker) and its registration with a coordinator are
# in common/service.
add_executable(neuroaction-worker main.cc)
neuroaction_strict(neuroaction-worker)
# The simulator link-time optimised (common/highway/CMakeLists.txt).
set_property(TARGET neuroaction-worker PROPERTY NEUROACTION_LTO ON)
target_link_libraries(neuroaction-worker PRIVATE
  neuroaction_service neuroaction_security_flags neuroaction_cli absl::flags absl::strings spdlog::spdlog)
