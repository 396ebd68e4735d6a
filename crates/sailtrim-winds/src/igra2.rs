//! IGRA2 version 2 data records (NOAA NCEI, `igra2-data-format.txt`): per
//! sounding a header line
//!
//! ```text
//! #USM00070026 2010 06 01 00 2303  158 ncdc6301 ncdc6301  712889 -1567833
//! ```
//!
//! (`#`, id in columns 2–12, year 14–17, month 19–20, day 22–23, hour
//! 25–26, release time HHMM 28–31, number of levels 33–36, latitude ×10⁴
//! 56–62, longitude ×10⁴ 64–71), then that many data records:
//!
//! ```text
//! 21     0 100980B   12     0B 1000     0    20    51
//! ```
//!
//! level type 1–2, elapsed time 4–8, pressure Pa 10–15 (flag 16),
//! geopotential height m 17–21 (flag 22), temperature ×10 °C 23–27 (flag
//! 28), relative humidity 29–33, dew-point depression 35–39, wind direction
//! degrees 41–45, wind speed ×10 m/s 47–51. `-9999` is missing, `-8888`
//! removed by quality control.

use crate::column::{Cells, RawLevel, ZERO_CELSIUS_K, column, number};
use crate::{ErrorKind, Format, SoundingError};

/// Whether `line` is an IGRA2 header line: `#`, an 11-character id, a year.
pub(crate) fn is_header(line: &str) -> bool {
    let b = line.as_bytes();
    b.len() >= 36
        && b[0] == b'#'
        && b[1..12].iter().all(|c| c.is_ascii_alphanumeric())
        && b[12] == b' '
        && b[13..17].iter().all(u8::is_ascii_digit)
}

/// The cell of columns `from`–`to` (1-based, inclusive) of an ASCII line,
/// and the column its text starts at.
fn cell(line: &str, from: usize, to: usize) -> (&str, usize) {
    let s = line.get(from - 1..to.min(line.len())).unwrap_or("");
    let lead = s.len() - s.trim_start().len();
    (s, from + lead)
}

/// A fixed-column integer with IGRA2's markers (`-9999`, `-8888`: `None`).
fn integer(
    line: &str,
    n: usize,
    from: usize,
    to: usize,
    field: &'static str,
) -> Result<Option<(f64, usize)>, SoundingError> {
    let (text, col) = cell(line, from, to);
    match number(text, field, n, col)? {
        None => Err(SoundingError::at(
            n,
            col,
            ErrorKind::NotANumber {
                field,
                text: String::new(),
            },
        )),
        Some(v) if v == -9999.0 || v == -8888.0 => Ok(None),
        Some(v) if v.fract() != 0.0 => Err(SoundingError::at(
            n,
            col,
            ErrorKind::NotANumber {
                field,
                text: text.trim().to_string(),
            },
        )),
        Some(v) => Ok(Some((v, col))),
    }
}

struct Header {
    station: String,
    time: String,
    release_time: Option<String>,
    levels: usize,
    latitude_deg: Option<f64>,
    longitude_deg: Option<f64>,
}

fn header(line: &str, n: usize) -> Result<Header, SoundingError> {
    if !line.is_ascii() {
        let col = line.chars().position(|c| !c.is_ascii()).unwrap_or(0) + 1;
        return Err(bad(n, col, "an IGRA2 header line is ASCII".into()));
    }
    if !is_header(line) {
        return Err(bad(
            n,
            1,
            "an IGRA2 header line starts `#`, an 11-character station id, a space and the year"
                .into(),
        ));
    }
    let int = |from, to, field| -> Result<i64, SoundingError> {
        let (text, col) = cell(line, from, to);
        text.trim().parse::<i64>().map_err(|_| {
            SoundingError::at(
                n,
                col,
                ErrorKind::NotANumber {
                    field,
                    text: text.trim().to_string(),
                },
            )
        })
    };
    let year = int(14, 17, "the year")?;
    let month = int(19, 20, "the month")?;
    let day = int(22, 23, "the day")?;
    let hour = int(25, 26, "the hour")?;
    let levels = int(33, 36, "the number of levels")?;
    if !(1..=12).contains(&month) || !(1..=31).contains(&day) {
        return Err(bad(n, 19, format!("no date {year}-{month:02}-{day:02}")));
    }
    // Hour 99: the nominal hour is missing.
    let time = if hour == 99 {
        format!("{year:04}-{month:02}-{day:02}")
    } else if (0..=23).contains(&hour) {
        format!("{year:04}-{month:02}-{day:02}T{hour:02}:00Z")
    } else {
        return Err(bad(n, 25, format!("no hour {hour}")));
    };
    let release = cell(line, 28, 31).0.trim();
    let release_time = (release.len() == 4
        && release.bytes().all(|b| b.is_ascii_digit())
        && !release.starts_with("99")
        && !release.ends_with("99"))
    .then(|| release.to_string());
    let coordinate = |from, to, field, limit: f64| -> Result<Option<f64>, SoundingError> {
        let (text, col) = cell(line, from, to);
        match text.trim() {
            "" => Ok(None),
            t => {
                let v = t.parse::<i64>().map_err(|_| {
                    SoundingError::at(
                        n,
                        col,
                        ErrorKind::NotANumber {
                            field,
                            text: t.to_string(),
                        },
                    )
                })? as f64
                    / 1e4;
                Ok((v.abs() <= limit).then_some(v))
            }
        }
    };
    Ok(Header {
        station: line[1..12].to_string(),
        time,
        release_time,
        levels: usize::try_from(levels)
            .map_err(|_| bad(n, 33, "a negative number of levels".into()))?,
        latitude_deg: coordinate(56, 62, "the latitude", 90.0)?,
        longitude_deg: coordinate(64, 71, "the longitude", 180.0)?,
    })
}

fn bad(line: usize, column: usize, what: String) -> SoundingError {
    SoundingError::at(line, column, ErrorKind::BadHeader { what })
}

/// A data record's level.
fn record(line: &str, n: usize) -> Result<RawLevel, SoundingError> {
    if !line.is_ascii() {
        let col = line.chars().position(|c| !c.is_ascii()).unwrap_or(0) + 1;
        return Err(SoundingError::at(
            n,
            col,
            ErrorKind::NotANumber {
                field: "an IGRA2 data record (ASCII)",
                text: line.chars().filter(|c| !c.is_ascii()).take(1).collect(),
            },
        ));
    }
    let length = line.trim_end().len();
    if length < 51 {
        return Err(SoundingError::at(
            n,
            length + 1,
            ErrorKind::ShortRecord { length, needed: 51 },
        ));
    }
    let cells = Cells { line: n };
    let pressure = integer(line, n, 10, 15, "pressure (Pa)")?;
    let height = integer(line, n, 17, 21, "geopotential height (m)")?;
    let temperature = integer(line, n, 23, 27, "temperature (tenths of °C)")?;
    let direction = integer(line, n, 41, 45, "wind direction (degrees)")?;
    let speed = integer(line, n, 47, 51, "wind speed (tenths of m/s)")?;
    Ok(RawLevel {
        line: n,
        height_gpm: cells.height(height)?,
        speed_mps: cells.speed(speed.map(|(v, c)| (v / 10.0, c)))?,
        direction_deg: cells.direction(direction)?,
        pressure_pa: cells.pressure(pressure)?,
        temperature_k: cells
            .temperature(temperature.map(|(v, c)| (v / 10.0 + ZERO_CELSIUS_K, c)))?,
    })
}

/// The sounding whose header is at `lines[i]`, and the index after its last record.
fn sounding(lines: &[&str], i: usize) -> Result<(crate::Sounding, usize), SoundingError> {
    let h = header(lines[i].trim_end_matches('\r'), i + 1)?;
    let mut raw = Vec::with_capacity(h.levels.min(10_000));
    let mut j = i + 1;
    while j < lines.len() && !lines[j].starts_with('#') {
        let l = lines[j].trim_end_matches('\r');
        if !l.trim().is_empty() {
            raw.push(record(l, j + 1)?);
        }
        j += 1;
    }
    if raw.len() != h.levels {
        return Err(SoundingError::at(
            i + 1,
            33,
            ErrorKind::LevelCount {
                announced: h.levels,
                found: raw.len(),
            },
        ));
    }
    let (levels, skipped) = column(&raw, j + 1)?;
    let s = crate::Sounding {
        format: Format::Igra2,
        station: Some(h.station),
        station_name: None,
        time: Some(h.time),
        release_time: h.release_time,
        latitude_deg: h.latitude_deg,
        longitude_deg: h.longitude_deg,
        levels,
        skipped,
        soundings_in_text: 1,
    };
    Ok((s, j))
}

/// The index of the first line that is not blank, from `i`.
fn skip_blank(lines: &[&str], mut i: usize) -> usize {
    while i < lines.len() && lines[i].trim().is_empty() {
        i += 1;
    }
    i
}

/// Every sounding of `text`, in its order.
pub(crate) fn parse_all(text: &str) -> Result<Vec<crate::Sounding>, SoundingError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = skip_blank(&lines, 0);
    while i < lines.len() {
        let (s, next) = sounding(&lines, i)?;
        out.push(s);
        i = skip_blank(&lines, next);
    }
    let n = out.len();
    for s in &mut out {
        s.soundings_in_text = n;
    }
    Ok(out)
}

/// The first sounding of `text`; the others are only counted (by their
/// header lines), so one without winds later in the file does not matter.
pub(crate) fn parse_first(text: &str) -> Result<crate::Sounding, SoundingError> {
    let lines: Vec<&str> = text.lines().collect();
    let i = skip_blank(&lines, 0);
    if i == lines.len() {
        return Err(SoundingError::at(1, 1, ErrorKind::Empty));
    }
    let (mut s, next) = sounding(&lines, i)?;
    s.soundings_in_text = 1 + lines[next..].iter().filter(|l| l.starts_with('#')).count();
    Ok(s)
}
