//! VLM benches at 160, 960 and 2 880 panels (rectangular AR 6 plate,
//! 20×8, 60×16, 120×24 cosine): assembly, LU factorization (the blocked LU
//! that checks a deadline between blocks, and faer's own recursive LU beside
//! it), and a full analysis (mesh, assembly, factorization, unit solutions,
//! loads with all derivatives), plus the per-condition cost once factored.
//! The plate is its own mirror image, so `full_analysis` solves it as two
//! halves; `full_analysis_whole` solves the same lattice whole, the cost of
//! a lattice without that symmetry.
//! Peers (AVL, OpenBLAS) are timed by `benches/peers/run_peers.py` at the
//! same sizes.

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::reference::rectangular_plate;
use sailtrim_physics::vlm::{Budget, Condition, Lu, VlmSystem, assemble_influence_matrix};

const SIZES: [(usize, usize); 3] = [(20, 8), (60, 16), (120, 24)];

fn condition() -> Condition {
    Condition {
        alpha_rad: 5f64.to_radians(),
        ..Condition::default()
    }
}

fn benches(c: &mut Criterion) {
    let limits = GeometryLimits::default();
    let mut group = c.benchmark_group("vlm");
    for (ns, nc) in SIZES {
        let n = ns * nc;
        let geometry = rectangular_plate(ns, nc);
        let lattice = Lattice::new(&geometry, &limits).expect("valid geometry");
        if n > 1000 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(20));
        } else {
            group.sample_size(20);
            group.measurement_time(Duration::from_secs(5));
        }
        group.bench_with_input(BenchmarkId::new("assembly", n), &lattice, |b, l| {
            b.iter(|| black_box(assemble_influence_matrix(l).expect("memory")))
        });
        let aic = assemble_influence_matrix(&lattice).expect("memory");
        // The copy of the matrix is set-up, not timed: the factorization works in place.
        group.bench_with_input(BenchmarkId::new("lu_factorization", n), &aic, |b, a| {
            b.iter_batched(
                || a.try_clone().expect("memory"),
                |m| black_box(Lu::factor(m).expect("regular")),
                BatchSize::LargeInput,
            )
        });
        group.bench_with_input(
            BenchmarkId::new("lu_factorization_faer", n),
            &aic,
            |b, a| {
                b.iter_batched(
                    || a.try_clone().expect("memory"),
                    |m| black_box(Lu::factor_unblocked(m).expect("regular")),
                    BatchSize::LargeInput,
                )
            },
        );
        group.bench_with_input(BenchmarkId::new("full_analysis", n), &geometry, |b, g| {
            b.iter(|| {
                let lattice = Lattice::new(g, &limits).expect("valid geometry");
                let system = VlmSystem::new(lattice, 0.0).expect("regular system");
                black_box(
                    system
                        .evaluate_with_derivatives(&condition())
                        .expect("valid condition"),
                )
            })
        });
        group.bench_with_input(
            BenchmarkId::new("full_analysis_whole", n),
            &geometry,
            |b, g| {
                b.iter(|| {
                    let lattice = Lattice::new(g, &limits).expect("valid geometry");
                    let (system, _) = VlmSystem::build_whole(lattice, 0.0, &Budget::unlimited())
                        .expect("regular system");
                    black_box(
                        system
                            .evaluate_with_derivatives(&condition())
                            .expect("valid condition"),
                    )
                })
            },
        );
        let system = VlmSystem::new(lattice, 0.0).expect("regular system");
        group.bench_with_input(
            BenchmarkId::new("condition_with_derivatives", n),
            &system,
            |b, s| {
                b.iter(|| {
                    black_box(
                        s.evaluate_with_derivatives(&condition())
                            .expect("valid condition"),
                    )
                })
            },
        );
    }
    group.finish();
}

criterion_group!(vlm, benches);
criterion_main!(vlm);
