//! The cost of the modes against a plain analysis of the reference design
//! (physics.md §10, 50 kg sail, 12 × 40 wing + 8 × 16 tail lattice):
//! - `plain_analysis`: mesh, factor, solve the equilibrium, static stability;
//! - `analysis_with_modes`: the same plus the modes (state matrix and
//!   eigenproblem) with the planform-estimated inertia;
//! - `modes_only`: the modes alone, from a converged equilibrium;
//! - `simulate_60s`: 60 s of the nonlinear simulation at 0.02 s steps.
//!
//! Issue 13 asks for `analysis_with_modes / plain_analysis ≤ 1.5`; the
//! ratio is measured within one run (the machine is shared).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

use sailtrim_physics::dynamics::{
    self, DynamicsOptions, InertiaInput, Perturbation, SimulationInput,
};
use sailtrim_physics::equilibrium::{ControlMode, SolverOptions, stability};
use sailtrim_physics::reference;

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("dynamics");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(10));
    let options = DynamicsOptions::default();
    group.bench_function("plain_analysis", |b| {
        b.iter(|| {
            let p = reference::problem(ControlMode::LiftCoefficient(0.8))
                .expect("the reference design");
            let eq = p.solve(&SolverOptions::default()).expect("trim");
            black_box(stability::analyze(&p, &eq).expect("stability"))
        })
    });
    group.bench_function("analysis_with_modes", |b| {
        b.iter(|| {
            let p = reference::problem(ControlMode::LiftCoefficient(0.8))
                .expect("the reference design");
            let eq = p.solve(&SolverOptions::default()).expect("trim");
            let st = stability::analyze(&p, &eq).expect("stability");
            let m = dynamics::modes(&p, &eq, &InertiaInput::Estimate, &options).expect("modes");
            black_box((st, m))
        })
    });
    let p = reference::problem(ControlMode::LiftCoefficient(0.8)).expect("the reference design");
    let eq = p.solve(&SolverOptions::default()).expect("trim");
    group.bench_function("modes_only", |b| {
        b.iter(|| {
            black_box(dynamics::modes(&p, &eq, &InertiaInput::Estimate, &options).expect("modes"))
        })
    });
    let d = dynamics::Dynamics::new(&p, &eq, &InertiaInput::Estimate, &options).expect("model");
    let input = SimulationInput {
        duration_s: 60.0,
        time_step_s: 0.02,
        output_interval_s: 0.5,
        perturbation: Perturbation::States(vec![("sail_rotation_span_y".into(), 0.01)]),
        ..SimulationInput::default()
    };
    group.bench_function("simulate_60s", |b| {
        b.iter(|| black_box(d.simulate(&input).expect("run")))
    });
    group.finish();
}

criterion_group!(dynamics_benches, benches);
criterion_main!(dynamics_benches);
