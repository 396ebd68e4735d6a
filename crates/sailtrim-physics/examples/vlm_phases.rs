//! Prints the time of each phase of a VLM analysis at 160, 960 and 2 880
//! panels (rectangular AR 6 plate), a quick complement to the criterion benches.

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{
    Camber, Geometry, GeometryLimits, Reference, Section, Spacing, Surface,
};
use sailtrim_physics::vlm::{Condition, VlmSystem};

fn main() {
    for (ns, nc) in [(20, 8), (60, 16), (120, 24)] {
        let section = |y: f64| Section {
            leading_edge_m: Vec3::new(0.0, y, 0.0),
            chord_m: 1.0,
            twist_rad: 0.0,
            camber: Camber::FlatPlate,
            controls: vec![],
            options: Default::default(),
        };
        let g = Geometry {
            surfaces: vec![Surface {
                name: "wing".into(),
                sections: vec![section(-3.0), section(3.0)],
                chordwise_panels: nc,
                chordwise_spacing: Spacing::Cosine,
                spanwise_panels: ns,
                spanwise_spacing: Spacing::Cosine,
                mirror_y_m: None,
                profile_polar: None,
                options: Default::default(),
            }],
            reference: Reference {
                area_m2: 6.0,
                chord_m: 1.0,
                span_m: 6.0,
                point_m: Vec3::new(0.25, 0.0, 0.0),
                cd_parasite: 0.0,
            },
        };
        let t = std::time::Instant::now();
        let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("valid");
        let mesh = t.elapsed().as_secs_f64();
        let (system, times) = VlmSystem::with_times(lattice, 0.0).expect("regular");
        let t = std::time::Instant::now();
        let c = Condition {
            alpha_rad: 5f64.to_radians(),
            ..Condition::default()
        };
        let r = system.evaluate_with_derivatives(&c).expect("ok");
        let eval = t.elapsed().as_secs_f64();
        println!(
            "{:5} panels: mesh {:.2} ms, assembly {:.2} ms, LU {:.2} ms, unit solves {:.2} ms, induced+trefftz {:.2} ms, loads+derivatives {:.3} ms (CL {:.5})",
            ns * nc,
            mesh * 1e3,
            times.assembly_s * 1e3,
            times.factorization_s * 1e3,
            times.unit_solves_s * 1e3,
            times.induced_s * 1e3,
            eval * 1e3,
            r.coefficients().cl
        );
    }
}
