#!/usr/bin/env bash
# Builds the offline container image: the statically linked release binary,
# then docker/Containerfile.static (FROM scratch) around it with podman. Nothing
# is pulled from an image registry.
#
#   bash scripts/container.sh                 # binary + image sailtrim:static
#   bash scripts/container.sh binary          # only the binary; prints its absolute path
#   SAILTRIM_BIN=path bash scripts/container.sh   # image around that binary
#   bash scripts/container.sh conf            # writes the containers.conf that
#                                             # works here; prints its path
#
# Environment knobs:
#   SAILTRIM_BIN      a static binary already built (e.g. by .ci/run); it is
#                     checked to be static, then used as it is
#   IMAGE             image name                       (localhost/sailtrim:static)
#   CONTAINERS_CONF   podman's containers.conf; unset: the one this script
#                     writes to target/container/containers.conf (below)
#   PODMAN            podman command                   (podman)
#
# The binary: RUSTFLAGS="-C target-feature=+crt-static" cargo build --release
# --target x86_64-unknown-linux-gnu. The explicit --target keeps the flag off
# the build scripts and proc macros (which must stay dynamic) and puts the
# binary at target/x86_64-unknown-linux-gnu/release/sailtrim. Every crate is
# compiled again for that target (minutes on 2 cores, as long as a plain
# `cargo build --release`), so CI builds only this binary and gives it to all
# its stages (SAILTRIM_BIN).
#
# podman on these machines (../shared/design/ecosystem.md, "Containers on
# these machines"): Debian's podman 4.3 with runc (crun fails on hybrid
# cgroups), a containers.conf with no default ulimits and the cgroupfs
# manager. Install them with `apt-get install podman runc`.
set -euo pipefail
# A relative SAILTRIM_BIN is relative to where the script was started.
if [[ -n "${SAILTRIM_BIN:-}" ]]; then SAILTRIM_BIN=$(realpath "$SAILTRIM_BIN"); fi
cd "$(dirname "$0")/.."

TARGET=x86_64-unknown-linux-gnu
IMAGE=${IMAGE:-localhost/sailtrim:static}
PODMAN=${PODMAN:-podman}
OUT=target/container

die() {
    printf 'container.sh: %s\n' "$*" >&2
    exit 1
}

# Writes the containers.conf that works here, unless one is given.
containers_conf() {
    if [[ -z "${CONTAINERS_CONF:-}" ]]; then
        mkdir -p "$OUT"
        cat >"$OUT/containers.conf" <<'CONF'
# Written by scripts/container.sh: what podman 4.3 needs on these machines.
[containers]
# The default ulimits (nofile, nproc) cannot be set here.
default_ulimits = []

[engine]
cgroup_manager = "cgroupfs"
# crun fails on this machine's hybrid cgroups; runc works.
runtime = "runc"
CONF
        export CONTAINERS_CONF="$PWD/$OUT/containers.conf"
    fi
}

# Fails unless $1 is a statically linked executable.
check_static() {
    local bin=$1 info
    [[ -x "$bin" ]] || die "no executable at $bin"
    # `file` may be missing on a fresh machine: read the ELF program headers
    # instead (a dynamically linked binary has a PT_INTERP, the loader).
    info=$(LC_ALL=C readelf -lW "$bin" 2>/dev/null) || die "$bin is not an ELF file"
    if grep -q 'INTERP' <<<"$info"; then
        die "$bin is dynamically linked (it names a program interpreter); build it with +crt-static"
    fi
}

build_binary() {
    if [[ -n "${SAILTRIM_BIN:-}" ]]; then
        check_static "$SAILTRIM_BIN"
        printf '%s\n' "$SAILTRIM_BIN"
        return
    fi
    # RUSTFLAGS replaces, not extends, flags from elsewhere: keep the caller's.
    RUSTFLAGS="${RUSTFLAGS:+$RUSTFLAGS }-C target-feature=+crt-static" \
        cargo build --release --locked --quiet --target "$TARGET" --bin sailtrim >&2
    local bin="$PWD/target/$TARGET/release/sailtrim"
    check_static "$bin"
    printf '%s\n' "$bin"
}

build_image() {
    local bin=$1 context="$OUT/context"
    containers_conf
    command -v "$PODMAN" >/dev/null || die "podman not found (Debian: apt-get install podman runc)"
    # The image's whole file tree, copied in by one `COPY rootfs/ /` (a
    # directory's contents are copied with their modes, so /tmp keeps 1777;
    # a `COPY tmp/ /tmp/` would create /tmp as 0755, and podman gives a tmpfs
    # on /tmp the mode of the image's /tmp, whatever `--tmpfs ...,mode=` says).
    local root="$context/rootfs"
    rm -rf "$context"
    mkdir -p "$root/etc" "$root/tmp" "$root/usr/local/bin"
    chmod 0755 "$root" "$root/etc" "$root/usr" "$root/usr/local" "$root/usr/local/bin"
    chmod 1777 "$root/tmp"
    install -m 0755 "$bin" "$root/usr/local/bin/sailtrim"
    # The users and groups of distroless' base image.
    printf '%s\n' 'root:x:0:0:root:/root:/sbin/nologin' \
        'nobody:x:65534:65534:nobody:/nonexistent:/sbin/nologin' \
        'nonroot:x:65532:65532:nonroot:/home/nonroot:/sbin/nologin' >"$root/etc/passwd"
    printf '%s\n' 'root:x:0:' 'nobody:x:65534:' 'nonroot:x:65532:' >"$root/etc/group"
    chmod 0644 "$root/etc/passwd" "$root/etc/group"
    local revision created
    revision=$(git rev-parse HEAD 2>/dev/null || echo unknown)
    created=$(date -u +%Y-%m-%dT%H:%M:%SZ)
    "$PODMAN" build --quiet --format docker --pull=never \
        -f docker/Containerfile.static -t "$IMAGE" \
        --build-arg VERSION="$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n1)" \
        --build-arg REVISION="$revision" \
        --build-arg CREATED="$created" \
        "$context" >/dev/null
    echo "built $IMAGE ($(du -h "$root/usr/local/bin/sailtrim" | cut -f1) binary) from $bin" >&2
}

case "${1:-all}" in
    binary) build_binary ;;
    conf)
        unset CONTAINERS_CONF
        containers_conf
        printf '%s\n' "$CONTAINERS_CONF"
        ;;
    image | all)
        bin=$(build_binary)
        build_image "$bin"
        ;;
    *) die "usage: container.sh [all|image|binary|conf]" ;;
esac
