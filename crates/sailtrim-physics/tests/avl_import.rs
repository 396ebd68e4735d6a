//! Import of AVL 3.x geometry files (`geometry::avl::parse_avl`).
//!
//! Inputs are files under `tests/data/avl_import/` or inline strings; the AVL
//! files of the VLM reference tests (`tests/data/avl/`) must parse as well.

use std::f64::consts::PI;
use std::path::Path;

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::avl::{AvlError, AvlFile, parse_avl};
use sailtrim_physics::geometry::{Camber, GeometryError, Spacing};

mod issue12;
mod samples;

fn data(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/avl_import")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn parse_ok(text: &str) -> AvlFile {
    parse_avl(text).unwrap_or_else(|e| panic!("{e}\n--- input ---\n{text}"))
}

fn parse_err(text: &str) -> AvlError {
    match parse_avl(text) {
        Ok(f) => panic!("expected an error, got {f:?}"),
        Err(e) => e,
    }
}

/// 1-based number of the first line whose trimmed text is `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.trim() == needle)
        .unwrap_or_else(|| panic!("no line \"{needle}\""))
        + 1
}

/// A five-line header (title, Mach, symmetry, reference lengths, reference point).
fn header(iysym: i32) -> String {
    format!("test case\n0.0\n{iysym} 0 0.0\n8.0 1.0 8.0\n0.25 0.0 0.0\n")
}

/// A header and a right-half rectangular wing of chord 1 and span 4, with `extra`
/// lines after its SURFACE data line.
fn wing(iysym: i32, surface_line: &str, extra: &str) -> String {
    format!(
        "{}SURFACE\nWing\n{surface_line}\n{extra}SECTION\n0.0 0.0 0.0 1.0 0.0\nSECTION\n0.0 4.0 0.0 1.0 0.0\n",
        header(iysym)
    )
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

fn assert_vec(a: Vec3, b: Vec3) {
    assert!(
        close(a.x, b.x) && close(a.y, b.y) && close(a.z, b.z),
        "{a:?} != {b:?}"
    );
}

// ---------------------------------------------------------------------------
// What is imported

#[test]
fn a_rectangular_wing_with_yduplicate_becomes_one_mirrored_surface() {
    let f = parse_ok(&data("rect_yduplicate.avl"));
    assert_eq!(
        f.title,
        "Rectangular wing, right half defined, mirrored by YDUPLICATE"
    );
    assert_eq!(f.mach, 0.1);
    assert_eq!(f.cd_parasite, 0.012);
    let r = f.geometry.reference;
    assert_eq!(
        (r.area_m2, r.chord_m, r.span_m),
        (8.0, 1.0, 8.0),
        "Sref Cref Bref"
    );
    assert_eq!(r.point_m, Vec3::new(0.25, 0.0, 0.0));

    assert_eq!(f.geometry.surfaces.len(), 1);
    let s = &f.geometry.surfaces[0];
    assert_eq!(s.name, "Wing");
    assert_eq!(s.mirror_y_m, Some(0.0));
    assert_eq!(
        (s.chordwise_panels, s.chordwise_spacing),
        (10, Spacing::Cosine)
    );
    // AVL's -2.0 ("-sine") bunches towards the last section, i.e. the tip.
    assert_eq!((s.spanwise_panels, s.spanwise_spacing), (20, Spacing::Sine));
    assert_eq!(f.geometry.reference.cd_parasite, 0.012);
    assert_eq!(s.profile_polar, None);
    assert_eq!(s.sections.len(), 2);
    assert_eq!(s.sections[0].leading_edge_m, Vec3::new(0.0, 0.0, 0.0));
    assert_eq!(s.sections[1].leading_edge_m, Vec3::new(0.0, 4.0, 0.0));
    for section in &s.sections {
        assert_eq!(section.chord_m, 1.0);
        assert!(
            close(section.twist_rad, 2.0 * PI / 180.0),
            "Ainc is degrees"
        );
        assert_eq!(section.camber, Camber::FlatPlate);
        assert!(section.controls.is_empty());
    }
    assert_eq!(f.geometry.panel_count(), 10 * 20 * 2);
}

#[test]
fn the_cdp_line_is_optional_and_defaults_to_zero() {
    let f = parse_ok(&wing(0, "4 1.0 8 1.0", ""));
    assert_eq!(f.cd_parasite, 0.0);
    assert_eq!(f.geometry.surfaces[0].mirror_y_m, None);
}

#[test]
fn scale_translate_and_angle_apply_to_every_section_of_their_surface() {
    let f = parse_ok(&data("transforms.avl"));
    let s = &f.geometry.surfaces[0];
    // SCALE 2 1.5 0.5 first, then TRANSLATE 1 0.5 0.25; chords scale by Xscale;
    // the last ANGLE (3 deg, not 10) adds to each Ainc.
    //   section 1: (0*2+1, 0*1.5+0.5, 0*0.5+0.25) = (1, 0.5, 0.25), chord 1*2 = 2, 2+3 = 5 deg
    //   section 2: (0.5*2+1, 4*1.5+0.5, 1*0.5+0.25) = (2, 6.5, 0.75), chord 0.5*2 = 1, -1+3 = 2 deg
    assert_vec(s.sections[0].leading_edge_m, Vec3::new(1.0, 0.5, 0.25));
    assert_vec(s.sections[1].leading_edge_m, Vec3::new(2.0, 6.5, 0.75));
    assert!(close(s.sections[0].chord_m, 2.0));
    assert!(close(s.sections[1].chord_m, 1.0));
    assert!(close(s.sections[0].twist_rad, 5.0 * PI / 180.0));
    assert!(close(s.sections[1].twist_rad, 2.0 * PI / 180.0));
    // Ydupl is a plane in the final coordinates: neither scaled nor translated.
    assert_eq!(s.mirror_y_m, Some(0.0));
}

#[test]
fn naca_camber_is_set_on_the_section_it_follows() {
    let f = parse_ok(&data("controls.avl"));
    let s = &f.geometry.surfaces[0];
    // AVL tabulates the analytic slope at 50 points and reads it by Akima's
    // spline: equal to the analytic slope away from the kink at x/c = 0.4.
    for (k, digits) in [(0, "2412"), (1, "4412")] {
        let exact = Camber::naca(digits).unwrap();
        assert!(matches!(s.sections[k].camber, Camber::Table(_)));
        for x in [0.05, 0.2, 0.6, 0.9] {
            assert!(
                (s.sections[k].camber.slope(x) - exact.slope(x)).abs() < 1e-3,
                "{digits} at {x}"
            );
        }
    }
    assert_eq!(
        s.sections[2].camber,
        Camber::FlatPlate,
        "no NACA: flat plate"
    );

    // AVL reads the designation as an integer: "12" is NACA 0012, a flat camber line;
    // the optional x/c range 0 1 is the whole chord.
    let short = wing(0, "4 1.0 8 1.0", "SECTION\n0 -1 0 1 0\nNACA\n12\n");
    assert_eq!(
        parse_ok(&short).geometry.surfaces[0].sections[0].camber,
        Camber::FlatPlate
    );
    // Numbers after the designation are ignored (AVL reads one integer);
    // an x/c range goes on the keyword line and is stretched over the chord.
    let plain = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nNACA\n6409 0.0 1.0\n",
    );
    let ranged = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nNACA 0.5 1.0\n6409\n",
    );
    let slope = |t: &str, x: f64| parse_ok(t).geometry.surfaces[0].sections[0].camber.slope(x);
    assert!((slope(&plain, 0.2) - Camber::naca("6409").unwrap().slope(0.2)).abs() < 1e-3);
    // x/c = 0 of the ranged line is x/c = 0.5 of the airfoil.
    assert!((slope(&ranged, 0.0) - slope(&plain, 0.5)).abs() < 1e-9);
}

#[test]
fn a_control_spanning_two_sections_keeps_its_hinge_gain_axis_and_duplicate_sign() {
    let f = parse_ok(&data("controls.avl"));
    let s = &f.geometry.surfaces[0];
    assert_eq!(f.geometry.control_names(), vec!["flap", "aileron"]);

    let flap_root = &s.sections[0].controls[0];
    assert_eq!(flap_root.name, "flap");
    assert_eq!(flap_root.gain, 0.8);
    assert_eq!(flap_root.hinge_chord_fraction, 0.70);
    assert_eq!(flap_root.hinge_axis, Some(Vec3::new(0.0, 1.0, 0.0)));
    assert_eq!(flap_root.duplicate_sign, 1.0);

    let mid = &s.sections[1].controls;
    assert_eq!(mid.len(), 2);
    assert_eq!(mid[0].name, "flap");
    assert_eq!((mid[0].gain, mid[0].hinge_chord_fraction), (0.6, 0.75));
    assert_eq!(mid[1].name, "aileron");
    assert_eq!(
        mid[1].hinge_axis, None,
        "XYZhvec 0 0 0 runs along the hinge line"
    );
    assert_eq!(mid[1].duplicate_sign, -1.0);

    let tip = &s.sections[2].controls;
    assert_eq!(tip.len(), 1);
    assert_eq!(tip[0].name, "aileron");
    assert_eq!(tip[0].hinge_chord_fraction, 0.80);
}

#[test]
fn scale_also_scales_a_given_hinge_vector_as_avl_does() {
    let text = wing(
        0,
        "4 1.0 8 1.0",
        "SCALE\n2.0 3.0 1.0\nSECTION\n0 -1 0 1 0\nCONTROL\nflap 1 0.7 1 1 0 1\n",
    );
    let s = &parse_ok(&text).geometry.surfaces[0];
    assert_eq!(
        s.sections[0].controls[0].hinge_axis,
        Some(Vec3::new(2.0, 3.0, 0.0))
    );
}

#[test]
fn iysym_1_mirrors_every_surface_about_y_0() {
    let text = format!(
        "{}SURFACE\nWing\n8 1.0 16 1.0\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 1 0\n\
         SURFACE\nTail\n4 1.0 6 1.0\nTRANSLATE\n3 0 0\nSECTION\n0 0.5 0 0.5 0\nSECTION\n0 1.5 0 0.5 0\n",
        header(1)
    );
    let f = parse_ok(&text);
    assert_eq!(f.geometry.surfaces.len(), 2);
    for s in &f.geometry.surfaces {
        assert_eq!(s.mirror_y_m, Some(0.0), "{}", s.name);
    }
    assert_eq!(f.geometry.panel_count(), 2 * (8 * 16 + 4 * 6));

    // Without symmetry nothing is mirrored.
    let plain = parse_ok(&text.replacen("\n1 0 0.0\n", "\n0 0 0.0\n", 1));
    assert!(
        plain
            .geometry
            .surfaces
            .iter()
            .all(|s| s.mirror_y_m.is_none())
    );
}

#[test]
fn comments_lower_case_and_four_character_keywords_are_accepted() {
    let f = parse_ok(&data("comments_and_abbreviations.avl"));
    assert_eq!(f.title, "Terse sail", "a `!` comment is cut off");
    let s = &f.geometry.surfaces[0];
    assert_eq!(s.name, "Sail");
    assert_eq!(s.sections.len(), 3);
    assert_eq!(s.sections[2].leading_edge_m, Vec3::new(0.0, 3.0, 0.0));
    assert_eq!(f.geometry.reference.area_m2, 6.0);
}

#[test]
fn the_title_is_the_first_significant_line_without_its_bang_comment() {
    // Comment and blank lines before it are skipped, as AVL's RDLINE does.
    let text = format!(
        "# leading comment\n\nMy sail ! version 2\n{}",
        wing(0, "4 1.0 8 1.0", "").split_once('\n').unwrap().1
    );
    assert_eq!(parse_ok(&text).title, "My sail");
}

#[test]
fn per_section_nspan_is_summed_and_the_first_sections_sspace_is_used() {
    let f = parse_ok(&data("comments_and_abbreviations.avl"));
    let s = &f.geometry.surfaces[0];
    // 4 + 6 strips; the last section's 99 and 3.0 are ignored, as in AVL; the
    // second section's Sspace 1.0 is not used.
    assert_eq!(s.spanwise_panels, 10);
    assert_eq!(
        s.spanwise_spacing,
        Spacing::Sine,
        "first section's Sspace -2.0"
    );
    assert_eq!(
        (s.chordwise_panels, s.chordwise_spacing),
        (8, Spacing::Cosine)
    );
}

#[test]
fn a_surface_line_nspan_wins_over_the_sections_and_nspan_0_means_absent() {
    let given = "SURFACE\nW\n4 1.0 12 0.0\nSECTION\n0 0 0 1 0 3 2.0\nSECTION\n0 4 0 1 0\n";
    let s = &parse_ok(&format!("{}{given}", header(0))).geometry.surfaces[0];
    assert_eq!(
        (s.spanwise_panels, s.spanwise_spacing),
        (12, Spacing::Uniform)
    );

    let zero = given.replace("4 1.0 12 0.0", "4 1.0 0 0.0");
    let s = &parse_ok(&format!("{}{zero}", header(0))).geometry.surfaces[0];
    assert_eq!(
        (s.spanwise_panels, s.spanwise_spacing),
        (3, Spacing::NegativeSine)
    );
}

#[test]
fn spacing_parameters_map_to_the_distribution_avl_draws() {
    // avl_doc: 3.0 equal, 2.0 sine (bunched at the start), 1.0 cosine, 0.0 equal,
    // -1.0 cosine, -2.0 -sine (bunched at the end), -3.0 equal.
    // Chordwise, AVL's sine spacings (CSPACER) are offset by a quarter
    // panel, so they stay AVL parameters; blends are AVL parameters too.
    for (value, chordwise, spanwise) in [
        ("3.0", Spacing::Uniform, Spacing::Uniform),
        ("2.0", Spacing::Avl(2.0), Spacing::NegativeSine),
        ("1.0", Spacing::Cosine, Spacing::Cosine),
        ("0.0", Spacing::Uniform, Spacing::Uniform),
        ("-1.0", Spacing::Cosine, Spacing::Cosine),
        ("-2.0", Spacing::Avl(-2.0), Spacing::Sine),
        ("-3.0", Spacing::Uniform, Spacing::Uniform),
        ("2", Spacing::Avl(2.0), Spacing::NegativeSine),
        ("0.5", Spacing::Avl(0.5), Spacing::Avl(0.5)),
        ("-1.5", Spacing::Avl(-1.5), Spacing::Avl(-1.5)),
    ] {
        let f = parse_ok(&wing(0, &format!("4 {value} 8 {value}"), ""));
        let s = &f.geometry.surfaces[0];
        assert_eq!(s.chordwise_spacing, chordwise, "Cspace {value}");
        assert_eq!(s.spanwise_spacing, spanwise, "Sspace {value}");
    }
    // AVL's SPACER blends: 1.5 is half cosine, half sine.
    let blend = Spacing::Avl(1.5).edge(3, 10);
    let expected = 0.5 * Spacing::Cosine.edge(3, 10) + 0.5 * Spacing::NegativeSine.edge(3, 10);
    assert!((blend - expected).abs() < 1e-12);
    // sailtrim's Sine is sin(pi t/2), bunched at t = 1; AVL's 2.0 is 1 - cos(theta/2), bunched at 0.
    assert!(Spacing::NegativeSine.edge(1, 10) < 0.1 * Spacing::Sine.edge(1, 10));
}

// ---------------------------------------------------------------------------
// Errors, each with its line

#[test]
fn an_unsupported_keyword_is_reported_with_its_line() {
    let unknown = wing(0, "4 1.0 8 1.0", "WINGLET\n");
    assert!(matches!(
        parse_err(&unknown),
        AvlError::UnsupportedKeyword { line: 9, ref keyword, .. } if keyword == "WINGLET"
    ));
}

/// A body's file: a closed body of revolution 2 m long, 0.3 m across,
/// tail first over the top (the layout of an airfoil file).
fn body_file() -> String {
    let mut text = String::from("pod\n");
    let n = 40;
    for k in 0..=2 * n {
        let t = std::f64::consts::PI * k as f64 / n as f64;
        let x = 1.0 + t.cos();
        let y = 0.15 * t.sin();
        text.push_str(&format!("{x:.9} {y:.9}\n"));
    }
    text
}

fn with_body(iysym: i32, body: &str) -> String {
    format!(
        "{}SURFACE\nWing\n4 1 8 1\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 1 0\nBODY\nPod\n{body}",
        header(iysym)
    )
}

fn parse_with_body(text: &str) -> Result<AvlFile, AvlError> {
    let file = |name: &str| (name == "pod.dat").then(body_file);
    sailtrim_physics::geometry::avl::parse_avl_with(text, &file)
}

#[test]
fn a_body_is_laid_as_avls_makebody_does_with_a_warning_that_names_it() {
    let text = with_body(
        0,
        "15 1.0\nTRANSLATE\n-1 0.5 0.1\nSCALE\n1.5 1 4\nBFILE\npod.dat\n",
    );
    let f = parse_with_body(&text).unwrap();
    assert_eq!(f.geometry.surfaces.len(), 1);
    let [body] = f.geometry.bodies.as_slice() else {
        panic!("{:?}", f.geometry.bodies)
    };
    assert_eq!(body.nodes_m.len(), 15);
    // Nose to tail over Xscale × the file's length, at Ytrans, the thread
    // line (here 0) moved by Ztrans; the radius scaled by √(Yscale·Zscale).
    assert!((body.nodes_m[0] - Vec3::new(-1.0, 0.5, 0.1)).norm() < 1e-9);
    assert!((body.nodes_m[14] - Vec3::new(2.0, 0.5, 0.1)).norm() < 1e-9);
    assert_eq!(body.radii_m[0], 0.0);
    // Cosine spacing: the middle node at the file's x = 1, its radius 0.15·2.
    assert!(
        (body.nodes_m[7].x - 0.5).abs() < 1e-9,
        "{}",
        body.nodes_m[7]
    );
    assert!((body.radii_m[7] - 0.3).abs() < 1e-4, "{}", body.radii_m[7]);
    let w = f.warnings.iter().find(|w| w.keyword == "BODY").unwrap();
    assert_eq!(w.line, 13);
    assert!(
        w.message
            .contains("\"Pod\" is modelled as AVL 3.52's slender body"),
        "{}",
        w.message
    );

    // YDUPLICATE makes a mirrored body; iYsym = 1 mirrors a body off the
    // plane the same way, and one on it stays one body.
    let dup = with_body(
        0,
        "15 1.0\nTRANSLATE\n0 0.5 0\nYDUPLICATE\n0.0\nBFILE\npod.dat\n",
    );
    let sym = with_body(1, "15 1.0\nTRANSLATE\n0 0.5 0\nBFILE\npod.dat\n");
    let (dup, sym) = (
        parse_with_body(&dup).unwrap(),
        parse_with_body(&sym).unwrap(),
    );
    assert_eq!(dup.geometry.bodies.len(), 2);
    assert_eq!(dup.geometry.bodies, sym.geometry.bodies);
    assert!((dup.geometry.bodies[1].nodes_m[3].y + 0.5).abs() < 1e-12);
    let centre = parse_with_body(&with_body(1, "15 1.0\nBFILE\npod.dat\n")).unwrap();
    assert_eq!(centre.geometry.bodies.len(), 1);
    assert_eq!(centre.geometry.bodies[0].strength, 1.0);
    // Near the plane (within 0.1 % of its length): two halves, as AVL's SDFAC.
    let near = parse_with_body(&with_body(
        1,
        "15 1.0\nTRANSLATE\n0 0.001 0\nBFILE\npod.dat\n",
    ))
    .unwrap();
    assert_eq!(near.geometry.bodies.len(), 2);
    assert!(near.geometry.bodies.iter().all(|b| b.strength == 0.5));

    // BSEC is read and not used (as in AVL 3.52), with a warning; more than
    // AVL's 101 nodes are cut to 101, with a warning.
    let f = parse_with_body(&with_body(0, "150 1.0\nBSEC\n0 0 0 0.1\nBFILE\npod.dat\n")).unwrap();
    assert_eq!(f.geometry.bodies[0].nodes_m.len(), 101);
    assert!(
        f.warnings
            .iter()
            .any(|w| w.keyword == "BSEC" && w.line == 16)
    );
    assert!(
        f.warnings
            .iter()
            .any(|w| w.keyword == "BODY" && w.message.contains("101"))
    );
}

#[test]
fn a_body_that_avl_cannot_shape_is_refused_at_its_line() {
    // No BFILE: AVL 3.52 leaves the shape undefined.
    let e = parse_with_body(&with_body(0, "15 1.0\nTRANSLATE\n0 0 0\n")).unwrap_err();
    assert!(
        matches!(&e, AvlError::Invalid { line: 13, reason } if reason.contains("no BFILE")),
        "{e:?}"
    );
    // A BFILE whose text is not given names its line, keyword and file.
    let e = parse_with_body(&with_body(0, "15 1.0\nBFILE\nother.dat\n")).unwrap_err();
    assert_eq!(
        e,
        AvlError::MissingAirfoil {
            line: 17,
            keyword: "BFILE".into(),
            file: "other.dat".into()
        }
    );
    // YDUPLICATE of a body under iYsym = 1, or onto itself on y = 0.
    let e =
        parse_with_body(&with_body(1, "15 1.0\nYDUPLICATE\n0.0\nBFILE\npod.dat\n")).unwrap_err();
    assert!(matches!(e, AvlError::Invalid { line: 17, .. }), "{e:?}");
    let e =
        parse_with_body(&with_body(0, "15 1.0\nYDUPLICATE\n0.0\nBFILE\npod.dat\n")).unwrap_err();
    assert!(matches!(e, AvlError::Invalid { line: 17, .. }), "{e:?}");
    let e = parse_with_body(&with_body(
        0,
        "15 1.0\nTRANSLATE\n0 0.5 0\nYDUPLICATE\n0.5\nBFILE\npod.dat\n",
    ))
    .unwrap_err();
    assert!(matches!(e, AvlError::Invalid { line: 19, .. }), "{e:?}");
    // More bodies than AVL's 20 (images counted), at the first one too many.
    let many: String = (0..11)
        .map(|k| {
            format!(
                "BODY\nPod{k}\n5 1.0\nTRANSLATE\n0 {} 0\nYDUPLICATE\n0\nBFILE\npod.dat\n",
                k + 1
            )
        })
        .collect();
    let text = format!(
        "{}SURFACE\nWing\n4 1 8 1\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 1 0\n{many}",
        header(0)
    );
    let e = parse_with_body(&text).unwrap_err();
    assert!(
        matches!(&e, AvlError::Geometry { source, .. } if source.to_string().contains("more than AVL's 20")),
        "{e:?}"
    );
    // A spacing parameter outside AVL's range.
    let e = parse_with_body(&with_body(0, "15 4.5\nBFILE\npod.dat\n")).unwrap_err();
    assert!(matches!(e, AvlError::Invalid { line: 15, .. }), "{e:?}");
}

#[test]
fn an_afile_without_its_text_names_the_line_and_the_file() {
    let text = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nAFILE\n\"my foil.dat\"\n",
    );
    assert_eq!(
        parse_err(&text),
        AvlError::MissingAirfoil {
            line: line_of(&text, "\"my foil.dat\""),
            keyword: "AFILE".into(),
            file: "my foil.dat".into()
        }
    );
    // A broken file is reported with the AFILE line and the file's own line.
    let broken = |_: &str| Some("name\n1 0\n0.5 x\n".to_string());
    let e = sailtrim_physics::geometry::avl::parse_avl_with(&text, &broken).unwrap_err();
    assert!(
        matches!(e, AvlError::Airfoil { ref file, .. } if file == "my foil.dat"),
        "{e}"
    );
    assert!(e.to_string().contains("line 3"), "{e}");
}

#[test]
fn inline_airfoil_coordinates_give_the_same_camber_as_the_file() {
    let coordinates = "1 0\n0.5 0.06\n0 0\n0.5 -0.02\n1 0\n";
    let inline = wing(
        0,
        "4 1.0 8 1.0",
        &format!("SECTION\n0 -1 0 1 0\nAIRFOIL\n{coordinates}"),
    );
    let file = wing(0, "4 1.0 8 1.0", "SECTION\n0 -1 0 1 0\nAFILE\nf.dat\n");
    let airfoils = |_: &str| Some(coordinates.to_string());
    let a = parse_ok(&inline);
    let b = sailtrim_physics::geometry::avl::parse_avl_with(&file, &airfoils).unwrap();
    assert_eq!(
        a.geometry.surfaces[0].sections[0].camber,
        b.geometry.surfaces[0].sections[0].camber
    );
    assert!(a.geometry.surfaces[0].sections[0].camber.slope(0.2) > 0.0);
}

#[test]
fn a_section_with_three_numbers_is_reported_at_its_data_line() {
    let text = format!(
        "{}SURFACE\nWing\n4 1.0 8 1.0\nSECTION\n0.0 0.0 0.0\n",
        header(0)
    );
    let e = parse_err(&text);
    assert_eq!(e.line(), Some(10));
    match e {
        AvlError::Expected { line, what, found } => {
            assert_eq!(line, 10);
            assert!(what.contains("Xle Yle Zle Chord Ainc"), "{what}");
            assert_eq!(found, "0.0 0.0 0.0");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_negative_chord_is_reported_at_the_section_it_came_from() {
    let text = format!(
        "{}SURFACE\nWing\n4 1.0 8 1.0\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 -0.5 0\n",
        header(0)
    );
    let e = parse_err(&text);
    assert_eq!(e.line(), Some(12));
    match e {
        AvlError::Geometry {
            source: GeometryError::NotPositive { at, value },
            ..
        } => {
            assert_eq!(
                (at.surface, at.section, at.field),
                (Some(0), Some(1), "chord_m")
            );
            assert_eq!(value, -0.5);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_chord_made_negative_by_scale_is_reported_at_the_scale_line() {
    let text = wing(0, "4 1.0 8 1.0", "SCALE\n-1 1 1\n");
    let e = parse_err(&text);
    assert_eq!(e.line(), Some(line_of(&text, "-1 1 1")), "{e}");
}

#[test]
fn a_missing_header_line_is_reported_where_the_numbers_do_not_fit() {
    // The Mach line is missing: AVL reads Mach from the first number of line 2
    // (its list-directed read ignores the rest), then iYsym iZsym Zsym from
    // line 3, "8.0 1.0 8.0": iZsym = 1, which sailtrim refuses there.
    let text = "case\n0 0 0.0\n8.0 1.0 8.0\n0.25 0 0\nSURFACE\nWing\n4 1 8 1\n";
    assert!(matches!(
        parse_err(text),
        AvlError::Invalid { line: 3, ref reason } if reason.contains("iZsym")
    ));
    // A line without the numbers a header line needs is reported with what was expected.
    let text = "case\nfast\n0 0 0.0\n8.0 1.0 8.0\n0.25 0 0\nSURFACE\nWing\n4 1 8 1\n";
    match parse_err(text) {
        AvlError::Expected { line, what, found } => {
            assert_eq!(line, 2);
            assert_eq!(what, "1 number: Mach");
            assert_eq!(found, "fast");
        }
        other => panic!("{other:?}"),
    }
    // The reference point line is missing: SURFACE stands where Xref Yref Zref belong.
    let text = "case\n0.0\n0 0 0.0\n8.0 1.0 8.0\nSURFACE\nWing\n4 1 8 1\n";
    assert!(matches!(
        parse_err(text),
        AvlError::Expected { line: 5, ref what, .. } if what == "3 numbers: Xref Yref Zref"
    ));
    // The header stops early.
    let e = parse_err("case\n0.0\n0 0 0.0\n");
    assert!(
        matches!(e, AvlError::UnexpectedEnd { ref what } if what.contains("Sref")),
        "{e}"
    );
    assert_eq!(e.line(), None);
}

#[test]
fn a_file_that_ends_inside_a_surface_is_reported() {
    let text = format!("{}SURFACE\nWing\n", header(0));
    let e = parse_err(&text);
    assert_eq!(e.line(), None);
    match &e {
        AvlError::UnexpectedEnd { what } => {
            assert!(what.contains("SURFACE at line 6"), "{what}");
            assert!(what.contains("Nchord"), "{what}");
        }
        other => panic!("{other:?}"),
    }

    let text = format!("{}SURFACE\nWing\n4 1 8 1\nSECTION\n", header(0));
    assert!(matches!(
        parse_err(&text),
        AvlError::UnexpectedEnd { ref what } if what.contains("SECTION at line 9")
    ));

    // Ending after a single SECTION leaves a surface AVL would refuse too.
    let text = format!("{}SURFACE\nWing\n4 1 8 1\nSECTION\n0 0 0 1 0\n", header(0));
    match parse_err(&text) {
        AvlError::Geometry {
            line,
            source: GeometryError::TooFew { at, value, min },
        } => {
            assert_eq!(line, 6, "the SURFACE keyword line");
            assert_eq!((at.field, value, min), ("sections", 1, 2));
        }
        other => panic!("{other:?}"),
    }

    // A header without any surface.
    assert!(matches!(
        parse_err(&header(0)),
        AvlError::UnexpectedEnd { ref what } if what.contains("SURFACE")
    ));
}

#[test]
fn a_control_before_any_section_is_invalid() {
    let text = wing(0, "4 1.0 8 1.0", "CONTROL\nflap 1 0.7 0 0 0 1\n");
    assert!(matches!(
        parse_err(&text),
        AvlError::Invalid { line: 9, ref reason } if reason.contains("CONTROL before any SECTION")
    ));
    let text = wing(0, "4 1.0 8 1.0", "NACA\n4412\n");
    assert!(matches!(
        parse_err(&text),
        AvlError::Invalid { line: 9, .. }
    ));
    let text = format!("{}SECTION\n0 0 0 1 0\n", header(0));
    assert!(matches!(
        parse_err(&text),
        AvlError::Invalid { line: 6, ref reason } if reason.contains("outside a SURFACE")
    ));
}

#[test]
fn control_lines_take_avl_defaults_and_leading_edge_hinges() {
    let short = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nCONTROL\nflap 0.5 0.7\n",
    );
    let c = &parse_ok(&short).geometry.surfaces[0].sections[0].controls[0];
    assert_eq!(
        (
            c.gain,
            c.hinge_chord_fraction,
            c.hinge_axis,
            c.duplicate_sign
        ),
        (0.5, 0.7, None, 1.0)
    );
    let leading = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nCONTROL\nslat 1 -0.2 0 0 0 1\n",
    );
    let c = &parse_ok(&leading).geometry.surfaces[0].sections[0].controls[0];
    assert_eq!(c.hinge_chord_fraction, -0.2);
    // A hinge at the trailing edge fails validation, reported at the CONTROL data line.
    let at_te = wing(
        0,
        "4 1.0 8 1.0",
        "SECTION\n0 -1 0 1 0\nCONTROL\nflap 1 1.0 0 0 0 1\n",
    );
    match parse_err(&at_te) {
        AvlError::Geometry {
            line,
            source: GeometryError::OutOfRange { at, .. },
        } => {
            assert_eq!(line, 12);
            assert_eq!((at.control, at.field), (Some(0), "hinge_chord_fraction"));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_out_of_range_spacing_is_invalid_and_says_what_is_accepted() {
    for value in ["3.5", "-4"] {
        let text = wing(0, &format!("4 {value} 8 1.0"), "");
        match parse_err(&text) {
            AvlError::Invalid { line, reason } => {
                assert_eq!(line, 8, "Cspace {value}");
                assert!(reason.contains("Cspace"), "{reason}");
                assert!(reason.contains("-3.0 ... +3.0"), "{reason}");
            }
            other => panic!("{value}: {other:?}"),
        }
    }
}

#[test]
fn sections_need_nspan_when_the_surface_line_has_none() {
    let text = format!(
        "{}SURFACE\nWing\n4 1.0\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 1 0\n",
        header(0)
    );
    assert!(matches!(
        parse_err(&text),
        AvlError::Invalid { line: 10, ref reason } if reason.contains("Nspan")
    ));
    // Nspan = 0 on a section leaves a gap to the next one, as in AVL.
    let gap = format!(
        "{}SURFACE\nWing\n4 1.0\nSECTION\n0 0 0 1 0 4 1\nSECTION\n0 2 0 1 0 0 1\nSECTION\n0 4 0 1 0\n",
        header(0)
    );
    let f = parse_ok(&gap);
    assert_eq!(f.geometry.surfaces[0].spanwise_panels, 4);
}

#[test]
fn symmetry_that_sailtrim_cannot_represent_is_invalid() {
    let z = wing(0, "4 1.0 8 1.0", "").replacen("\n0 0 0.0\n", "\n0 1 -2.0\n", 1);
    assert!(matches!(
        parse_err(&z),
        AvlError::Invalid { line: 3, ref reason } if reason.contains("iZsym")
    ));
    let anti = wing(-1, "4 1.0 8 1.0", "");
    assert!(matches!(
        parse_err(&anti),
        AvlError::Invalid { line: 3, ref reason } if reason.contains("iYsym")
    ));
    // avl_doc: "The YDUPLICATE keyword can _only_ be used if iYsym = 0".
    let both = wing(1, "4 1.0 8 1.0", "YDUPLICATE\n0.0\n");
    assert!(matches!(
        parse_err(&both),
        AvlError::Invalid { line: 10, ref reason } if reason.contains("YDUPLICATE")
    ));
    // A surface across the symmetry plane would overlap its own image.
    let across = format!(
        "{}SURFACE\nWing\n4 1 8 1\nSECTION\n0 -4 0 1 0\nSECTION\n0 4 0 1 0\n",
        header(1)
    );
    assert!(matches!(
        parse_err(&across),
        AvlError::Invalid { line: 3, ref reason } if reason.contains("mirror plane")
    ));
}

#[test]
fn non_positive_reference_quantities_are_invalid_at_the_header_line() {
    let text = wing(0, "4 1.0 8 1.0", "").replacen("\n8.0 1.0 8.0\n", "\n0.0 1.0 8.0\n", 1);
    assert!(matches!(
        parse_err(&text),
        AvlError::Invalid { line: 4, ref reason } if reason.contains("Sref")
    ));
}

#[test]
fn a_number_line_where_a_keyword_belongs_is_reported() {
    let text = wing(0, "4 1.0 8 1.0", "0.0 1.0\n");
    assert!(matches!(
        parse_err(&text),
        AvlError::Expected { line: 9, ref what, .. } if what.contains("keyword")
    ));
}

#[test]
fn panel_counts_that_fail_validation_point_at_the_surface_data_line() {
    let zero = wing(0, "0 1.0 8 1.0", "");
    match parse_err(&zero) {
        AvlError::Geometry {
            line,
            source: GeometryError::TooFew { at, .. },
        } => {
            assert_eq!(line, 8);
            assert_eq!(at.field, "chordwise_panels");
        }
        other => panic!("{other:?}"),
    }
    let huge = wing(0, "50 1.0 500 1.0", "");
    assert!(matches!(
        parse_err(&huge),
        AvlError::Geometry {
            line: 8,
            source: GeometryError::TooManyPanels { .. }
        }
    ));
    let fractional = wing(0, "4.5 1.0 8 1.0", "");
    assert!(matches!(
        parse_err(&fractional),
        AvlError::Invalid { line: 8, ref reason } if reason.contains("Nchord")
    ));
}

#[test]
fn errors_display_their_line() {
    let text = format!("{}WINGLET\n", header(0));
    assert_eq!(
        parse_err(&text).to_string().split(':').next().unwrap(),
        "line 6"
    );
}

// ---------------------------------------------------------------------------
// The AVL files of the VLM reference tests

#[test]
fn the_avl_reference_files_parse() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/avl");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return; // not written yet
    };
    let mut paths: Vec<_> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("avl")))
        .collect();
    paths.sort();
    for path in paths {
        let text = std::fs::read_to_string(&path).unwrap();
        let f = parse_avl(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(!f.geometry.surfaces.is_empty(), "{}", path.display());
        assert!(f.geometry.panel_count() > 0, "{}", path.display());
    }
}

// ---------------------------------------------------------------------------
// Overlapping surfaces

#[test]
fn two_coincident_surfaces_are_refused_naming_both() {
    use sailtrim_physics::geometry::GeometryLimits;
    use sailtrim_physics::geometry::mesh::Lattice;
    let one = "SURFACE\nWing\n4 1.0 8 1.0\nSECTION\n0 0 0 1 0\nSECTION\n0 4 0 1 0\n";
    let copy = one.replace("Wing", "Copy");
    let f = parse_ok(&format!("{}{one}{copy}", header(0)));
    match Lattice::new(&f.geometry, &GeometryLimits::default()) {
        Err(GeometryError::Overlap { at, other, reason }) => {
            assert_eq!((at.surface, other.surface), (Some(0), Some(1)));
            assert!(
                reason.contains("\"Wing\"") && reason.contains("\"Copy\""),
                "{reason}"
            );
        }
        other => panic!("{other:?}"),
    }
    // A surface lying on part of another (a shorter plate on the wing) too.
    let part = "SURFACE\nPlate\n4 1.0 4 1.0\nSECTION\n0.2 1 0 0.5 0\nSECTION\n0.2 2 0 0.5 0\n";
    let f = parse_ok(&format!("{}{one}{part}", header(0)));
    assert!(matches!(
        Lattice::new(&f.geometry, &GeometryLimits::default()),
        Err(GeometryError::Overlap { .. })
    ));
    // AVL's intended geometries are accepted: a YDUPLICATE image, panels
    // that touch along an edge, and a surface above another.
    let mirrored = one.replace("4 1.0 8 1.0\n", "4 1.0 8 1.0\nYDUPLICATE\n0.0\n");
    let next = "SURFACE\nOuter\n4 1.0 8 1.0\nYDUPLICATE\n0.0\nSECTION\n0 4 0 1 0\nSECTION\n0.2 6 0.3 0.6 0\n";
    let above = "SURFACE\nTail\n4 1.0 8 1.0\nSECTION\n0 0 0.5 1 0\nSECTION\n0 4 0.5 1 0\n";
    let f = parse_ok(&format!("{}{mirrored}{next}{above}", header(0)));
    Lattice::new(&f.geometry, &GeometryLimits::default()).expect("no overlap");
}
