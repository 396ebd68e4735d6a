#!/usr/bin/env bash
# Contract test: schemathesis (PyPI) drives the live server with requests
# generated from the committed openapi/openapi.json, and fails on any 5xx and
# on any response that does not conform to the schema (status, content type,
# body). Runs from the repository root; builds nothing but the release binary.
set -euo pipefail
cd "$(dirname "$0")/.."

venv="${SCHEMATHESIS_VENV:-target/schemathesis-venv}"
version="4.32.5"
if [ ! -x "$venv/bin/schemathesis" ] || ! "$venv/bin/schemathesis" --version 2>/dev/null | grep -q "$version"; then
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input "schemathesis==$version"
fi

# The binary: $SAILTRIM_BIN (.ci/run's one release build), else this checkout's.
bin="${SAILTRIM_BIN:-target/release/sailtrim}"
if [ -z "${SAILTRIM_BIN:-}" ]; then cargo build --release --locked --quiet --bin sailtrim; fi
port="${SCHEMATHESIS_PORT:-18631}"
log="target/schemathesis-server.log"
SAILTRIM_BIND="127.0.0.1:$port" RUST_LOG=warn "$bin" serve >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  "$bin" healthcheck --url "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  sleep 0.1
done

echo "+ schemathesis run openapi/openapi.json --url http://127.0.0.1:$port"
SCHEMATHESIS_HOOKS=schemathesis_hooks PYTHONPATH="scripts${PYTHONPATH:+:$PYTHONPATH}" \
  "$venv/bin/schemathesis" run openapi/openapi.json \
  --url "http://127.0.0.1:$port" \
  --checks not_a_server_error,status_code_conformance,content_type_conformance,response_schema_conformance \
  --max-examples "${SCHEMATHESIS_MAX_EXAMPLES:-40}" \
  --generation-deterministic \
  --request-timeout 30 \
  --no-color
