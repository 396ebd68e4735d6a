//! The one place the physics checks a number against what it must be:
//! finite, positive, at least zero, or within a range. Each check returns
//! the value or an [`OutOfRange`] that says what was expected and what came;
//! the caller adds *where* (a geometry [`Location`](crate::geometry::Location),
//! a problem [`Input`](crate::equilibrium::Input), a named quantity), so that
//! every module words the same rule the same way.

use std::fmt;

/// What a number must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expected {
    /// Not NaN or infinite.
    Finite,
    /// Finite and > 0.
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite and in `[min, max]`.
    Within { min: f64, max: f64 },
    /// Finite and in `(min, max]`.
    AboveAtMost { min: f64, max: f64 },
}

impl fmt::Display for Expected {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expected::Finite => f.write_str("a finite number"),
            Expected::Positive => f.write_str("a positive number"),
            Expected::NonNegative => f.write_str("a finite number ≥ 0"),
            Expected::Within { min, max } => write!(f, "within [{min}, {max}]"),
            Expected::AboveAtMost { min, max } => write!(f, "within ({min}, {max}]"),
        }
    }
}

/// A number that is not what it must be.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("must be {expected}, got {got}")]
pub struct OutOfRange {
    pub expected: Expected,
    pub got: f64,
}

fn require(ok: bool, expected: Expected, got: f64) -> Result<f64, OutOfRange> {
    if ok {
        Ok(got)
    } else {
        Err(OutOfRange { expected, got })
    }
}

/// `v` if it is finite.
pub fn finite(v: f64) -> Result<f64, OutOfRange> {
    require(v.is_finite(), Expected::Finite, v)
}

/// `v` if it is finite and > 0.
pub fn positive(v: f64) -> Result<f64, OutOfRange> {
    require(v.is_finite() && v > 0.0, Expected::Positive, v)
}

/// `v` if it is finite and ≥ 0.
pub fn non_negative(v: f64) -> Result<f64, OutOfRange> {
    require(v.is_finite() && v >= 0.0, Expected::NonNegative, v)
}

/// `v` if it is finite and in `[min, max]`.
pub fn within(v: f64, min: f64, max: f64) -> Result<f64, OutOfRange> {
    require(
        v.is_finite() && (min..=max).contains(&v),
        Expected::Within { min, max },
        v,
    )
}

/// `v` if it is finite and in `(min, max]`.
pub fn above_at_most(v: f64, min: f64, max: f64) -> Result<f64, OutOfRange> {
    require(
        v.is_finite() && v > min && v <= max,
        Expected::AboveAtMost { min, max },
        v,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_accepts_its_range_and_says_what_it_wanted_otherwise() {
        assert_eq!(positive(2.0), Ok(2.0));
        assert_eq!(positive(0.0).unwrap_err().expected, Expected::Positive);
        assert!(positive(f64::NAN).is_err());
        assert!(positive(f64::INFINITY).is_err());
        assert_eq!(non_negative(0.0), Ok(0.0));
        assert!(non_negative(-1e-300).is_err());
        assert!(finite(f64::NEG_INFINITY).is_err());
        assert_eq!(within(45.0, 0.0, 45.0), Ok(45.0));
        assert!(within(45.1, 0.0, 45.0).is_err());
        assert!(above_at_most(0.0, 0.0, 45.0).is_err());
        assert_eq!(above_at_most(45.0, 0.0, 45.0), Ok(45.0));
        assert_eq!(
            positive(-3.0).unwrap_err().to_string(),
            "must be a positive number, got -3"
        );
    }
}
