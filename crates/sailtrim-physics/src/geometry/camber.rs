//! Mean camber lines: the flat plate and the NACA 4-digit family.

/// A section's mean camber line, used only through its slope at the control points.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Camber {
    #[default]
    FlatPlate,
    /// NACA 4-digit mean line: maximum camber `max_camber` (fraction of chord,
    /// the first digit / 100) at `max_camber_position` (fraction of chord,
    /// the second digit / 10).
    Naca4 {
        max_camber: f64,
        max_camber_position: f64,
    },
}

impl Camber {
    /// Parses the four digits of a NACA 4-digit designation (`"4412"`); the
    /// thickness digits are accepted and ignored (a VLM uses the camber line only).
    pub fn naca(designation: &str) -> Result<Camber, String> {
        let d = designation.trim();
        let digits: Vec<u32> = d.chars().filter_map(|c| c.to_digit(10)).collect();
        if digits.len() != 4 || d.chars().count() != 4 {
            return Err(format!(
                "expected a NACA 4-digit designation such as \"4412\", got \"{d}\""
            ));
        }
        let m = f64::from(digits[0]) / 100.0;
        let p = f64::from(digits[1]) / 10.0;
        if m == 0.0 {
            return Ok(Camber::FlatPlate);
        }
        if p == 0.0 {
            return Err(format!(
                "NACA {d}: a cambered section needs a non-zero camber position (second digit)"
            ));
        }
        Ok(Camber::Naca4 {
            max_camber: m,
            max_camber_position: p,
        })
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        match *self {
            Camber::FlatPlate => Ok(()),
            Camber::Naca4 {
                max_camber,
                max_camber_position,
            } => {
                if !max_camber.is_finite() || !(0.0..=0.2).contains(&max_camber) {
                    return Err(format!(
                        "max_camber must be within [0, 0.2] of the chord, got {max_camber}"
                    ));
                }
                if !max_camber_position.is_finite() || !(0.05..=0.95).contains(&max_camber_position)
                {
                    return Err(format!(
                        "max_camber_position must be within [0.05, 0.95] of the chord, got {max_camber_position}"
                    ));
                }
                Ok(())
            }
        }
    }

    /// Slope dz/dx of the camber line at chord fraction `x` (0 at the leading edge).
    pub fn slope(&self, x: f64) -> f64 {
        match *self {
            Camber::FlatPlate => 0.0,
            Camber::Naca4 {
                max_camber: m,
                max_camber_position: p,
            } => {
                if x < p {
                    2.0 * m / (p * p) * (p - x)
                } else {
                    2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x)
                }
            }
        }
    }

    /// Linear blend of two camber lines' slopes (for strips between sections).
    pub fn blended_slope(a: &Camber, b: &Camber, t: f64, x: f64) -> f64 {
        (1.0 - t) * a.slope(x) + t * b.slope(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn naca_4412_slope_vanishes_at_maximum_camber() {
        let c = Camber::naca("4412").unwrap();
        assert!(c.slope(0.4).abs() < 1e-15);
        assert!((c.slope(0.0) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn symmetric_sections_are_flat() {
        assert_eq!(Camber::naca("0012").unwrap(), Camber::FlatPlate);
        assert!(Camber::naca("44x2").is_err());
    }
}
