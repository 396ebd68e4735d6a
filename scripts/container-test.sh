#!/usr/bin/env bash
# CI stage: builds the offline image (docker/Containerfile.static, FROM scratch
# around the static release binary) and checks it in podman: read-only root
# and non-root user, the image's health check, the reference analysis and a
# sweep, the drain on SIGTERM, `podman kube play` of docker/k8s with its probes
# through the published port, and the Indexed Job's shards against one
# unsharded run (scripts/container_test.py says what each check proves).
#
#   bash scripts/container-test.sh
#   SAILTRIM_BIN=target/x86_64-unknown-linux-gnu/release/sailtrim bash scripts/container-test.sh
#
# Installs from Debian what is missing: podman, runc, catatonit (kube play's
# pause image is built from it locally, nothing is pulled), iptables (the port
# mappings) and python3-venv; PyYAML (pinned) into a venv. Runs as root, or
# with passwordless sudo (it runs itself again under sudo). Needs no image registry.
#
# Environment knobs:
#   SAILTRIM_BIN          the static binary to put in the image (else built
#                         by scripts/container.sh)
#   IMAGE                 image name                     (localhost/sailtrim:static)
#   CONTAINER_TEST_VENV   venv for PyYAML                (target/container-venv)
#   CONTAINER_TEST_PORT   first of 4 host ports, on 127.0.0.1 (18680)
set -euo pipefail
if [[ -n "${SAILTRIM_BIN:-}" ]]; then SAILTRIM_BIN=$(realpath "$SAILTRIM_BIN"); fi
cd "$(dirname "$0")/.."
start=$SECONDS

die() {
    printf 'container-test: FAILED: %s\n' "$*" >&2
    exit 1
}

# Rootful podman (rootless needs subuids and a user session): as root, or
# again under passwordless sudo.
if [[ $(id -u) != 0 ]]; then
    sudo -n true 2>/dev/null || die "needs root or passwordless sudo (rootful podman, apt-get)"
    exec sudo -n -E env "PATH=$PATH" bash "$0" "$@"
fi

echo "== podman and runc (Debian)"
need=()
for pair in podman:podman runc:runc catatonit:catatonit iptables:iptables; do
    command -v "${pair%%:*}" >/dev/null || need+=("${pair#*:}")
done
python3 -c 'import ensurepip, venv' 2>/dev/null || need+=(python3-venv)
if ((${#need[@]})); then
    echo "+ apt-get install ${need[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends \
        "${need[@]}" >/dev/null
fi
podman --version
CONTAINERS_CONF=$(bash scripts/container.sh conf)
export CONTAINERS_CONF

echo "== PyYAML venv"
venv=${CONTAINER_TEST_VENV:-target/container-venv}
if ! "$venv/bin/python" -c 'import yaml' 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input PyYAML==6.0.4
fi

echo "== image (scripts/container.sh)"
bin=$(bash scripts/container.sh binary)
SAILTRIM_BIN=$(realpath "$bin")
export SAILTRIM_BIN
SAILTRIM_BIN=$SAILTRIM_BIN bash scripts/container.sh image

echo "== checks in podman (scripts/container_test.py)"
"$venv/bin/python" scripts/container_test.py
echo "container-test: $((SECONDS - start)) s in all"
