# Deployment tests: they run the real tools (kubectl, podman, Slurm) against the
# files in deploy/ and the service binaries, and skip, saying why, where a tool
# cannot run. Each receives the source tree's path (deploy/ lives there).
function(deploy_test name source)
  cmake_parse_arguments(D "" "RESOURCE_LOCK" "" ${ARGN})
  neuroaction_test(${name} SOURCES ${source} LIBS nlohmann_json::nlohmann_json RESOURCE_LOCK ${D_RESOURCE_LOCK})
  target_compile_definitions(${name} PRIVATE NEUROACTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${D_UNPARSED_ARGUMENTS})
  foreach(binary neuroaction-coordinator neuroaction-worker neuroaction-status neuroaction-health)
    if(TARGET ${binary})
      add_dependencies(${name} ${binary})
    endif()
  endforeach()
endfunction()

deploy_test(deploy_health_check_test health_check_test.cc)
target_link_libraries(deploy_health_check_test PRIVATE gRPC::grpc++)
add_dependencies(deploy_health_check_test neuroaction-health)
deploy_test(deploy_k8s_test k8s_manifests_test.cc)
target_link_libraries(deploy_k8s_test PRIVATE absl::strings)
deploy_test(deploy_local_cluster_test local_cluster_test.cc)
deploy_test(deploy_slurm_test slurm_test.cc)
# The podman state (containers.conf, the cached base image tarball) lives in the build tree.
# Its tests build, tag and remove images in one store: one at a time (two at
# once failed 'podman rmi' with "invalid repository name" under ctest -j2).
deploy_test(deploy_container_test container_test.cc NEUROACTION_PODMAN_STATE_DIR="${CMAKE_BINARY_DIR}/podman"
  RESOURCE_LOCK podman)
