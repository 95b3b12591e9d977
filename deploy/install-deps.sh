#!/usr/bin/env bash
# Installs every build and test dependency of NeuroAction from Debian 12's apt
# registry. Idempotent: packages already present are skipped, so running it on
# every build costs only a dpkg query.
#   bash deploy/install-deps.sh               # build, test and deployment tools
#   bash deploy/install-deps.sh --build-only  # what compiling needs (deploy/Dockerfile's build stage)
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  ninja-build  # deploy/test.sh's generator
  lld  # the linker (CMakeLists.txt): about three times faster than GNU ld
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libeigen3-dev libabsl-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev nlohmann-json3-dev zlib1g-dev libsqlite3-dev
)
if [ "${1:-}" != --build-only ]; then
  packages+=(
    # deploy/: containers (podman with runc and netavark; netavark needs
    # iptables), the offline base image, Slurm, the Kubernetes schema check.
    podman podman-compose runc netavark aardvark-dns iptables debootstrap
    slurmctld slurmd slurm-client munge
    python3-kubernetes
    # Cluster security tests make their certificates with the openssl tool.
    openssl
    # `neuroaction report` draws its plots with gnuplot's pngcairo terminal.
    gnuplot-nox
    # tests/fuzz/run.sh (CI's fuzz stage): clang 14 with its libFuzzer,
    # ASan and UBSan runtimes.
    clang libclang-rt-14-dev
  )
  # `kubectl kustomize` renders deploy/k8s; any kubectl will do, Debian's
  # kubernetes-client when there is none (it conflicts with other kubectl packages).
  if ! command -v kubectl >/dev/null 2>&1; then packages+=(kubernetes-client); fi
fi

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
