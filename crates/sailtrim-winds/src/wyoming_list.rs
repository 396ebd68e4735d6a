//! University of Wyoming `TYPE=TEXT:LIST`: an HTML page whose title names
//! the station and time (`<H2>72357 OUN Norman Observations at 00Z 04 May
//! 1999</H2>`), then in `<PRE>` a fixed-width table
//!
//! ```text
//! -----------------------------------------------------------------------------
//!    PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV
//!     hPa     m      C      C      %    g/kg    deg   knot     K      K      K
//! -----------------------------------------------------------------------------
//!  1000.0     85
//!   959.0    345   22.2   19.0     82  14.56    160     18  298.7  341.7  301.3
//! ```
//!
//! and a block of `Station …: value` lines. Each column ends where its name
//! in the header ends and starts after the previous one; a blank cell is a
//! missing value. `HGHT` (m, geopotential), `DRCT` (deg) and a speed,
//! `SKNT` (knot) or `SPED` (m/s), are needed; `PRES` (hPa) and `TEMP` (°C)
//! are read where present. The page's first table is read.

use crate::column::{Cells, KNOT_MPS, RawLevel, ZERO_CELSIUS_K, column, number};
use crate::{ErrorKind, Format, Sounding, SoundingError};

/// Whether `line` is the header of a TEXT:LIST table (its first words `PRES HGHT`).
pub(crate) fn is_table_header(line: &str) -> bool {
    let mut w = line.split_whitespace();
    w.next() == Some("PRES") && w.next() == Some("HGHT")
}

/// A column of the table: its name and character span `[start, end)` (0-based).
struct Span {
    name: String,
    start: usize,
    end: usize,
}

fn spans(header: &str) -> Vec<Span> {
    let chars: Vec<char> = header.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    let mut previous_end = 0;
    while i < chars.len() {
        if chars[i].is_whitespace() {
            i += 1;
            continue;
        }
        let begin = i;
        while i < chars.len() && !chars[i].is_whitespace() {
            i += 1;
        }
        out.push(Span {
            name: chars[begin..i].iter().collect(),
            start: previous_end,
            end: i,
        });
        previous_end = i;
    }
    out
}

/// The text of characters `[start, end)` of `chars` and the 1-based column its text starts at.
fn cell(chars: &[char], start: usize, end: usize) -> (String, usize) {
    let s: String = chars
        .get(start.min(chars.len())..end.min(chars.len()))
        .unwrap_or(&[])
        .iter()
        .collect();
    let lead = s.chars().take_while(|c| c.is_whitespace()).count();
    (s, start + lead + 1)
}

const EXPECTED: &str = "a table header line `   PRES   HGHT   TEMP …   DRCT   SKNT …`";

pub(crate) fn parse(text: &str) -> Result<Sounding, SoundingError> {
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    let h = lines
        .iter()
        .position(|l| is_table_header(l))
        .ok_or(SoundingError::at(
            1,
            1,
            ErrorKind::NoHeader { expected: EXPECTED },
        ))?;
    let hn = h + 1;
    let spans = spans(lines[h]);
    let find = |name: &str| spans.iter().position(|s| s.name == name);
    let need = |name: &'static str| {
        find(name).ok_or(SoundingError::at(
            hn,
            1,
            ErrorKind::MissingColumn { column: name },
        ))
    };
    let height = need("HGHT")?;
    let direction = need("DRCT")?;
    let (speed, knots) = match (find("SKNT"), find("SPED")) {
        (Some(s), _) => (s, true),
        (None, Some(s)) => (s, false),
        (None, None) => {
            return Err(SoundingError::at(
                hn,
                1,
                ErrorKind::MissingColumn { column: "SKNT" },
            ));
        }
    };
    let pressure = find("PRES");
    let temperature = find("TEMP");
    // The units line under the header must say what the columns are in.
    let units_line = lines.get(h + 1).copied().unwrap_or("");
    let units: Vec<char> = units_line.chars().collect();
    for (i, want) in [
        (Some(height), "m"),
        (Some(direction), "deg"),
        (Some(speed), if knots { "knot" } else { "m/s" }),
        (pressure, "hPa"),
        (temperature, "C"),
    ]
    .into_iter()
    .filter_map(|(i, w)| i.map(|i| (i, w)))
    {
        let (u, col) = cell(&units, spans[i].start, spans[i].end);
        if u.trim() != want {
            return Err(SoundingError::at(
                hn + 1,
                col,
                ErrorKind::UnknownUnit {
                    quantity: match spans[i].name.as_str() {
                        "HGHT" => "HGHT",
                        "DRCT" => "DRCT",
                        "PRES" => "PRES",
                        "TEMP" => "TEMP",
                        _ => "the wind speed",
                    },
                    unit: u.trim().to_string(),
                    expected: match want {
                        "m" => "`m`",
                        "deg" => "`deg`",
                        "knot" => "`knot`",
                        "m/s" => "`m/s`",
                        "hPa" => "`hPa`",
                        _ => "`C`",
                    },
                },
            ));
        }
    }
    // Data from after the rule under the units to the end of the <PRE> block.
    let mut i = h + 2;
    if lines
        .get(i)
        .is_some_and(|l| l.trim_start().starts_with("---"))
    {
        i += 1;
    }
    let width = spans.last().map_or(0, |s| s.end);
    let mut raw = Vec::new();
    while i < lines.len() {
        let line = lines[i];
        let t = line.trim_start();
        if t.starts_with('<') || t.starts_with("---") || t.is_empty() {
            break;
        }
        let n = i + 1;
        let chars: Vec<char> = line.chars().collect();
        if chars.len() > width && chars[width..].iter().any(|c| !c.is_whitespace()) {
            let col = width
                + chars[width..]
                    .iter()
                    .take_while(|c| c.is_whitespace())
                    .count()
                + 1;
            return Err(SoundingError::at(
                n,
                col,
                ErrorKind::FieldCount {
                    found: spans.len() + 1,
                    expected: spans.len(),
                },
            ));
        }
        let value =
            |k: usize, field: &'static str| -> Result<Option<(f64, usize)>, SoundingError> {
                let (text, col) = cell(&chars, spans[k].start, spans[k].end);
                Ok(number(&text, field, n, col)?.map(|v| (v, col)))
            };
        let c = Cells { line: n };
        raw.push(RawLevel {
            line: n,
            height_gpm: c.height(value(height, "HGHT")?)?,
            speed_mps: c.speed(
                value(speed, if knots { "SKNT" } else { "SPED" })?
                    .map(|(v, col)| (if knots { v * KNOT_MPS } else { v }, col)),
            )?,
            direction_deg: c.direction(value(direction, "DRCT")?)?,
            pressure_pa: c.pressure(
                pressure
                    .map(|k| value(k, "PRES"))
                    .transpose()?
                    .flatten()
                    .map(|(v, col)| (v * 100.0, col)),
            )?,
            temperature_k: c.temperature(
                temperature
                    .map(|k| value(k, "TEMP"))
                    .transpose()?
                    .flatten()
                    .map(|(v, col)| (v + ZERO_CELSIUS_K, col)),
            )?,
        });
        i += 1;
    }
    let (levels, skipped) = column(&raw, i + 1)?;
    let info = |key: &str| {
        lines[i..].iter().find_map(|l| {
            let (k, v) = l.split_once(':')?;
            (k.trim() == key).then(|| v.trim().to_string())
        })
    };
    let title = lines[..h].iter().find_map(|l| title(l));
    let station = match (info("Station number"), info("Station identifier")) {
        (Some(n), Some(id)) => Some(format!("{n} {id}")),
        (Some(n), None) => Some(n),
        (None, Some(id)) => Some(id),
        (None, None) => title.as_ref().map(|t| t.station.clone()),
    };
    let coordinate = |key: &str, limit: f64| {
        info(key)
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|v| v.abs() <= limit)
    };
    Ok(Sounding {
        format: Format::WyomingList,
        station,
        station_name: title.as_ref().and_then(|t| t.name.clone()),
        time: title
            .as_ref()
            .and_then(|t| t.time.clone())
            .or_else(|| info("Observation time").and_then(|t| observation_time(&t))),
        release_time: None,
        latitude_deg: coordinate("Station latitude", 90.0),
        longitude_deg: coordinate("Station longitude", 180.0),
        levels,
        skipped,
        soundings_in_text: 1,
    })
}

struct Title {
    station: String,
    name: Option<String>,
    time: Option<String>,
}

/// `<H2>72357 OUN Norman Observations at 00Z 04 May 1999</H2>`.
fn title(line: &str) -> Option<Title> {
    let t = line.trim();
    let t = t.strip_prefix("<H2>").or_else(|| t.strip_prefix("<h2>"))?;
    let t = t.split('<').next()?.trim();
    let (who, when) = t.split_once(" Observations at ")?;
    let mut w = who.split_whitespace();
    let number = w.next()?.to_string();
    // The id is upper case letters or digits; the rest is the name.
    let rest: Vec<&str> = w.collect();
    let (station, name) = match rest.split_first() {
        Some((id, name))
            if id
                .chars()
                .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit()) =>
        {
            (
                format!("{number} {id}"),
                (!name.is_empty()).then(|| name.join(" ")),
            )
        }
        _ => (number, (!rest.is_empty()).then(|| rest.join(" "))),
    };
    Some(Title {
        station,
        name,
        time: when_time(when),
    })
}

/// `00Z 04 May 1999` as `1999-05-04T00:00Z`.
fn when_time(when: &str) -> Option<String> {
    let mut w = when.split_whitespace();
    let hour: u32 = w.next()?.strip_suffix('Z')?.parse().ok()?;
    let day: u32 = w.next()?.parse().ok()?;
    let month = match w.next()? {
        "Jan" => 1,
        "Feb" => 2,
        "Mar" => 3,
        "Apr" => 4,
        "May" => 5,
        "Jun" => 6,
        "Jul" => 7,
        "Aug" => 8,
        "Sep" => 9,
        "Oct" => 10,
        "Nov" => 11,
        "Dec" => 12,
        _ => return None,
    };
    let year: u32 = w.next()?.parse().ok()?;
    (hour < 24 && (1..=31).contains(&day))
        .then(|| format!("{year:04}-{month:02}-{day:02}T{hour:02}:00Z"))
}

/// `990504/0000` (two-digit year: 1950–2049) as `1999-05-04T00:00Z`.
fn observation_time(t: &str) -> Option<String> {
    let (date, clock) = t.split_once('/')?;
    if date.len() != 6
        || clock.len() != 4
        || !(date.bytes().chain(clock.bytes())).all(|b| b.is_ascii_digit())
    {
        return None;
    }
    let yy: u32 = date[..2].parse().ok()?;
    let year = if yy >= 50 { 1900 + yy } else { 2000 + yy };
    Some(format!(
        "{year}-{}-{}T{}:{}Z",
        &date[2..4],
        &date[4..6],
        &clock[..2],
        &clock[2..]
    ))
}
