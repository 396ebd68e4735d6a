//! The phase table of one analysis of the reference design (issue 14): mesh,
//! kernels, LU, unit solves, Newton, stability, the response and its JSON, at
//! 160, 608 (the reference mesh), 960 and 2 880 panels. Each phase is the
//! fastest of a few repetitions, so that other work on a shared machine
//! inflates it less; ratios between the phases of one run are what to quote.
//!
//! `cargo run --release --example phases [REPETITIONS]`

use std::sync::{Arc, Mutex};
use std::time::Instant;

use sailtrim::lattices::{BuildError, SystemSource};
use sailtrim::reference;
use sailtrim::wire::convert::AnalysisLimits;
use sailtrim::wire::response::AnalysisResponse;
use sailtrim_physics::analysis::analyze;
use sailtrim_physics::equilibrium::stability;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Geometry, GeometryLimits};
use sailtrim_physics::vlm::{Budget, PhaseTimes, VlmSystem};

/// Builds the system as the analysis does, keeping the time of each phase.
#[derive(Default)]
struct Timed(Mutex<Option<(f64, PhaseTimes)>>);

impl SystemSource for Timed {
    fn system(
        &self,
        geometry: &Geometry,
        mach: f64,
        trailing_leg_forces: bool,
        limits: &GeometryLimits,
        budget: &Budget,
    ) -> Result<Arc<VlmSystem>, BuildError> {
        let clock = Instant::now();
        let lattice = Lattice::new(geometry, limits)?;
        let mesh_s = clock.elapsed().as_secs_f64();
        let (system, times) = VlmSystem::build(lattice, mach, budget)?;
        if let Ok(mut t) = self.0.lock() {
            *t = Some((mesh_s, times));
        }
        Ok(Arc::new(
            system.with_trailing_leg_forces(trailing_leg_forces),
        ))
    }
}

/// Wing and tail panels (spanwise, chordwise) for each lattice size.
const MESHES: [(usize, [(usize, usize); 2]); 4] = [
    (160, [(16, 8), (8, 4)]),
    (608, [(40, 12), (16, 8)]),
    (960, [(60, 12), (30, 8)]),
    (2880, [(120, 18), (60, 12)]),
];

const PHASES: [&str; 9] = [
    "mesh",
    "kernels",
    "LU",
    "unit solves",
    "Newton",
    "stability",
    "response",
    "JSON",
    "total",
];

fn main() {
    let repetitions: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    println!(
        "| panels | {} |",
        PHASES
            .iter()
            .map(|p| format!("{p} (ms)"))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---{}|", "|---".repeat(PHASES.len()));
    for (panels, [(ws, wc), (ts, tc)]) in MESHES {
        let mut request = reference::analysis_request();
        let Some(p) = request
            .sail
            .geometry
            .as_mut()
            .and_then(|g| g.parametric.as_mut())
        else {
            unreachable!("the reference design is parametric")
        };
        (p.wing.spanwise_panels, p.wing.chordwise_panels) = (ws, wc);
        if let Some(t) = p.tail.as_mut() {
            (t.spanwise_panels, t.chordwise_panels) = (ts, tc);
        }
        let limits = AnalysisLimits::default();
        let mut best = [f64::INFINITY; PHASES.len()];
        let reps = if panels > 1000 {
            repetitions.div_ceil(2)
        } else {
            repetitions
        };
        for _ in 0..reps {
            let source = Timed::default();
            let clock = Instant::now();
            let problem = request
                .to_problem_with(&limits, &source, &Budget::unlimited())
                .expect("a valid design");
            let setup_s = clock.elapsed().as_secs_f64();
            let Some((mesh_s, t)) = source.0.lock().ok().and_then(|t| *t) else {
                unreachable!("the lattice was built")
            };
            let clock = Instant::now();
            let eq = problem
                .problem
                .solve(&problem.options.solver)
                .expect("converges");
            let newton_s = clock.elapsed().as_secs_f64();
            let clock = Instant::now();
            stability::analyze(&problem.problem, &eq).expect("stability");
            let stability_s = clock.elapsed().as_secs_f64();
            // The whole analysis again (Newton, stability, response), less the parts above.
            let clock = Instant::now();
            let a = analyze(&problem.problem, &problem.options).expect("converges");
            let response = AnalysisResponse::from(&a);
            let analysis_s = clock.elapsed().as_secs_f64();
            let clock = Instant::now();
            let json = serde_json::to_string_pretty(&response).expect("serialisable");
            let json_s = clock.elapsed().as_secs_f64();
            std::hint::black_box(json);
            let phases = [
                mesh_s,
                t.kernels_s(),
                t.factorization_s,
                t.unit_solves_s,
                newton_s,
                stability_s,
                (analysis_s - newton_s - stability_s).max(0.0),
                json_s,
                setup_s + analysis_s + json_s,
            ];
            for (b, p) in best.iter_mut().zip(phases) {
                *b = b.min(p);
            }
        }
        println!(
            "| {panels} | {} |",
            best.iter()
                .map(|s| format!("{:.2}", s * 1e3))
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
}
