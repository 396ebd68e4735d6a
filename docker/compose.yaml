# Local / single-host run of sailtrim.
#
#   docker compose -f docker/compose.yaml up --build
#
# Paths here are relative to this file, so the build context `..` is the
# repository root (the Dockerfile expects that).
name: sailtrim

services:
  sailtrim:
    image: sailtrim:dev
    build:
      context: ..
      dockerfile: docker/Dockerfile
    command: ["serve"]
    ports:
      - "8080:8080"
      # Metrics on their own port, published on the host's loopback only.
      - "127.0.0.1:9090:9090"
    environment:
      SAILTRIM_BIND: "0.0.0.0:8080"
      SAILTRIM_METRICS_BIND: "0.0.0.0:9090"
      # Solver pool size. Match it to the CPU limit below: the work is
      # CPU-bound (~20 ms of one core per solve), more threads than cores only
      # adds latency.
      SAILTRIM_WORKERS: "2"
      # Requests that may wait for a worker before new ones get 503;
      # unset = one per worker.
      # SAILTRIM_QUEUE: "4"
      SAILTRIM_DEADLINE_S: "10"
      SAILTRIM_MAX_BODY_BYTES: "1048576"
      # Comma-separated allowed browser origins; `none` = no cross-origin
      # access, `*` = any origin (without credentials).
      SAILTRIM_CORS_ORIGINS: "none"
      # Slow and stalled clients, connections and the shutdown (README,
      # "Operations"); these are the binary's defaults, spelled out.
      SAILTRIM_MAX_CONNECTIONS: "2048"
      SAILTRIM_HEADER_READ_TIMEOUT_S: "10"
      SAILTRIM_BODY_READ_TIMEOUT_S: "15"
      SAILTRIM_WRITE_TIMEOUT_S: "30"
      SAILTRIM_DRAIN_TIMEOUT_S: "15"
      RUST_LOG: "info"
    healthcheck:
      test: ["CMD", "/usr/local/bin/sailtrim", "healthcheck"]
      interval: 10s
      timeout: 5s  # > the subcommand's own 3 s timeout
      retries: 3
      start_period: 10s
    restart: unless-stopped
    # Must be > SAILTRIM_DRAIN_TIMEOUT_S (itself >= SAILTRIM_DEADLINE_S) so
    # that SIGTERM can drain in-flight requests before Docker sends SIGKILL.
    stop_signal: SIGTERM
    stop_grace_period: 20s
    user: "65532:65532"
    read_only: true
    tmpfs:
      - /tmp:size=16m,mode=1777
    cap_drop:
      - ALL
    security_opt:
      - "no-new-privileges:true"
    deploy:
      resources:
        limits:
          cpus: "2"
          # ~400 MiB per worker for a largest (4000-panel) request.
          memory: 1G
          pids: 256
        reservations:
          cpus: "0.5"
          memory: 256M
    logging:
      driver: json-file
      options:
        max-size: "10m"
        max-file: "3"
