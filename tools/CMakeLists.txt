add_subdirectory(neuroaction)
add_subdirectory(neuroaction-health)
add_subdirectory(neuroaction-status)
