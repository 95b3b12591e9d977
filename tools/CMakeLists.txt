add_subdirectory(neuroaction)
add_subdirectory(neuroaction-health)
