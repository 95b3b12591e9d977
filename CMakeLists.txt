cmake_minimum_required(VERSION 3.25)
project(neuroaction VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# -O2 everywhere (RelWithDebInfo defaults to it); the instruction-count figures
# in docs/benchmarks.md are measured at this level.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

option(NEUROACTION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NEUROACTION_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NEUROACTION_BUILD_BENCHMARKS "Build benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Unity builds: CMake joins up to 8 sources of a target into one translation
# unit. Our libraries' sources share heavy headers (nlohmann's json, abseil,
# protobuf, gRPC) whose parsing and template instantiation was most of each
# file's compile time: joined, our libraries compile in about two thirds of
# the time, neuroaction_coordinator's 14 files in 45 % of it
# (docs/benchmarks.md "CI time"). Not for the simulator
# (per-file flags, measured as compiled; common/highway/CMakeLists.txt) or
# the generated protobuf code (proto/CMakeLists.txt). -DCMAKE_UNITY_BUILD=OFF
# rebuilds only the file you touched, for incremental work.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

option(NEUROACTION_TSAN "Build with ThreadSanitizer (the concurrent tests, tests/tsan/run.sh)" OFF)
option(NEUROACTION_FUZZ "Build tests/fuzz as libFuzzer targets (clang), everything with ASan and UBSan" OFF)

if(NEUROACTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NEUROACTION_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Our code gets libFuzzer's coverage instrumentation; only the fuzz
  # targets link the fuzzer runtime itself (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NEUROACTION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NEUROACTION_TSAN)
  if(NEUROACTION_SANITIZE OR NEUROACTION_FUZZ)
    message(FATAL_ERROR "NEUROACTION_TSAN cannot be combined with NEUROACTION_SANITIZE or NEUROACTION_FUZZ (ThreadSanitizer excludes AddressSanitizer)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  # protobuf's map_field.h with the layout of Debian's uninstrumented
  # libprotobuf (under TSan it grows MapFieldBase; the header says why).
  include_directories(BEFORE SYSTEM ${PROJECT_SOURCE_DIR}/tests/tsan/include)
endif()

# lld (deploy/install-deps.sh) links about three times faster than GNU ld
# (docs/benchmarks.md "CI time"); GNU ld where lld is not installed, for
# the programs that link-time optimise the simulator (common/highway/CMakeLists.txt),
# and in the sanitizer builds (not tried with lld there yet).
if(NOT NEUROACTION_SANITIZE AND NOT NEUROACTION_TSAN AND NOT NEUROACTION_FUZZ)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld NEUROACTION_HAVE_LLD)
  if(NEUROACTION_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# Bit-exactness with highway-env (float64 Python, evaluated left to right)
# requires that the compiler never fuses multiply-adds or reassociates.
add_compile_options(-ffp-contract=off -fno-fast-math)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(absl CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Our own targets compile with warnings as errors; third-party code (generated
# protobuf sources) does not go through this function.
function(neuroaction_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(NEUROACTION_SANITIZE)
    # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++
    # (std::regex, std::function) once the sanitizers instrument the code; it
    # stays a warning there and an error in the normal build.
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
  if(NEUROACTION_TSAN AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC warns that TSan does not model std::atomic_thread_fence, which
    # abseil's flag reads use (absl/flags/internal/sequence_lock.h): theirs,
    # read once on the main thread; a warning, not an error.
    target_compile_options(${target} PRIVATE -Wno-error=tsan)
  endif()
endfunction()

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(coordinator)
add_subdirectory(worker)
add_subdirectory(tools)

if(NEUROACTION_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
