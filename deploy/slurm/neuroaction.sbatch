#!/bin/bash
# NeuroAction on Slurm: one job, the evaluation workers as one job step (one
# worker per task of the allocation) and the coordinator as another step that
# shares the allocation with them (--overlap). The workers' addresses come from
# the job's environment (SLURM_JOB_NODELIST, SLURM_TASKS_PER_NODE, each node's
# NodeAddr): task i on a node listens on NEUROACTION_PORT + its local id.
#
#   sbatch [--nodes=K] [--ntasks=W] [--cpus-per-task=T] deploy/slurm/neuroaction.sbatch [coordinator flags]
#   e.g. sbatch --ntasks=8 --cpus-per-task=4 deploy/slurm/neuroaction.sbatch --config exp.json --seed 3
#
# The coordinator flags (--config, --algorithm, --seed, ...) are passed on; the
# run directory is NEUROACTION_OUT. Environment (sbatch exports yours):
#   NEUROACTION_BIN          folder with neuroaction-worker and neuroaction-coordinator
#                            (default: the one on PATH, else $SLURM_SUBMIT_DIR/build/bin)
#   NEUROACTION_OUT          run directory (default $SLURM_SUBMIT_DIR/runs/slurm-$SLURM_JOB_ID)
#   NEUROACTION_PORT         first worker port on each node (default 50051)
#   NEUROACTION_STATUS_PORT  the coordinator's status/health port (default 50050)
#   NEUROACTION_LISTEN_HOST  interface the processes bind (default 0.0.0.0)
#   NEUROACTION_SECURITY     security flags of every process (default --insecure:
#                            plaintext on the cluster network), e.g. "--tls-cert
#                            node.pem --tls-key node.key --tls-ca ca.pem --token-file
#                            token" (README.md, Securing a cluster); split on spaces
# Running more tasks than a node has CPUs needs `sbatch --overcommit`; the
# steps then overcommit too.
#SBATCH --job-name=neuroaction
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=2
#SBATCH --output=neuroaction-%j.out
set -euo pipefail

if [ -n "${NEUROACTION_BIN:-}" ]; then
  bin=$NEUROACTION_BIN
elif command -v neuroaction-coordinator >/dev/null 2>&1; then
  bin=$(dirname "$(command -v neuroaction-coordinator)")
else
  bin=$SLURM_SUBMIT_DIR/build/bin
fi
out=${NEUROACTION_OUT:-$SLURM_SUBMIT_DIR/runs/slurm-$SLURM_JOB_ID}
port=${NEUROACTION_PORT:-50051}
status_port=${NEUROACTION_STATUS_PORT:-50050}
listen_host=${NEUROACTION_LISTEN_HOST:-0.0.0.0}
threads=${SLURM_CPUS_PER_TASK:-1}
read -ra security <<<"${NEUROACTION_SECURITY:---insecure}"
step_flags=(--overlap)
if [ -n "${SLURM_OVERCOMMIT:-}" ]; then step_flags+=(--overcommit); fi

# The worker addresses, in task order: SLURM_TASKS_PER_NODE reads like
# "2(x3),1" (2 tasks on each of the first 3 nodes, then 1).
counts=()
IFS=, read -ra groups <<<"$SLURM_TASKS_PER_NODE"
for group in "${groups[@]}"; do
  if [[ $group =~ ^([0-9]+)\(x([0-9]+)\)$ ]]; then
    for ((i = 0; i < BASH_REMATCH[2]; i++)); do counts+=("${BASH_REMATCH[1]}"); done
  else
    counts+=("$group")
  fi
done
mapfile -t nodes < <(scontrol show hostnames "$SLURM_JOB_NODELIST")
addresses=()
for ((n = 0; n < ${#nodes[@]}; n++)); do
  host=$(scontrol show node -o "${nodes[n]}" | sed -n 's/.*NodeAddr=\([^ ]*\).*/\1/p')
  for ((local_id = 0; local_id < counts[n]; local_id++)); do
    addresses+=("${host:-${nodes[n]}}:$((port + local_id))")
  done
done
workers=$(IFS=,; echo "${addresses[*]}")
coordinator_host=$(scontrol show node -o "${nodes[0]}" | sed -n 's/.*NodeAddr=\([^ ]*\).*/\1/p')
echo "neuroaction: ${#addresses[@]} workers ($workers), $threads threads each"
echo "neuroaction: coordinator status at ${coordinator_host:-${nodes[0]}}:$status_port, run directory $out"

srun "${step_flags[@]}" --job-name=neuroaction-worker --ntasks="$SLURM_NTASKS" --cpus-per-task="$threads" \
  --kill-on-bad-exit=0 bash -c 'exec "$0" --listen "$1:$(($2 + SLURM_LOCALID))" --threads "$3" "${@:4}"' \
  "$bin/neuroaction-worker" "$listen_host" "$port" "$threads" "${security[@]}" &
workers_srun=$!
# Stopping: SIGTERM to the workers themselves (scancel --signal on their step;
# a signalled srun would SIGKILL them), which finish or hand back their batch.
stop_workers() {
  local step
  step=$(squeue -h -s -j "$SLURM_JOB_ID" -o '%i %j' | awk '$2 == "neuroaction-worker" {print $1}')
  if [ -n "$step" ]; then scancel --signal=TERM "$step" || true; fi
  wait "$workers_srun" 2>/dev/null || true
}
trap stop_workers EXIT

status=0
srun "${step_flags[@]}" --ntasks=1 --nodes=1 --cpus-per-task=1 \
  "$bin/neuroaction-coordinator" --out "$out" --workers "$workers" --listen "$listen_host:$status_port" \
  "${security[@]}" "$@" ||
  status=$?
echo "neuroaction: coordinator exited with $status"
exit "$status"
