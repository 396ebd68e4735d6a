//! VLM benches at 160, 960 and 2 880 panels (rectangular AR 6 plate,
//! 20×8, 60×16, 120×24 cosine): assembly, LU factorization (the blocked LU
//! that checks a deadline between blocks, and faer's own recursive LU beside
//! it), and a full analysis (mesh, assembly, factorization, unit solutions,
//! loads with all derivatives), plus the per-condition cost once factored.
//! Peers (AVL, OpenBLAS) are timed by `benches/peers/run_peers.py` at the
//! same sizes.

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{
    Camber, Geometry, GeometryLimits, Reference, Section, Spacing, Surface,
};
use sailtrim_physics::vlm::{Condition, Lu, VlmSystem, assemble_influence_matrix};

fn rectangle(span_panels: usize, chord_panels: usize) -> Geometry {
    let section = |y: f64| Section {
        leading_edge_m: Vec3::new(0.0, y, 0.0),
        chord_m: 1.0,
        twist_rad: 0.0,
        camber: Camber::FlatPlate,
        controls: vec![],
        options: Default::default(),
    };
    Geometry {
        surfaces: vec![Surface {
            name: "wing".into(),
            sections: vec![section(-3.0), section(3.0)],
            chordwise_panels: chord_panels,
            chordwise_spacing: Spacing::Cosine,
            spanwise_panels: span_panels,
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
    }
}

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
        let geometry = rectangle(ns, nc);
        let lattice = Lattice::new(&geometry, &limits).expect("valid geometry");
        if n > 1000 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(20));
        } else {
            group.sample_size(20);
            group.measurement_time(Duration::from_secs(5));
        }
        group.bench_with_input(BenchmarkId::new("assembly", n), &lattice, |b, l| {
            b.iter(|| black_box(assemble_influence_matrix(l)))
        });
        let aic = assemble_influence_matrix(&lattice);
        // The copy of the matrix is set-up, not timed: the factorization works in place.
        group.bench_with_input(BenchmarkId::new("lu_factorization", n), &aic, |b, a| {
            b.iter_batched(
                || a.clone(),
                |m| black_box(Lu::factor(m).expect("regular")),
                BatchSize::LargeInput,
            )
        });
        group.bench_with_input(
            BenchmarkId::new("lu_factorization_faer", n),
            &aic,
            |b, a| {
                b.iter_batched(
                    || a.clone(),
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
