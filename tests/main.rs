//! The service's integration tests, one binary (each binary links the whole
//! dependency tree: one per file took most of a fresh `cargo test`). A
//! module per concern; `tests/browser/` is the explorer's browser test, run
//! by `scripts/browser-test.sh`.

mod api;
mod architecture;
mod cli;
mod dynamics;
mod sounding;
mod studies;
mod sweep;
