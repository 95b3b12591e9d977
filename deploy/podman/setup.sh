#!/usr/bin/env bash
# Prepares podman on this machine for deploy/Dockerfile and
# deploy/docker-compose.yml, without Docker Hub or any registry:
#   - STATE_DIR/containers.conf: runtime runc, network backend netavark,
#     default ulimits within this machine's hard limits (nofile = ulimit -Hn,
#     nproc 32768 or the hard limit if lower);
#   - the base image localhost/neuroaction-base:bookworm, a Debian 12 minbase
#     made with debootstrap from this machine's own apt mirror (read from
#     /etc/apt/sources* now) and `podman import`ed. Its tarball is cached in
#     STATE_DIR, so the ~50 s debootstrap runs once per STATE_DIR (delete
#     STATE_DIR/base-bookworm.tar to refresh it).
#
#   eval "$(deploy/podman/setup.sh build/podman)"   # sets CONTAINERS_CONF and BASE_IMAGE
#   podman build -f deploy/Dockerfile --build-arg BASE_IMAGE="$BASE_IMAGE" -t localhost/neuroaction .
#
# Prints the two assignments on stdout (exported); progress goes to stderr.
# Needs root (debootstrap), podman, runc, netavark, aardvark-dns, iptables and
# debootstrap (deploy/install-deps.sh).
set -euo pipefail

[ $# -eq 1 ] || { echo "usage: $0 STATE_DIR" >&2; exit 2; }
state=$(realpath -m "$1")
suite=bookworm
image=localhost/neuroaction-base:$suite
mkdir -p "$state"

for tool in podman runc netavark debootstrap iptables; do
  command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/lib/podman/$tool" ] ||
    { echo "$0: $tool is not installed (deploy/install-deps.sh)" >&2; exit 1; }
done

nofile=$(ulimit -Hn)
nproc=$(ulimit -Hu)
if [ "$nproc" = unlimited ] || [ "$nproc" -gt 32768 ]; then nproc=32768; fi
[ "$nofile" = unlimited ] && nofile=1048576
cat >"$state/containers.conf" <<CONF
# Written by deploy/podman/setup.sh for this machine.
[containers]
default_ulimits = ["nofile=$nofile:$nofile", "nproc=$nproc:$nproc"]

[engine]
runtime = "runc"

[network]
network_backend = "netavark"
CONF
export CONTAINERS_CONF=$state/containers.conf

# The first apt source of Debian's $suite main, one-line or deb822 format.
mirror() {
  local file
  for file in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$file" ] || continue
    awk -v suite="$suite" '$1 == "deb" {
        i = 2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
        if ($(i + 1) == suite) for (c = i + 2; c <= NF; c++) if ($c == "main") { print $i; exit }
      }' "$file"
  done
  for file in /etc/apt/sources.list.d/*.sources; do
    [ -f "$file" ] || continue
    awk -v suite="$suite" '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && (" " suites " ") ~ (" " suite " ") && (" " comps " ") ~ / main /) {
          split(uris, u, " "); print u[1]; found = 1; exit
        }
        types = uris = suites = comps = ""
      }
      /^[ \t]*$/ { flush(); next }
      /^Types:/ { sub(/^Types:[ \t]*/, ""); types = $0 }
      /^URIs:/ { sub(/^URIs:[ \t]*/, ""); uris = $0 }
      /^Suites:/ { sub(/^Suites:[ \t]*/, ""); suites = $0 }
      /^Components:/ { sub(/^Components:[ \t]*/, ""); comps = $0 }
      END { if (!found) flush() }' "$file"
  done
}

if ! podman image exists "$image"; then
  tarball=$state/base-$suite.tar
  if [ ! -s "$tarball" ]; then
    source_uri=$(mirror | head -n 1)
    [ -n "$source_uri" ] || { echo "$0: no apt source for Debian $suite main in /etc/apt/sources*" >&2; exit 1; }
    rootfs=$state/rootfs.$$
    trap 'rm -rf "$rootfs" "$tarball.tmp"' EXIT
    echo "setup: debootstrap --variant=minbase $suite from this machine's apt mirror (about a minute)" >&2
    start=$SECONDS
    debootstrap --variant=minbase "$suite" "$rootfs" "$source_uri" >"$state/debootstrap.log" 2>&1 ||
      { echo "$0: debootstrap failed, see $state/debootstrap.log" >&2; exit 1; }
    rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/lib/apt/lists/*
    tar --numeric-owner -C "$rootfs" -cf "$tarball.tmp" .
    mv "$tarball.tmp" "$tarball"
    rm -rf "$rootfs"
    echo "setup: base system in $((SECONDS - start)) s, cached as $tarball" >&2
  fi
  podman import --quiet --change 'CMD ["/bin/bash"]' "$tarball" "$image" >/dev/null
  echo "setup: imported $image" >&2
fi

echo "export CONTAINERS_CONF=$CONTAINERS_CONF"
echo "export BASE_IMAGE=$image"
