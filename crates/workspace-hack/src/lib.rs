//! No code. This crate pins the features that `cargo test --workspace`
//! enables in shared dependencies, for the two crates the tests build again
//! in a nested cargo invocation: the FMU's shared library (`smact-fmu-ffi`,
//! built by `crates/cli/tests/cli/fmu.rs`) and the Python wheel
//! (`smact-python`, built by `maturin build` in
//! `crates/cli/tests/cli/python.rs`).
//!
//! Cargo resolves a dependency's features over the packages and targets of
//! one invocation. `cargo test --workspace` includes every member's
//! dev-dependencies (proptest turns on `rand/std`, criterion `serde/alloc`,
//! and so on), while `cargo build -p smact-fmu-ffi` includes none, so the
//! nested build saw other features of serde, rand, num-traits and syn,
//! gave them other hashes and compiled the whole workspace a second and a
//! third time (2026-12-25, clean clone: the Python test 161 s and the FMU
//! tests about 75 s of the 194 s the CLI test binary took). Both crates
//! depend on this one, whose dependencies carry the test build's features,
//! so the nested builds reuse its libraries and compile only themselves,
//! pyo3 and numpy.
//!
//! The list only affects build time, never a result. To check it after a
//! dependency change, compare the feature sets of the three builds (any
//! line the first command prints beyond the `smact` crates is an entry to
//! add here):
//!
//! ```text
//! t() { cargo tree "$@" --prefix none -f '{p} [{f}]' | sed 's/ (\*)//; s/ (proc-macro)//' | sort -u; }
//! diff <(t -p smact-fmu-ffi -e normal,build) <(t --workspace -e normal,build,dev) | grep '^<'
//! diff <(t -p smact-python -e normal,build) <(t --workspace -e normal,build,dev) | grep '^<'
//! ```
//!
//! This is the "workspace hack" of cargo-hakari, written by hand: the tool
//! would add a dependency on the hack to every member, where two need it.
