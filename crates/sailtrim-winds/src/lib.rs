//! Winds as planners have them, read into a wind column: radiosonde
//! soundings in the University of Wyoming's TEXT:LIST and TEXT:CSV answers
//! and in IGRA2 version 2 data records (NOAA NCEI).
//!
//! This crate only parses: no HTTP, no JSON, no physics beyond the one
//! conversion below. [`parse`] takes the text as the server sent it and a
//! [`Format`] ([`Format::Auto`] detects the format by content) and returns a
//! [`Sounding`]: the station and time its header carries, and its
//! [`Level`]s **sorted by geometric altitude**, each with the wind speed
//! (m/s) and the meteorological direction it blows *from* (degrees clockwise
//! from north), and the pressure and temperature where the sounding gives
//! them.
//!
//! # What is kept
//! - Levels without a wind (speed or direction missing) or without a height
//!   are skipped and counted in [`Skipped`]; a level at the altitude of one
//!   kept before it (after sorting) is skipped too (a wind column needs
//!   strictly increasing altitudes).
//! - Missing-value markers: Wyoming leaves the cell blank; IGRA2 writes
//!   `-9999` (missing) and `-8888` (removed by quality control).
//! - Speeds in knots (Wyoming `SKNT` / `knot`) become m/s at exactly
//!   1 kn = 1852/3600 m/s; IGRA2 speeds are tenths of m/s.
//!
//! # Heights
//! All three formats give heights as **geopotential** metres (gpm,
//! `H = Φ/g0`, g0 = 9.806 65 m/s²). The column is in **geometric**
//! altitude `z`, converted as the US Standard Atmosphere 1976 does:
//!
//! `z = r0·H / (r0 − H)`, r0 = 6 356 766 m
//!
//! ([`sailtrim_physics::atmosphere::geometric_altitude_m`], r0 =
//! [`sailtrim_physics::atmosphere::EARTH_RADIUS_US76_M`], an effective radius
//! consistent with g0; no latitude dependence). At 30 km, `z − H` is 142 m.
//!
//! # Errors
//! A malformed sounding is a [`SoundingError`] naming the 1-based line and
//! column (in characters) where reading stopped, and what was expected.

mod column;
mod igra2;
mod wyoming_csv;
mod wyoming_list;

use std::fmt;

pub use column::Skipped;

/// How the text of a sounding is laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Detect by content (see [`detect`]).
    Auto,
    /// University of Wyoming `TYPE=TEXT:LIST`: the HTML page with a
    /// fixed-width table (`PRES HGHT TEMP … DRCT SKNT …`) in `<PRE>` and the
    /// station information below it (plain text without the tags also reads).
    WyomingList,
    /// University of Wyoming `TYPE=TEXT:CSV`: one header line of
    /// `quantity_unit` names, one line per level.
    WyomingCsv,
    /// IGRA2 version 2 data records: a `#` header line per sounding, then
    /// fixed-column data records. Of a text holding several soundings, the
    /// first is read ([`Sounding::soundings_in_text`] says how many there were;
    /// [`parse_igra2_all`] reads each).
    Igra2,
}

impl Format {
    /// The name on the wire and in messages: `auto`, `wyoming_list`, `wyoming_csv`, `igra2`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Auto => "auto",
            Format::WyomingList => "wyoming_list",
            Format::WyomingCsv => "wyoming_csv",
            Format::Igra2 => "igra2",
        }
    }
}

/// One level of the column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level {
    /// Geometric altitude, m (from the geopotential height, see the crate docs).
    pub altitude_m: f64,
    /// The height as the sounding gave it: geopotential metres.
    pub geopotential_height_m: f64,
    /// Wind speed, m/s (≥ 0).
    pub speed_mps: f64,
    /// Meteorological wind direction: where the wind blows **from**, degrees
    /// clockwise from true north, 0–360 (calm: speed 0, direction as given).
    pub direction_deg: f64,
    /// Pressure, Pa, where the level has one.
    pub pressure_pa: Option<f64>,
    /// Air temperature, K, where the level has one.
    pub temperature_k: Option<f64>,
    /// The 1-based line of the text the level was read from.
    pub line: usize,
}

/// A parsed sounding: its header and its wind column.
#[derive(Debug, Clone, PartialEq)]
pub struct Sounding {
    /// The format read (never [`Format::Auto`]).
    pub format: Format,
    /// Station identifier: Wyoming TEXT:LIST `number identifier` (e.g.
    /// `72357 OUN`), IGRA2 the 11-character IGRA2 id (e.g. `USM00070026`);
    /// `None` for TEXT:CSV, which carries none.
    pub station: Option<String>,
    /// The station's name where the text gives one (Wyoming TEXT:LIST title).
    pub station_name: Option<String>,
    /// UTC time of the sounding, ISO 8601 (`1999-05-04T00:00Z`): the nominal
    /// observation time of TEXT:LIST and IGRA2; TEXT:CSV gives only the
    /// release time of each row, which this is. `None` when absent.
    pub time: Option<String>,
    /// IGRA2 only: the release time the header gives (`HHMM` UTC), when known.
    pub release_time: Option<String>,
    /// Station latitude, degrees north (absent or given as −99.99: `None`).
    pub latitude_deg: Option<f64>,
    /// Station longitude, degrees east.
    pub longitude_deg: Option<f64>,
    /// The wind column, strictly increasing in altitude; never empty.
    pub levels: Vec<Level>,
    /// Levels read but left out of the column, and why.
    pub skipped: Skipped,
    /// How many soundings the text holds (IGRA2 may hold several; the first is this one).
    pub soundings_in_text: usize,
}

impl Sounding {
    /// The altitudes the data cover, m: the lowest and the highest level.
    pub fn altitude_range_m(&self) -> (f64, f64) {
        let first = self.levels.first().map_or(f64::NAN, |l| l.altitude_m);
        let last = self.levels.last().map_or(f64::NAN, |l| l.altitude_m);
        (first, last)
    }
}

/// Where reading stopped: 1-based line and column (in characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Position {
    pub line: usize,
    pub column: usize,
}

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}", self.line, self.column)
    }
}

/// A sounding that cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{position}: {kind}")]
pub struct SoundingError {
    /// Where: the cell, line or header concerned (for a text with nothing
    /// to read, line 1 column 1; for "no level", the line after the last).
    pub position: Position,
    pub kind: ErrorKind,
}

/// What is wrong with a sounding.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    #[error("the text is empty")]
    Empty,
    #[error(
        "not a sounding sailtrim reads: expected a Wyoming TEXT:LIST table (a `PRES HGHT …` header), \
         a Wyoming TEXT:CSV header (`time,longitude,latitude,pressure_hPa,…`) or an IGRA2 v2 header line (`#` and an 11-character station id)"
    )]
    UnknownFormat,
    #[error("no header: {expected}")]
    NoHeader { expected: &'static str },
    #[error("the header has no `{column}` column")]
    MissingColumn { column: &'static str },
    #[error("unknown unit `{unit}` for {quantity} (expected {expected})")]
    UnknownUnit {
        quantity: &'static str,
        unit: String,
        expected: &'static str,
    },
    #[error("{field} must be a number, got {text:?}")]
    NotANumber { field: &'static str, text: String },
    #[error("{field} of {value} is outside {range}")]
    OutOfRange {
        field: &'static str,
        value: f64,
        range: &'static str,
    },
    #[error("the line has {found} fields, the header {expected}")]
    FieldCount { found: usize, expected: usize },
    #[error("the line ends at column {length}: a data record reaches column {needed}")]
    ShortRecord { length: usize, needed: usize },
    #[error("{what}")]
    BadHeader { what: String },
    #[error("the sounding has no level with both a height and a wind ({read} levels read)")]
    NoWindLevels { read: usize },
    #[error("the IGRA2 header announces {announced} levels, the sounding has {found}")]
    LevelCount { announced: usize, found: usize },
}

impl SoundingError {
    pub(crate) fn at(line: usize, column: usize, kind: ErrorKind) -> SoundingError {
        SoundingError {
            position: Position { line, column },
            kind,
        }
    }
}

/// The format of `text` by its content: an IGRA2 header line (`#` then an
/// 11-character id and a year), a Wyoming CSV header
/// (`…pressure_hPa…,geopotential height_m…`) or a Wyoming list table (a line
/// whose first words are `PRES HGHT`); `None` when it is none of them.
pub fn detect(text: &str) -> Option<Format> {
    let first = text
        .lines()
        .map(str::trim_end)
        .find(|l| !l.trim().is_empty())?;
    if igra2::is_header(first) {
        return Some(Format::Igra2);
    }
    let lower = first.to_ascii_lowercase();
    if lower.contains("pressure_hpa") && lower.contains("geopotential height") {
        return Some(Format::WyomingCsv);
    }
    if text.lines().any(wyoming_list::is_table_header) {
        return Some(Format::WyomingList);
    }
    None
}

/// Reads the sounding of `text` laid out as `format`.
pub fn parse(text: &str, format: Format) -> Result<Sounding, SoundingError> {
    let format = match format {
        Format::Auto => {
            if text.trim().is_empty() {
                return Err(SoundingError::at(1, 1, ErrorKind::Empty));
            }
            detect(text).ok_or(SoundingError::at(1, 1, ErrorKind::UnknownFormat))?
        }
        f => f,
    };
    if text.trim().is_empty() {
        return Err(SoundingError::at(1, 1, ErrorKind::Empty));
    }
    match format {
        Format::WyomingList => wyoming_list::parse(text),
        Format::WyomingCsv => wyoming_csv::parse(text),
        Format::Igra2 | Format::Auto => igra2::parse_first(text),
    }
}

/// Every sounding of an IGRA2 text, in the order of the text.
pub fn parse_igra2_all(text: &str) -> Result<Vec<Sounding>, SoundingError> {
    if text.trim().is_empty() {
        return Err(SoundingError::at(1, 1, ErrorKind::Empty));
    }
    igra2::parse_all(text)
}
