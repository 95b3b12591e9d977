# NeuroAction's service image: neuroaction-coordinator, neuroaction-worker and
# the other neuroaction-* service binaries on a slim Debian 12 runtime.
#
#   podman build -f deploy/Dockerfile -t localhost/neuroaction .        (or docker build)
#       builds from source (the default target; ~7 minutes of compiling on 2 cores)
#   podman build -f deploy/Dockerfile --target prebuilt --build-context prebuilt=build/bin \
#       -t localhost/neuroaction .
#       takes the binaries of a host build instead (built on Debian 12 too; seconds)
#
# BASE_IMAGE: any Debian 12 image; deploy/podman/setup.sh makes one offline
# (debootstrap from this machine's apt mirror) and prints it.
ARG BASE_IMAGE=debian:bookworm-slim

# Build stage: compiler and -dev packages from deploy/install-deps.sh.
FROM ${BASE_IMAGE} AS build
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --build-only && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DNEUROACTION_BUILD_TESTS=OFF -DNEUROACTION_BUILD_BENCHMARKS=OFF \
    && cmake --build /build -j"$(nproc)" \
    && mkdir /out && cp /build/bin/neuroaction-* /out/ && strip /out/*

# Runtime: the shared libraries the service binaries link, nothing else; an
# unprivileged user (uid 10001) owns the run directory /runs.
FROM ${BASE_IMAGE} AS runtime-base
RUN apt-get update \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
        libgrpc++1.51 libprotobuf32 libabsl20220623 libspdlog1.10 libfmt9 libsqlite3-0 \
    && rm -rf /var/lib/apt/lists/* /var/cache/apt/archives/*.deb \
    && useradd --uid 10001 --user-group --home-dir /runs --shell /usr/sbin/nologin neuroaction \
    && mkdir -p /runs && chown neuroaction:neuroaction /runs
WORKDIR /runs
EXPOSE 50050 50051

# Host-built binaries, from the build context named "prebuilt" (a folder
# holding neuroaction-coordinator, neuroaction-worker, ...).
FROM runtime-base AS prebuilt
COPY --from=prebuilt neuroaction-* /usr/local/bin/
USER 10001

# Default target: the binaries built from source above.
FROM runtime-base AS runtime
COPY --from=build /out/ /usr/local/bin/
USER 10001
