#!/usr/bin/env bash
# The ThreadSanitizer stage of CI (deploy/test.sh): builds the tests of the
# concurrent parts (thread pool, local and remote evaluators, batch
# scheduler, worker pool, run status, worker service, the distributed mode
# with real coordinator, worker and status processes) with -fsanitize=thread in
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
# history_size=7 (the most, 4M accesses per thread; the default 2 keeps 128K):
# a suppressed gRPC hand-off is only recognised if the stack of its earlier
# access can still be restored, and a coordinator's call can stay in flight
# for seconds of the generation loop's work (a report "failed to restore the
# stack" for the write of CallbackUnaryCallImpl, suppressions.txt).
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ignore_noninstrumented_modules=1 history_size=7 log_path=$reports/report suppressions=$PWD/tests/tsan/suppressions.txt ${TSAN_OPTIONS:-}"
status=0
# Left out of coordinator_distributed_test (the distributed mode end to end,
# real coordinator, worker and status processes): the suite run (it needs the
# neuroaction CLI, whose report and render libraries this stage does not
# build), a worker registering mid-run (about a minute under TSan; the
# registration service is service_registration_test's) and the coordinator
# killed and resumed (its concurrency is the plain run's). Kept: a run on one
# and on three workers, a worker killed and another frozen mid-generation, the
# status service during a run, SIGTERM, no worker answering.
skip='DistributedTest\.(ASuiteOnWorkers|AWorkerStartedWithCoordinator|ACoordinatorKilledMidRun)'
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
