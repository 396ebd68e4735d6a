# syntax=docker/dockerfile:1
#
# sailtrim container image.
#
# The build context is the REPOSITORY ROOT, not docker/:
#
#     docker build -f docker/Dockerfile -t sailtrim:dev .
#
# Stages:
#   chef     Rust toolchain + a pinned cargo-chef
#   planner  computes recipe.json (the dependency skeleton: manifests + Cargo.lock)
#   cook     builds only the dependencies from recipe.json; this layer is cached
#            until Cargo.toml / Cargo.lock change, so source edits rebuild only
#            the workspace crates
#   builder  builds the real `sailtrim` binary
#   runtime  distroless cc (glibc, libgcc, CA certs; no shell), uid 65532
#
# The builder is Debian 12 (bookworm) so that the binary's glibc requirement
# matches the distroless cc-debian12 runtime. Keep the two in step.

# Images are pinned by tag. For fully reproducible builds, append the digest
# you have verified, e.g. `rust:1.95-slim-bookworm@sha256:...`.

# ---------------------------------------------------------------------------
FROM rust:1.95-slim-bookworm AS chef
ARG CARGO_CHEF_VERSION=0.1.78
ENV CARGO_TERM_COLOR=never
RUN cargo install cargo-chef --locked --version "${CARGO_CHEF_VERSION}" \
    && rm -rf "${CARGO_HOME}/registry" "${CARGO_HOME}/git"
WORKDIR /app

# ---------------------------------------------------------------------------
FROM chef AS planner
# Only what Cargo needs to see the workspace. Explicit paths (rather than
# `COPY . .`) keep target/, .git/ and editor files out of the recipe even
# without a .dockerignore.
COPY Cargo.toml Cargo.lock ./
COPY src/ src/
COPY benches/ benches/
COPY tests/ tests/
COPY crates/ crates/
RUN cargo chef prepare --recipe-path recipe.json

# ---------------------------------------------------------------------------
FROM chef AS cook
COPY --from=planner /app/recipe.json recipe.json
RUN cargo chef cook --release --locked --bin sailtrim --recipe-path recipe.json

# ---------------------------------------------------------------------------
FROM cook AS builder
COPY Cargo.toml Cargo.lock ./
COPY src/ src/
COPY benches/ benches/
COPY tests/ tests/
COPY crates/ crates/
# openapi/ is not a build input (only a test compares it with the code), so it
# is not copied: editing it does not invalidate this layer.
RUN cargo build --release --locked --bin sailtrim \
    && install -D -m 0755 target/release/sailtrim /out/sailtrim

# ---------------------------------------------------------------------------
FROM gcr.io/distroless/cc-debian12:nonroot AS runtime

ARG VERSION=0.1.0
ARG REVISION=unknown
ARG CREATED=unknown
ARG SOURCE=unknown
LABEL org.opencontainers.image.title="sailtrim" \
      org.opencontainers.image.description="HTTP service for the design analysis of aerodynamic sails that steer high-altitude balloons" \
      org.opencontainers.image.licenses="MIT OR Apache-2.0" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.revision="${REVISION}" \
      org.opencontainers.image.created="${CREATED}" \
      org.opencontainers.image.source="${SOURCE}" \
      org.opencontainers.image.base.name="gcr.io/distroless/cc-debian12:nonroot"

COPY --from=builder /out/sailtrim /usr/local/bin/sailtrim

# distroless :nonroot already runs as 65532; say so explicitly so that
# `runAsNonRoot` admission checks and readers of this file need not guess.
USER 65532:65532

# Locked down by default (README, "Operations"): no cross-origin browser
# access (set SAILTRIM_CORS_ORIGINS to your front end's origin), and /metrics
# only on its own port, which is not for the outside world.
ENV SAILTRIM_BIND=0.0.0.0:8080 \
    SAILTRIM_METRICS_BIND=0.0.0.0:9090 \
    SAILTRIM_CORS_ORIGINS=none \
    SAILTRIM_DRAIN_TIMEOUT_S=15 \
    RUST_LOG=info
EXPOSE 8080 9090

# `sailtrim healthcheck` GETs http://127.0.0.1:8080/healthz and exits 0 on 200
# (no curl in distroless). If you change the port in SAILTRIM_BIND, override
# this with `--url`.
HEALTHCHECK --interval=10s --timeout=5s --start-period=10s --retries=3 \
    CMD ["/usr/local/bin/sailtrim", "healthcheck"]

# The service drains in-flight requests on SIGTERM, for at most
# SAILTRIM_DRAIN_TIMEOUT_S.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/sailtrim"]
CMD ["serve"]
