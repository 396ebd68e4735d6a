//! A radiosonde sounding as the request's wind (`wind.sounding: {format,
//! text}`), and where any wind column came from (the response's
//! `wind_source`).
//!
//! The text is read by `sailtrim-winds` into a column of levels, and the
//! column becomes the wind table through the same physics type as
//! `wind.profile` ([`WindProfile`]), each level a speed/direction row. Every
//! error points at `/wind/sounding/text` and its message names the line and
//! column of the text.
//!
//! After the solve, [`annotate`] says in the response what the column is
//! (rows, or the sounding's station and time), the altitudes its data cover,
//! and which of the balloon and the sail stand beyond them: there the wind
//! of the nearest data altitude is held (`wind.beyond_data: "hold"`, a
//! warning naming the altitudes) or the request is refused (`"refuse"`, a
//! 422 at `/wind/beyond_data`).

use serde::{Deserialize, Serialize};

use sailtrim_physics::wind::{WindProfile, WindRow as PhysicsWindRow};
use sailtrim_winds::{Format, Sounding as Column};

use super::request::{AnalysisRequest, BeyondData, Sounding, SoundingFormat, WindRow};
use super::response::AnalysisResponse;
use super::warning::Warning;
use super::{FieldError, InputError};

/// The text's pointer.
pub const TEXT_POINTER: &str = "/wind/sounding/text";
/// The warning's pointer.
pub const SOUNDING_POINTER: &str = "/wind/sounding";

/// Where a wind column came from and what it covers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SoundingSource {
    /// The format read (`wyoming_list`, `wyoming_csv`, `igra2`).
    pub format: String,
    /// Station identifier (Wyoming number and id, IGRA2 id); absent when the text carries none (Wyoming CSV).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub station: Option<String>,
    /// Station name, where the text gives one (Wyoming TEXT:LIST).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub station_name: Option<String>,
    /// UTC time, ISO 8601 (nominal time; Wyoming CSV: the release time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<String>,
    /// Station latitude, degrees north.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latitude_deg: Option<f64>,
    /// Station longitude, degrees east.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub longitude_deg: Option<f64>,
    /// Levels in the wind table.
    pub levels: usize,
    /// Levels read but left out: without a wind, without a height, or at an altitude already in the table.
    pub skipped_levels: usize,
    /// Lowest and highest geometric altitude of the data, m.
    pub data_altitude_range_m: [f64; 2],
}

impl From<SoundingFormat> for Format {
    fn from(f: SoundingFormat) -> Format {
        match f {
            SoundingFormat::Auto => Format::Auto,
            SoundingFormat::WyomingList => Format::WyomingList,
            SoundingFormat::WyomingCsv => Format::WyomingCsv,
            SoundingFormat::Igra2 => Format::Igra2,
        }
    }
}

/// Reads `sounding` into a column (the CLI's `--wind FILE` uses this too).
pub fn read(sounding: &Sounding) -> Result<Column, FieldError> {
    sailtrim_winds::parse(&sounding.text, sounding.format.into()).map_err(|e| FieldError {
        pointer: TEXT_POINTER.into(),
        message: format!(
            "{} sounding: {e}",
            format_label(sounding.format, &sounding.text)
        ),
    })
}

/// The format named in messages: the one asked for, or the one detected.
fn format_label(f: SoundingFormat, text: &str) -> &'static str {
    match f {
        SoundingFormat::Auto => sailtrim_winds::detect(text).map_or("auto", Format::name),
        other => Format::from(other).name(),
    }
}

/// The wind table of a column, and where it came from.
pub fn profile(
    sounding: &Sounding,
    max_rows: usize,
) -> Result<(WindProfile, SoundingSource), FieldError> {
    let column = read(sounding)?;
    let rows = column
        .levels
        .iter()
        .map(|l| PhysicsWindRow::from_speed_direction(l.altitude_m, l.speed_mps, l.direction_deg))
        .collect();
    let profile = WindProfile::new(rows, max_rows).map_err(|e| FieldError {
        pointer: TEXT_POINTER.into(),
        message: match e.row().and_then(|(row, _)| column.levels.get(row)) {
            Some(level) => format!("line {}: {e} (the level of that line)", level.line),
            None => format!(
                "the sounding's {} levels with a wind: {e}",
                column.levels.len()
            ),
        },
    })?;
    let s = column.skipped;
    let (lo, hi) = column.altitude_range_m();
    let source = SoundingSource {
        format: column.format.name().into(),
        station: column.station.clone(),
        station_name: column.station_name.clone(),
        time: column.time.clone(),
        latitude_deg: column.latitude_deg,
        longitude_deg: column.longitude_deg,
        levels: column.levels.len(),
        skipped_levels: s.without_wind + s.without_height + s.duplicate_altitude,
        data_altitude_range_m: [lo, hi],
    };
    Ok((profile, source))
}

/// Where the wind column of a response came from and how much of the
/// answer it covers (the response's `wind_source`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct WindSource {
    /// `profile` (the request's `wind.profile` rows) or `sounding` (`wind.sounding`).
    pub kind: WindSourceKind,
    /// Rows of the wind table the analysis used (a sounding: its levels with a height and a wind).
    pub rows: usize,
    /// The sounding read: format, station, time, levels kept and skipped (absent for `profile`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sounding: Option<SoundingSource>,
    /// Lowest and highest geometric altitude with data, m.
    pub data_altitude_range_m: [f64; 2],
    /// `wind.beyond_data` as applied.
    pub beyond_data: BeyondData,
    /// The points of the answer beyond the data, where the wind of the nearest data altitude was held (empty: the answer is all data).
    pub held: Vec<HeldWind>,
}

/// What the wind column is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum WindSourceKind {
    /// The rows of `wind.profile`.
    Profile,
    /// The levels of `wind.sounding`.
    Sounding,
}

/// A point of the answer at which the wind is not data but held.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct HeldWind {
    /// `balloon` or `sail` (its centre of mass).
    pub at: String,
    /// Its geometric altitude at the equilibrium, m.
    pub altitude_m: f64,
    /// The altitude whose wind was used there (the edge of the data), m.
    pub wind_of_altitude_m: f64,
}

/// The wind source of `request` as answered in `response`: the table's
/// rows or the sounding's header, the data range, and the balloon and sail
/// altitudes of `response.state` beyond it. `wind.beyond_data: "refuse"`
/// and a point beyond the data: a 422 at `/wind/beyond_data` naming the
/// altitudes; `hold`: a warning naming them. Also the sounding's header
/// warning. Call once per analysis response, after the solve, with the
/// sounding as the conversion read it (`sounding`; `None` for rows).
pub fn annotate(
    request: &AnalysisRequest,
    sounding: Option<&SoundingSource>,
    response: &mut AnalysisResponse,
) -> Result<(), InputError> {
    let wind = &request.wind;
    let (kind, rows, sounding, lo, hi) = match sounding {
        Some(source) => {
            let [lo, hi] = source.data_altitude_range_m;
            // Every level read is a row of the table.
            let n = source.levels;
            (WindSourceKind::Sounding, n, Some(source.clone()), lo, hi)
        }
        None => {
            let alt = wind.profile.iter().map(|r| match r {
                WindRow::Components(c) => c.altitude_m,
                WindRow::SpeedDirection(d) => d.altitude_m,
            });
            let lo = alt.clone().fold(f64::INFINITY, f64::min);
            let hi = alt.fold(f64::NEG_INFINITY, f64::max);
            (WindSourceKind::Profile, wind.profile.len(), None, lo, hi)
        }
    };
    let st = &response.state;
    let held: Vec<HeldWind> = [
        ("balloon", st.balloon_altitude_m),
        ("sail", st.sail_altitude_m),
    ]
    .into_iter()
    .filter_map(|(at, z)| {
        let edge = if z > hi {
            hi
        } else if z < lo {
            lo
        } else {
            return None;
        };
        Some(HeldWind {
            at: at.into(),
            altitude_m: z,
            wind_of_altitude_m: edge,
        })
    })
    .collect();
    let named: Vec<String> = held
        .iter()
        .map(|h| {
            format!(
                "the {} at {:.0} m (the wind of {:.0} m held)",
                h.at, h.altitude_m, h.wind_of_altitude_m
            )
        })
        .collect();
    let pointer = match kind {
        WindSourceKind::Sounding => SOUNDING_POINTER,
        WindSourceKind::Profile => "/wind/profile",
    };
    if !held.is_empty() && wind.beyond_data == BeyondData::Refuse {
        return Err(InputError::field(
            "/wind/beyond_data",
            format!(
                "the wind data cover {lo:.0} to {hi:.0} m and `beyond_data` is `refuse`, but the equilibrium has {}",
                named.join(" and ")
            ),
        ));
    }
    if let Some(source) = &sounding {
        response.warnings.push(Warning::field(
            SOUNDING_POINTER,
            format!(
                "wind from a {} sounding{}{}: {} levels ({} skipped), data from {lo:.0} to {hi:.0} m geometric altitude",
                source.format,
                source.station.as_ref().map(|s| format!(" of station {s}")).unwrap_or_default(),
                source.time.as_ref().map(|t| format!(" at {t}")).unwrap_or_default(),
                source.levels,
                source.skipped_levels,
            ),
        ));
    }
    if !held.is_empty() {
        response.warnings.push(Warning::field(
            pointer,
            format!(
                "beyond the wind data ({lo:.0} to {hi:.0} m): {}; that part of the answer is extrapolation, not data",
                named.join(" and ")
            ),
        ));
    }
    response.wind_source = Some(WindSource {
        kind,
        rows,
        sounding,
        data_altitude_range_m: [lo, hi],
        beyond_data: wind.beyond_data,
        held,
    });
    Ok(())
}
