//! The full analysis of the reference design against the VLM alone on the
//! same 608-panel mesh, both through the wire layer as a request takes them:
//! validation, meshing, factorization, then the equilibrium (Newton,
//! stability, the response's derivatives) or the VLM's loads and derivatives;
//! and the full analysis with a tether that has mass and drag.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use sailtrim::reference;
use sailtrim::wire::analysis::{AnalysisLimits, analyze};
use sailtrim::wire::vlm;

fn benches(c: &mut Criterion) {
    let limits = AnalysisLimits::default();
    let analysis_request = reference::analysis_request();
    let vlm_request = reference::vlm_request();
    let mut group = c.benchmark_group("reference_design");
    group.sample_size(30);
    group.bench_function("vlm_only", |b| {
        b.iter(|| {
            let problem = vlm_request
                .to_problem(&limits.geometry)
                .expect("valid request");
            black_box(vlm::analyze(&problem, &vlm_request).expect("solves"))
        })
    });
    group.bench_function("full_analysis", |b| {
        b.iter(|| {
            let problem = analysis_request.to_problem(&limits).expect("valid request");
            black_box(analyze(&problem).expect("converges"))
        })
    });
    // The same design on a 1.5 mm line of 1.5 g/m (issue 6): one RK4 march per residual.
    let mut with_line = analysis_request.clone();
    with_line.tether.linear_density_kg_m = 0.0015;
    with_line.tether.diameter_m = 0.0015;
    group.bench_function("full_analysis_with_tether_mass_and_drag", |b| {
        b.iter(|| {
            let problem = with_line.to_problem(&limits).expect("valid request");
            black_box(analyze(&problem).expect("converges"))
        })
    });
    let problem = analysis_request.to_problem(&limits).expect("valid request");
    group.bench_function("equilibrium_after_factorization", |b| {
        b.iter(|| black_box(analyze(&problem).expect("converges")))
    });
    group.finish();
}

criterion_group!(analysis, benches);
criterion_main!(analysis);
