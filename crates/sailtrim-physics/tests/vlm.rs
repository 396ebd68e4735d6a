//! Vortex-lattice validation against closed forms, published values, AVL 3.52
//! and invariants.

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{
    Camber, Geometry, GeometryLimits, Reference, Section, Spacing, Surface,
};
use sailtrim_physics::vlm::{AeroResult, Condition, VlmSystem};

fn section(le: Vec3, chord: f64) -> Section {
    Section {
        leading_edge_m: le,
        chord_m: chord,
        twist_rad: 0.0,
        camber: Camber::FlatPlate,
        controls: vec![],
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
    }
}

fn rectangle(aspect_ratio: f64, span_panels: usize, chord_panels: usize) -> Geometry {
    let b = aspect_ratio;
    Geometry {
        surfaces: vec![surface(
            vec![
                section(Vec3::new(0.0, -b / 2.0, 0.0), 1.0),
                section(Vec3::new(0.0, b / 2.0, 0.0), 1.0),
            ],
            span_panels,
            chord_panels,
            Spacing::Cosine,
        )],
        reference: Reference {
            area_m2: b,
            chord_m: 1.0,
            span_m: b,
            point_m: Vec3::new(0.25, 0.0, 0.0),
        },
    }
}

fn system(g: &Geometry) -> VlmSystem {
    VlmSystem::new(Lattice::new(g, &GeometryLimits::default()).unwrap(), 0.0).unwrap()
}

fn at_alpha(s: &VlmSystem, alpha_deg: f64) -> AeroResult {
    let c = Condition {
        alpha_rad: alpha_deg.to_radians(),
        controls_rad: vec![0.0; s.lattice().controls.len()],
        ..Condition::default()
    };
    s.evaluate_with_derivatives(&c).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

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

#[test]
fn scratch_mesh_study() {
    for (sp, cs, ns, nc) in [
        (Spacing::Cosine, Spacing::Uniform, 60, 16),
        (Spacing::Cosine, Spacing::Cosine, 60, 16),
        (Spacing::Cosine, Spacing::Uniform, 120, 24),
        (Spacing::Uniform, Spacing::Uniform, 20, 8),
        (Spacing::Cosine, Spacing::Cosine, 20, 8),
        (Spacing::Cosine, Spacing::Cosine, 120, 24),
    ] {
        let mut g = rectangle(6.0, ns, nc);
        g.surfaces[0].spanwise_spacing = sp;
        g.surfaces[0].chordwise_spacing = cs;
        let s = system(&g);
        let r = at_alpha(&s, 5.0);
        let r0 = at_alpha(&s, 0.0);
        let c = r.coefficients();
        println!(
            "{sp:?}/{cs:?} {ns}x{nc}: CL5 {:.5} CLa0 {:.4} CDi {:.6} CDinf {:.6} e {:.4}",
            c.cl,
            r0.derivatives.as_ref().unwrap().alpha.coefficients.cl,
            c.cdi,
            c.cdi_near_field,
            r.span_efficiency.unwrap()
        );
    }
}
