//! Sweeps in-process: the plan (order, coordinates, rejections by pointer),
//! the run (per-point errors as data, continuation giving the same answers
//! as single analyses, the shared lattice) and the CSV table.

use serde_json::{Value, json};

use sailtrim::run;
use sailtrim::sweep::{SweepSettings, run_collect};
use sailtrim::wire::InputError;
use sailtrim::wire::convert::AnalysisLimits;
use sailtrim::wire::from_json;
use sailtrim::wire::sweep::{SweepPlan, SweepRequest, SweepResult};
use sailtrim::wire::table::{Columns, Table};

fn base() -> Value {
    serde_json::to_value(sailtrim::reference::analysis_request()).expect("serialisable")
}

fn request(v: Value) -> SweepRequest {
    from_json(&v.to_string()).expect("a sweep request")
}

fn plan(v: Value) -> SweepPlan {
    request(v).plan(10_000).expect("a valid sweep")
}

fn settings() -> SweepSettings {
    SweepSettings {
        limits: AnalysisLimits::default(),
        point_deadline_s: 60.0,
        budget: sailtrim_physics::Budget::unlimited(),
        stop: None,
    }
}

fn run(v: Value, threads: usize) -> Vec<SweepResult> {
    run_collect(plan(v), settings(), threads, &|_| {})
}

fn pointers(e: InputError) -> Vec<String> {
    match e {
        InputError::Invalid(errors) => errors.into_iter().map(|e| e.pointer).collect(),
        InputError::Malformed(m) => panic!("malformed: {m}"),
    }
}

#[test]
fn grid_points_are_row_major_and_candidates_outermost() {
    let p = plan(json!({
        "base": base(),
        "candidates": [
            {"label": "light", "set": {"/sail/mass_kg": 10.0}},
            {"set": {"/sail/mass_kg": 50.0}}
        ],
        "grid": [
            {"pointer": "/tether/length_m", "values": [14000.0, 15000.0]},
            {"pointer": "/control/value", "values": [0.2, 0.4, 0.6]}
        ]
    }));
    assert_eq!(p.points.len(), 2 * 2 * 3);
    assert!(p.along_control);
    let coord = |i: usize, k: &str| p.points[i].coordinates[k].as_f64().expect("a number");
    // The last axis fastest, then the first, then the candidate.
    assert_eq!(coord(0, "/control/value"), 0.2);
    assert_eq!(coord(1, "/control/value"), 0.4);
    assert_eq!(coord(2, "/control/value"), 0.6);
    assert_eq!(coord(2, "/tether/length_m"), 14000.0);
    assert_eq!(coord(3, "/tether/length_m"), 15000.0);
    assert_eq!(coord(5, "/sail/mass_kg"), 10.0);
    assert_eq!(coord(6, "/sail/mass_kg"), 50.0);
    assert_eq!(coord(6, "/tether/length_m"), 14000.0);
    assert_eq!(p.label(&p.points[0]).as_deref(), Some("light"));
    assert_eq!(p.label(&p.points[11]).as_deref(), Some("1"));
    let r = p.request(&p.points[7]).expect("a request");
    assert_eq!(r.sail.mass_kg, 50.0);
    assert_eq!(r.tether.length_m, 14000.0);
    assert_eq!(r.control.value, Some(0.4));
}

#[test]
fn a_pointer_may_add_a_field_the_base_leaves_to_its_default() {
    let p = plan(json!({
        "base": base(),
        "grid": [{"pointer": "/tether/linear_density_kg_m", "values": [0.0, 0.001]}]
    }));
    let r = p.request(&p.points[1]).expect("a request");
    assert_eq!(r.tether.linear_density_kg_m, 0.001);
}

#[test]
fn bad_sweeps_are_rejected_with_the_pointer_of_the_offending_field() {
    let bad = |v: Value| pointers(request(v).plan(100).expect_err("rejected"));
    assert_eq!(
        bad(json!({"base": base(), "grid": [{"pointer": "/sail/nonsense/x", "values": [1]}]})),
        ["/grid/0/pointer"]
    );
    assert_eq!(
        bad(json!({"base": base(), "grid": [{"pointer": "sail/mass_kg", "values": [1]}]})),
        ["/grid/0/pointer"]
    );
    assert_eq!(
        bad(json!({"base": base(), "grid": [{"pointer": "/sail/mass_kg", "values": []}]})),
        ["/grid/0/values"]
    );
    assert_eq!(
        bad(json!({"base": base(), "grid": [
            {"pointer": "/sail/mass_kg", "values": [1]},
            {"pointer": "/sail/mass_kg", "values": [2]}
        ]})),
        ["/grid/1/pointer"]
    );
    assert_eq!(
        bad(json!({"base": base(),
            "candidates": [{"set": {"/sail/mass_kg": 1}}],
            "grid": [{"pointer": "/sail/mass_kg", "values": [2]}]})),
        ["/candidates/0/set/~1sail~1mass_kg"]
    );
    // Over the limit: 11 × 10 > 100.
    let values: Vec<f64> = (0..10).map(f64::from).collect();
    assert_eq!(
        bad(json!({"base": base(), "grid": [
            {"pointer": "/sail/mass_kg", "values": values},
            {"pointer": "/control/value", "values": [0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0,0.05]}
        ]})),
        [""]
    );
    // The base must be a request itself; its errors point into it.
    let mut b = base();
    b["sail"]["mass_kg"] = json!("heavy");
    assert_eq!(
        bad(json!({"base": b, "grid": [{"pointer": "/control/value", "values": [0.5]}]})),
        ["/base/sail/mass_kg"]
    );
}

#[test]
fn a_failed_point_is_an_error_entry_and_the_others_are_answered() {
    let results = run(
        json!({
            "base": base(),
            "grid": [{"pointer": "/control/value", "values": [0.6, 1.5, "high", 0.8]}],
            "output": "summary"
        }),
        2,
    );
    assert_eq!(results.len(), 4);
    assert_eq!(
        results.iter().map(|r| r.index).collect::<Vec<_>>(),
        [0, 1, 2, 3]
    );
    let ok = |i: usize| results[i].summary.as_ref().expect("a summary");
    assert!((ok(0).CL - 0.6).abs() < 1e-8 && (ok(3).CL - 0.8).abs() < 1e-8);
    let e1 = results[1].error.as_ref().expect("CL 1.5 is beyond CL_max");
    assert_eq!(e1.kind, "/problems/invalid-request");
    assert_eq!(e1.errors[0].pointer, "/control/value");
    let e2 = results[2].error.as_ref().expect("a string is not a CL");
    assert_eq!(e2.errors[0].pointer, "/control/value");
    assert_eq!(results[2].coordinates["/control/value"], json!("high"));
}

#[test]
fn continuation_along_the_control_gives_the_single_analyses() {
    let values: Vec<f64> = (0..12).map(|i| 0.1 + 0.08 * f64::from(i)).collect();
    let results = run(
        json!({"base": base(), "grid": [{"pointer": "/control/value", "values": values}]}),
        1,
    );
    let mut warm_evaluations = 0;
    let mut cold_evaluations = 0;
    for (r, cl) in results.iter().zip(&values) {
        let swept = r.result.as_ref().expect("every point solves");
        let mut single = sailtrim::reference::analysis_request();
        single.control.value = Some(*cl);
        let limits = AnalysisLimits::default();
        let (single, _) = run::analysis(
            &single,
            &run::Run::new(&limits, sailtrim_physics::Budget::unlimited()),
        )
        .expect("solves");
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        assert!(
            rel(
                swept.guidance.cross_wind_force_n,
                single.guidance.cross_wind_force_n
            ) < 1e-7,
            "CL {cl}: {} vs {}",
            swept.guidance.cross_wind_force_n,
            single.guidance.cross_wind_force_n
        );
        assert!(rel(swept.trim.alpha_deg, single.trim.alpha_deg) < 1e-7);
        assert!(rel(swept.drift.cross_wind_mps, single.drift.cross_wind_mps) < 1e-7);
        warm_evaluations += swept.solver.evaluations;
        cold_evaluations += single.solver.evaluations;
    }
    // One thread, one segment of 12: eleven points continue from their neighbour.
    assert!(
        warm_evaluations < cold_evaluations,
        "continuation costs {warm_evaluations} evaluations, cold starts {cold_evaluations}"
    );
}

#[test]
fn threads_change_the_speed_not_the_answers() {
    let v = json!({
        "base": base(),
        "grid": [
            {"pointer": "/sail/mass_kg", "values": [20.0, 50.0]},
            {"pointer": "/control/value", "values": [0.3, 0.5, 0.7, 0.9]}
        ],
        "output": "summary"
    });
    let one = run(v.clone(), 1);
    let two = run(v, 2);
    for (a, b) in one.iter().zip(&two) {
        let (a, b) = (
            a.summary.as_ref().expect("ok"),
            b.summary.as_ref().expect("ok"),
        );
        assert!((a.cross_wind_drift_mps - b.cross_wind_drift_mps).abs() < 1e-8);
        assert!((a.alpha_deg - b.alpha_deg).abs() < 1e-7);
    }
}

#[test]
fn the_table_has_a_column_per_coordinate_and_round_trips_through_csv() {
    let p = plan(json!({
        "base": base(),
        "candidates": [{"label": "A", "set": {"/sail/mass_kg": 30.0}}],
        "grid": [{"pointer": "/control/value", "values": [0.5, 2.0]}],
        "estimate": true
    }));
    let columns = Columns::of(&p);
    let results = run_collect(p, settings(), 2, &|_| {});
    let table = Table::new(&columns, &results);
    for c in [
        "index",
        "candidate",
        "/sail/mass_kg",
        "/control/value",
        "status",
        "cross_wind_drift_mps",
        "closed_form_max_drift_mps",
        "error_type",
    ] {
        assert!(
            table.column(c).is_some(),
            "no column {c}: {:?}",
            table.header
        );
    }
    let csv = table.to_csv().expect("CSV");
    let back = Table::from_csv(&csv).expect("parses");
    assert_eq!(back, table);
    let status = back.column("status").expect("status");
    assert_eq!(back.rows[0][status], "ok");
    assert_eq!(back.rows[1][status], "error");
    let drift = back.numbers("cross_wind_drift_mps").expect("drift");
    assert!(drift[0] > 0.0 && drift[1].is_nan());
    // The closed form bounds the full model from above (thesis ch. 3).
    let bound = back.numbers("closed_form_max_drift_mps").expect("bound");
    assert!(bound[0] >= drift[0], "{} < {}", bound[0], drift[0]);
}

#[test]
fn shards_are_contiguous_blocks_that_cover_the_sweep_once() {
    let values: Vec<f64> = (0..10).map(|i| 0.1 + 0.05 * f64::from(i)).collect();
    let r = request(json!({
        "base": base(),
        "grid": [
            {"pointer": "/sail/mass_kg", "values": [10.0, 20.0, 30.0]},
            {"pointer": "/control/value", "values": values}
        ]
    }));
    let mut all = Vec::new();
    for i in 0..7 {
        let p = r.plan_shard(100, Some((i, 7))).expect("a shard");
        let idx: Vec<usize> = p.points.iter().map(|p| p.index).collect();
        assert!(idx.windows(2).all(|w| w[1] == w[0] + 1), "{idx:?}");
        all.extend(idx);
    }
    assert_eq!(all, (0..30).collect::<Vec<_>>());
    // Sharded points are the same points.
    let whole = r.plan(100).expect("the sweep");
    let last = r.plan_shard(100, Some((6, 7))).expect("a shard");
    assert_eq!(last.points[0], whole.points[last.points[0].index]);
    // A shard index near usize::MAX does not overflow.
    let huge = r
        .plan_shard(100, Some((usize::MAX - 1, usize::MAX)))
        .expect("a shard");
    assert!(huge.points.len() <= 1);
    assert!(r.plan_shard(100, Some((7, 7))).is_err());
}

#[test]
fn a_sweep_sets_a_bounded_number_of_distinct_fields() {
    let candidates: Vec<Value> = (0..70)
        .map(|i| json!({"set": {format!("/sail/controls_deg/flap{i}"): 1.0}}))
        .collect();
    let e = request(json!({"base": base(), "candidates": candidates}))
        .plan(1000)
        .expect_err("too many fields");
    match e {
        InputError::Invalid(errors) => {
            assert!(
                errors
                    .iter()
                    .any(|e| e.message.contains("at most 64 distinct fields"))
            )
        }
        other => panic!("{other:?}"),
    }
}
