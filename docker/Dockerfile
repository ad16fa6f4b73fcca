# The project's images, in two stages (build from the repository root):
#   docker build -f docker/Dockerfile --target build -t auv-pipeline-tracker:build .   every package of
#       scripts/bootstrap.sh and the whole build tree: what the tests run in (docker-compose.yml)
#   docker build -f docker/Dockerfile -t auv-pipeline-tracker:runtime .                the programs, their
#       configuration and runtime libraries only, as a non-root user (docker-compose.mission.yml)
# Layers are ordered so that a change in the sources rebuilds only the COPY and the build: the
# package layers depend on scripts/bootstrap.sh (build) and on this file (runtime) alone.
# Works with the classic builder (it builds the stages in order; the runtime stage is the last).

# The Debian packages of scripts/bootstrap.sh (compilers, -dev packages, test tools): rebuilt only
# when that script changes.
FROM debian:12 AS deps
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /opt/auv
COPY scripts/bootstrap.sh scripts/bootstrap.sh
RUN ./scripts/bootstrap.sh && rm -rf /var/lib/apt/lists/*

FROM deps AS build
COPY . .
RUN ./scripts/build.sh /opt/auv/build
# What the runtime stage takes: the programs, stripped of their debug information (about 44 MB each
# with it: RelWithDebInfo), in the build tree's layout (so the launcher's
# --build-dir finds them), the configuration and the run-time scripts. The programs find config/
# through the source path compiled in (/opt/auv), the same in both stages.
RUN mkdir -p /stage/build/services && \
    for f in build/services/*/auv_*; do \
      if [ -f "$f" ] && [ -x "$f" ]; then install -D -s -m 0755 "$f" "/stage/$f"; fi; \
    done && \
    cp -r config /stage/config && \
    mkdir -p /stage/scripts && \
    cp -r scripts/lib scripts/run_mission.sh scripts/run_fleet.sh scripts/plot_mission.py scripts/plot_fleet.py \
          /stage/scripts/ && \
    install -D -m 0755 docker/entrypoint.sh /stage/docker/entrypoint.sh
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
COPY --from=build /stage/ /opt/auv/
# Every program finds every library it links: a missing runtime package fails the build here, by name.
RUN missing=$(for f in build/services/*/auv_*; do ldd "$f" | sed -n "s|^\t*\(.*\) => not found|$f: \1|p"; done); \
    if [ -n "$missing" ]; then echo "runtime image: libraries not found:"; echo "$missing"; exit 1; fi
# Compose runs the containers as the invoking user (user: AUV_UID:AUV_GID), who has no home here.
ENV HOME=/tmp MPLCONFIGDIR=/tmp/matplotlib
USER auv
ENTRYPOINT ["/opt/auv/docker/entrypoint.sh"]
CMD ["./scripts/run_mission.sh", "--no-build", "--build-dir", "/opt/auv/build", "--out", "/tmp/run"]
