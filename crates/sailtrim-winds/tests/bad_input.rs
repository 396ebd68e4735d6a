//! Malformed soundings: a typed error naming the line and column, never a panic.

use sailtrim_winds::{ErrorKind, Format, Position, parse};

const IGRA2: &str = "\
#USM00070026 2010 06 01 00 2303    3 ncdc6301 ncdc6301  712889 -1567833
21     0 100980B   12     0B 1000     0    20    51 
10    12 100000    90B   -7B  936     9 -9999 -9999 
20   100  97290   309B  -24B  949     7   300    77 
";

const CSV: &str = "\
time,longitude,latitude,pressure_hPa,geopotential height_m,temperature_C,wind direction_degree,wind speed_m/s
2023-05-22 11:04:00,-97.4400,35.1800, 977.0,  345, 12.8,  0, 0.0
2023-05-22 11:04:00,-97.4400,35.1800, 971.0,  397, 15.0,145, 5.2
";

fn error(text: &str, format: Format) -> (Position, ErrorKind) {
    let e = parse(text, format).unwrap_err();
    (e.position, e.kind)
}

#[test]
fn the_small_texts_read() {
    let s = parse(IGRA2, Format::Auto).unwrap();
    // The 1000 hPa level has no wind; the two others do.
    assert_eq!(s.levels.len(), 2);
    assert_eq!(s.skipped.without_wind, 1);
    assert_eq!(s.levels[1].speed_mps, 7.7);
    assert_eq!(s.levels[1].temperature_k, Some(-2.4 + 273.15));
    assert_eq!(s.release_time.as_deref(), Some("2303"));
    let c = parse(CSV, Format::Auto).unwrap();
    assert_eq!(c.levels.len(), 2);
}

#[test]
fn a_malformed_number_is_named_by_line_and_column() {
    let bad = CSV.replace(" 5.2", " 5,2");
    let (p, k) = error(&bad, Format::Auto);
    assert_eq!(p.line, 3);
    assert!(
        matches!(
            k,
            ErrorKind::FieldCount {
                found: 9,
                expected: 8
            }
        ),
        "{k:?}"
    );

    let bad = CSV.replace("145", "1x5");
    let (p, k) = error(&bad, Format::Auto);
    assert_eq!((p.line, p.column), (3, 57));
    assert!(matches!(k, ErrorKind::NotANumber { .. }), "{k:?}");

    let bad = IGRA2.replace("  309B", "  3o9B");
    let (p, k) = error(&bad, Format::Igra2);
    assert_eq!((p.line, p.column), (4, 19));
    assert!(matches!(k, ErrorKind::NotANumber { .. }), "{k:?}");
}

#[test]
fn values_outside_physics_are_refused_where_they_stand() {
    let bad = CSV.replace("145", "400");
    let (p, k) = error(&bad, Format::Auto);
    assert_eq!((p.line, p.column), (3, 57));
    assert!(
        matches!(
            k,
            ErrorKind::OutOfRange {
                field: "wind direction",
                ..
            }
        ),
        "{k:?}"
    );
    let bad = IGRA2.replace("   300    77", "   300  9999");
    let (p, k) = error(&bad, Format::Auto);
    assert_eq!((p.line, p.column), (4, 48));
    assert!(
        matches!(
            k,
            ErrorKind::OutOfRange {
                field: "wind speed",
                ..
            }
        ),
        "{k:?}"
    );
}

#[test]
fn a_truncated_igra2_sounding_is_refused_at_its_header_or_its_record() {
    let cut: String = IGRA2.lines().take(3).map(|l| format!("{l}\n")).collect();
    let (p, k) = error(&cut, Format::Auto);
    assert_eq!((p.line, p.column), (1, 33));
    assert!(
        matches!(
            k,
            ErrorKind::LevelCount {
                announced: 3,
                found: 2
            }
        ),
        "{k:?}"
    );
    let short = &IGRA2[..IGRA2.len() - 5];
    let (p, k) = error(short, Format::Auto);
    assert_eq!(p.line, 4);
    assert!(matches!(k, ErrorKind::ShortRecord { .. }), "{k:?}");
}

#[test]
fn no_wind_anywhere_or_no_format_at_all_is_a_typed_error() {
    let calm = CSV
        .replace("  0, 0.0", "   ,    ")
        .replace("145, 5.2", "   ,    ");
    let (p, k) = error(&calm, Format::Auto);
    assert_eq!(p.line, 4);
    assert!(matches!(k, ErrorKind::NoWindLevels { read: 2 }), "{k:?}");
    assert!(matches!(error("", Format::Auto).1, ErrorKind::Empty));
    assert!(matches!(
        error("hello\nworld\n", Format::Auto).1,
        ErrorKind::UnknownFormat
    ));
    assert!(matches!(
        error("hello\n", Format::Igra2).1,
        ErrorKind::BadHeader { .. }
    ));
    assert!(matches!(
        error("a,b\n1,2\n", Format::WyomingCsv).1,
        ErrorKind::NoHeader { .. }
    ));
    assert!(matches!(
        error("a,b\n", Format::WyomingList).1,
        ErrorKind::NoHeader { .. }
    ));
    // Non-ASCII bytes inside fixed columns: an error, not a panic on a char boundary.
    let odd = IGRA2.replace("  309B", " 3é9B");
    assert!(parse(&odd, Format::Igra2).is_err());
}

#[test]
fn a_million_lines_are_read_or_refused_without_a_panic() {
    let mut big = String::from(CSV);
    let row = "2023-05-22 11:04:00,-97.4400,35.1800, 500.0, 5000,-10.0,270,10.0\n";
    for _ in 0..1_000_000 {
        big.push_str(row);
    }
    let s = parse(&big, Format::Auto).unwrap();
    // All at one altitude: one level kept, the rest duplicates.
    assert_eq!(s.levels.len(), 3);
    assert_eq!(s.skipped.duplicate_altitude, 999_999);
}
