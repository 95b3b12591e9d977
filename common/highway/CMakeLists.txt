# The highway-v0 simulator: C++ standard library and Eigen only.
add_library(neuroaction_highway
  collision.cc config.cc controller.cc dynamics.cc env.cc idm.cc lane_occupancy.cc numerics.cc observation.cc road.cc)
neuroaction_strict(neuroaction_highway)
target_include_directories(neuroaction_highway PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_highway PUBLIC neuroaction_random Eigen3::Eigen)
# np.power(x, 2) in highway-env's IDM is libm's pow; keep g++ from turning
# std::pow(x, 2.0) into x * x (see idm.cc).
set_source_files_properties(idm.cc numerics.cc PROPERTIES COMPILE_OPTIONS "-fno-builtin-pow")
# One file per translation unit, as the instruction counts of
# docs/benchmarks.md were measured (and the flag above stays per file).
set_property(TARGET neuroaction_highway PROPERTY UNITY_BUILD OFF)

# glibc exports pow's kernel without the errno wrapper as a compatibility
# symbol; use it only if it links here and returns what pow returns (see
# LibmPowKernel in numerics.h). Anywhere else the plain pow is used.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-fno-builtin-pow")
check_cxx_source_runs([[
#include <cmath>
#include <cstring>
extern "C" double neuroaction_glibc_pow_kernel(double x, double y);
__asm__(".symver neuroaction_glibc_pow_kernel, __pow_finite@GLIBC_2.15");
int main() {
  volatile double x = 0.9;
  for (int i = 0; i < 1000; ++i, x = x + 0.0003) {
    const double y = 3.5 + i * 0.001;
    const double a = std::pow(x, y);
    const double b = neuroaction_glibc_pow_kernel(x, y);
    if (std::memcmp(&a, &b, sizeof a) != 0) return 1;
  }
  return 0;
}
]] NEUROACTION_HAVE_GLIBC_POW_FINITE)
unset(CMAKE_REQUIRED_FLAGS)
if(NEUROACTION_HAVE_GLIBC_POW_FINITE)
  target_compile_definitions(neuroaction_highway PUBLIC NEUROACTION_HAVE_GLIBC_POW_FINITE)
endif()

# Link-time optimisation of the simulator: its hot loop crosses files (IDM,
# controllers, lane index, collisions) and inlining across them saves about
# 4% of the instructions per step (docs/benchmarks.md). Floating point is
# unaffected: no fast-math, no contraction. One partition keeps the .symver
# directive of numerics.h next to the calls it renames. Off in sanitizer
# and fuzz builds, where it only slows the link (and clang has no
# -flto-partition).
# The optimisation runs in the link of each program whose target has the
# property NEUROACTION_LTO (the shipped binaries, the benchmarks and the
# golden test), with GNU ld, which runs GCC's LTO plugin (lld cannot). Every
# other program (most tests) links the machine code that the fat objects also
# hold, compiled from the same sources with the same flags: redoing the LTO
# in each of ~50 test links cost about 4 s of CPU per link (docs/benchmarks.md
# "CI time").
include(CheckIPOSupported)
check_ipo_supported(RESULT neuroaction_highway_ipo OUTPUT neuroaction_highway_ipo_error LANGUAGES CXX)
if(neuroaction_highway_ipo AND NOT NEUROACTION_SANITIZE AND NOT NEUROACTION_FUZZ AND NOT NEUROACTION_TSAN)
  set_property(TARGET neuroaction_highway PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
  target_compile_options(neuroaction_highway PRIVATE -ffat-lto-objects)
  target_link_options(neuroaction_highway INTERFACE
    "$<IF:$<BOOL:$<TARGET_PROPERTY:NEUROACTION_LTO>>,-flto-partition=one;-fuse-ld=bfd,-fno-lto>")
endif()
