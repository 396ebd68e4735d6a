//! The full analysis of the reference design against the VLM alone on the
//! same 608-panel mesh, both through the wire layer as a request takes them:
//! validation, meshing, factorization, then the equilibrium (Newton,
//! stability, the response's derivatives) or the VLM's loads and derivatives.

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
    let problem = analysis_request.to_problem(&limits).expect("valid request");
    group.bench_function("equilibrium_after_factorization", |b| {
        b.iter(|| black_box(analyze(&problem).expect("converges")))
    });
    group.finish();
}

criterion_group!(analysis, benches);
criterion_main!(analysis);
