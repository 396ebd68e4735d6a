//! AVL's slender bodies against closed forms and invariants (the AVL 3.52
//! comparisons are in `avl_import/issue12.rs`): Munk's moment on a closed
//! body of revolution, the zero net force of a closed body, the mirror
//! image of an off-centre body, and the exact derivatives against central
//! differences of the loads.

use std::f64::consts::PI;

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::avl::parse_avl_with;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Body, Geometry, GeometryLimits};
use sailtrim_physics::vlm::{Coefficients, Condition, Sensitivity, VlmSystem};

/// A tiny wing 300 m away: the lattice needs a surface, and the body's
/// velocity there (≈ 1e-9) changes nothing measurable.
const FAR_WING: &str = "far\n0.0\n0 0 0.0\n1.0 1.0 1.0\n0.0 0.0 0.0\n\
    SURFACE\nfar\n2 1.0 2 1.0\nSECTION\n300 0 0 0.01 0\nSECTION\n300 0.01 0 0.01 0\n";

fn geometry(bodies: Vec<Body>) -> Geometry {
    let mut g = parse_avl_with(FAR_WING, &|_| None)
        .expect("far wing")
        .geometry;
    g.bodies = bodies;
    g
}

fn coefficients(g: &Geometry, condition: &Condition) -> Coefficients {
    let lattice = Lattice::new(g, &GeometryLimits::default()).expect("lattice");
    let system = VlmSystem::new(lattice, 0.0).expect("system");
    *system.evaluate(condition).expect("evaluate").coefficients()
}

/// An ellipsoid of revolution, `length` long, `radius` at its middle, on the
/// x axis from the origin, with AVL's most nodes (101), cosine spaced.
fn ellipsoid(length: f64, radius: f64) -> Body {
    let n = 101;
    let mut nodes_m = Vec::new();
    let mut radii_m = Vec::new();
    for k in 0..n {
        let t = 0.5 * (1.0 - (PI * k as f64 / (n - 1) as f64).cos());
        let s = 2.0 * t - 1.0;
        nodes_m.push(Vec3::new(length * t, 0.0, 0.0));
        radii_m.push(radius * (1.0 - s * s).max(0.0).sqrt());
    }
    Body {
        name: "ellipsoid".into(),
        nodes_m,
        radii_m,
        strength: 1.0,
    }
}

/// Munk (1924): a closed slender body in a flow at incidence `a` feels no
/// force but a couple `ρV²·Vol·sin a cos a` turning it broadside (nose
/// up in pitch, nose away from the wind in yaw): `Cm = 2·Vol·sin α cos α/(S c)`,
/// `Cn = −2·Vol·sin β cos β/(S b)` with S = c = b = 1.
#[test]
fn a_closed_body_feels_munks_couple_and_no_force() {
    let (length, radius) = (2.0, 0.15);
    let volume = 4.0 / 3.0 * PI * radius * radius * (0.5 * length);
    let with = geometry(vec![ellipsoid(length, radius)]);
    let without = geometry(Vec::new());
    for (alpha, beta) in [(5.0f64, 0.0f64), (12.0, 0.0), (0.0, 6.0)] {
        let condition = Condition {
            alpha_rad: alpha.to_radians(),
            beta_rad: beta.to_radians(),
            ..Condition::default()
        };
        let (a, b) = (
            coefficients(&with, &condition),
            coefficients(&without, &condition),
        );
        let (sa, ca) = alpha.to_radians().sin_cos();
        let (sb, cb) = beta.to_radians().sin_cos();
        let cm = 2.0 * volume * sa * ca * cb * cb;
        let cn = -2.0 * volume * sb * cb;
        let (dcm, dcn) = (a.pitch - b.pitch, a.yaw - b.yaw);
        println!(
            "alpha {alpha} beta {beta}: Cm {dcm:.6e} (Munk {cm:.6e}), Cn {dcn:.6e} (Munk {cn:.6e})"
        );
        assert!(
            (dcm - cm).abs() <= 2e-3 * cm.abs().max(1e-3),
            "Cm {dcm} vs {cm}"
        );
        assert!(
            (dcn - cn).abs() <= 2e-3 * cn.abs().max(1e-3),
            "Cn {dcn} vs {cn}"
        );
        for (q, d) in [
            ("CL", a.cl - b.cl),
            ("CY", a.cy - b.cy),
            ("CD", a.cd - b.cd),
        ] {
            assert!(d.abs() < 1e-10, "{q} {d}");
        }
    }
}

/// A wing with one pod off its centre line, and its mirror image: the
/// mirrored flow (β, p, r and the roll/yaw controls reversed) gives the same
/// lift, drag and pitch and the opposite side force, roll and yaw.
#[test]
fn an_off_centre_body_and_its_mirror_image_give_mirrored_loads() {
    let pod = |y: f64| {
        let file = |_: &str| {
            Some(
                (0..=40)
                    .map(|k| {
                        let t = PI * k as f64 / 20.0;
                        format!("{} {}\n", 1.0 + t.cos(), 0.12 * t.sin())
                    })
                    .collect::<String>(),
            )
        };
        let text = format!(
            "pod\n0.0\n0 0 0.0\n4.0 1.0 4.0\n0.3 0.0 0.0\n\
             SURFACE\nWing\n6 1.0 16 1.0\nYDUPLICATE\n0.0\nSECTION\n0 0 0 1 0\nSECTION\n0 2 0 1 0\n\
             BODY\nPod\n21 1.0\nTRANSLATE\n-0.6 {y} -0.1\nBFILE\npod.dat\n"
        );
        parse_avl_with(&text, &file).expect("pod file").geometry
    };
    let solve = |g: &Geometry, sign: f64| {
        let lattice = Lattice::new(g, &GeometryLimits::default()).expect("lattice");
        let system = VlmSystem::new(lattice, 0.0).expect("system");
        let condition = Condition {
            alpha_rad: 6f64.to_radians(),
            beta_rad: sign * 4f64.to_radians(),
            roll_rate: sign * 0.03,
            pitch_rate: 0.02,
            yaw_rate: sign * -0.02,
            controls_rad: Vec::new(),
        };
        system.evaluate_with_derivatives(&condition).expect("loads")
    };
    let (right, left) = (solve(&pod(0.8), 1.0), solve(&pod(-0.8), -1.0));
    let (a, b) = (right.coefficients(), left.coefficients());
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * x.abs().max(1e-3);
    assert!(a.cy.abs() > 1e-4 && a.yaw.abs() > 1e-3, "{a:?}");
    for (q, x, y) in [
        ("CL", a.cl, b.cl),
        ("CD", a.cd, b.cd),
        ("Cm", a.pitch, b.pitch),
        ("CY", a.cy, -b.cy),
        ("Cl", a.roll, -b.roll),
        ("Cn", a.yaw, -b.yaw),
    ] {
        assert!(close(x, y), "{q}: {x} vs {y}");
    }
    // The pod breaks the wing's symmetry: at β = 0 it alone makes the
    // side force and yaw that the comparison above mirrors.
    let d = right.derivatives.as_ref().expect("derivatives");
    let e = left.derivatives.as_ref().expect("derivatives");
    assert!(close(d.beta.coefficients.cy, e.beta.coefficients.cy));
    assert!(close(d.beta.coefficients.cl, -e.beta.coefficients.cl));
}

/// A change of one input of a condition by `h`.
type Step = dyn Fn(&mut Condition, f64);

/// The exact derivatives of a wing–tail–fuselage (bodies in both the
/// right-hand sides and the loads) equal central differences of its loads,
/// at sideslip and rates, including the body force's own α, β and rate terms.
#[test]
fn derivatives_with_a_body_are_the_differences_of_the_loads() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/avl/issue12");
    let text = std::fs::read_to_string(dir.join("a1_glider.avl")).expect("a1_glider.avl");
    let files = |name: &str| std::fs::read_to_string(dir.join(name)).ok();
    let file = parse_avl_with(&text, &files).expect("glider");
    assert_eq!(file.geometry.bodies.len(), 1);
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
    let controls = lattice.controls.len();
    let system = VlmSystem::new(lattice, file.mach).expect("system");
    let base = Condition {
        alpha_rad: 7f64.to_radians(),
        beta_rad: 5f64.to_radians(),
        roll_rate: 0.03,
        pitch_rate: -0.02,
        yaw_rate: 0.025,
        controls_rad: vec![0.0; controls],
    };
    let exact = system
        .evaluate_with_derivatives(&base)
        .expect("derivatives");
    let d = exact.derivatives.as_ref().expect("derivatives");
    let h = 1e-5;
    let at = |f: &Step| {
        let (mut plus, mut minus) = (base.clone(), base.clone());
        f(&mut plus, h);
        f(&mut minus, -h);
        let (p, m) = (
            *system.evaluate(&plus).expect("plus").coefficients(),
            *system.evaluate(&minus).expect("minus").coefficients(),
        );
        let diff = |a: f64, b: f64| (a - b) / (2.0 * h);
        [
            diff(p.cl, m.cl),
            diff(p.cd, m.cd),
            diff(p.cy, m.cy),
            diff(p.roll, m.roll),
            diff(p.pitch, m.pitch),
            diff(p.yaw, m.yaw),
        ]
    };
    let of = |s: &Sensitivity| {
        let c = &s.coefficients;
        [c.cl, c.cd, c.cy, c.roll, c.pitch, c.yaw]
    };
    let cases: [(&str, &Sensitivity, &Step); 5] = [
        ("alpha", &d.alpha, &|c, h| c.alpha_rad += h),
        ("beta", &d.beta, &|c, h| c.beta_rad += h),
        ("p", &d.roll_rate, &|c, h| c.roll_rate += h),
        ("q", &d.pitch_rate, &|c, h| c.pitch_rate += h),
        ("r", &d.yaw_rate, &|c, h| c.yaw_rate += h),
    ];
    let names = ["CL", "CD", "CY", "Cl", "Cm", "Cn"];
    for (name, sensitivity, step) in cases {
        let fd = at(step);
        for ((q, ours), theirs) in names.iter().zip(of(sensitivity)).zip(fd) {
            assert!(
                (ours - theirs).abs() <= 1e-7 * theirs.abs().max(1e-2),
                "{q}_{name}: exact {ours}, difference {theirs}"
            );
        }
    }
}
