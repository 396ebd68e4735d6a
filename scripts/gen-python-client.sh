#!/usr/bin/env bash
# Regenerates the Python client, clients/python, from the committed contract
# openapi/openapi.json with openapi-python-client (pinned, with ruff, in
# scripts/contract/requirements.txt). `bash scripts/gen-python-client.sh DIR`
# writes it to DIR instead: .ci/contract does that and diffs DIR against
# clients/python. The client's README is the template
# scripts/contract/python-templates/README.md.jinja.
set -euo pipefail
cd "$(dirname "$0")/.."

out="${1:-clients/python}"
# shellcheck source=contract/venv.sh
source scripts/contract/venv.sh

rm -rf "$out"
mkdir -p "$(dirname "$out")"
# The generator's post hooks (ruff) are looked up on PATH.
PATH="$contract_venv/bin:$PATH" openapi-python-client generate \
  --path openapi/openapi.json \
  --config scripts/contract/python-client.yaml \
  --custom-template-path scripts/contract/python-templates \
  --meta pdm \
  --fail-on-warning \
  --output-path "$out" >/dev/null
# ruff's cache is not part of the client.
rm -rf "$out/.ruff_cache"
echo "wrote $out"
