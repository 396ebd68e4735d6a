//! Vortex-lattice validation against closed forms, published values, AVL 3.52
//! and invariants.
//!
//! References: `docs/reference/vlm-cases.md` (quoted by section below) and
//! `tests/data/avl/reference.json` (AVL 3.52 through optvl 2.5.0; provenance,
//! lattices and conventions in `tests/data/avl/README.md`). AVL numbers are
//! compared on like lattices; each quantity has its own tolerance.
//!
//! Conventions (those of `sailtrim_physics::vlm`): geometry axes x aft, y
//! spanwise, z up; moments about the reference point in body axes (x forward,
//! y right, z down); AVL's stability-axis roll and yaw moments are
//! `Cl' = Cl cos α + Cn sin α`, `Cn' = Cn cos α − Cl sin α`.

use std::f64::consts::PI;

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::avl::parse_avl;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::parametric::{ELEVATOR, ParametricSail, TailParams, WingParams};
use sailtrim_physics::geometry::{
    Camber, Geometry, GeometryError, GeometryLimits, ProfilePolar, Reference, Section,
    SectionControl, Spacing, Surface,
};
use sailtrim_physics::vlm::{
    AeroResult, Coefficients, Condition, Derivatives, Sensitivity, VlmError, VlmSystem,
};

// ---------------------------------------------------------------- builders

fn v(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}

fn section(le: Vec3, chord: f64) -> Section {
    Section {
        leading_edge_m: le,
        chord_m: chord,
        twist_rad: 0.0,
        camber: Camber::FlatPlate,
        controls: vec![],
        options: Default::default(),
    }
}

fn surface(sections: Vec<Section>, span: usize, chord: usize, spacing: Spacing) -> Surface {
    Surface {
        name: "wing".into(),
        sections,
        chordwise_panels: chord,
        chordwise_spacing: spacing,
        spanwise_panels: span,
        spanwise_spacing: spacing,
        mirror_y_m: None,
        profile_polar: None,
        options: Default::default(),
    }
}

fn reference(area_m2: f64, chord_m: f64, span_m: f64, point_m: Vec3) -> Reference {
    Reference {
        area_m2,
        chord_m,
        span_m,
        point_m,
        cd_parasite: 0.0,
    }
}

fn control(name: &str, hinge: f64) -> SectionControl {
    SectionControl {
        name: name.into(),
        hinge_chord_fraction: hinge,
        gain: 1.0,
        hinge_axis: None,
        duplicate_sign: 1.0,
    }
}

/// Flat rectangular plate of chord 1 from y = −AR/2 to +AR/2, cosine/cosine,
/// moment reference at the root quarter chord (`docs/reference/vlm-cases.md` §1).
fn rectangle(aspect_ratio: f64, span_panels: usize, chord_panels: usize) -> Geometry {
    let b = aspect_ratio;
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![surface(
            vec![
                section(v(0.0, -b / 2.0, 0.0), 1.0),
                section(v(0.0, b / 2.0, 0.0), 1.0),
            ],
            span_panels,
            chord_panels,
            Spacing::Cosine,
        )],
        reference: reference(b, 1.0, b, v(0.25, 0.0, 0.0)),
    }
}

fn lattice(g: &Geometry) -> Lattice {
    Lattice::new(g, &GeometryLimits::default()).unwrap()
}

fn system(g: &Geometry) -> VlmSystem {
    system_at_mach(g, 0.0)
}

fn system_at_mach(g: &Geometry, mach: f64) -> VlmSystem {
    VlmSystem::new(lattice(g), mach).unwrap()
}

fn condition(s: &VlmSystem, alpha_deg: f64) -> Condition {
    Condition {
        alpha_rad: alpha_deg.to_radians(),
        controls_rad: vec![0.0; s.lattice().controls.len()],
        ..Condition::default()
    }
}

fn at_alpha(s: &VlmSystem, alpha_deg: f64) -> AeroResult {
    s.evaluate_with_derivatives(&condition(s, alpha_deg))
        .unwrap()
}

fn derivatives(r: &AeroResult) -> &Derivatives {
    r.derivatives.as_ref().unwrap()
}

/// dCL/dα at α = 0, per radian.
fn lift_slope(s: &VlmSystem) -> f64 {
    derivatives(&at_alpha(s, 0.0)).alpha.coefficients.cl
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[track_caller]
fn assert_rel(what: &str, got: f64, want: f64, tol: f64) {
    let err = rel(got, want);
    println!(
        "{what}: {got:.6} vs {want:.6} ({:+.4} %)",
        100.0 * (got / want - 1.0)
    );
    assert!(
        err <= tol,
        "{what}: got {got}, expected {want}, relative error {err:.3e} > {tol:e}"
    );
}

/// |a − b| ≤ tol · scale.
#[track_caller]
fn assert_same(what: &str, a: f64, b: f64, tol: f64, scale: f64) {
    assert!(
        (a - b).abs() <= tol * scale,
        "{what}: {a:e} vs {b:e} differ by {:e} > {tol:e} × {scale:e}",
        (a - b).abs()
    );
}

/// The six coefficients the tests compare, in a fixed order.
fn six(c: &Coefficients) -> [(&'static str, f64); 6] {
    [
        ("CL", c.cl),
        ("CD", c.cd),
        ("CY", c.cy),
        ("Cl", c.roll),
        ("Cm", c.pitch),
        ("Cn", c.yaw),
    ]
}

/// AVL's stability-axis roll and yaw moments from body-axis ones.
fn stability_axes(roll: f64, yaw: f64, alpha_rad: f64) -> (f64, f64) {
    let (s, c) = alpha_rad.sin_cos();
    (roll * c + yaw * s, yaw * c - roll * s)
}

// ------------------------------------------------- rectangle (vlm-cases §1)

#[test]
fn rectangular_wings_match_tuck_and_avl() {
    for (ar, tuck, e_avl) in [
        (4.0, 3.6237, 0.9938),
        (6.0, 4.2156, 0.9839),
        (8.0, 4.5861, 0.9720),
    ] {
        let s = system(&rectangle(ar, 60, 16));
        let r = at_alpha(&s, 0.0);
        let cla = r.derivatives.as_ref().unwrap().alpha.coefficients.cl;
        let r5 = at_alpha(&s, 5.0);
        let e = r5.span_efficiency.unwrap();
        println!(
            "AR {ar}: CLa {cla} (Tuck {tuck}) e {e} (AVL {e_avl}) CL5 {}",
            r5.coefficients().cl
        );
        assert!(
            rel(cla, tuck) < 0.01,
            "AR {ar}: CL_alpha {cla} vs Tuck {tuck}"
        );
        assert!(rel(e, e_avl) < 0.005, "AR {ar}: e {e} vs AVL {e_avl}");
    }
}

// ------------------------------------------- elliptic planform (vlm-cases §2)

const ELLIPSE_STRIPS: usize = 48;

/// An elliptic wing of root chord 1 and aspect ratio `ar` with a straight
/// quarter-chord line at x = 0: `n + 1` sections at the cosine stations
/// `y_k = −(b/2) cos(πk/n)` with their elliptic chords, one strip between
/// consecutive sections (Uniform spacing, so `share_strips` has nothing to
/// share), 12 chordwise cosine panels. Validation needs positive chords, so
/// the two tip sections get 1e-6 of the root chord instead of 0.
/// Reference area: the ellipse's, π·b·c₀/4.
fn elliptic_wing(ar: f64, n: usize) -> Geometry {
    let b = PI * ar / 4.0;
    let sections = (0..=n)
        .map(|k| {
            let y = -(b / 2.0) * (PI * k as f64 / n as f64).cos();
            let c = (1.0 - (2.0 * y / b).powi(2)).max(0.0).sqrt().max(1e-6);
            section(v(-0.25 * c, y, 0.0), c)
        })
        .collect();
    let mut wing = surface(sections, n, 12, Spacing::Cosine);
    wing.spanwise_spacing = Spacing::Uniform;
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![wing],
        reference: reference(PI * b / 4.0, 1.0, b, Vec3::zeros()),
    }
}

/// The lattice AVL builds for [`elliptic_wing`] with a surface-wide
/// `Nspan = n`, `Sspace = 1` (cosine): the same strips, but each strip's
/// control points and Trefftz-plane station at the θ-midpoint
/// `−(b/2) cos(π(k + ½)/n)` (the semicircle rule) instead of mid-strip, with
/// the leading edge and chord interpolated linearly between the strip's two
/// sections there. sailtrim's mesh applies the spacing segment by segment, so
/// with one strip per segment it puts them mid-strip; `geometry::avl` documents
/// that difference. This builds AVL's lattice from sailtrim's by moving only
/// those points.
fn with_semicircle_stations(mut lattice: Lattice, g: &Geometry) -> Lattice {
    let sections = &g.surfaces[0].sections;
    let n = sections.len() - 1;
    let b = g.reference.span_m;
    assert_eq!(lattice.strips.len(), n);
    for (k, strip) in lattice.strips.iter_mut().enumerate() {
        let (a, bsec) = (&sections[k], &sections[k + 1]);
        let y = -(b / 2.0) * (PI * (k as f64 + 0.5) / n as f64).cos();
        let f = (y - a.leading_edge_m.y) / (bsec.leading_edge_m.y - a.leading_edge_m.y);
        let le = a.leading_edge_m.lerp(&bsec.leading_edge_m, f);
        let chord = a.chord_m + f * (bsec.chord_m - a.chord_m);
        for p in &mut lattice.panels[strip.first_panel..strip.first_panel + strip.panel_count] {
            // The mesh put the control point at mid-strip, where the strip's
            // leading edge and chord are given.
            assert!((p.control_point.y - strip.leading_edge_m.y).abs() < 1e-12);
            let fc = (p.control_point.x - strip.leading_edge_m.x) / strip.chord_m;
            p.control_point = le + Vec3::x() * (chord * fc);
        }
        strip.trefftz_control = [le.y, le.z];
    }
    lattice
}

#[test]
fn elliptic_wings_on_avls_lattice_have_unit_span_efficiency_and_avls_lift_slope() {
    for (ar, avl) in [(4.0, 3.7348), (6.0, 4.3924), (8.0, 4.7912)] {
        let g = elliptic_wing(ar, ELLIPSE_STRIPS);
        let s = VlmSystem::new(with_semicircle_stations(lattice(&g), &g), 0.0).unwrap();
        let cla = lift_slope(&s);
        let e = at_alpha(&s, 5.0).span_efficiency.unwrap();
        let helmbold = 2.0 * PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
        println!("AR {ar}: CL_alpha {cla:.5} (AVL {avl}, Helmbold {helmbold:.4}), e {e:.5}");
        assert!((e - 1.0).abs() < 0.005, "AR {ar}: span efficiency {e}");
        let below = 1.0 - cla / helmbold;
        assert!(
            (0.01..0.05).contains(&below),
            "AR {ar}: CL_alpha {cla} is {:.2} % below Helmbold",
            100.0 * below
        );
        assert_rel(&format!("AR {ar} CL_alpha vs AVL"), cla, avl, 0.01);
    }
}

#[test]
fn elliptic_wings_meshed_strip_by_strip_approach_unit_span_efficiency_as_strips_double() {
    // Mid-strip control points on cosine-placed strips (sailtrim's mesh of
    // `elliptic_wing`) overestimate e at O(1/n); the error must fall steadily.
    let errors: Vec<f64> = [ELLIPSE_STRIPS, 2 * ELLIPSE_STRIPS, 4 * ELLIPSE_STRIPS]
        .iter()
        .map(|&n| {
            let e = at_alpha(&system(&elliptic_wing(6.0, n)), 5.0)
                .span_efficiency
                .unwrap();
            println!("{n} strips: e {e:.5}");
            e - 1.0
        })
        .collect();
    for w in errors.windows(2) {
        assert!(
            w[1].abs() < 0.6 * w[0].abs(),
            "e − 1 does not shrink: {errors:?}"
        );
    }
}

// --------------------------------------------------- Warren-12 (vlm-cases §3)

/// Warren-12, mirrored about y = 0, `span_panels_per_half` × `chord_panels`.
fn warren_12(span_panels_per_half: usize, chord_panels: usize, spacing: Spacing) -> Geometry {
    let semispan = 2f64.sqrt();
    let tip_x = semispan * 53.54f64.to_radians().tan();
    let mut wing = surface(
        vec![
            section(Vec3::zeros(), 1.5),
            section(v(tip_x, semispan, 0.0), 0.5),
        ],
        span_panels_per_half,
        chord_panels,
        spacing,
    );
    wing.mirror_y_m = Some(0.0);
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![wing],
        reference: reference(2.0 * semispan, 1.0, 2.0 * semispan, Vec3::zeros()),
    }
}

#[test]
fn warren_12_matches_published_and_avl_derivatives() {
    // vlm-cases §3 counts this wing's lattices per half (YDUPLICATE): its 4×1
    // and 8×4 uniform and 40×20 cosine AVL numbers are reproduced to four
    // digits only with that many panels on each half.
    for (n_span, n_chord, spacing, cla_avl, cma_avl) in [
        (4, 1, Spacing::Uniform, 2.904, -3.304),
        (8, 4, Spacing::Uniform, 2.833, -3.241),
        (24, 12, Spacing::Cosine, 2.7436, -3.0951),
        (40, 20, Spacing::Cosine, 2.7462, -3.1003),
    ] {
        let s = system(&warren_12(n_span, n_chord, spacing));
        let d = derivatives(&at_alpha(&s, 0.0)).clone();
        let what = format!("Warren-12 {n_span}x{n_chord} {spacing:?}");
        assert_rel(
            &format!("{what} CL_alpha vs AVL"),
            d.alpha.coefficients.cl,
            cla_avl,
            0.005,
        );
        assert_rel(
            &format!("{what} Cm_alpha vs AVL"),
            d.alpha.coefficients.pitch,
            cma_avl,
            0.005,
        );
    }
    let s = system(&warren_12(24, 12, Spacing::Cosine));
    let r = at_alpha(&s, 0.0);
    let d = derivatives(&r);
    assert_rel(
        "Warren-12 CL_alpha vs published",
        d.alpha.coefficients.cl,
        2.743,
        0.01,
    );
    assert_rel(
        "Warren-12 Cm_alpha vs published",
        d.alpha.coefficients.pitch,
        -3.10,
        0.01,
    );
    assert_rel(
        "Warren-12 x_np [from the apex]",
        d.neutral_point_x_m(0.0, 1.0),
        1.129,
        0.005,
    );
    assert_rel(
        "Warren-12 e vs AVL",
        at_alpha(&s, 5.0).span_efficiency.unwrap(),
        0.992,
        0.005,
    );
}

// ------------------------------------------- Bertin–Smith wing (vlm-cases §4)

fn bertin_smith(span_panels: usize, chord_panels: usize, spacing: Spacing) -> Geometry {
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![surface(
            vec![
                section(v(2.5, -2.5, 0.0), 1.0),
                section(Vec3::zeros(), 1.0),
                section(v(2.5, 2.5, 0.0), 1.0),
            ],
            span_panels,
            chord_panels,
            spacing,
        )],
        reference: reference(5.0, 1.0, 5.0, Vec3::zeros()),
    }
}

#[test]
fn bertin_smith_swept_wing_matches_the_textbook_lattice_and_avl() {
    let s = system(&bertin_smith(8, 1, Spacing::Uniform));
    let r = at_alpha(&s, 0.0);
    assert_rel(
        "8x1 CL_alpha vs Bertin-Smith/AVL",
        derivatives(&r).alpha.coefficients.cl,
        3.4442,
        0.005,
    );
    assert_rel(
        "8x1 CL(5°) vs AVL",
        at_alpha(&s, 5.0).coefficients().cl,
        0.2998,
        0.005,
    );
    assert_rel(
        "8x1 x_np vs AVL",
        derivatives(&r).neutral_point_x_m(0.0, 1.0),
        1.480,
        0.005,
    );

    let s = system(&bertin_smith(60, 16, Spacing::Cosine));
    let r = at_alpha(&s, 0.0);
    assert_rel(
        "60x16 CL_alpha vs AVL",
        derivatives(&r).alpha.coefficients.cl,
        3.1804,
        0.01,
    );
    assert_rel(
        "60x16 CL(5°) vs AVL",
        at_alpha(&s, 5.0).coefficients().cl,
        0.2767,
        0.01,
    );
    assert_rel(
        "60x16 x_np vs AVL",
        derivatives(&r).neutral_point_x_m(0.0, 1.0),
        1.425,
        0.005,
    );
}

// -------------------------------------------------- simplewing (vlm-cases §5)

fn simplewing(
    span_panels: usize,
    chord_panels: usize,
    span_spacing: Spacing,
    chord_spacing: Spacing,
) -> Geometry {
    let twisted = |le: Vec3, chord: f64| Section {
        twist_rad: 2f64.to_radians(),
        ..section(le, chord)
    };
    let mut wing = surface(
        vec![twisted(Vec3::zeros(), 2.2), twisted(v(0.4, 7.5, 0.0), 1.8)],
        span_panels,
        chord_panels,
        span_spacing,
    );
    wing.chordwise_spacing = chord_spacing;
    wing.mirror_y_m = Some(0.0);
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![wing],
        reference: reference(30.0, 2.0, 15.0, v(0.5, 0.0, 0.0)),
    }
}

#[test]
fn simplewing_matches_avl_forces_and_rate_derivatives() {
    use Spacing::{Cosine, Uniform};
    // (lattice per half, α, CL, CDi, Cm)
    let cases = [
        (12, 1, Uniform, Uniform, 1.0, 0.24324, 0.00245, -0.02252),
        (12, 1, Cosine, Uniform, 1.0, 0.23744, 0.00243, -0.02165),
        (12, 1, Uniform, Uniform, 8.0, 0.80348, 0.02696, -0.07399),
        (12, 6, Uniform, Uniform, 1.0, 0.24454, 0.00248, -0.02091),
        (12, 6, Cosine, Cosine, 1.0, 0.23879, 0.0024626, -0.01995),
    ];
    for (ns, nc, ss, cs, alpha, cl, cdi, cm) in cases {
        let s = system(&simplewing(ns, nc, ss, cs));
        let r = at_alpha(&s, alpha);
        let c = r.coefficients();
        let what = format!("{ns}x{nc} {ss:?}/{cs:?} α {alpha}°");
        assert_rel(&format!("{what} CL"), c.cl, cl, 0.005);
        assert_rel(&format!("{what} CDi"), c.cdi, cdi, 0.005);
        assert_rel(&format!("{what} Cm"), c.pitch, cm, 0.005);
    }

    let s = system(&simplewing(12, 1, Uniform, Uniform));
    let alpha = 1f64.to_radians();
    let r = at_alpha(&s, 1.0);
    let d = derivatives(&r);
    assert_rel("CL_alpha", d.alpha.coefficients.cl, 4.638088, 0.01);
    assert_rel("Cm_alpha", d.alpha.coefficients.pitch, -0.429247, 0.01);
    let (cl_p, _) = stability_axes(
        d.roll_rate.coefficients.roll,
        d.roll_rate.coefficients.yaw,
        alpha,
    );
    assert_rel("Cl'_p", cl_p, -0.518725, 0.01);
    assert_rel("Cm_q", d.pitch_rate.coefficients.pitch, -0.517094, 0.01);
    let (_, cn_r) = stability_axes(
        d.yaw_rate.coefficients.roll,
        d.yaw_rate.coefficients.yaw,
        alpha,
    );
    println!(
        "Cn'_r {cn_r:e} (AVL -0.000898), body Cn_r {:e}",
        d.yaw_rate.coefficients.yaw
    );
    assert!(
        cn_r < 0.0 && (0.5..2.0).contains(&(cn_r / -0.000898)),
        "Cn'_r {cn_r}"
    );
    assert_rel("x_np", d.neutral_point_x_m(0.5, 2.0), 0.6851, 0.005);
}

// ---------------------------------------------- Prandtl–Glauert (vlm-cases §7)

#[test]
fn compressibility_follows_prandtl_glauert_and_the_gothert_rule() {
    for (mach, avl) in [(0.3, 4.3493), (0.5, 4.6308)] {
        let cla = lift_slope(&system_at_mach(&rectangle(6.0, 60, 16), mach));
        assert_rel(&format!("M {mach} CL_alpha vs AVL"), cla, avl, 0.005);
        // Göthert: the wing at Mach M is the incompressible wing stretched
        // by 1/β along x, i.e. of aspect ratio β·AR, lift coefficient × 1/β.
        // For the lattice (same panels, stretched) this is an identity of the
        // Prandtl–Glauert transformation, hence the tight tolerance.
        let beta = (1.0 - mach * mach).sqrt();
        let gothert = lift_slope(&system(&rectangle(6.0 * beta, 60, 16))) / beta;
        assert_rel(&format!("M {mach} CL_alpha vs Göthert"), cla, gothert, 1e-6);
    }
}

// --------------------------------------------------- wing on end (vlm-cases §8)

#[test]
fn a_wing_on_end_in_sideslip_is_the_horizontal_wing_at_incidence() {
    let horizontal = rectangle(6.0, 60, 16);
    let mut vertical = horizontal.clone();
    for s in &mut vertical.surfaces[0].sections {
        s.leading_edge_m = v(s.leading_edge_m.x, 0.0, s.leading_edge_m.y);
    }
    let (h, vs) = (system(&horizontal), system(&vertical));
    let cla = lift_slope(&h);
    let cy_beta = derivatives(&vs.evaluate_with_derivatives(&condition(&vs, 0.0)).unwrap())
        .beta
        .coefficients
        .cy;
    println!("CY_beta {cy_beta} CL_alpha {cla}");
    assert_same("CY_beta = −CL_alpha", cy_beta, -cla, 1e-9, cla.abs());
    let cdi_h = at_alpha(&h, 5.0).coefficients().cdi;
    let sideslip = Condition {
        beta_rad: 5f64.to_radians(),
        ..condition(&vs, 0.0)
    };
    let cdi_v = vs.evaluate(&sideslip).unwrap().coefficients().cdi;
    println!("CDi {cdi_v} vs {cdi_h}");
    assert_same("Trefftz CDi", cdi_v, cdi_h, 1e-9, cdi_h);
}

// ---------------------------------------------------------- mirror images

/// An asymmetric two-surface geometry: a cranked, swept, tapered, twisted,
/// cambered wing crossing y = 0 off-centre with dihedral on its outer panel
/// and an aileron with an explicit hinge axis, and an offset tail with an
/// elevator hinged along its hinge line. Moment reference off the plane y = 0.
fn asymmetric_geometry() -> Geometry {
    let naca = Camber::naca("4412").unwrap();
    let wing_section = |le: Vec3, chord: f64, twist_deg: f64| Section {
        twist_rad: twist_deg.to_radians(),
        camber: naca.clone(),
        ..section(le, chord)
    };
    let mut aileron = control("aileron", 0.7);
    aileron.hinge_axis = Some(v(0.1, 1.0, 0.05));
    aileron.gain = 0.8;
    let mut root = wing_section(v(0.0, 0.0, 0.0), 1.2, 1.0);
    let mut tip = wing_section(v(0.9, 3.0, 0.4), 0.6, -2.0);
    root.controls.push(aileron.clone());
    tip.controls.push(aileron);
    let mut wing = surface(
        vec![wing_section(v(0.2, -1.0, 0.0), 1.1, 2.0), root, tip],
        16,
        6,
        Spacing::Cosine,
    );
    wing.profile_polar = Some(ProfilePolar {
        cd0: 0.01,
        cd2: 0.02,
    });
    let tail_section = |y: f64| Section {
        controls: vec![control("elevator", 0.6)],
        ..section(v(3.0, y, 0.3), 0.5)
    };
    let tail = Surface {
        name: "tail".into(),
        ..surface(
            vec![tail_section(0.5), tail_section(2.0)],
            6,
            4,
            Spacing::Cosine,
        )
    };
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![wing, tail],
        reference: reference(4.5, 1.0, 4.0, v(0.4, 0.7, 0.1)),
    }
}

/// The mirror image of `g` about y = 0, built section by section: sections in
/// reverse order (so that the normals are mirror images), y negated, hinge
/// axes mirrored as the rotation axes they are (x and z flip).
fn mirror_image(g: &Geometry) -> Geometry {
    let mut m = g.clone();
    for s in &mut m.surfaces {
        s.sections.reverse();
        for sec in &mut s.sections {
            sec.leading_edge_m.y = -sec.leading_edge_m.y;
            for c in &mut sec.controls {
                c.hinge_axis = c.hinge_axis.map(|h| v(-h.x, h.y, -h.z));
            }
        }
    }
    m.reference.point_m.y = -m.reference.point_m.y;
    m
}

fn mirrored_condition(c: &Condition) -> Condition {
    Condition {
        beta_rad: -c.beta_rad,
        roll_rate: -c.roll_rate,
        yaw_rate: -c.yaw_rate,
        ..c.clone()
    }
}

/// Mirror images give equal CL, CD, Cm and opposite CY, Cl, Cn.
#[track_caller]
fn assert_mirrored(what: &str, a: &Coefficients, b: &Coefficients, tol: f64, scale: f64) {
    for ((name, x), (_, y)) in six(a).into_iter().zip(six(b)) {
        let sign = if matches!(name, "CY" | "Cl" | "Cn") {
            -1.0
        } else {
            1.0
        };
        assert_same(&format!("{what} {name}"), x, sign * y, tol, scale);
    }
}

#[test]
fn a_mirror_image_has_mirrored_loads() {
    let g = asymmetric_geometry();
    let (s, m) = (system(&g), system(&mirror_image(&g)));
    let c = Condition {
        alpha_rad: 6f64.to_radians(),
        beta_rad: 4f64.to_radians(),
        roll_rate: 0.03,
        pitch_rate: 0.02,
        yaw_rate: -0.04,
        controls_rad: vec![5f64.to_radians(), -3f64.to_radians()],
    };
    let (r, rm) = (
        s.evaluate_with_derivatives(&c).unwrap(),
        m.evaluate_with_derivatives(&mirrored_condition(&c))
            .unwrap(),
    );
    let scale = r.coefficients().cl.abs();
    assert!(
        r.coefficients().cy.abs() > 1e-3 && r.coefficients().roll.abs() > 1e-3,
        "the case is asymmetric"
    );
    assert_mirrored("loads", r.coefficients(), rm.coefficients(), 1e-9, scale);
    let (d, dm) = (derivatives(&r), derivatives(&rm));
    // β, p and r change sign in the mirror: so do their derivatives.
    let pairs: [(&str, &Sensitivity, &Sensitivity, f64); 5] = [
        ("d/dalpha", &d.alpha, &dm.alpha, 1.0),
        ("d/dbeta", &d.beta, &dm.beta, -1.0),
        ("d/dp", &d.roll_rate, &dm.roll_rate, -1.0),
        ("d/dq", &d.pitch_rate, &dm.pitch_rate, 1.0),
        ("d/dr", &d.yaw_rate, &dm.yaw_rate, -1.0),
    ];
    for (what, a, b, sign) in pairs {
        let mut bc = b.coefficients;
        for x in [
            &mut bc.cl,
            &mut bc.cd,
            &mut bc.cy,
            &mut bc.roll,
            &mut bc.pitch,
            &mut bc.yaw,
        ] {
            *x *= sign;
        }
        let scale = six(&a.coefficients)
            .iter()
            .map(|(_, x)| x.abs())
            .fold(0.0, f64::max);
        assert_mirrored(what, &a.coefficients, &bc, 1e-9, scale);
    }
    // Strips: surface by surface in reverse order, at mirrored positions.
    let (ls, lm) = (s.lattice(), m.lattice());
    assert_eq!(ls.surfaces.len(), lm.surfaces.len());
    for (sa, sb) in ls.surfaces.iter().zip(&lm.surfaces) {
        assert_eq!(sa.strip_count, sb.strip_count);
        for k in 0..sa.strip_count {
            let a = &r.strips[sa.first_strip + k];
            let b = &rm.strips[sb.first_strip + sb.strip_count - 1 - k];
            let p = b.position_m;
            assert_same("strip x", a.position_m.x, p.x, 1e-12, 1.0);
            assert_same("strip y", a.position_m.y, -p.y, 1e-12, 1.0);
            assert_same("strip z", a.position_m.z, p.z, 1e-12, 1.0);
            assert_same("strip width", a.width_m, b.width_m, 1e-12, 1.0);
            assert_same(
                "strip circulation",
                a.circulation_m,
                b.circulation_m,
                1e-9,
                scale,
            );
            assert_same("strip cl", a.cl, b.cl, 1e-9, scale);
            assert_same("strip cd", a.cd_profile, b.cd_profile, 1e-9, scale);
        }
    }
}

/// A half wing (sweep, taper, dihedral kink, camber, aileron) defined from its
/// root at y = 0 outwards, with `spacing` along its span.
fn half_wing(spacing: Spacing, spanwise_panels: usize) -> Surface {
    let naca = Camber::naca("2412").unwrap();
    let wing_section = |le: Vec3, chord: f64, twist_deg: f64| Section {
        twist_rad: twist_deg.to_radians(),
        camber: naca.clone(),
        controls: vec![SectionControl {
            duplicate_sign: -1.0,
            ..control("aileron", 0.75)
        }],
        ..section(le, chord)
    };
    // Two segments of exactly equal span (1.25 in the y–z plane; the outer
    // one with 36.9° dihedral): an odd number of strips cannot be shared
    // equally between them.
    Surface {
        name: "half wing".into(),
        ..surface(
            vec![
                wing_section(Vec3::zeros(), 1.0, 0.0),
                wing_section(v(0.2, 1.25, 0.0), 0.8, -1.0),
                wing_section(v(0.45, 2.25, 0.75), 0.5, -3.0),
            ],
            spanwise_panels,
            5,
            spacing,
        )
    }
}

#[test]
fn mirroring_a_half_wing_builds_the_mirror_image_of_it() {
    for spacing in [
        Spacing::Cosine,
        Spacing::Uniform,
        Spacing::Sine,
        Spacing::NegativeSine,
    ] {
        for spanwise_panels in [10, 11] {
            let mut half = half_wing(spacing, spanwise_panels);
            half.mirror_y_m = Some(0.0);
            let g = Geometry {
                bodies: Vec::new(),
                surfaces: vec![half],
                reference: reference(3.9, 0.8, 4.5, v(0.3, 0.0, 0.0)),
            };
            let l = lattice(&g);
            let (right, left) = (&l.surfaces[0], &l.surfaces[1]);
            assert!(left.mirrored && !right.mirrored);
            assert_eq!(right.strip_count, left.strip_count);
            let what = format!("{spacing:?} {spanwise_panels} strips");
            for k in 0..right.strip_count {
                let a = &l.strips[right.first_strip + k];
                let b = &l.strips[left.first_strip + left.strip_count - 1 - k];
                assert_same(
                    &format!("{what}: strip {k} y"),
                    a.leading_edge_m.y,
                    -b.leading_edge_m.y,
                    1e-12,
                    1.0,
                );
                assert_same(
                    &format!("{what}: strip {k} width"),
                    a.width_m,
                    b.width_m,
                    1e-12,
                    1.0,
                );
                assert_same(
                    &format!("{what}: strip {k} Trefftz y"),
                    a.trefftz_control[0],
                    -b.trefftz_control[0],
                    1e-12,
                    1.0,
                );
            }
            // Symmetric flight, symmetric lattice: no lateral loads.
            let s = VlmSystem::new(l, 0.0).unwrap();
            let c = s.evaluate(&condition(&s, 5.0)).unwrap();
            let c = c.coefficients();
            for (name, x) in [("CY", c.cy), ("Cl", c.roll), ("Cn", c.yaw)] {
                assert_same(&format!("{what}: {name}"), x, 0.0, 1e-12, c.cl);
            }
        }
    }
}

#[test]
fn a_mirrored_half_wing_equals_the_full_wing_built_explicitly() {
    let mut half = half_wing(Spacing::Cosine, 12);
    half.mirror_y_m = Some(0.0);
    let reference = reference(3.9, 0.8, 4.5, v(0.3, 0.0, 0.0));
    let mirrored = Geometry {
        bodies: Vec::new(),
        surfaces: vec![half.clone()],
        reference,
    };
    // The same wing as one surface from tip to tip: the left half's sections
    // mirrored and in reverse order, the aileron's gain times its SgnDup.
    let mut left: Vec<Section> = half.sections.iter().rev().cloned().collect();
    for s in &mut left {
        s.leading_edge_m.y = -s.leading_edge_m.y;
        for c in &mut s.controls {
            c.gain *= c.duplicate_sign;
            c.name = "aileron (left)".into();
        }
    }
    // The root section carries both ailerons; each acts between sections that both carry it.
    let mut sections = left;
    let mut right = half.sections.clone();
    sections
        .last_mut()
        .unwrap()
        .controls
        .push(right[0].controls[0].clone());
    right.remove(0);
    sections.extend(right);
    let full = Geometry {
        bodies: Vec::new(),
        surfaces: vec![Surface {
            sections,
            spanwise_panels: 24,
            mirror_y_m: None,
            ..half
        }],
        reference,
    };
    let (sm, sf) = (system(&mirrored), system(&full));
    assert_eq!(sm.lattice().panel_count(), sf.lattice().panel_count());
    // One control in the mirrored lattice drives both ailerons (gain ±1);
    // the explicit wing has two, which the condition deflects together.
    assert_eq!(sm.lattice().controls, vec!["aileron".to_string()]);
    assert_eq!(sf.lattice().controls.len(), 2);
    let base = Condition {
        alpha_rad: 5f64.to_radians(),
        beta_rad: -3f64.to_radians(),
        roll_rate: 0.02,
        pitch_rate: -0.01,
        yaw_rate: 0.03,
        controls_rad: vec![],
    };
    let delta = 4f64.to_radians();
    let rm = sm
        .evaluate_with_derivatives(&Condition {
            controls_rad: vec![delta],
            ..base.clone()
        })
        .unwrap();
    let rf = sf
        .evaluate_with_derivatives(&Condition {
            controls_rad: vec![delta, delta],
            ..base
        })
        .unwrap();
    let scale = rm.coefficients().cl.abs();
    for ((name, a), (_, b)) in six(rm.coefficients())
        .into_iter()
        .zip(six(rf.coefficients()))
    {
        assert_same(name, a, b, 1e-9, scale);
    }
    let (dm, df) = (derivatives(&rm), derivatives(&rf));
    for (what, a, b) in [
        ("alpha", &dm.alpha, &df.alpha),
        ("beta", &dm.beta, &df.beta),
        ("p", &dm.roll_rate, &df.roll_rate),
        ("q", &dm.pitch_rate, &df.pitch_rate),
        ("r", &dm.yaw_rate, &df.yaw_rate),
    ] {
        for ((name, x), (_, y)) in six(&a.coefficients).into_iter().zip(six(&b.coefficients)) {
            assert_same(&format!("{name}_{what}"), x, y, 1e-9, scale);
        }
    }
    // The one mirrored control is the sum of the explicit wing's two.
    let mut sum = df.controls[0].coefficients;
    let other = df.controls[1].coefficients;
    for (x, y) in [
        (&mut sum.cl, other.cl),
        (&mut sum.cd, other.cd),
        (&mut sum.cy, other.cy),
        (&mut sum.roll, other.roll),
        (&mut sum.pitch, other.pitch),
        (&mut sum.yaw, other.yaw),
    ] {
        *x += y;
    }
    for ((name, x), (_, y)) in six(&dm.controls[0].coefficients).into_iter().zip(six(&sum)) {
        assert_same(&format!("{name}_delta"), x, y, 1e-9, scale);
    }
}

// -------------------------------------------------- moment reference point

#[test]
fn moments_about_two_points_differ_by_the_moment_of_the_force() {
    let g1 = asymmetric_geometry();
    let mut g2 = g1.clone();
    g2.reference.point_m = v(-1.3, 2.1, 0.6);
    let (r1, r2) = (g1.reference.point_m, g2.reference.point_m);
    let (s1, s2) = (system(&g1), system(&g2));
    let c = Condition {
        alpha_rad: 7f64.to_radians(),
        beta_rad: -5f64.to_radians(),
        controls_rad: vec![3f64.to_radians(), -6f64.to_radians()],
        ..Condition::default()
    };
    let (a, b) = (
        s1.evaluate_with_derivatives(&c).unwrap(),
        s2.evaluate_with_derivatives(&c).unwrap(),
    );
    let check = |what: &str, x: &Sensitivity, y: &Sensitivity| {
        let moved = x.moment_per_q_m3 + (r1 - r2).cross(&x.applied_force_per_q_m2);
        let scale = y.moment_per_q_m3.norm().max(x.moment_per_q_m3.norm());
        assert!(scale > 0.0);
        for (m, n) in moved.iter().copied().zip(y.moment_per_q_m3.iter().copied()) {
            assert_same(&format!("{what} moment"), m, n, 1e-10, scale);
        }
        for (m, n) in x
            .force_per_q_m2
            .iter()
            .copied()
            .zip(y.force_per_q_m2.iter().copied())
        {
            assert_same(
                &format!("{what} force"),
                m,
                n,
                1e-10,
                x.force_per_q_m2.norm(),
            );
        }
    };
    check("loads", &a.loads, &b.loads);
    let (da, db) = (derivatives(&a), derivatives(&b));
    check("d/dalpha", &da.alpha, &db.alpha);
    check("d/dbeta", &da.beta, &db.beta);
    for k in 0..2 {
        check(&format!("d/dcontrol {k}"), &da.controls[k], &db.controls[k]);
    }
}

// ---------------------------------------------------------- mesh refinement

#[test]
fn lift_converges_as_the_lattice_is_refined() {
    let naca = Camber::naca("4412").unwrap();
    let wing_section = |le: Vec3, chord: f64| Section {
        camber: naca.clone(),
        ..section(le, chord)
    };
    let cl: Vec<f64> = [(8, 4), (16, 8), (32, 16), (64, 32)]
        .iter()
        .map(|&(ns, nc)| {
            let mut wing = surface(
                vec![
                    wing_section(Vec3::zeros(), 1.5),
                    wing_section(v(1.2, 4.0, 0.0), 0.6),
                ],
                ns,
                nc,
                Spacing::Cosine,
            );
            wing.mirror_y_m = Some(0.0);
            let g = Geometry {
                bodies: Vec::new(),
                surfaces: vec![wing],
                reference: reference(8.4, 1.1, 8.0, v(0.4, 0.0, 0.0)),
            };
            at_alpha(&system(&g), 5.0).coefficients().cl
        })
        .collect();
    println!("CL {cl:?}");
    let steps: Vec<f64> = cl.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    for w in steps.windows(2) {
        assert!(
            w[1] < 0.7 * w[0],
            "CL on doubled lattices {cl:?}: steps {steps:?} do not shrink"
        );
    }
}

// ------------------------------------------------------- zero incidence

#[test]
fn a_flat_plate_at_zero_incidence_carries_no_load() {
    let mut g = asymmetric_geometry();
    for s in &mut g.surfaces {
        for sec in &mut s.sections {
            sec.twist_rad = 0.0;
            sec.camber = Camber::FlatPlate;
        }
        s.profile_polar = None;
    }
    let s = system(&g);
    let r = s.evaluate_with_derivatives(&condition(&s, 0.0)).unwrap();
    for (name, x) in six(r.coefficients()) {
        assert!(x.abs() < 1e-12, "{name} = {x:e}");
    }
    assert!(r.strips.iter().all(|st| st.circulation_m.abs() < 1e-12));
}

#[test]
fn nose_up_twist_acts_as_incidence() {
    // Twist rotates the flow-tangency normals (AVL's convention): a wing
    // twisted θ nose up at α = 0 meets the freestream as the untwisted wing
    // at α = θ does. Only the projection of the lattice's own induced
    // velocity on the turned normals differs (its chordwise part, times θ),
    // which here shifts the circulation by 0.1 % of its peak.
    let theta = 3f64.to_radians();
    let plain = rectangle(6.0, 20, 8);
    let mut twisted = plain.clone();
    for sec in &mut twisted.surfaces[0].sections {
        sec.twist_rad = theta;
    }
    let t = system(&twisted);
    let t = t.evaluate(&condition(&t, 0.0)).unwrap();
    let p = system(&plain);
    let p = p.evaluate(&condition(&p, theta.to_degrees())).unwrap();
    assert_rel(
        "CL twisted vs inclined",
        t.coefficients().cl,
        p.coefficients().cl,
        0.01,
    );
    let scale = p
        .strips
        .iter()
        .map(|s| s.circulation_m.abs())
        .fold(0.0, f64::max);
    for (a, b) in t.strips.iter().zip(&p.strips) {
        assert_same(
            "strip circulation",
            a.circulation_m,
            b.circulation_m,
            5e-3,
            scale,
        );
    }
}

#[test]
fn a_cambered_wing_at_zero_incidence_lifts_and_pitches_nose_down() {
    let mut g = rectangle(6.0, 30, 12);
    for sec in &mut g.surfaces[0].sections {
        sec.camber = Camber::naca("4412").unwrap();
    }
    let s = system(&g);
    let c = at_alpha(&s, 0.0);
    let c = c.coefficients();
    println!("NACA 4412 at 0°: CL {} Cm {}", c.cl, c.pitch);
    assert!(c.cl > 0.3, "CL {}", c.cl);
    assert!(c.pitch < -0.05, "Cm about the quarter chord {}", c.pitch);
}

// ------------------------------------------------------- exact derivatives

/// The parametric sail of the derivative and trim tests: a tapered, swept,
/// washed-out NACA 4412 wing with a profile polar, and an offset tail.
fn parametric_sail() -> ParametricSail {
    ParametricSail {
        wing: WingParams {
            span_m: 8.0,
            root_chord_m: 1.6,
            tip_chord_m: 1.0,
            quarter_chord_sweep_rad: 5f64.to_radians(),
            camber: Camber::naca("4412").unwrap(),
            tip_twist_rad: -2f64.to_radians(),
            profile_polar: Some(ProfilePolar {
                cd0: 0.012,
                cd2: 0.03,
            }),
            chordwise_panels: 8,
            spanwise_panels: 20,
        },
        tail: Some(TailParams {
            span_m: 3.0,
            chord_m: 0.8,
            arm_m: 4.0,
            spanwise_center_m: 4.0,
            normal_offset_m: 0.3,
            elevator_chord_fraction: 0.35,
            camber: Camber::FlatPlate,
            profile_polar: Some(ProfilePolar {
                cd0: 0.01,
                cd2: 0.05,
            }),
            chordwise_panels: 6,
            spanwise_panels: 10,
        }),
    }
}

#[test]
fn analytic_derivatives_equal_central_differences() {
    let mut g = parametric_sail().to_geometry().unwrap();
    // A second control, on the wing, with an explicit hinge axis.
    for sec in &mut g.surfaces[0].sections {
        sec.controls.push(SectionControl {
            hinge_axis: Some(v(0.05, 1.0, -0.02)),
            gain: 0.7,
            ..control("flap", 0.75)
        });
    }
    let s = system(&g);
    assert_eq!(s.lattice().controls.len(), 2);
    let c0 = Condition {
        alpha_rad: 4f64.to_radians(),
        beta_rad: 3f64.to_radians(),
        roll_rate: 0.04,
        pitch_rate: -0.03,
        yaw_rate: 0.05,
        controls_rad: vec![-3f64.to_radians(), 2f64.to_radians()],
    };
    let r = s.evaluate_with_derivatives(&c0).unwrap();
    let d = derivatives(&r);
    let h = 1e-6;
    type Setter = fn(&mut Condition, f64);
    let params: [(&str, &Sensitivity, Setter); 7] = [
        ("alpha", &d.alpha, |c, x| c.alpha_rad += x),
        ("beta", &d.beta, |c, x| c.beta_rad += x),
        ("p", &d.roll_rate, |c, x| c.roll_rate += x),
        ("q", &d.pitch_rate, |c, x| c.pitch_rate += x),
        ("r", &d.yaw_rate, |c, x| c.yaw_rate += x),
        ("elevator", &d.controls[0], |c, x| c.controls_rad[0] += x),
        ("flap", &d.controls[1], |c, x| c.controls_rad[1] += x),
    ];
    for (what, analytic, step) in params {
        let at = |x: f64| {
            let mut c = c0.clone();
            step(&mut c, x);
            *s.evaluate(&c).unwrap().coefficients()
        };
        let (plus, minus) = (at(h), at(-h));
        for (((name, a), (_, p)), (_, m)) in six(&analytic.coefficients)
            .into_iter()
            .zip(six(&plus))
            .zip(six(&minus))
        {
            let fd = (p - m) / (2.0 * h);
            let err = (a - fd).abs();
            assert!(
                err <= 1e-6 * fd.abs() || err <= 1e-9,
                "d{name}/d{what}: analytic {a:e}, central difference {fd:e} (error {err:e})"
            );
        }
    }
}

// --------------------------------------------------- thin-airfoil theory

/// −(1/π) ∫₀^π s(x(θ)) (cos θ − 1) dθ with x = (1 − cos θ)/2: composite
/// 3-point Gauss–Legendre on [0, θ_k] and [θ_k, π], where θ_k is the angle of
/// `kink_x`, a point where the slope `s` is not smooth (never evaluated there).
fn thin_airfoil_zero_lift_angle(slope: impl Fn(f64) -> f64, kink_x: f64) -> f64 {
    let f = |t: f64| slope(0.5 * (1.0 - t.cos())) * (t.cos() - 1.0);
    let (nodes, weights) = (
        [-(0.6f64).sqrt(), 0.0, (0.6f64).sqrt()],
        [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0],
    );
    let gauss = |a: f64, b: f64| {
        let n = 2000;
        let h = (b - a) / n as f64;
        (0..n)
            .map(|i| {
                let mid = a + (i as f64 + 0.5) * h;
                nodes
                    .iter()
                    .zip(weights)
                    .map(|(x, w)| w * f(mid + 0.5 * h * x))
                    .sum::<f64>()
                    * 0.5
                    * h
            })
            .sum::<f64>()
    };
    let tk = (1.0 - 2.0 * kink_x).acos();
    -(gauss(0.0, tk) + gauss(tk, PI)) / PI
}

/// Zero-lift angle of a lattice, by Newton iteration on CL(α).
fn zero_lift_angle(s: &VlmSystem) -> f64 {
    let mut alpha = 0.0;
    for _ in 0..8 {
        let r = s
            .evaluate_with_derivatives(&Condition {
                alpha_rad: alpha,
                ..condition(s, 0.0)
            })
            .unwrap();
        alpha -= r.coefficients().cl / derivatives(&r).alpha.coefficients.cl;
    }
    alpha
}

#[test]
fn a_high_aspect_ratio_wing_follows_thin_airfoil_theory() {
    // Zero-lift angle of the NACA 4412 mean line.
    let naca = Camber::naca("4412").unwrap();
    let theory = thin_airfoil_zero_lift_angle(|x| naca.slope(x), 0.4);
    let mut g = rectangle(20.0, 40, 16);
    for sec in &mut g.surfaces[0].sections {
        sec.camber = naca.clone();
    }
    let alpha_l0 = zero_lift_angle(&system(&g));
    assert_rel(
        "NACA 4412 zero-lift angle [deg]",
        alpha_l0.to_degrees(),
        theory.to_degrees(),
        0.03,
    );

    // Plain flap over the aft 30 %: τ = 1 − (θ_h − sin θ_h)/π with θ_h the
    // hinge's angle in x = (1 − cos θ)/2, i.e. cos θ_h = 1 − 2·0.7.
    let hinge: f64 = 0.7;
    let theta_h = (1.0 - 2.0 * hinge).acos();
    let tau = 1.0 - (theta_h - theta_h.sin()) / PI;
    // The same from the quadrature: a unit deflection is a slope of −1 aft of the hinge.
    let tau_quadrature =
        -thin_airfoil_zero_lift_angle(|x| if x > hinge { -1.0 } else { 0.0 }, hinge);
    assert_rel("tau closed form vs quadrature", tau, tau_quadrature, 1e-6);
    let mut g = rectangle(20.0, 40, 20);
    g.surfaces[0].chordwise_spacing = Spacing::Uniform; // a panel edge on the hinge
    for sec in &mut g.surfaces[0].sections {
        sec.controls.push(control("flap", hinge));
    }
    let s = system(&g);
    let r = at_alpha(&s, 0.0);
    let d = derivatives(&r);
    assert!(
        d.controls[0].coefficients.cl > 0.0,
        "trailing edge down (hinge along +y) adds lift"
    );
    // The default hinge axis runs along the hinge line in section order (+y
    // here): an explicit +y axis is the same control, a −y axis its opposite.
    for (axis, sign) in [(Vec3::y(), 1.0), (-Vec3::y(), -1.0)] {
        let mut explicit = g.clone();
        for sec in &mut explicit.surfaces[0].sections {
            sec.controls[0].hinge_axis = Some(axis);
        }
        let cl_delta = derivatives(&at_alpha(&system(&explicit), 0.0)).controls[0]
            .coefficients
            .cl;
        let want = sign * d.controls[0].coefficients.cl;
        assert_same(
            "CL_delta with an explicit hinge axis",
            cl_delta,
            want,
            1e-12,
            want.abs(),
        );
    }
    assert_rel(
        "flap effectiveness CL_delta/CL_alpha",
        d.controls[0].coefficients.cl / d.alpha.coefficients.cl,
        tau,
        0.05,
    );
    let deflected = s
        .evaluate(&Condition {
            controls_rad: vec![5f64.to_radians()],
            ..condition(&s, 2.0)
        })
        .unwrap();
    assert!(deflected.coefficients().cl > at_alpha(&s, 2.0).coefficients().cl);
}

// ------------------------------------------------------------------- trim

#[test]
fn trimming_the_elevator_zeroes_the_pitching_moment() {
    let s = system(&parametric_sail().to_geometry().unwrap());
    let elevator = s.control_index(ELEVATOR).unwrap();
    let c = condition(&s, 4.0);
    let untrimmed = s.evaluate_with_derivatives(&c).unwrap();
    let linear = -untrimmed.coefficients().pitch
        / derivatives(&untrimmed).controls[elevator]
            .coefficients
            .pitch;
    let trimmed = s.trim_pitch(&c, elevator).unwrap();
    let delta = trimmed.condition.controls_rad[elevator];
    println!(
        "trim {:.4}° (linear estimate {:.4}°)",
        delta.to_degrees(),
        linear.to_degrees()
    );
    assert!(trimmed.coefficients().pitch.abs() < 1e-10);
    let again = s.evaluate(&trimmed.condition).unwrap();
    assert!(again.coefficients().pitch.abs() < 1e-10);
    assert!(delta.abs() > 1f64.to_radians(), "the case needs trimming");
    assert_rel("trim deflection vs linear estimate", delta, linear, 0.05);
}

// ------------------------------------------------------------- bad inputs

#[test]
fn bad_geometry_is_a_typed_error() {
    let limits = GeometryLimits::default();
    let check =
        |g: &Geometry, limits: &GeometryLimits| Lattice::new(g, limits).map(|_| ()).unwrap_err();

    let mut g = rectangle(6.0, 10, 4);
    g.surfaces[0].sections[1].chord_m = 0.0;
    let e = check(&g, &limits);
    assert!(
        matches!(e, GeometryError::NotPositive { value, .. } if value == 0.0),
        "{e:?}"
    );
    assert_eq!(
        (e.location().section, e.location().field),
        (Some(1), "chord_m")
    );

    let mut g = rectangle(6.0, 10, 4);
    g.surfaces[0].sections[0].leading_edge_m.x = f64::NAN;
    let e = check(&g, &limits);
    assert!(matches!(e, GeometryError::NotFinite { .. }), "{e:?}");
    assert_eq!(
        (e.location().section, e.location().field),
        (Some(0), "leading_edge_m")
    );

    let mut g = rectangle(6.0, 10, 4);
    g.surfaces[0].sections.push(section(v(0.0, 1.0, 0.0), 1.0));
    let e = check(&g, &limits);
    assert!(
        matches!(e, GeometryError::SectionsOutOfOrder { section: 2, .. }),
        "{e:?}"
    );

    let g = rectangle(6.0, 20, 8);
    let e = check(&g, &GeometryLimits { max_panels: 100 });
    assert!(
        matches!(
            e,
            GeometryError::TooManyPanels {
                count: 160,
                limit: 100,
                ..
            }
        ),
        "{e:?}"
    );
    let mut g = g;
    g.surfaces[0].sections[0].leading_edge_m.y = 0.0;
    g.surfaces[0].mirror_y_m = Some(0.0);
    let e = check(&g, &GeometryLimits { max_panels: 300 });
    assert!(
        matches!(e, GeometryError::TooManyPanels { count: 320, .. }),
        "mirrored copies count: {e:?}"
    );

    let mut sail = parametric_sail();
    sail.wing.span_m = -1.0;
    assert!(matches!(
        sail.to_geometry(),
        Err(GeometryError::NotPositive { .. })
    ));
}

#[test]
fn bad_conditions_are_typed_errors() {
    let s = system(&parametric_sail().to_geometry().unwrap());
    let c = Condition {
        controls_rad: vec![],
        ..condition(&s, 2.0)
    };
    assert_eq!(
        s.evaluate(&c).unwrap_err(),
        VlmError::ControlCount {
            given: 0,
            expected: 1
        }
    );
    let c = Condition {
        alpha_rad: f64::NAN,
        ..condition(&s, 0.0)
    };
    assert_eq!(
        s.evaluate_with_derivatives(&c).unwrap_err(),
        VlmError::NotFinite { field: "alpha_rad" }
    );
    let c = Condition {
        controls_rad: vec![f64::INFINITY],
        ..condition(&s, 0.0)
    };
    assert_eq!(
        s.evaluate(&c).unwrap_err(),
        VlmError::NotFinite {
            field: "controls_rad"
        }
    );
    assert!(matches!(
        s.control_index("rudder"),
        Err(VlmError::UnknownControl { .. })
    ));
    let l = lattice(&rectangle(6.0, 10, 4));
    assert!(matches!(
        VlmSystem::new(l.clone(), 0.95),
        Err(VlmError::MachOutOfRange { .. })
    ));
    assert!(matches!(
        VlmSystem::new(l, f64::NAN),
        Err(VlmError::MachOutOfRange { .. })
    ));
}

#[test]
fn a_surface_mirrored_onto_itself_makes_a_singular_system() {
    // A fin in the plane y = 0 mirrored about y = 0: every panel twice.
    let mut fin = surface(
        vec![section(Vec3::zeros(), 1.0), section(v(0.3, 0.0, 2.0), 0.7)],
        8,
        4,
        Spacing::Cosine,
    );
    fin.mirror_y_m = Some(0.0);
    let g = Geometry {
        bodies: Vec::new(),
        surfaces: vec![fin],
        reference: reference(1.7, 0.85, 2.0, Vec3::zeros()),
    };
    assert_eq!(
        VlmSystem::new(lattice(&g), 0.0).unwrap_err(),
        VlmError::Singular
    );
}

// ------------------------------------- AVL reference data (tests/data/avl)

/// `reference.json`: AVL 3.52 runs on `rect_ar6.avl` and `sail_reference.avl`
/// (provenance and conventions in `tests/data/avl/README.md`).
const AVL_REFERENCE: &str = include_str!("data/avl/reference.json");

fn avl_reference() -> serde_json::Value {
    serde_json::from_str(AVL_REFERENCE).expect("reference.json parses")
}

/// The number at JSON pointer `path` under `v`.
#[track_caller]
fn num(v: &serde_json::Value, path: &str) -> f64 {
    v.pointer(path)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("reference.json has no number at {path}"))
}

/// `sail_reference.avl` as a parametric sail (the reference design's): the wing's quarter-chord line
/// is straight and unswept, the tail a flat rectangle with a 35 % elevator;
/// AVL's Cref 1.3 replaces the wing's mean aerodynamic chord (1.3231).
fn avl_sail_reference() -> Geometry {
    // The reference design's sail, without the profile drag AVL's file lacks.
    let mut sail = sailtrim_physics::reference::sail();
    sail.wing.profile_polar = None;
    if let Some(tail) = sail.tail.as_mut() {
        tail.profile_polar = None;
    }
    let mut g = sail.to_geometry().unwrap();
    assert_eq!(g.reference.area_m2, 10.4);
    g.reference.chord_m = 1.3;
    g
}

/// Our stability derivatives in AVL's form (per radian, rates per unit
/// normalised stability-axis rate, roll and yaw moments in stability axes).
fn avl_form(d: &Derivatives, r: &AeroResult, alpha_rad: f64) -> Vec<(&'static str, f64)> {
    let stab = |s: &Sensitivity| stability_axes(s.coefficients.roll, s.coefficients.yaw, alpha_rad);
    let mut out = vec![];
    for (suffix, s) in [
        ("alpha", &d.alpha),
        ("beta", &d.beta),
        ("p", &d.roll_rate),
        ("q", &d.pitch_rate),
        ("r", &d.yaw_rate),
    ] {
        let (mut cl, mut cn) = stab(s);
        if suffix == "alpha" {
            // d/dα of Cl' and Cn' includes the turn of the stability axes.
            let c = r.coefficients();
            let (dcl, dcn) = stability_axes(c.yaw, -c.roll, alpha_rad);
            cl += dcl;
            cn += dcn;
        }
        let names: [&'static str; 6] = match suffix {
            "alpha" => [
                "CL_alpha", "CD_alpha", "CY_alpha", "Cl_alpha", "Cm_alpha", "Cn_alpha",
            ],
            "beta" => [
                "CL_beta", "CD_beta", "CY_beta", "Cl_beta", "Cm_beta", "Cn_beta",
            ],
            "p" => ["CL_p", "CD_p", "CY_p", "Cl_p", "Cm_p", "Cn_p"],
            "q" => ["CL_q", "CD_q", "CY_q", "Cl_q", "Cm_q", "Cn_q"],
            _ => ["CL_r", "CD_r", "CY_r", "Cl_r", "Cm_r", "Cn_r"],
        };
        let c = &s.coefficients;
        out.extend(names.into_iter().zip([c.cl, c.cd, c.cy, cl, c.pitch, cn]));
    }
    out
}

/// Compares `ours` with the number at `path`, relative to it within `tol`.
#[track_caller]
fn check_avl(avl: &serde_json::Value, what: &str, path: &str, ours: f64, tol: f64) {
    assert_rel(
        &format!("{what} {}", path.rsplit('/').next().unwrap()),
        ours,
        num(avl, path),
        tol,
    );
}

#[test]
fn the_avl_rectangle_reference_is_reproduced() {
    let avl = avl_reference();
    let s = system(&rectangle(6.0, 60, 16));
    // α = 0: no load at all, derivatives as AVL's.
    let base = "/rect_ar6/runs/0";
    assert_eq!(num(&avl, &format!("{base}/alpha_deg")), 0.0);
    let r = at_alpha(&s, 0.0);
    for (name, x) in six(r.coefficients()) {
        assert!(x.abs() < 1e-12, "{name} at α = 0: {x:e}");
    }
    for (name, ours) in avl_form(derivatives(&r), &r, 0.0) {
        if matches!(name, "CL_alpha" | "Cm_alpha" | "Cl_p" | "CL_q" | "Cm_q") {
            check_avl(
                &avl,
                "rect α 0",
                &format!("{base}/stability_derivatives/{name}"),
                ours,
                0.01,
            );
        }
    }
    check_avl(
        &avl,
        "rect α 0",
        &format!("{base}/stability_derivatives/x_np"),
        derivatives(&r).neutral_point_x_m(0.25, 1.0),
        0.01,
    );

    let base = "/rect_ar6/runs/1";
    let alpha = num(&avl, &format!("{base}/alpha_deg"));
    let r = at_alpha(&s, alpha);
    let c = r.coefficients();
    for (name, ours) in [
        ("CL", c.cl),
        ("CDi_trefftz", c.cdi),
        ("CDi_nearfield", c.cdi_near_field),
        ("Cm", c.pitch),
        ("e", r.span_efficiency.unwrap()),
    ] {
        check_avl(
            &avl,
            "rect α 5",
            &format!("{base}/forces/{name}"),
            ours,
            0.01,
        );
    }
    let d = derivatives(&r);
    check_avl(
        &avl,
        "rect α 5",
        &format!("{base}/stability_derivatives/CD_alpha"),
        d.alpha.coefficients.cdi_near_field,
        0.02,
    );
    for (name, ours) in avl_form(d, &r, alpha.to_radians()) {
        if matches!(
            name,
            "CL_alpha" | "Cm_alpha" | "Cl_p" | "Cn_p" | "CL_q" | "Cm_q" | "Cl_r" | "Cn_r"
        ) {
            check_avl(
                &avl,
                "rect α 5",
                &format!("{base}/stability_derivatives/{name}"),
                ours,
                0.02,
            );
        }
    }

    for k in 1..3 {
        let base = format!("/rect_ar6/mach_sweep/{k}");
        let mach = num(&avl, &format!("{base}/mach"));
        let r = at_alpha(&system_at_mach(&rectangle(6.0, 60, 16), mach), 0.0);
        let d = derivatives(&r);
        let what = format!("rect M {mach}");
        check_avl(
            &avl,
            &what,
            &format!("{base}/CL_alpha"),
            d.alpha.coefficients.cl,
            0.005,
        );
        check_avl(
            &avl,
            &what,
            &format!("{base}/Cm_alpha"),
            d.alpha.coefficients.pitch,
            0.01,
        );
        check_avl(
            &avl,
            &what,
            &format!("{base}/x_np"),
            d.neutral_point_x_m(0.25, 1.0),
            0.005,
        );
    }
}

#[test]
fn the_avl_sail_reference_is_reproduced() {
    let avl = avl_reference();
    let s = system(&avl_sail_reference());
    let per_deg = PI / 180.0;
    for run in 0..4 {
        let base = format!("/sail_reference/runs/{run}");
        let alpha = num(&avl, &format!("{base}/alpha_deg"));
        let elevator = num(&avl, &format!("{base}/elevator_deg"));
        let what = format!("sail α {alpha} δe {elevator}");
        let c = Condition {
            controls_rad: vec![elevator.to_radians()],
            ..condition(&s, alpha)
        };
        let r = s.evaluate_with_derivatives(&c).unwrap();
        let k = r.coefficients();
        for (name, ours) in [
            ("CL", k.cl),
            ("CDi_trefftz", k.cdi),
            ("CDi_nearfield", k.cdi_near_field),
            ("CY", k.cy),
            ("Cl", k.roll),
            ("Cm", k.pitch),
            ("Cn", k.yaw),
            ("e", r.span_efficiency.unwrap()),
        ] {
            check_avl(&avl, &what, &format!("{base}/forces/{name}"), ours, 0.01);
        }
        let d = derivatives(&r);
        check_avl(
            &avl,
            &what,
            &format!("{base}/stability_derivatives/CD_alpha"),
            d.alpha.coefficients.cdi_near_field,
            0.02,
        );
        for (name, ours) in avl_form(d, &r, alpha.to_radians()) {
            // β-derivatives: compared on AVL's own lattice (every_force_and_derivative_…).
            if name.ends_with("_beta") || name.starts_with("CD_") {
                continue;
            }
            check_avl(
                &avl,
                &what,
                &format!("{base}/stability_derivatives/{name}"),
                ours,
                0.02,
            );
        }
        check_avl(
            &avl,
            &what,
            &format!("{base}/stability_derivatives/x_np"),
            d.neutral_point_x_m(0.4, 1.3),
            0.005,
        );
        let e = &d.controls[0].coefficients;
        let (cl_stab, cn_stab) = stability_axes(e.roll, e.yaw, alpha.to_radians());
        for (name, ours) in [
            ("CL", e.cl),
            ("CD", e.cdi_near_field),
            ("Cl", e.roll),
            ("Cm", e.pitch),
            ("Cn", e.yaw),
            ("Cl_stab", cl_stab),
            ("Cn_stab", cn_stab),
        ] {
            check_avl(
                &avl,
                &what,
                &format!("{base}/control_derivatives_per_deg/{name}_delevator"),
                ours * per_deg,
                0.02,
            );
        }
    }

    // Strip loading at α = 4°: c·cl strip by strip (wing strips, then tail).
    let r = at_alpha(&s, 4.0);
    let mut strips = r.strips.iter();
    for key in ["span_loading_wing_alpha4", "span_loading_tail_alpha4"] {
        let loading = avl
            .pointer(&format!("/sail_reference/{key}/c_cl"))
            .unwrap()
            .as_array()
            .unwrap();
        let widths = avl
            .pointer(&format!("/sail_reference/{key}/width"))
            .unwrap()
            .as_array()
            .unwrap();
        for (k, (c_cl, width)) in loading.iter().zip(widths).enumerate() {
            let strip = strips.next().unwrap();
            assert_same(
                &format!("{key}[{k}] width"),
                strip.width_m,
                width.as_f64().unwrap(),
                1e-9,
                1.0,
            );
            let (ours, want) = (strip.c_cl_m, c_cl.as_f64().unwrap());
            assert!(
                rel(ours, want) < 0.01,
                "{key}[{k}]: c·cl {ours} vs AVL {want}"
            );
        }
    }
    assert!(strips.next().is_none());

    let trimmed = s
        .trim_pitch(&condition(&s, 4.0), s.control_index(ELEVATOR).unwrap())
        .unwrap();
    let base = "/sail_reference/trim_alpha4_Cm0";
    check_avl(
        &avl,
        "trim",
        &format!("{base}/elevator_deg"),
        trimmed.condition.controls_rad[0].to_degrees(),
        0.01,
    );
    check_avl(
        &avl,
        "trim",
        &format!("{base}/CL"),
        trimmed.coefficients().cl,
        0.01,
    );
    check_avl(
        &avl,
        "trim",
        &format!("{base}/CDi_trefftz"),
        trimmed.coefficients().cdi,
        0.01,
    );
    check_avl(
        &avl,
        "trim",
        &format!("{base}/e"),
        trimmed.span_efficiency.unwrap(),
        0.01,
    );
}

/// The committed AVL file `name` as sailtrim imports it: the lattice is AVL's
/// own (same vortices and control points), so the numbers should agree to
/// AVL's rounding, not to a discretisation tolerance.
fn avl_file_system(name: &str) -> VlmSystem {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/avl")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let file = parse_avl(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    VlmSystem::new(lattice(&file.geometry), file.mach).unwrap()
}

/// |ours − AVL| ≤ tol·max(|AVL|, 1e-5): what AVL gives as ±1e-12 for a
/// quantity that is zero by symmetry counts as zero.
#[track_caller]
fn assert_avl(what: &str, ours: f64, avl: f64, tol: f64) {
    let err = (ours - avl).abs() / avl.abs().max(1e-5);
    assert!(
        err <= tol,
        "{what}: ours {ours:e}, AVL {avl:e}, relative difference {err:.2e} > {tol:e}"
    );
}

#[test]
fn every_force_and_derivative_of_the_avl_files_matches_avl_with_and_without_trailing_leg_forces() {
    // reference.json: each run as AVL 3.52 (optvl) starts, LTRFORCE off, and
    // the same run with LTRFORCE on under `trailing_leg_forces`. Rate
    // derivatives are AVL's: stability-axis rates p' = p·b/2V, q' = q·c/2V,
    // r' = r·b/2V acting on the stability-axis Cl', Cn'.
    let avl = avl_reference();
    let per_deg = PI / 180.0;
    for (file, key) in [
        ("rect_ar6.avl", "rect_ar6"),
        ("sail_reference.avl", "sail_reference"),
    ] {
        let plain = avl_file_system(file);
        for legs in [false, true] {
            let s = plain.clone().with_trailing_leg_forces(legs);
            assert_eq!(s.trailing_leg_forces(), legs);
            let runs = avl
                .pointer(&format!("/{key}/runs"))
                .unwrap()
                .as_array()
                .unwrap();
            for (k, run) in runs.iter().enumerate() {
                let alpha = num(run, "/alpha_deg");
                let elevator = run
                    .pointer("/elevator_deg")
                    .map_or(0.0, |_| num(run, "/elevator_deg"));
                let want = if legs {
                    &run["trailing_leg_forces"]
                } else {
                    run
                };
                let what = format!("{key} run {k} (α {alpha}°, δe {elevator}°, legs {legs})");
                let c = Condition {
                    alpha_rad: alpha.to_radians(),
                    controls_rad: vec![elevator.to_radians(); s.lattice().controls.len()],
                    ..Condition::default()
                };
                let r = s.evaluate_with_derivatives(&c).unwrap();
                let f = r.coefficients();
                for (name, ours) in [
                    ("CL", f.cl),
                    ("CY", f.cy),
                    ("Cl", f.roll),
                    ("Cm", f.pitch),
                    ("Cn", f.yaw),
                    ("CDi_trefftz", f.cdi),
                    ("CDi_nearfield", f.cdi_near_field),
                ] {
                    let w = num(want, &format!("/forces/{name}"));
                    assert_avl(&format!("{what} {name}"), ours, w, 1e-6);
                }
                let d = derivatives(&r);
                // Our CY carries the side component of the Trefftz drag along
                // V̂ (total = near field + V̂·(CDff − CDi)), AVL's the near
                // field's: in sideslip they differ by (CDff − CDi)·∂V̂_y/∂β.
                let drag_side = f.cdi - f.cdi_near_field;
                for (name, ours) in avl_form(d, &r, alpha.to_radians()) {
                    if name.starts_with("CD_") {
                        continue;
                    }
                    let ours = if name == "CY_beta" {
                        ours + drag_side
                    } else {
                        ours
                    };
                    let w = num(want, &format!("/stability_derivatives/{name}"));
                    assert_avl(&format!("{what} {name}"), ours, w, 1e-6);
                }
                assert_avl(
                    &format!("{what} CD_alpha"),
                    d.alpha.coefficients.cdi_near_field,
                    num(want, "/stability_derivatives/CD_alpha"),
                    1e-6,
                );
                if let Some(e) = d.controls.first() {
                    let e = &e.coefficients;
                    let (cl_stab, cn_stab) = stability_axes(e.roll, e.yaw, alpha.to_radians());
                    for (name, ours) in [
                        ("CL", e.cl),
                        ("CD", e.cdi_near_field),
                        ("CY", e.cy),
                        ("Cl", e.roll),
                        ("Cm", e.pitch),
                        ("Cn", e.yaw),
                        ("Cl_stab", cl_stab),
                        ("Cn_stab", cn_stab),
                    ] {
                        let w = num(
                            want,
                            &format!("/control_derivatives_per_deg/{name}_delevator"),
                        );
                        assert_avl(&format!("{what} {name}_delevator"), ours * per_deg, w, 1e-6);
                    }
                }
            }
        }
    }
}

#[test]
fn trailing_leg_forces_change_only_the_lateral_loads_and_are_exact_derivatives() {
    // The legs run along x: in the freestream alone their force is ⊥ x̂ and
    // V̂, so lift, drag and pitch stay as they were; the circulation does not
    // change at all. Their derivatives are exact: central differences agree.
    let off = avl_file_system("sail_reference.avl");
    let on = off.clone().with_trailing_leg_forces(true);
    let c = Condition {
        alpha_rad: 4f64.to_radians(),
        beta_rad: 0.03,
        roll_rate: 0.02,
        pitch_rate: -0.01,
        yaw_rate: 0.04,
        controls_rad: vec![0.05],
    };
    let a = off
        .evaluate(&Condition {
            beta_rad: 0.0,
            roll_rate: 0.0,
            pitch_rate: 0.0,
            yaw_rate: 0.0,
            ..c.clone()
        })
        .unwrap();
    let b = on
        .evaluate(&Condition {
            beta_rad: 0.0,
            roll_rate: 0.0,
            pitch_rate: 0.0,
            yaw_rate: 0.0,
            ..c.clone()
        })
        .unwrap();
    for (x, y) in a.strips.iter().zip(&b.strips) {
        assert_eq!(x.circulation_m, y.circulation_m);
    }
    let (ca, cb) = (a.coefficients(), b.coefficients());
    for (name, x, y) in [
        ("CL", ca.cl, cb.cl),
        ("CD", ca.cd, cb.cd),
        ("Cm", ca.pitch, cb.pitch),
    ] {
        assert_same(name, x, y, 1e-14, 1.0);
    }
    assert!(
        (ca.cy - cb.cy).abs() > 1e-4,
        "the legs' side force: {} vs {}",
        ca.cy,
        cb.cy
    );

    let r = on.evaluate_with_derivatives(&c).unwrap();
    let d = derivatives(&r);
    let h = 1e-6;
    type Shift = fn(&mut Condition, f64);
    let params: [(&str, &Sensitivity, Shift); 6] = [
        ("α", &d.alpha, |c, x| c.alpha_rad += x),
        ("β", &d.beta, |c, x| c.beta_rad += x),
        ("p", &d.roll_rate, |c, x| c.roll_rate += x),
        ("q", &d.pitch_rate, |c, x| c.pitch_rate += x),
        ("r", &d.yaw_rate, |c, x| c.yaw_rate += x),
        ("δe", &d.controls[0], |c, x| c.controls_rad[0] += x),
    ];
    for (name, exact, shift) in params {
        let mut plus = c.clone();
        shift(&mut plus, h);
        let mut minus = c.clone();
        shift(&mut minus, -h);
        let (p, m) = (on.evaluate(&plus).unwrap(), on.evaluate(&minus).unwrap());
        for ((n, e), ((_, cp), (_, cm))) in six(&exact.coefficients)
            .into_iter()
            .zip(six(p.coefficients()).into_iter().zip(six(m.coefficients())))
        {
            let fd = (cp - cm) / (2.0 * h);
            assert_same(&format!("d{n}/d{name}"), e, fd, 1e-7, 1.0 + fd.abs());
        }
    }
}
