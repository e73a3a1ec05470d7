//! Errors of building a 3D view, glTF file or picture.

use thiserror::Error;

/// Everything that can go wrong in `smact-view`.
#[derive(Debug, Error)]
pub enum ViewError {
    /// The bend could not be evaluated (e.g. a segment bent over 180 deg).
    #[error(transparent)]
    Bend(#[from] smact_bend::BendError),
    /// An option out of range.
    #[error("{field} = {value} is invalid: must be {allowed}")]
    Option {
        /// The option's name.
        field: &'static str,
        /// The value given.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// The picture backend failed.
    #[error("drawing the picture failed: {0}")]
    Draw(String),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, ViewError>;
