# io layer: bounded file reads (regular files only, size and inflation caps),
# atomic writes, the bounded JSON reader and excerpts of bad values.
find_package(ZLIB REQUIRED)
add_library(neuroaction_io excerpt.cc file.cc json_reader.cc memory_limit.cc)
neuroaction_strict(neuroaction_io)
target_include_directories(neuroaction_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_io PUBLIC absl::status absl::statusor absl::strings absl::str_format nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB)
