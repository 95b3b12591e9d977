# Deployment tests: they run the real tools (kubectl, podman, Slurm) against the
# files in deploy/ and skip, saying why, where a tool cannot run.
neuroaction_test(deploy_k8s_test SOURCES k8s_manifests_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_k8s_test PRIVATE NEUROACTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
neuroaction_test(deploy_slurm_test SOURCES slurm_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_slurm_test PRIVATE NEUROACTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(binary neuroaction-coordinator neuroaction-worker)
  if(TARGET ${binary})
    add_dependencies(deploy_slurm_test ${binary})
  endif()
endforeach()
# The podman state (containers.conf, the cached base image tarball) lives in the build tree.
neuroaction_test(deploy_container_test SOURCES container_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_container_test PRIVATE NEUROACTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEUROACTION_PODMAN_STATE_DIR="${CMAKE_BINARY_DIR}/podman")
foreach(binary neuroaction-coordinator neuroaction-worker)
  if(TARGET ${binary})
    add_dependencies(deploy_container_test ${binary})
  endif()
endforeach()
