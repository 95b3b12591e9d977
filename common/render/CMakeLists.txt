# Cairo rendering of highway scenes: frames, frame strips, episodes.
add_library(neuroaction_render
  action_names.cc
  episode_render.cc
  frame_strip.cc
  scene_renderer.cc
  surface.cc
  viewport.cc)
neuroaction_strict(neuroaction_render)
target_include_directories(neuroaction_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_render PUBLIC neuroaction_highway PkgConfig::CAIRO
  absl::status absl::statusor absl::strings absl::str_format PRIVATE neuroaction_io)

