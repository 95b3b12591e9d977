#!/usr/bin/env bash
# The bounded fuzz stage of CI (deploy/test.sh): builds the libFuzzer targets
# of tests/fuzz with clang, ASan and UBSan in build-fuzz/ and runs each one
# for a fixed time from its seed corpus, failing on the first crash, leak,
# sanitizer report, timeout (-timeout) or out-of-memory (-rss_limit_mb).
#   bash tests/fuzz/run.sh                 # every target, 10 s each
#   bash tests/fuzz/run.sh 600 scenario_fuzzer   # one target, 10 minutes
# Bounded because CI must stay near 25 minutes on two cores: a fixed time
# per target finds what is shallow (a new parser path that crashes on its
# first odd byte) and keeps the stage at a few minutes; the deep search is
# the long runs recorded in docs/benchmarks.md ("Fuzzing"), run by hand.
# A crash leaves its input as build-fuzz/fuzz-artifacts/<target>-crash-...;
# replay it with build-fuzz/bin/<target> FILE, fix the library, and add the
# file to tests/fuzz/corpus/<target>/ so ctest keeps it as a regression test.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds="${1:-10}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(env_config_fuzzer experiment_config_fuzzer scenario_fuzzer scenario_gzip_fuzzer safetensors_fuzzer
           objective_csv_fuzzer sample_fuzzer worker_request_fuzzer)
fi
build_dir="${NEUROACTION_FUZZ_BUILD_DIR:-build-fuzz}"

# -O1 with line tables: libFuzzer's recommendation, and half the compile
# time of -O2 -g. No NDEBUG, so Eigen's and our asserts are checked too.
cmake -S . -B "$build_dir" -DNEUROACTION_FUZZ=ON -DNEUROACTION_BUILD_BENCHMARKS=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_C_FLAGS="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only"
cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]}"

artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"

# One target's bounded run; its output goes to its log, its status is the run's.
fuzz_one() {
  local target="$1"
  # New inputs go to a scratch corpus; the seeds in the repository stay as they are.
  local scratch
  scratch="$(mktemp -d)"
  local status=0
  "$build_dir/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$scratch" "tests/fuzz/corpus/$target" \
      > "$artifacts/$target.log" 2>&1 || status=$?
  rm -rf "$scratch"
  return "$status"
}

# As many targets at a time as there are cores (each fuzzer is one process,
# one thread): the stage's wall time is the sum over rounds, not targets.
parallel="$(nproc)"
for ((first = 0; first < ${#targets[@]}; first += parallel)); do
  round=("${targets[@]:first:parallel}")
  pids=()
  for target in "${round[@]}"; do
    echo "fuzz: $target for ${seconds} s"
    fuzz_one "$target" &
    pids+=("$!")
  done
  failed=()
  for i in "${!round[@]}"; do
    if ! wait "${pids[$i]}"; then failed+=("${round[$i]}"); fi
  done
  for target in "${round[@]}"; do
    printf '%s: ' "$target"
    grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$artifacts/$target.log" | tr '\n' ' '
    echo
  done
  for target in "${failed[@]}"; do
    tail -n 60 "$artifacts/$target.log"
    echo "fuzz: $target FAILED; the input is in $artifacts/ (log: $artifacts/$target.log)" >&2
  done
  if [ ${#failed[@]} -gt 0 ]; then exit 1; fi
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, $parallel at a time, no crash"
