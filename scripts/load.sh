#!/usr/bin/env bash
# Load test of POST /v1/analyze on the reference design at concurrency 1, 2, 8
# and 64, with `oha` (crates.io), against a release server on loopback, next
# to the in-process analysis rate measured in the same run. Bounded: each
# level runs for a fixed time; every request goes to 127.0.0.1 only.
# Usage: scripts/load.sh [seconds per level, default 10]
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-10}"
command -v oha >/dev/null || cargo install --locked oha
cargo build --release --locked --quiet --bin sailtrim
cargo bench --locked --bench analysis --no-run --quiet 2>/dev/null || true

port=18632
SAILTRIM_BIND="127.0.0.1:$port" RUST_LOG=warn target/release/sailtrim serve >target/load-server.log 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  target/release/sailtrim healthcheck --url "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  sleep 0.1
done
body=target/load-reference.json
target/release/sailtrim example analyze >"$body"

echo "== in-process: analyses per second on one core (criterion, full analysis of the reference design)"
cargo bench --locked --bench analysis -- --noplot full_analysis 2>/dev/null | grep -E "time:" || true

for c in 1 2 8 64; do
  echo "== HTTP, concurrency $c, ${secs}s"
  oha --no-tui -z "${secs}s" -c "$c" -m POST -H 'content-type: application/json' -D "$body" \
    "http://127.0.0.1:$port/v1/analyze" | grep -E "Requests/sec|Slowest|Fastest|Average|50.00%|99.00%|\[2|\[5" || true
done
