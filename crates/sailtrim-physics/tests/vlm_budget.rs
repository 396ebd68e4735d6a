//! The deadline contract of building a VLM system (issue 11, item 5): a
//! lattice whose assembly and factorization take seconds, given half a
//! second, gives up with `VlmError::Stopped(Stopped::DeadlineExceeded)` at about half a second,
//! because the budget is checked during the assembly and between the blocks
//! of the LU. These tests bound a wall time because that bound is the
//! contract, not a speed claim; the margins are generous for a shared machine.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use sailtrim_physics::Stopped;
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::reference::rectangular_plate;
use sailtrim_physics::vlm::{Budget, VlmError, VlmSystem};

/// A rectangular AR 6 wing of 200 × 20 = 4 000 panels (the service's limit).
fn lattice_4000() -> Lattice {
    let geometry = rectangular_plate(200, 20);
    let limits = GeometryLimits { max_panels: 4000 };
    let lattice = Lattice::new(&geometry, &limits).expect("a valid wing");
    assert_eq!(lattice.panel_count(), 4000);
    lattice
}

#[test]
fn a_4000_panel_system_given_half_a_second_gives_up_at_about_half_a_second() {
    let lattice = lattice_4000();
    let started = Instant::now();
    let result = VlmSystem::new_with(
        lattice,
        0.0,
        &Budget::until(started + Duration::from_millis(500)),
    );
    let elapsed = started.elapsed().as_secs_f64();
    // The assembly and LU of 4 000 panels are ⅔·4000³ ≈ 4.3e10 flop and 1.6e7
    // kernels: seconds on the 2-core development machine. A machine fast
    // enough to finish inside the deadline may answer; nothing may answer late.
    match result {
        Err(e) => assert_eq!(e, VlmError::Stopped(Stopped::DeadlineExceeded)),
        Ok(_) => assert!(elapsed < 0.5, "answered after the deadline, at {elapsed} s"),
    }
    assert!(elapsed < 1.5, "gave up only after {elapsed} s");
}

#[test]
fn a_deadline_already_past_stops_before_any_work() {
    let started = Instant::now();
    let result = VlmSystem::new_with(lattice_4000(), 0.0, &Budget::until(started));
    assert_eq!(
        result.err(),
        Some(VlmError::Stopped(Stopped::DeadlineExceeded))
    );
}

#[test]
fn a_cancellation_from_another_thread_stops_a_4000_panel_system() {
    let lattice = lattice_4000();
    let flag = Arc::new(AtomicBool::new(false));
    let budget = Budget::unlimited().cancelled_by(Arc::clone(&flag));
    let started = Instant::now();
    let result = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(Duration::from_millis(200));
            flag.store(true, Ordering::Relaxed);
        });
        VlmSystem::new_with(lattice, 0.0, &budget)
    });
    let elapsed = started.elapsed().as_secs_f64();
    match result {
        Err(e) => assert_eq!(e, VlmError::Stopped(Stopped::Cancelled)),
        Ok(_) => assert!(
            elapsed < 0.2,
            "finished after the cancellation, at {elapsed} s"
        ),
    }
    assert!(elapsed < 1.2, "stopped only after {elapsed} s");
}
