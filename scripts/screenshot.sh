#!/usr/bin/env bash
# Regenerates docs/explorer.png (the README's picture of the design explorer)
# from the running page in headless Chromium; see scripts/browser-test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
exec bash scripts/browser-test.sh --screenshot "$PWD/docs/explorer.png"
