#!/usr/bin/env bash
# Installs the dependencies, builds NeuroAction and runs the whole test suite.
#   bash deploy/test.sh              # RelWithDebInfo (-O2) build in build/
#   bash deploy/test.sh --sanitize   # ASan + UBSan build in build-sanitize/
# The normal run ends with the bounded fuzz stage (tests/fuzz/run.sh, clang in build-fuzz/;
# its cold build is the expensive part, docs/benchmarks.md "Fuzzing");
# NEUROACTION_SKIP_FUZZ=1 leaves it out. Before it, the ThreadSanitizer stage
# (tests/tsan/run.sh: the concurrent tests, gcc -fsanitize=thread in build-tsan/;
# docs/benchmarks.md "ThreadSanitizer"); NEUROACTION_SKIP_TSAN=1 leaves it out.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  cmake_args+=(-DNEUROACTION_SANITIZE=ON)
fi

bash deploy/install-deps.sh
# Ninja (install-deps) for new build trees, here and in the TSan and fuzz
# stages: it starts a target's compiles before the libraries it links are
# built, which Makefiles do not (docs/benchmarks.md "CI time"). A build tree
# made earlier keeps its generator; CMAKE_GENERATOR from the caller wins.
export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"
cmake -S . -B "$build_dir" "${cmake_args[@]}"
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" --timeout 900
if [ "${1:-}" != "--sanitize" ] && [ "${NEUROACTION_SKIP_TSAN:-0}" != 1 ]; then
  bash tests/tsan/run.sh
fi
if [ "${1:-}" != "--sanitize" ] && [ "${NEUROACTION_SKIP_FUZZ:-0}" != 1 ]; then
  bash tests/fuzz/run.sh
fi
