#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the paper's experiment
# on this machine (NSGA-II, population 50, 1000 evaluations, 2 episodes each,
# highway-v0 defaults), picks the knee policy of its front and renders it
# driving its run's first test seed as a frame strip.
#   bash deploy/main-job.sh [RUN_DIR]     (default RUN_DIR: runs/main)
set -euo pipefail
cd "$(dirname "$0")/.."
run_dir=${1:-runs/main}

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)" --target neuroaction neuroaction-coordinator

# --overwrite: running the main job again starts its run afresh.
build/bin/neuroaction-coordinator --out "$run_dir" --overwrite --local-workers "$(nproc)"
# The knee of the front on the held-out test objectives, driven on the run's
# first test seed (the same seeds its front_test was measured on).
knee=$(build/bin/neuroaction select "$run_dir" --knee --on test)
knee_path=$(printf '%s\n' "$knee" | sed -n 's/.*"path":"\([^"]*\)".*/\1/p')
first_test_seed=$(build/bin/neuroaction drive --policy "$knee_path" --test-seeds "$run_dir" \
  | sed -n '1s/^{"seed":\([0-9]*\),.*/\1/p')
build/bin/neuroaction drive --policy "$knee_path" --seeds "$first_test_seed" --render "$run_dir/knee_drive" >/dev/null

echo
echo "Pareto front of driving policies:"
echo "  $run_dir/summary.json     hypervolume (train/test), front objectives, config"
echo "  $run_dir/front.csv        one row per front policy: train and test objectives"
echo "  $run_dir/policies/        each front policy as SB3-loadable safetensors"
echo "  knee policy: $knee"
echo "  $run_dir/knee_drive/seed-$first_test_seed.png   the knee policy driving test seed $first_test_seed"
