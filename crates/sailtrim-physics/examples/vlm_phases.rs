//! Prints the time of each phase of a VLM analysis — the reference sail
//! (608 panels, one control) and a rectangular AR 6 plate at 160, 960 and
//! 2 880 panels — the fastest of five builds each, a quick complement to the
//! criterion benches. `cargo run --release -p sailtrim-physics --example vlm_phases`.

use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::reference::{self, rectangular_plate};
use sailtrim_physics::vlm::{Condition, PhaseTimes, VlmSystem};

fn main() {
    let cases = [
        (
            "reference sail",
            reference::sail().to_geometry().expect("valid"),
        ),
        ("plate 20×8", rectangular_plate(20, 8)),
        ("plate 60×16", rectangular_plate(60, 16)),
        ("plate 120×24", rectangular_plate(120, 24)),
    ];
    println!(
        "| case | panels | units | mesh | assembly | LU | unit solves | induced + Trefftz | loads + derivatives | total (ms) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (name, g) in cases {
        let mut best: Option<(f64, PhaseTimes, f64, usize, usize)> = None;
        for _ in 0..5 {
            let t = std::time::Instant::now();
            let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("valid");
            let mesh = t.elapsed().as_secs_f64();
            let n = lattice.panel_count();
            let (system, times) = VlmSystem::with_times(lattice, 0.0).expect("regular");
            let t = std::time::Instant::now();
            let c = Condition {
                alpha_rad: 5f64.to_radians(),
                controls_rad: vec![0.0; system.lattice().controls.len()],
                ..Condition::default()
            };
            let r = system.evaluate_with_derivatives(&c).expect("ok");
            std::hint::black_box(r.coefficients().cl);
            let eval = t.elapsed().as_secs_f64();
            let total = mesh + times.kernels_s() + times.factorization_s + times.unit_solves_s;
            if best.as_ref().is_none_or(|b| total + eval < b.0 + b.2) {
                best = Some((total, times, eval, n, system.unit_count()));
            }
        }
        let Some((total, t, eval, n, units)) = best else {
            continue;
        };
        let mesh = total - t.kernels_s() - t.factorization_s - t.unit_solves_s;
        println!(
            "| {name} | {n} | {units} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.3} | {:.2} |",
            mesh * 1e3,
            t.assembly_s * 1e3,
            t.factorization_s * 1e3,
            t.unit_solves_s * 1e3,
            t.induced_s * 1e3,
            eval * 1e3,
            (total + eval) * 1e3,
        );
    }
}
