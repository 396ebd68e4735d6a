//! University of Wyoming `TYPE=TEXT:CSV` (weather.uwyo.edu / the
//! `wsgi/sounding` service): a header of `quantity_unit` names
//!
//! ```text
//! time,longitude,latitude,pressure_hPa,geopotential height_m,temperature_C,…,wind direction_degree,wind speed_m/s
//! ```
//!
//! and one line per level, a blank cell where a value is missing. The
//! columns are found by name (`geopotential height`, `wind direction`,
//! `wind speed` are needed; `pressure`, `temperature`, `time`, `latitude`,
//! `longitude` are read where present); speeds in `m/s` or `knot`. The file
//! has no station identifier; a latitude or longitude of −99.99 is
//! Wyoming's "unknown".

use crate::column::{Cells, KNOT_MPS, RawLevel, ZERO_CELSIUS_K, column, number};
use crate::{ErrorKind, Format, Sounding, SoundingError};

/// The cells of a line with the 1-based column each starts at (its first non-blank character).
fn cells(line: &str) -> Vec<(&str, usize)> {
    let mut out = Vec::new();
    let mut col = 1;
    for cell in line.split(',') {
        let lead = cell.chars().take_while(|c| c.is_whitespace()).count();
        out.push((cell.trim(), col + lead));
        col += cell.chars().count() + 1;
    }
    out
}

const EXPECTED: &str = "`time,longitude,latitude,pressure_hPa,geopotential height_m,…,wind direction_degree,wind speed_m/s`";

pub(crate) fn parse(text: &str) -> Result<Sounding, SoundingError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty());
    let (hn, header) = lines
        .next()
        .ok_or(SoundingError::at(1, 1, ErrorKind::Empty))?;
    let names: Vec<(String, String, usize)> = cells(header)
        .into_iter()
        .map(|(c, col)| {
            let c = c.to_ascii_lowercase();
            match c.rsplit_once('_') {
                Some((q, u)) => (q.trim().to_string(), u.trim().to_string(), col),
                None => (c.trim().to_string(), String::new(), col),
            }
        })
        .collect();
    if !names.iter().any(|(q, _, _)| q == "geopotential height") {
        return Err(SoundingError::at(
            hn,
            1,
            ErrorKind::NoHeader { expected: EXPECTED },
        ));
    }
    let find = |q: &str| names.iter().position(|(n, _, _)| n == q);
    let need = |q: &'static str| {
        find(q).ok_or(SoundingError::at(
            hn,
            1,
            ErrorKind::MissingColumn { column: q },
        ))
    };
    let unit = |i: usize, quantity: &'static str, allowed: &[&str], expected: &'static str| {
        let (_, u, col) = &names[i];
        if allowed.contains(&u.as_str()) {
            Ok(u.clone())
        } else {
            Err(SoundingError::at(
                hn,
                *col,
                ErrorKind::UnknownUnit {
                    quantity,
                    unit: u.clone(),
                    expected,
                },
            ))
        }
    };
    let height = need("geopotential height")?;
    unit(height, "geopotential height", &["m"], "`m`")?;
    let direction = need("wind direction")?;
    unit(direction, "wind direction", &["degree", "deg"], "`degree`")?;
    let speed = need("wind speed")?;
    let knots = unit(speed, "wind speed", &["m/s", "knot"], "`m/s` or `knot`")? == "knot";
    let pressure = find("pressure");
    if let Some(p) = pressure {
        unit(p, "pressure", &["hpa"], "`hPa`")?;
    }
    let temperature = find("temperature");
    if let Some(t) = temperature {
        unit(t, "temperature", &["c"], "`C`")?;
    }
    let (time, latitude, longitude) = (find("time"), find("latitude"), find("longitude"));

    let mut raw = Vec::new();
    let mut last_line = hn;
    let mut first_row: Option<Vec<(String, usize)>> = None;
    for (n, line) in lines {
        last_line = n;
        let row = cells(line);
        if row.len() != names.len() {
            let col = line.chars().count() + 1;
            return Err(SoundingError::at(
                n,
                col,
                ErrorKind::FieldCount {
                    found: row.len(),
                    expected: names.len(),
                },
            ));
        }
        let value =
            |i: usize, field: &'static str| -> Result<Option<(f64, usize)>, SoundingError> {
                let (text, col) = row[i];
                Ok(number(text, field, n, col)?.map(|v| (v, col)))
            };
        let c = Cells { line: n };
        raw.push(RawLevel {
            line: n,
            height_gpm: c.height(value(height, "the geopotential height")?)?,
            speed_mps: c.speed(
                value(speed, "the wind speed")?
                    .map(|(v, col)| (if knots { v * KNOT_MPS } else { v }, col)),
            )?,
            direction_deg: c.direction(value(direction, "the wind direction")?)?,
            pressure_pa: c.pressure(
                pressure
                    .map(|p| value(p, "the pressure"))
                    .transpose()?
                    .flatten()
                    .map(|(v, col)| (v * 100.0, col)),
            )?,
            temperature_k: c.temperature(
                temperature
                    .map(|t| value(t, "the temperature"))
                    .transpose()?
                    .flatten()
                    .map(|(v, col)| (v + ZERO_CELSIUS_K, col)),
            )?,
        });
        if first_row.is_none() {
            first_row = Some(row.iter().map(|(t, c)| (t.to_string(), *c)).collect());
        }
    }
    let (levels, skipped) = column(&raw, last_line + 1)?;
    let first = first_row.unwrap_or_default();
    let coordinate = |i: Option<usize>, limit: f64| {
        i.and_then(|i| first.get(i))
            .and_then(|(t, _)| t.parse::<f64>().ok())
            .filter(|v| v.abs() <= limit && *v != -99.99)
    };
    let time = time
        .and_then(|i| first.get(i))
        .and_then(|(t, _)| iso_time(t));
    Ok(Sounding {
        format: Format::WyomingCsv,
        station: None,
        station_name: None,
        time,
        release_time: None,
        latitude_deg: coordinate(latitude, 90.0),
        longitude_deg: coordinate(longitude, 180.0),
        levels,
        skipped,
        soundings_in_text: 1,
    })
}

/// `2023-05-22 11:04:00` as `2023-05-22T11:04:00Z`; `None` if it is not that shape.
fn iso_time(t: &str) -> Option<String> {
    let (date, clock) = t.trim().split_once(' ')?;
    let ok = date.len() == 10
        && date.bytes().enumerate().all(|(i, b)| {
            if i == 4 || i == 7 {
                b == b'-'
            } else {
                b.is_ascii_digit()
            }
        })
        && clock.len() == 8
        && clock.bytes().enumerate().all(|(i, b)| {
            if i == 2 || i == 5 {
                b == b':'
            } else {
                b.is_ascii_digit()
            }
        });
    ok.then(|| format!("{date}T{clock}Z"))
}
