#!/usr/bin/env bash
# The ThreadSanitizer stage of CI (deploy/test.sh): builds the tests of the
# concurrent parts (thread pool, local and remote evaluators, batch
# scheduler, worker pool, run status, worker service, the distributed mode
# with real coordinator and worker processes) with -fsanitize=thread in
# build-tsan/ and runs them through ctest. Which tests: NEUROACTION_TSAN_TESTS
# in tests/CMakeLists.txt (ctest label "tsan"); only they and the binaries
# they start are built, not the whole tree, to keep CI near 25 minutes
# (docs/benchmarks.md "ThreadSanitizer").
#   bash tests/tsan/run.sh                   # build and run every tsan test
#   bash tests/tsan/run.sh -R ThreadPool     # extra ctest arguments
# Fails on the first report of any process, the test's own or a coordinator
# or worker it started (their stderr goes to files the tests read, so every
# report is also written to build-tsan/tsan-reports/ and printed here).
# Suppressions (tests/tsan/suppressions.txt) cover only frames inside
# Debian's uninstrumented gRPC, protobuf and abseil, never our code.
set -euo pipefail
cd "$(dirname "$0")/../.."

build_dir="${NEUROACTION_TSAN_BUILD_DIR:-build-tsan}"
jobs="$(nproc)"

# GCC, the compiler of the main build: no second toolchain needed, and its
# cold build of these targets is no slower than clang's. -O1 with minimal
# line tables halves the compile time of -O2 -g and keeps file:line in
# reports. CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache) is honoured from the
# environment by cmake itself.
cmake -S . -B "$build_dir" -DNEUROACTION_TSAN=ON -DNEUROACTION_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=TSan -DCMAKE_C_FLAGS="-O1 -g1" -DCMAKE_CXX_FLAGS="-O1 -g1"
cmake --build "$build_dir" -j"$jobs" --target neuroaction_tsan_tests

reports="$(cd "$build_dir" && pwd)/tsan-reports"
rm -rf "$reports"
mkdir -p "$reports"
# ignore_noninstrumented_modules: the accesses Debian's gRPC, protobuf and
# abseil make from their own (uninstrumented) code, through memcpy, epoll and
# the like, are not checked; their synchronisation is invisible to TSan.
# Children inherit the options (the tests start them with this environment).
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ignore_noninstrumented_modules=1 log_path=$reports/report suppressions=$PWD/tests/tsan/suppressions.txt ${TSAN_OPTIONS:-}"
status=0
# Left out: the one test whose timing assumes an uninstrumented worker (a batch
# of 8,000 episodes within its 120 s deadline; TSan makes the episodes about
# ten times slower). Its signal handling is covered by SigintWhenIdleExitsZero.
skip='WorkerProcessTest.SigtermFinishesTheBatchInFlightThenExitsZero'
ctest --test-dir "$build_dir" -L tsan -E "$skip" --output-on-failure -j"$jobs" --timeout 900 "$@" || status=$?
if compgen -G "$reports/report.*" > /dev/null; then
  for report in "$reports"/report.*; do
    echo "tsan: $report"
    cat "$report"
  done
  echo "tsan: ThreadSanitizer reports above (kept in $reports/)" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "tsan: a test failed (no ThreadSanitizer report)" >&2
  exit "$status"
fi
echo "tsan: every tsan test passed, no ThreadSanitizer report"
