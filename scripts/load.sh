#!/usr/bin/env bash
# Load test of POST /v1/analyze on the reference design against a release
# server on loopback. Bounded: each part runs for a fixed time; every request
# goes to 127.0.0.1 only.
#
# Modes (default: throughput):
#   throughput  `oha` (crates.io) at concurrency 1, 2, 8 and 64, next to the
#               in-process analysis rate measured in the same run
#   retry       overload (64 clients, 2 workers, queue 2) with a client that
#               honours Retry-After: answers, resets instead of answers, time
#               to success (scripts/load_clients.py)
#   slow        1000 stalled connections (nothing, a partial header, a header
#               whose body never comes) and a never-read streamed sweep against
#               a server capped at 500 connections, while an ordinary client is
#               served: what the server closed, its open files and RSS
#
# Usage: scripts/load.sh [seconds per part, default 10] [MODE...|all]
# SAILTRIM_BIN=path uses that binary instead of building the release one.
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-10}"
shift || true
modes=("$@")
[[ ${#modes[@]} -eq 0 ]] && modes=(throughput)
[[ "${modes[*]}" == all ]] && modes=(throughput retry slow)

bin="${SAILTRIM_BIN:-target/release/sailtrim}"
if [[ -z "${SAILTRIM_BIN:-}" ]]; then
  cargo build --release --locked --quiet --bin sailtrim
fi
body=target/load-reference.json
"$bin" example analyze >"$body"
port=18632
server=""

start_server() {
  env SAILTRIM_BIND="127.0.0.1:$port" RUST_LOG=warn "$bin" serve "$@" \
    >target/load-server.log 2>&1 &
  server=$!
  for _ in $(seq 1 100); do
    "$bin" healthcheck --url "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && return
    sleep 0.1
  done
  echo "the server did not start" >&2
  exit 1
}
stop_server() {
  if [[ -n "$server" ]]; then
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
    server=""
  fi
}
trap stop_server EXIT

for mode in "${modes[@]}"; do
  case "$mode" in
  throughput)
    command -v oha >/dev/null || cargo install --locked oha
    cargo bench --locked --bench analysis --no-run --quiet 2>/dev/null || true
    start_server
    echo "== in-process: analyses per second on one core (criterion, full analysis of the reference design)"
    cargo bench --locked --bench analysis -- --noplot full_analysis 2>/dev/null | grep -E "time:" || true
    for c in 1 2 8 64; do
      echo "== HTTP, concurrency $c, ${secs}s"
      oha --no-tui -z "${secs}s" -c "$c" -m POST -H 'content-type: application/json' -D "$body" \
        "http://127.0.0.1:$port/v1/analyze" | grep -E "Requests/sec|Slowest|Fastest|Average|50.00%|99.00%|\[2|\[5" || true
    done
    stop_server
    ;;
  retry)
    start_server --workers 2 --queue 2
    echo "== overload: 64 clients honouring Retry-After, 2 workers, queue 2, ${secs}s"
    python3 scripts/load_clients.py retry "http://127.0.0.1:$port" "$body" "$secs" 64
    echo "  server log lines: $(wc -l <target/load-server.log) (RUST_LOG=warn)"
    stop_server
    ;;
  slow)
    start_server --workers 2 --max-connections 500 --header-read-timeout-s 2 \
      --body-read-timeout-s 2 --write-timeout-s 3
    echo "== slow clients: 1000 stalled connections + a never-read sweep, cap 500, ${secs}s"
    python3 scripts/load_clients.py slow "http://127.0.0.1:$port" "$body" "$secs" 1000 "$server"
    stop_server
    ;;
  *)
    echo "unknown mode $mode (throughput, retry, slow, all)" >&2
    exit 2
    ;;
  esac
done
