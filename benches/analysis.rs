//! The full analysis of the reference design against the VLM alone on the
//! same 608-panel mesh, both through the wire layer as a request takes them:
//! validation, meshing, factorization, then the equilibrium (Newton,
//! stability, the response's derivatives) or the VLM's loads and derivatives;
//! and the full analysis with a tether that has mass and drag.
//!
//! Sweeps (issue 5), in-process on one and on two threads: 1000 points along
//! the lift coefficient (one shared factorization, continuation from each
//! neighbour) and 100 points along the wing span (a new lattice at every
//! point, so each costs a full analysis). Points per second are the
//! sweep's size over the reported time.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use sailtrim::reference;
use sailtrim::run;
use sailtrim::sweep::{SweepSettings, run_collect};
use sailtrim::wire::convert::AnalysisLimits;
use sailtrim::wire::response::AnalysisResponse;
use sailtrim_physics::analysis::analyze;

fn benches(c: &mut Criterion) {
    let limits = AnalysisLimits::default();
    let analysis_request = reference::analysis_request();
    let vlm_request = reference::vlm_request();
    let mut group = c.benchmark_group("reference_design");
    group.sample_size(30);
    group.bench_function("vlm_only", |b| {
        b.iter(|| black_box(run::aero(&vlm_request, &limits.geometry, None).expect("solves")))
    });
    group.bench_function("full_analysis", |b| {
        b.iter(|| black_box(run::analysis(&analysis_request, &limits, None).expect("converges")))
    });
    // The same design on a 1.5 mm line of 1.5 g/m (issue 6): one RK4 march per residual.
    let mut with_line = analysis_request.clone();
    with_line.tether.linear_density_kg_m = 0.0015;
    with_line.tether.diameter_m = 0.0015;
    group.bench_function("full_analysis_with_tether_mass_and_drag", |b| {
        b.iter(|| black_box(run::analysis(&with_line, &limits, None).expect("converges")))
    });
    let converted = analysis_request.to_problem(&limits).expect("valid request");
    group.bench_function("equilibrium_after_factorization", |b| {
        b.iter(|| {
            let a = analyze(&converted.problem, &converted.options).expect("converges");
            black_box(AnalysisResponse::from(&a))
        })
    });
    group.finish();
}

fn sweep_request(pointer: &str, values: Vec<f64>) -> sailtrim::wire::sweep::SweepRequest {
    sailtrim::wire::sweep::SweepRequest {
        base: serde_json::to_value(reference::analysis_request()).expect("serialisable"),
        candidates: Vec::new(),
        grid: vec![sailtrim::wire::sweep::GridAxis {
            pointer: pointer.into(),
            values: values.into_iter().map(serde_json::Value::from).collect(),
        }],
        output: sailtrim::wire::sweep::SweepOutput::Summary,
        estimate: false,
    }
}

fn sweeps(c: &mut Criterion) {
    let settings = SweepSettings {
        limits: AnalysisLimits::default(),
        point_deadline_s: 60.0,
        deadline: None,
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
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for (name, request) in [
        ("cl_1000_points", &along_cl),
        ("span_100_points", &along_span),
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
