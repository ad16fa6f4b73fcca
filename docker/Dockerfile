# The project's images, in two stages (build from the repository root):
#   docker build -f docker/Dockerfile --target build -t auv-pipeline-tracker:build .   every package of
#       scripts/bootstrap.sh and the whole build tree: what the tests run in (docker-compose.yml)
#   docker build -f docker/Dockerfile -t auv-pipeline-tracker:runtime .                the programs, their
#       configuration and runtime libraries only (cmake --install into /opt/auv), as a non-root user
#       (docker-compose.mission.yml)
# Layers are ordered so that a change in the sources rebuilds only the COPY and the build: the
# package layers depend on scripts/bootstrap.sh (build) and on this file (runtime) alone.
# Works with the classic builder (it builds the stages in order; the runtime stage is the last).

# The Debian packages of scripts/bootstrap.sh --tests (compilers, -dev packages, test tools): rebuilt
# only when that script changes.
FROM debian:12 AS deps
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /opt/auv
COPY scripts/bootstrap.sh scripts/bootstrap.sh
RUN ./scripts/bootstrap.sh --tests && rm -rf /var/lib/apt/lists/*

FROM deps AS build
COPY . .
RUN ./scripts/build.sh --tests /opt/auv/build
# What the runtime stage takes: the installed tree (cmake --install, README.md "Install and package"),
# the programs stripped of their debug information (about 44 MB each with it: RelWithDebInfo):
# /opt/auv/bin/auv_* and auv_run_mission, /opt/auv/share/auv/config and scripts. The programs find
# config/ beside their prefix (/opt/auv/bin/../share/auv/config).
RUN cmake --install /opt/auv/build --prefix /stage/opt/auv --strip >/dev/null && \
    install -D -m 0755 docker/entrypoint.sh /stage/opt/auv/docker/entrypoint.sh
CMD ["./scripts/test.sh"]

FROM debian:12 AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# Only what the programs load at run time: Fast DDS and its CDR library, yaml-cpp, OpenSSL
# (DDS-Security, the link's HMAC), cpp-httplib (auv_monitor), Python with matplotlib for the plots, the Discovery Server
# (fastdds-tools) and socat/procps for the launcher's serial link and process checks. python3-munkres
# is named so that matplotlib's fonttools takes it for its "python3-scipy | python3-munkres"
# dependency: scipy pulls pythran, g++ and the Boost headers (about 700 MB, measured).
RUN apt-get update -q && \
    apt-get install -y -q --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libssl3 libcpp-httplib0.11 \
      python3 python3-matplotlib python3-munkres python3-yaml fastdds-tools socat procps && \
    rm -rf /var/lib/apt/lists/* && \
    useradd --uid 1000 --user-group --create-home auv
WORKDIR /opt/auv
COPY --from=build /stage/opt/auv/ /opt/auv/
ENV PATH=/opt/auv/bin:$PATH
# Every program finds every library it links: a missing runtime package fails the build here, by name.
RUN missing=$(for f in bin/auv_*; do [ -L "$f" ] || ldd "$f" | sed -n "s|^\t*\(.*\) => not found|$f: \1|p"; done); \
    if [ -n "$missing" ]; then echo "runtime image: libraries not found:"; echo "$missing"; exit 1; fi
# Compose runs the containers as the invoking user (user: AUV_UID:AUV_GID), who has no home here.
ENV HOME=/tmp MPLCONFIGDIR=/tmp/matplotlib
USER auv
ENTRYPOINT ["/opt/auv/docker/entrypoint.sh"]
CMD ["auv_run_mission", "--out", "/tmp/run"]
