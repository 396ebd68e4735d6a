//! The crate's one integration-test binary.

mod bad_input;
mod siphon;
