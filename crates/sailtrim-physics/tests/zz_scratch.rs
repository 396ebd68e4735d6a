use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{
    Camber, Geometry, GeometryLimits, Reference, Section, Spacing, Surface,
};
use sailtrim_physics::vlm::{AeroResult, Condition, VlmSystem};

fn section(x: f64, y: f64, z: f64, chord: f64) -> Section {
    Section {
        leading_edge_m: Vec3::new(x, y, z),
        chord_m: chord,
        twist_rad: 0.0,
        camber: Camber::FlatPlate,
        controls: vec![],
    }
}

fn surface(sections: Vec<Section>, span: usize, chord: usize, ss: Spacing, cs: Spacing) -> Surface {
    Surface {
        name: "wing".into(),
        sections,
        chordwise_panels: chord,
        chordwise_spacing: cs,
        spanwise_panels: span,
        spanwise_spacing: ss,
        mirror_y_m: None,
        profile_polar: None,
    }
}

fn system(g: &Geometry, mach: f64) -> VlmSystem {
    VlmSystem::new(Lattice::new(g, &GeometryLimits::default()).unwrap(), mach).unwrap()
}

fn at_alpha(s: &VlmSystem, alpha_deg: f64) -> AeroResult {
    let c = Condition {
        alpha_rad: alpha_deg.to_radians(),
        controls_rad: vec![0.0; s.lattice().controls.len()],
        ..Condition::default()
    };
    s.evaluate_with_derivatives(&c).unwrap()
}

fn elliptic(ar: f64, variant: u32) -> Geometry {
    elliptic_n(ar, variant, 48)
}
fn elliptic_n(ar: f64, variant: u32, n: usize) -> Geometry {
    let c0 = 1.0;
    let b = std::f64::consts::PI * ar * c0 / 4.0;
    let stations: Vec<f64> = match variant {
        2 => (0..=n)
            .map(|k| -(b / 2.0) + b * k as f64 / n as f64)
            .collect(),
        0 => (0..=n)
            .map(|k| -(b / 2.0) * (std::f64::consts::PI * k as f64 / n as f64).cos())
            .collect(),
        _ => (0..=n)
            .map(|k| -(b / 2.0) * (std::f64::consts::PI * (k as f64 + 0.5) / (n + 1) as f64).cos())
            .collect(),
    };
    let sections = stations
        .iter()
        .map(|&y| {
            let c = (c0 * (1.0 - (2.0 * y / b).powi(2)).max(0.0).sqrt()).max(1e-9);
            section(-0.25 * c, y, 0.0, c)
        })
        .collect();
    Geometry {
        surfaces: vec![surface(sections, n, 12, Spacing::Uniform, Spacing::Cosine)],
        reference: Reference {
            area_m2: std::f64::consts::PI * b * c0 / 4.0,
            chord_m: 1.0,
            span_m: b,
            point_m: Vec3::ZERO,
        },
    }
}

#[test]
fn scratch_elliptic() {
    for variant in [0, 1] {
        for (ar, avl) in [(4.0, 3.7348), (6.0, 4.3924), (8.0, 4.7912)] {
            let s = system(&elliptic(ar, variant), 0.0);
            let r0 = at_alpha(&s, 0.0);
            let r5 = at_alpha(&s, 5.0);
            let cla = r0.derivatives.as_ref().unwrap().alpha.coefficients.cl;
            let helm = 2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
            println!(
                "var {variant} AR {ar}: CLa {cla:.5} AVL {avl} ({:+.3}%) helm {helm:.4} ({:+.2}%) e {:.5} strips {}",
                100.0 * (cla / avl - 1.0),
                100.0 * (cla / helm - 1.0),
                r5.span_efficiency.unwrap(),
                s.lattice().strips.len()
            );
        }
    }
}

#[test]
fn scratch_elliptic_conv() {
    for variant in [0, 1, 2] {
        for n in [24, 48, 96, 192] {
            let ar = 6.0;
            let s = system(&elliptic_n(ar, variant, n), 0.0);
            let r0 = at_alpha(&s, 0.0);
            let r5 = at_alpha(&s, 5.0);
            let cla = r0.derivatives.as_ref().unwrap().alpha.coefficients.cl;
            println!(
                "conv var {variant} n {n}: CLa {cla:.5} e {:.5}",
                r5.span_efficiency.unwrap()
            );
        }
    }
}
