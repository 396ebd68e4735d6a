//! Horizontal wind as a function of altitude: a table interpolated linearly.
//!
//! Components are east and north, m/s, in a fixed east–north–up frame (the
//! frame the equilibrium is solved in). Outside the table the wind is held at
//! the nearest row's value and the caller is told so.

use crate::vector::Vec2;

/// One row of a wind table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindRow {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    pub east_mps: f64,
    pub north_mps: f64,
}

impl WindRow {
    /// A row from a speed and the meteorological direction the wind blows
    /// **from**, degrees clockwise from north (a forecast's or a sounding's
    /// convention): a west wind (270°) blows towards the east,
    /// `east = −speed·sin(dir)`, `north = −speed·cos(dir)`. Multiples of 90°
    /// give exact components (no 1e-16 crumbs from `sin(π)`).
    pub fn from_speed_direction(altitude_m: f64, speed_mps: f64, direction_deg: f64) -> WindRow {
        let (s, c) = sin_cos_deg(direction_deg);
        WindRow {
            altitude_m,
            // + 0.0: a zero component is +0, not −0 (atan2 tells them apart).
            east_mps: -speed_mps * s + 0.0,
            north_mps: -speed_mps * c + 0.0,
        }
    }
}

/// `(sin, cos)` of an angle in degrees, exact at multiples of 90°.
fn sin_cos_deg(deg: f64) -> (f64, f64) {
    let r = deg.rem_euclid(360.0);
    match r {
        0.0 => (0.0, 1.0),
        90.0 => (1.0, 0.0),
        180.0 => (0.0, -1.0),
        270.0 => (-1.0, 0.0),
        _ => r.to_radians().sin_cos(),
    }
}

/// A validated wind table, rows in strictly increasing altitude.
#[derive(Debug, Clone, PartialEq)]
pub struct WindProfile {
    rows: Vec<WindRow>,
}

/// Why a wind table was rejected; `row` indexes the table as given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindError {
    #[error("a wind profile needs at least {min} rows, got {given}")]
    TooFewRows { given: usize, min: usize },
    #[error("a wind profile may have at most {max} rows, got {given}")]
    TooManyRows { given: usize, max: usize },
    #[error("row {row}: {field} must be a finite number")]
    NotFinite { row: usize, field: &'static str },
    #[error(
        "row {row}: altitudes must increase strictly ({altitude_m} m does not exceed the row before)"
    )]
    NotIncreasing { row: usize, altitude_m: f64 },
    #[error(
        "row {row}: the altitude must be within the atmosphere, −1 000 to 86 000 m, got {altitude_m} m"
    )]
    OutsideAtmosphere { row: usize, altitude_m: f64 },
    #[error("row {row}: a wind of {speed_mps} m/s (above {MAX_WIND_MPS} m/s) is not physical")]
    TooStrong { row: usize, speed_mps: f64 },
}

/// Strongest wind a row may give, m/s.
pub const MAX_WIND_MPS: f64 = 300.0;
/// Altitudes a row may give, m (a little below sea level for tables that start there).
pub const ALTITUDE_RANGE_M: std::ops::RangeInclusive<f64> = -1000.0..=86_000.0;

impl WindError {
    /// The row the error is about, and its field (empty: the whole row); `None`: the table.
    pub fn row(&self) -> Option<(usize, &'static str)> {
        match self {
            WindError::TooFewRows { .. } | WindError::TooManyRows { .. } => None,
            WindError::NotFinite { row, field } => Some((*row, field)),
            WindError::NotIncreasing { row, .. } | WindError::OutsideAtmosphere { row, .. } => {
                Some((*row, "altitude_m"))
            }
            WindError::TooStrong { row, .. } => Some((*row, "")),
        }
    }
}

/// Wind at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    /// (east, north), m/s.
    pub velocity_mps: Vec2,
    /// d(velocity)/d(altitude), 1/s.
    pub shear_per_s: Vec2,
    /// False when the altitude lies outside the table (the value is held).
    pub in_range: bool,
}

impl WindProfile {
    /// Validates a table (at most `max_rows` rows).
    pub fn new(rows: Vec<WindRow>, max_rows: usize) -> Result<WindProfile, WindError> {
        if rows.is_empty() {
            return Err(WindError::TooFewRows { given: 0, min: 1 });
        }
        if rows.len() > max_rows {
            return Err(WindError::TooManyRows {
                given: rows.len(),
                max: max_rows,
            });
        }
        for (i, r) in rows.iter().enumerate() {
            for (field, v) in [
                ("altitude_m", r.altitude_m),
                ("east_mps", r.east_mps),
                ("north_mps", r.north_mps),
            ] {
                if !v.is_finite() {
                    return Err(WindError::NotFinite { row: i, field });
                }
            }
            if i > 0 && r.altitude_m <= rows[i - 1].altitude_m {
                return Err(WindError::NotIncreasing {
                    row: i,
                    altitude_m: r.altitude_m,
                });
            }
            if !ALTITUDE_RANGE_M.contains(&r.altitude_m) {
                return Err(WindError::OutsideAtmosphere {
                    row: i,
                    altitude_m: r.altitude_m,
                });
            }
            let speed_mps = r.east_mps.hypot(r.north_mps);
            if speed_mps > MAX_WIND_MPS {
                return Err(WindError::TooStrong { row: i, speed_mps });
            }
        }
        Ok(WindProfile { rows })
    }

    pub fn rows(&self) -> &[WindRow] {
        &self.rows
    }

    /// Altitude range covered by the table, m.
    pub fn range_m(&self) -> (f64, f64) {
        (
            self.rows[0].altitude_m,
            self.rows[self.rows.len() - 1].altitude_m,
        )
    }

    /// Wind at `altitude_m`, linear between rows.
    pub fn at(&self, altitude_m: f64) -> Wind {
        let rows = &self.rows;
        let (lo, hi) = self.range_m();
        let held = |r: &WindRow| Wind {
            velocity_mps: Vec2::new(r.east_mps, r.north_mps),
            shear_per_s: Vec2::zeros(),
            in_range: false,
        };
        if rows.len() == 1 {
            return Wind {
                in_range: altitude_m == lo,
                ..held(&rows[0])
            };
        }
        if altitude_m < lo {
            return held(&rows[0]);
        }
        if altitude_m > hi {
            return held(&rows[rows.len() - 1]);
        }
        let k = rows
            .windows(2)
            .position(|w| altitude_m <= w[1].altitude_m)
            .unwrap_or(rows.len() - 2);
        let (a, b) = (&rows[k], &rows[k + 1]);
        let dh = b.altitude_m - a.altitude_m;
        let t = (altitude_m - a.altitude_m) / dh;
        let shear = Vec2::new(
            (b.east_mps - a.east_mps) / dh,
            (b.north_mps - a.north_mps) / dh,
        );
        Wind {
            velocity_mps: Vec2::new(
                a.east_mps + t * (b.east_mps - a.east_mps),
                a.north_mps + t * (b.north_mps - a.north_mps),
            ),
            shear_per_s: shear,
            in_range: true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shear() -> WindProfile {
        WindProfile::new(
            vec![
                WindRow {
                    altitude_m: 20_000.0,
                    east_mps: 10.0,
                    north_mps: 0.0,
                },
                WindRow {
                    altitude_m: 35_000.0,
                    east_mps: 30.0,
                    north_mps: -3.0,
                },
            ],
            100,
        )
        .unwrap()
    }

    #[test]
    fn two_rows_give_a_linear_shear() {
        let w = shear().at(27_500.0);
        assert!((w.velocity_mps[0] - 20.0).abs() < 1e-12);
        assert!((w.velocity_mps[1] + 1.5).abs() < 1e-12);
        assert!(w.in_range);
    }

    #[test]
    fn outside_the_table_the_wind_is_held_and_flagged() {
        let w = shear().at(40_000.0);
        assert_eq!(w.velocity_mps, Vec2::new(30.0, -3.0));
        assert!(!w.in_range);
    }

    #[test]
    fn a_west_wind_blows_towards_the_east_and_a_north_wind_towards_the_south() {
        let w = WindRow::from_speed_direction(0.0, 10.0, 270.0);
        assert_eq!((w.east_mps, w.north_mps), (10.0, 0.0));
        let n = WindRow::from_speed_direction(0.0, 10.0, 360.0);
        assert_eq!((n.east_mps, n.north_mps), (0.0, -10.0));
        // From the south-west (225°): towards the north-east.
        let sw = WindRow::from_speed_direction(0.0, 10.0, 225.0);
        let h = std::f64::consts::FRAC_1_SQRT_2 * 10.0;
        assert!((sw.east_mps - h).abs() < 1e-12 && (sw.north_mps - h).abs() < 1e-12);
    }

    #[test]
    fn unordered_rows_are_rejected() {
        let mut rows = shear().rows().to_vec();
        rows.swap(0, 1);
        assert!(matches!(
            WindProfile::new(rows, 100),
            Err(WindError::NotIncreasing { row: 1, .. })
        ));
    }
}
