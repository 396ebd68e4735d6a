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
    environment:
      SAILTRIM_BIND: "0.0.0.0:8080"
      # Solver pool size. Match it to the CPU limit below: the work is
      # CPU-bound (~20 ms of one core per solve), more threads than cores only
      # adds latency.
      SAILTRIM_WORKERS: "2"
      # Requests that may wait for a worker before new ones get 503;
      # unset = one per worker.
      # SAILTRIM_QUEUE: "4"
      SAILTRIM_DEADLINE_S: "10"
      SAILTRIM_MAX_BODY_BYTES: "1048576"
      # Comma-separated allowed browser origins; unset, empty or `*` = any
      # origin (without credentials).
      # SAILTRIM_CORS_ORIGINS: "http://localhost:3000"
      RUST_LOG: "info"
    healthcheck:
      test: ["CMD", "/usr/local/bin/sailtrim", "healthcheck"]
      interval: 10s
      timeout: 5s  # > the subcommand's own 3 s timeout
      retries: 3
      start_period: 10s
    restart: unless-stopped
    # Must be >= SAILTRIM_DEADLINE_S + a few seconds so that SIGTERM can drain
    # in-flight requests before Docker sends SIGKILL.
    stop_signal: SIGTERM
    stop_grace_period: 15s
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
