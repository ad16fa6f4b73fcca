# The project's image: Debian 12, the Debian packages of scripts/bootstrap.sh, the repository, a build.
# Build from the repository root:  docker build -f docker/Dockerfile -t auv-pipeline-tracker .
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src

# Dependencies first: this layer is rebuilt only when the package list changes.
COPY scripts/bootstrap.sh scripts/bootstrap.sh
RUN ./scripts/bootstrap.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN ./scripts/build.sh /src/build

# Default: every test, as CI runs it.
CMD ["./scripts/test.sh"]
