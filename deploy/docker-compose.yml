# NeuroAction as containers: one coordinator and a scalable service of
# evaluation workers, which the coordinator finds by the service name: every
# replica answers to "worker", and `dns:///worker:50051` resolves to all.
#
#   eval "$(deploy/podman/setup.sh build/podman)"          # podman: config and offline base image
#   podman build -f deploy/Dockerfile --build-arg BASE_IMAGE="$BASE_IMAGE" -t localhost/neuroaction .
#   NEUROACTION_CONFIG=$PWD/exp.json podman-compose -f deploy/docker-compose.yml -p neuroaction up -d
#   podman wait neuroaction_coordinator_1; podman logs neuroaction_coordinator_1
#   podman cp neuroaction_coordinator_1:/runs/compose runs/compose      # the run directory
#   podman-compose -f deploy/docker-compose.yml -p neuroaction down -t 0 -v
#   podman network rm neuroaction_default                  # podman-compose 1.0.3 leaves it
#
# The number of workers is deploy.replicas (podman-compose 1.0.3 honours it
# and ignores --scale; with Docker, `docker compose up --scale worker=8` also
# works). Variables: NEUROACTION_IMAGE, NEUROACTION_CONFIG (experiment JSON,
# default deploy/k8s/experiment.json), NEUROACTION_RUN (run directory name in
# the volume), NEUROACTION_WORKER_THREADS, NEUROACTION_STATUS_PORT (host port
# for `neuroaction-status --coordinator 127.0.0.1:PORT`).
#
# The processes talk plaintext on the compose network, hence --insecure (a
# non-loopback --listen refuses plaintext without it); to encrypt and
# authenticate, mount certificates and a token and pass --tls-cert, --tls-key,
# --tls-ca and --token-file instead (README.md, Securing a cluster).
services:
  worker:
    image: ${NEUROACTION_IMAGE:-localhost/neuroaction:latest}
    command: ["neuroaction-worker", "--listen", "0.0.0.0:50051", "--threads", "${NEUROACTION_WORKER_THREADS:-1}",
              "--insecure"]
    deploy:
      replicas: 3
    # SIGTERM lets a worker finish its in-flight batch (up to 25 s, its
    # --grace); Docker honours this, podman-compose 1.0.3 uses `down -t`.
    stop_grace_period: 30s
    # The standard gRPC health service; the string form (a shell command)
    # because podman-compose 1.0.3 mangles the list form for every replica
    # after the first.
    healthcheck:
      test: "neuroaction-health 127.0.0.1:50051"
      interval: 5s
      timeout: 2s
      retries: 3
      start_period: 5s

  coordinator:
    image: ${NEUROACTION_IMAGE:-localhost/neuroaction:latest}
    command: ["neuroaction-coordinator", "--config", "/etc/neuroaction/experiment.json",
              "--out", "/runs/${NEUROACTION_RUN:-compose}",
              "--workers", "dns:///worker:50051", "--listen", "0.0.0.0:50050", "--insecure"]
    depends_on:
      - worker
    volumes:
      - runs:/runs
      - ${NEUROACTION_CONFIG:-./k8s/experiment.json}:/etc/neuroaction/experiment.json:ro
    ports:
      - "127.0.0.1:${NEUROACTION_STATUS_PORT:-50050}:50050"
    healthcheck:
      test: "neuroaction-health 127.0.0.1:50050"
      interval: 5s
      timeout: 2s
      retries: 3
      start_period: 5s

# The run directories (summary.json, front.csv, policies/, run.sqlite).
volumes:
  runs:
