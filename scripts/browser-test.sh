#!/usr/bin/env bash
# The design explorer's browser test: Debian's headless Chromium, driven by
# playwright-core (tests/browser), against the release binary. Installs what
# it needs: chromium from apt when /usr/bin/chromium is missing, and the
# locked npm packages (playwright-core, which downloads no browser of its own).
# `scripts/browser-test.sh --screenshot` regenerates docs/explorer.png instead.
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ ! -x /usr/bin/chromium ]]; then
  echo "== installing chromium (apt)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver >/dev/null
fi
command -v node >/dev/null || { echo "browser test: node is required" >&2; exit 1; }

echo "== npm ci (tests/browser)"
(cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)

echo "== release binary"
# $SAILTRIM_BIN (.ci/run's one release build; tests/browser/lib.mjs runs it),
# else this checkout's release build.
if [[ -z "${SAILTRIM_BIN:-}" ]]; then cargo build --release --locked --quiet --bin sailtrim; fi

cd tests/browser
if [[ "${1:-}" == "--screenshot" ]]; then
  node screenshot.mjs "${2:-../../docs/explorer.png}"
else
  echo "== explorer in headless chromium"
  node --test --test-concurrency=1 --test-reporter=spec explorer.test.mjs
fi
