//! The full analysis of the reference design against the VLM alone on the
//! same 608-panel mesh, both through the wire layer as a request takes them:
//! validation, meshing, factorization, then the equilibrium (Newton,
//! stability, the response's derivatives) or the VLM's loads and derivatives;
//! and the full analysis with a tether that has mass and drag. The full
//! analysis with the dynamics (issue 13: the modes about the trim, with the
//! planform-estimated inertia) against the plain one: at most 1.5×.
//!
//! Sweeps (issue 5), in-process on one and on two threads: 1000 points along
//! the lift coefficient (one shared factorization, continuation from each
//! neighbour) and 100 points along the wing span (a new lattice at every
//! point, so each costs a full analysis), and 100 new-geometry candidates on
//! a 10 × 10 grid of wing span × root chord (issue 14's trade study; its
//! 10 000-candidate run through `sailtrim sweep` is `benches/sweeps/`).
//! Points per second are the sweep's size over the reported time.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use sailtrim::reference;
use sailtrim::run;
use sailtrim::sweep::{SweepSettings, run_collect};
use sailtrim::wire::convert::AnalysisLimits;
use sailtrim::wire::response::AnalysisResponse;
// The physics alone, after the factorization: below the service's pipeline
// on purpose, to time the equilibrium without the lattice's build.
use sailtrim_physics::Budget;
use sailtrim_physics::analysis::analyze;

fn benches(c: &mut Criterion) {
    let limits = AnalysisLimits::default();
    let analysis_request = reference::analysis_request();
    let vlm_request = reference::vlm_request();
    let mut group = c.benchmark_group("reference_design");
    group.sample_size(30);
    group.bench_function("vlm_only", |b| {
        b.iter(|| {
            black_box(
                run::aero(&vlm_request, &limits.geometry, &Budget::unlimited()).expect("solves"),
            )
        })
    });
    group.bench_function("full_analysis", |b| {
        b.iter(|| {
            black_box(
                run::analysis(
                    &analysis_request,
                    &run::Run::new(&limits, Budget::unlimited()),
                )
                .expect("converges"),
            )
        })
    });
    let mut with_dynamics = analysis_request.clone();
    with_dynamics.dynamics = true;
    group.bench_function("full_analysis_with_dynamics", |b| {
        b.iter(|| {
            black_box(
                run::analysis(&with_dynamics, &run::Run::new(&limits, Budget::unlimited()))
                    .expect("converges"),
            )
        })
    });
    // The same design on a 1.5 mm line of 1.5 g/m (issue 6): one RK4 march per residual.
    let mut with_line = analysis_request.clone();
    with_line.tether.linear_density_kg_m = 0.0015;
    with_line.tether.diameter_m = 0.0015;
    group.bench_function("full_analysis_with_tether_mass_and_drag", |b| {
        b.iter(|| {
            black_box(
                run::analysis(&with_line, &run::Run::new(&limits, Budget::unlimited()))
                    .expect("converges"),
            )
        })
    });
    let converted = run::convert(
        &analysis_request,
        &run::Run::new(&limits, Budget::unlimited()),
    )
    .expect("valid request");
    group.bench_function("equilibrium_after_factorization", |b| {
        b.iter(|| {
            let a = analyze(&converted.problem, &converted.options).expect("converges");
            black_box(AnalysisResponse::from(&a))
        })
    });
    let converted = run::convert(&with_dynamics, &run::Run::new(&limits, Budget::unlimited()))
        .expect("valid request");
    group.bench_function("equilibrium_after_factorization_with_dynamics", |b| {
        b.iter(|| {
            let a = analyze(&converted.problem, &converted.options).expect("converges");
            black_box(AnalysisResponse::from(&a))
        })
    });
    group.finish();
}

fn sweep_request(pointer: &str, values: Vec<f64>) -> sailtrim::wire::sweep::SweepRequest {
    grid_request(&[(pointer, values)])
}

fn grid_request(axes: &[(&str, Vec<f64>)]) -> sailtrim::wire::sweep::SweepRequest {
    sailtrim::wire::sweep::SweepRequest {
        base: serde_json::to_value(reference::analysis_request()).expect("serialisable"),
        candidates: Vec::new(),
        grid: axes
            .iter()
            .map(|(pointer, values)| sailtrim::wire::sweep::GridAxis {
                pointer: (*pointer).into(),
                values: values
                    .iter()
                    .copied()
                    .map(serde_json::Value::from)
                    .collect(),
            })
            .collect(),
        output: sailtrim::wire::sweep::SweepOutput::Summary,
        estimate: false,
    }
}

fn sweeps(c: &mut Criterion) {
    let settings = SweepSettings {
        limits: AnalysisLimits::default(),
        point_deadline_s: 60.0,
        budget: Budget::unlimited(),
        stop: None,
    };
    let along_cl = sweep_request(
        "/control/value",
        (0..1000)
            .map(|i| 0.05 + 0.9 * f64::from(i) / 999.0)
            .collect(),
    );
    let along_span = sweep_request(
        "/sail/geometry/parametric/wing/span_m",
        (0..100).map(|i| 7.0 + 0.01 * f64::from(i)).collect(),
    );
    // The grid of benches/sweeps/new-geometry-*.json, 10 × 10.
    let span_by_chord = grid_request(&[
        (
            "/sail/geometry/parametric/wing/span_m",
            (0..10).map(|i| 6.0 + 0.4 * f64::from(i)).collect(),
        ),
        (
            "/sail/geometry/parametric/wing/root_chord_m",
            (0..10).map(|k| 1.2 + 0.79 * f64::from(k) / 9.0).collect(),
        ),
    ]);
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for (name, request) in [
        ("cl_1000_points", &along_cl),
        ("span_100_points", &along_span),
        ("new_geometry_100_candidates", &span_by_chord),
    ] {
        for threads in [1, 2] {
            group.bench_function(format!("{name}_{threads}_threads"), |b| {
                b.iter(|| {
                    let plan = request.plan(10_000).expect("valid sweep");
                    let results = run_collect(plan, settings.clone(), threads, &|_| {});
                    assert!(results.iter().all(|r| r.error.is_none()));
                    black_box(results)
                })
            });
        }
    }
    group.finish();
}

criterion_group!(analysis, benches, sweeps);
criterion_main!(analysis);
