#!/usr/bin/env bash
# A coordinator and N evaluation workers as separate processes on this
# machine, talking gRPC over loopback: the distributed topology without
# containers or a scheduler. Waits for the experiment to finish and leaves
# nothing running (every worker is stopped by its PID, on success, failure or
# Ctrl-C).
#
#   deploy/local-cluster.sh N [coordinator flags]
#   e.g. deploy/local-cluster.sh 2 --out runs/two-workers --seed 3
#
# Environment: NEUROACTION_BIN (default build/bin of this checkout),
# NEUROACTION_PORT (first worker port, default 50051; worker i listens on
# 127.0.0.1:PORT+i), NEUROACTION_STATUS_PORT (the coordinator's status port,
# default 50050), NEUROACTION_WORKER_THREADS (default: the CPUs divided among
# the workers, at least 1). Exits with the coordinator's status.
set -euo pipefail

usage() { echo "usage: $0 N [coordinator flags]   (N = number of workers, 1..256)" >&2; exit 2; }
[ $# -ge 1 ] || usage
workers=$1; shift
[[ $workers =~ ^[0-9]+$ ]] && [ "$workers" -ge 1 ] && [ "$workers" -le 256 ] || usage

bin=${NEUROACTION_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/bin}
port=${NEUROACTION_PORT:-50051}
status_port=${NEUROACTION_STATUS_PORT:-50050}
threads=${NEUROACTION_WORKER_THREADS:-$(( $(nproc) / workers > 0 ? $(nproc) / workers : 1 ))}
for binary in neuroaction-worker neuroaction-coordinator neuroaction-health; do
  [ -x "$bin/$binary" ] || { echo "$0: $bin/$binary not found (build it, or set NEUROACTION_BIN)" >&2; exit 1; }
done

pids=()
coordinator=
stop_all() {
  local pid
  for pid in "${pids[@]}" $coordinator; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}" $coordinator; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}
trap stop_all EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

addresses=()
for ((i = 0; i < workers; i++)); do
  address=127.0.0.1:$((port + i))
  "$bin/neuroaction-worker" --listen "$address" --threads "$threads" &
  pids+=($!)
  addresses+=("$address")
  echo "local-cluster: worker $i (pid $!) at $address, $threads threads" >&2
done
# Each worker serves (its gRPC health service says so) before the coordinator
# starts, or has died, say on a busy port.
for ((i = 0; i < workers; i++)); do
  for _ in $(seq 100); do
    if ! kill -0 "${pids[i]}" 2>/dev/null; then
      echo "$0: worker $i (${addresses[i]}) exited at start" >&2
      exit 1
    fi
    if "$bin/neuroaction-health" --timeout 1s "${addresses[i]}" >/dev/null 2>&1; then continue 2; fi
    sleep 0.1
  done
  echo "$0: worker $i does not serve on ${addresses[i]} after 10 s" >&2
  exit 1
done

"$bin/neuroaction-coordinator" --workers "$(IFS=,; echo "${addresses[*]}")" \
  --listen "127.0.0.1:$status_port" "$@" &
coordinator=$!
echo "local-cluster: coordinator (pid $coordinator), status at 127.0.0.1:$status_port" >&2
status=0
wait "$coordinator" || status=$?
coordinator=
exit "$status"
