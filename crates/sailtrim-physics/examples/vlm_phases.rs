//! Prints the time of each phase of a VLM analysis — the reference sail
//! (608 panels, one control) and a rectangular AR 6 plate at 160, 960 and
//! 2 880 panels, the plate both as the two mirror halves it is solved as
//! and whole (as a lattice without that symmetry would be) — the fastest of
//! five builds each, a quick complement to the criterion benches. `cargo run --release -p sailtrim-physics --example vlm_phases
//! [-- THREADS]`: the build on THREADS threads (default 1).

use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::reference::{self, rectangular_plate};
use sailtrim_physics::vlm::{Budget, Condition, PhaseTimes, VlmSystem};

fn main() {
    let threads: usize = std::env::args()
        .nth(1)
        .map_or(1, |t| t.parse().expect("THREADS is a whole number"));
    let budget = Budget::unlimited().with_threads(threads);
    let mut cases = vec![(
        "reference sail",
        reference::sail().to_geometry().expect("valid"),
        false,
    )];
    for (name, ns, nc) in [
        ("plate 20×8", 20, 8),
        ("plate 60×16", 60, 16),
        ("plate 120×24", 120, 24),
    ] {
        cases.push((name, rectangular_plate(ns, nc), false));
        cases.push((name, rectangular_plate(ns, nc), true));
    }
    println!(
        "| case | panels | units | mesh | assembly | LU | unit solves | induced + Trefftz | loads + derivatives | total (ms) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (name, g, whole) in cases {
        let mut best: Option<(f64, PhaseTimes, f64, usize, usize)> = None;
        for _ in 0..5 {
            let t = std::time::Instant::now();
            let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("valid");
            let mesh = t.elapsed().as_secs_f64();
            let n = lattice.panel_count();
            let build = if whole {
                VlmSystem::build_whole
            } else {
                VlmSystem::build
            };
            let (system, times) = build(lattice, 0.0, &budget).expect("regular");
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
            "| {name}{} | {n} | {units} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.3} | {:.2} |",
            if whole { " whole" } else { "" },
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
