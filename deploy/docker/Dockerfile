# SPDX-License-Identifier: GPL-3.0-or-later
# buckled in a container, Debian 12, two stages (build context: the
# repository's root):
#   docker build -f deploy/docker/Dockerfile -t buckle/buckled:0.1.0 .
#   docker run -p 8080:8080 buckle/buckled:0.1.0
# The build stage has the -dev packages and installs the lib and server
# components into /out; the runtime stage has the shared libraries only
# (exactly the Depends of the buckled and libbuckle .debs, which
# tests/deploy/manifests.mjs checks against dpkg-shlibdeps), runs as a
# non-root user and checks /healthz.
ARG BUCKLE_VERSION=0.1.0

FROM debian:12 AS build
RUN apt-get update \
 && apt-get install -y --no-install-recommends build-essential cmake pkg-config \
        libgsl-dev libjansson-dev libmicrohttpd-dev zlib1g-dev nodejs npm ca-certificates \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY CMakeLists.txt LICENSE CHANGES openapi.yaml ./
COPY cmake/ cmake/
COPY include/ include/
COPY src/ src/
COPY docs/scene-actin.json docs/scene-microtubule.json docs/
COPY deploy/build.sh deploy/npm-ci.sh deploy/
COPY deploy/systemd/ deploy/systemd/
RUN ./deploy/build.sh /build -DCMAKE_INSTALL_PREFIX=/usr -DBK_WITH_TESTS=OFF \
        -DBK_WITH_BENCH=OFF -DBK_STATIC=OFF \
 && DESTDIR=/out cmake --install /build --component lib \
 && DESTDIR=/out cmake --install /build --component server \
 && rm -rf /out/lib/systemd /out/etc

FROM debian:12-slim AS runtime
ARG BUCKLE_VERSION
LABEL org.opencontainers.image.title="buckled" \
      org.opencontainers.image.description="HTTP/JSON daemon of buckle: overdamped stress relaxation in buckled rods" \
      org.opencontainers.image.version="${BUCKLE_VERSION}" \
      org.opencontainers.image.licenses="GPL-3.0-or-later"
RUN apt-get update \
 && apt-get install -y --no-install-recommends libgsl27 libjansson4 libmicrohttpd12 zlib1g \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --no-create-home --uid 10001 --shell /usr/sbin/nologin buckle
COPY --from=build /out/ /
USER 10001:10001
ENV BUCKLED_BIND=0.0.0.0 \
    BUCKLED_PORT=8080 \
    BUCKLED_CACHE_MB=128 \
    BUCKLED_SHUTDOWN_TIMEOUT=30
EXPOSE 8080
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
  CMD ["/bin/bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/${BUCKLED_PORT} && printf 'GET /healthz HTTP/1.0\\r\\n\\r\\n' >&3 && head -1 <&3 | grep -q ' 200 '"]
ENTRYPOINT ["/usr/bin/buckled"]
