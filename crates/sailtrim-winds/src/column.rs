//! From the levels a format reads to the wind column: levels without a
//! height or a wind are left out and counted, the rest become geometric
//! altitudes and are sorted, and a level at an altitude already in the column
//! is left out (the first one read is kept).

use sailtrim_physics::atmosphere::geometric_altitude_m;

use crate::{ErrorKind, Level, SoundingError};

/// Levels read but not in the column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Skipped {
    /// Levels with a height but no wind (speed or direction missing).
    pub without_wind: usize,
    /// Levels without a height (e.g. a surface or pressure-only level).
    pub without_height: usize,
    /// Levels at the altitude of a level kept before them.
    pub duplicate_altitude: usize,
}

/// One level as a format reads it, values in the column's units (gpm, m/s,
/// degrees, Pa, K); `None` where the text has the missing-value marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RawLevel {
    pub line: usize,
    pub height_gpm: Option<f64>,
    pub speed_mps: Option<f64>,
    pub direction_deg: Option<f64>,
    pub pressure_pa: Option<f64>,
    pub temperature_k: Option<f64>,
}

/// The column of `raw`; `end_line` is the line after the text's last (for
/// a sounding with no usable level).
pub(crate) fn column(
    raw: &[RawLevel],
    end_line: usize,
) -> Result<(Vec<Level>, Skipped), SoundingError> {
    let mut skipped = Skipped::default();
    let mut levels: Vec<Level> = Vec::with_capacity(raw.len());
    for r in raw {
        let Some(h) = r.height_gpm else {
            skipped.without_height += 1;
            continue;
        };
        let (Some(speed_mps), Some(direction_deg)) = (r.speed_mps, r.direction_deg) else {
            skipped.without_wind += 1;
            continue;
        };
        levels.push(Level {
            altitude_m: geometric_altitude_m(h),
            geopotential_height_m: h,
            speed_mps,
            direction_deg,
            pressure_pa: r.pressure_pa,
            temperature_k: r.temperature_k,
            line: r.line,
        });
    }
    // Stable: of levels at one altitude, the first read stays first.
    levels.sort_by(|a, b| a.altitude_m.total_cmp(&b.altitude_m));
    let before = levels.len();
    levels.dedup_by(|later, kept| later.altitude_m == kept.altitude_m);
    skipped.duplicate_altitude = before - levels.len();
    if levels.is_empty() {
        return Err(SoundingError::at(
            end_line,
            1,
            ErrorKind::NoWindLevels { read: raw.len() },
        ));
    }
    Ok((levels, skipped))
}

/// Checks a value read at `line`, `column` against the physical range of
/// its field.
pub(crate) fn check_range(
    value: f64,
    field: &'static str,
    range: std::ops::RangeInclusive<f64>,
    described: &'static str,
    line: usize,
    column: usize,
) -> Result<f64, SoundingError> {
    if range.contains(&value) {
        Ok(value)
    } else {
        Err(SoundingError::at(
            line,
            column,
            ErrorKind::OutOfRange {
                field,
                value,
                range: described,
            },
        ))
    }
}

/// The ranges every format checks.
pub(crate) mod ranges {
    use std::ops::RangeInclusive;
    pub const SPEED_MPS: RangeInclusive<f64> = 0.0..=300.0;
    pub const SPEED: &str = "0–300 m/s";
    pub const DIRECTION_DEG: RangeInclusive<f64> = 0.0..=360.0;
    pub const DIRECTION: &str = "0–360°";
    /// Geopotential metres: a little below sea level to the top of US76.
    pub const HEIGHT_GPM: RangeInclusive<f64> = -1000.0..=84_852.0;
    pub const HEIGHT: &str = "−1 000 to 84 852 gpm (the US 1976 atmosphere's top at 86 km)";
    pub const PRESSURE_PA: RangeInclusive<f64> = 0.0..=120_000.0;
    pub const PRESSURE: &str = "0–1 200 hPa";
    pub const TEMPERATURE_K: RangeInclusive<f64> = 100.0..=400.0;
    pub const TEMPERATURE: &str = "−173 to 127 °C";
}

/// 1 knot in m/s (exactly: one nautical mile of 1 852 m per hour).
pub(crate) const KNOT_MPS: f64 = 1852.0 / 3600.0;
/// 0 °C in K.
pub(crate) const ZERO_CELSIUS_K: f64 = 273.15;

/// A checked speed, direction, height, pressure and temperature from
/// numbers already in the column's units; each `(value, column)` names its
/// cell for the error.
pub(crate) struct Cells {
    pub line: usize,
}

impl Cells {
    pub fn speed(&self, v: Option<(f64, usize)>) -> Result<Option<f64>, SoundingError> {
        v.map(|(x, c)| {
            check_range(
                x,
                "wind speed",
                ranges::SPEED_MPS,
                ranges::SPEED,
                self.line,
                c,
            )
        })
        .transpose()
    }
    pub fn direction(&self, v: Option<(f64, usize)>) -> Result<Option<f64>, SoundingError> {
        v.map(|(x, c)| {
            check_range(
                x,
                "wind direction",
                ranges::DIRECTION_DEG,
                ranges::DIRECTION,
                self.line,
                c,
            )
        })
        .transpose()
    }
    pub fn height(&self, v: Option<(f64, usize)>) -> Result<Option<f64>, SoundingError> {
        v.map(|(x, c)| {
            check_range(
                x,
                "height",
                ranges::HEIGHT_GPM,
                ranges::HEIGHT,
                self.line,
                c,
            )
        })
        .transpose()
    }
    pub fn pressure(&self, v: Option<(f64, usize)>) -> Result<Option<f64>, SoundingError> {
        v.map(|(x, c)| {
            check_range(
                x,
                "pressure",
                ranges::PRESSURE_PA,
                ranges::PRESSURE,
                self.line,
                c,
            )
        })
        .transpose()
    }
    pub fn temperature(&self, v: Option<(f64, usize)>) -> Result<Option<f64>, SoundingError> {
        v.map(|(x, c)| {
            check_range(
                x,
                "temperature",
                ranges::TEMPERATURE_K,
                ranges::TEMPERATURE,
                self.line,
                c,
            )
        })
        .transpose()
    }
}

/// A number of a cell, or `None` for a blank one.
pub(crate) fn number(
    cell: &str,
    field: &'static str,
    line: usize,
    column: usize,
) -> Result<Option<f64>, SoundingError> {
    let t = cell.trim();
    if t.is_empty() {
        return Ok(None);
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        _ => Err(SoundingError::at(
            line,
            column,
            ErrorKind::NotANumber {
                field,
                text: t.to_string(),
            },
        )),
    }
}
