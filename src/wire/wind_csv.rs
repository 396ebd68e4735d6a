//! A wind table from CSV text, as forecasts and soundings come (the CLI's
//! `--wind FILE.csv`): a header naming the columns, then one row per
//! altitude. The two forms of a JSON wind row are the two forms here:
//! `altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`
//! (meteorological: where the wind blows from, degrees clockwise from
//! north), the columns in any order. Lines starting with `#` are comments;
//! the separator is the header's (comma, semicolon or tab). The rows are then
//! the request's `wind.profile` and validated with it (increasing
//! altitudes, finite values, speeds ≥ 0): this only reads the table.

use super::InputError;
use super::request::{Wind, WindComponents, WindRow, WindSpeedDirection};

const COMPONENTS: [&str; 3] = ["altitude_m", "east_mps", "north_mps"];
const SPEED_DIRECTION: [&str; 3] = ["altitude_m", "speed_mps", "direction_deg"];

/// The wind table of `text`; `name` (the flag and the file) is every
/// error's pointer, and the message names the line and the column.
pub fn wind_from_csv(text: &str, name: &str) -> Result<Wind, InputError> {
    // The flag and file are the error's pointer, so the message starts at the line.
    let fail = |line: Option<u64>, message: String| match line {
        Some(l) => InputError::field(name, format!("line {l}: {message}")),
        None => InputError::field(name, message),
    };
    let header_line = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .ok_or_else(|| fail(None, "no header: the first line names the columns, e.g. `altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`".into()))?;
    let delimiter = [b',', b';', b'\t']
        .into_iter()
        .max_by_key(|d| header_line.bytes().filter(|b| b == d).count())
        .unwrap_or(b',');
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(false)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| fail(None, format!("the header cannot be read: {e}")))?
        .clone();
    let names: Vec<String> = header.iter().map(str::to_ascii_lowercase).collect();
    if let Some(unknown) = names
        .iter()
        .find(|n| !COMPONENTS.contains(&n.as_str()) && !SPEED_DIRECTION.contains(&n.as_str()))
    {
        return Err(fail(
            None,
            format!(
                "unknown column `{unknown}`: the columns are {} or {}",
                COMPONENTS.join(","),
                SPEED_DIRECTION.join(",")
            ),
        ));
    }
    let has = |form: &[&str; 3]| form.iter().all(|c| names.iter().any(|n| n == c));
    let (form, by_components) = match (has(&COMPONENTS), has(&SPEED_DIRECTION)) {
        (true, false) if names.len() == 3 => (COMPONENTS, true),
        (false, true) if names.len() == 3 => (SPEED_DIRECTION, false),
        _ => {
            return Err(fail(
                None,
                format!(
                    "the header `{}` is neither form: give exactly {} or exactly {} (each once, any order)",
                    header.iter().collect::<Vec<_>>().join(","),
                    COMPONENTS.join(","),
                    SPEED_DIRECTION.join(",")
                ),
            ));
        }
    };
    let column = |c: &str| names.iter().position(|n| n == c).unwrap_or_default();
    let columns = form.map(column);
    let mut profile = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map(|p| p.line());
            fail(line, format!("{e}"))
        })?;
        let line = record.position().map(|p| p.line());
        let mut values = [0.0; 3];
        for ((value, &col), name) in values.iter_mut().zip(&columns).zip(form) {
            let cell = record.get(col).unwrap_or_default();
            *value = cell
                .parse::<f64>()
                .map_err(|_| fail(line, format!("`{name}` must be a number, got {cell:?}")))?;
        }
        let [altitude_m, a, b] = values;
        profile.push(if by_components {
            WindRow::Components(WindComponents {
                altitude_m,
                east_mps: a,
                north_mps: b,
            })
        } else {
            WindRow::SpeedDirection(WindSpeedDirection {
                altitude_m,
                speed_mps: a,
                direction_deg: b,
            })
        });
    }
    if profile.is_empty() {
        return Err(fail(None, "the table has a header but no rows".into()));
    }
    Ok(Wind {
        profile,
        sounding: None,
        beyond_data: Default::default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(e: InputError) -> String {
        match e {
            InputError::Invalid(f) => format!("{}: {}", f[0].pointer, f[0].message),
            InputError::Malformed(m) => m,
        }
    }

    #[test]
    fn both_forms_read_in_any_column_order_with_comments_and_other_separators() {
        let w = wind_from_csv(
            "# a sounding\nspeed_mps,altitude_m,direction_deg\n10, 20000, 270\n30,35000,270.5\n",
            "w.csv",
        )
        .unwrap();
        assert_eq!(
            w.profile[1],
            WindRow::SpeedDirection(WindSpeedDirection {
                altitude_m: 35000.0,
                speed_mps: 30.0,
                direction_deg: 270.5
            })
        );
        let w = wind_from_csv("altitude_m;east_mps;north_mps\n20000;10;-1\n", "w.csv").unwrap();
        assert_eq!(
            w.profile,
            vec![WindRow::Components(WindComponents {
                altitude_m: 20000.0,
                east_mps: 10.0,
                north_mps: -1.0
            })]
        );
        let w = wind_from_csv("ALTITUDE_M\tEAST_MPS\tNORTH_MPS\n1\t2\t3\n", "w.csv").unwrap();
        assert_eq!(w.profile.len(), 1);
    }

    #[test]
    fn a_bad_table_is_refused_naming_its_line_and_column() {
        for (text, says) in [
            ("", "no header"),
            ("altitude_m,east_mps\n1,2\n", "neither form"),
            (
                "altitude_m,east_mps,north_mps,speed_mps\n1,2,3,4\n",
                "neither form",
            ),
            (
                "altitude_m,east_mps,gust_mps\n1,2,3\n",
                "unknown column `gust_mps`",
            ),
            ("altitude_m,east_mps,north_mps\n", "no rows"),
            (
                "altitude_m,east_mps,north_mps\n1,2,3\n1,x,3\n",
                "line 3: `east_mps` must be a number, got \"x\"",
            ),
            ("altitude_m,east_mps,north_mps\n1,2,3\n4,5\n", "line 3"),
        ] {
            let m = message(wind_from_csv(text, "w.csv").unwrap_err());
            assert!(m.starts_with("w.csv"), "{m}");
            assert!(m.contains(says), "{text:?}: {m}");
        }
    }
}
