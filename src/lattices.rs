//! Where an analysis gets the factored lattice of a geometry: meshed and
//! factored for each request ([`BuildEach`]), or shared along a sweep
//! through a bounded cache ([`LatticeCache`]) so that every point of one
//! geometry uses one factorization. Every build runs within a [`Budget`]
//! (the request's deadline, a sweep's cancellation): the kernels and the
//! factorization are most of a large lattice's time, and a blocking build
//! cannot be stopped from outside.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, OnceLock};

use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Geometry, GeometryError, GeometryLimits};
use sailtrim_physics::vlm::{Budget, VlmError, VlmSystem};

/// Why a geometry has no factored lattice.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BuildError {
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Vlm(#[from] VlmError),
}

/// A source of factored lattices.
pub trait SystemSource {
    /// The lattice of `geometry` at Mach `mach`, its loads with or without
    /// the trailing-leg forces (AVL's `LTRFORCE`), meshed within `limits`
    /// and factored within `budget`.
    fn system(
        &self,
        geometry: &Geometry,
        mach: f64,
        trailing_leg_forces: bool,
        limits: &GeometryLimits,
        budget: &Budget,
    ) -> Result<Arc<VlmSystem>, BuildError>;
}

/// Meshes and factors every time.
#[derive(Debug, Clone, Copy, Default)]
pub struct BuildEach;

impl SystemSource for BuildEach {
    fn system(
        &self,
        geometry: &Geometry,
        mach: f64,
        trailing_leg_forces: bool,
        limits: &GeometryLimits,
        budget: &Budget,
    ) -> Result<Arc<VlmSystem>, BuildError> {
        build(geometry, mach, trailing_leg_forces, limits, budget)
    }
}

/// Meshes `geometry` and factors its influence matrix within `budget`.
pub fn build(
    geometry: &Geometry,
    mach: f64,
    trailing_leg_forces: bool,
    limits: &GeometryLimits,
    budget: &Budget,
) -> Result<Arc<VlmSystem>, BuildError> {
    budget.check().map_err(VlmError::from)?;
    let lattice = Lattice::new(geometry, limits)?;
    let system = VlmSystem::new_with(lattice, mach, budget)?;
    Ok(Arc::new(
        system.with_trailing_leg_forces(trailing_leg_forces),
    ))
}

type Factored = Arc<OnceLock<Result<Arc<VlmSystem>, BuildError>>>;

/// What a cached system was built from.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    geometry: Geometry,
    mach: f64,
    trailing_leg_forces: bool,
    max_panels: usize,
}

/// The factored lattices of the geometries met most recently. Bounded in
/// count: a sweep over the geometry itself must not keep every system. (A
/// system keeps its unit solutions, not its LU: about 2 MB at 4000 panels.)
pub struct LatticeCache {
    entries: Mutex<VecDeque<(Key, Factored)>>,
    capacity: usize,
}

impl LatticeCache {
    pub fn new(capacity: usize) -> LatticeCache {
        LatticeCache {
            entries: Mutex::new(VecDeque::new()),
            capacity: capacity.max(1),
        }
    }

    #[cfg(test)]
    fn len(&self) -> usize {
        self.entries.lock().map(|e| e.len()).unwrap_or(0)
    }
}

impl SystemSource for LatticeCache {
    fn system(
        &self,
        geometry: &Geometry,
        mach: f64,
        trailing_leg_forces: bool,
        limits: &GeometryLimits,
        budget: &Budget,
    ) -> Result<Arc<VlmSystem>, BuildError> {
        let key = Key {
            geometry: geometry.clone(),
            mach,
            trailing_leg_forces,
            max_panels: limits.max_panels,
        };
        let cell = {
            let Ok(mut entries) = self.entries.lock() else {
                return build(geometry, mach, trailing_leg_forces, limits, budget);
            };
            match entries.iter().position(|(k, _)| *k == key) {
                Some(i) => Arc::clone(&entries[i].1),
                None => {
                    let cell: Factored = Arc::new(OnceLock::new());
                    if entries.len() >= self.capacity {
                        entries.pop_front();
                    }
                    entries.push_back((key, Arc::clone(&cell)));
                    cell
                }
            }
        };
        // Threads that need the same geometry wait for one factorization.
        let result = cell
            .get_or_init(|| build(geometry, mach, trailing_leg_forces, limits, budget))
            .clone();
        // A build stopped by one point's budget says nothing about the
        // geometry: forget it, so that the next point builds it again.
        if matches!(result, Err(BuildError::Vlm(VlmError::Stopped(_))))
            && let Ok(mut entries) = self.entries.lock()
        {
            entries.retain(|(_, c)| !Arc::ptr_eq(c, &cell));
        }
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wing(span_m: f64) -> Geometry {
        let mut g = crate::reference::sail_geometry();
        if let Some(p) = g.parametric.as_mut() {
            p.wing.span_m = span_m;
        }
        g.to_geometry("", &GeometryLimits::default())
            .expect("valid")
            .geometry
    }

    #[test]
    fn one_geometry_is_factored_once_and_the_cache_stays_bounded() {
        let cache = LatticeCache::new(2);
        let limits = GeometryLimits::default();
        let any = Budget::unlimited();
        let a = cache
            .system(&wing(8.0), 0.0, false, &limits, &any)
            .expect("valid");
        let again = cache
            .system(&wing(8.0), 0.0, false, &limits, &any)
            .expect("valid");
        assert!(
            Arc::ptr_eq(&a, &again),
            "the same geometry shares one factorization"
        );
        let other_mach = cache
            .system(&wing(8.0), 0.3, false, &limits, &any)
            .expect("valid");
        assert!(
            !Arc::ptr_eq(&a, &other_mach),
            "another Mach number is another system"
        );
        let legs = cache
            .system(&wing(8.0), 0.0, true, &limits, &any)
            .expect("valid");
        assert!(
            !Arc::ptr_eq(&a, &legs) && legs.trailing_leg_forces() && !a.trailing_leg_forces(),
            "the trailing-leg switch is another system"
        );
        let _ = cache
            .system(&wing(7.0), 0.0, false, &limits, &any)
            .expect("valid");
        assert_eq!(cache.len(), 2);
        let evicted = cache
            .system(&wing(8.0), 0.0, false, &limits, &any)
            .expect("valid");
        assert!(!Arc::ptr_eq(&a, &evicted), "the oldest entry was dropped");
    }

    #[test]
    fn a_build_stopped_by_its_budget_is_not_kept() {
        let cache = LatticeCache::new(4);
        let limits = GeometryLimits::default();
        let spent = Budget::until(std::time::Instant::now());
        let stopped = cache.system(&wing(8.0), 0.0, false, &limits, &spent);
        assert_eq!(
            stopped.err(),
            Some(BuildError::Vlm(VlmError::Stopped(
                sailtrim_physics::Stopped::DeadlineExceeded
            )))
        );
        assert_eq!(cache.len(), 0, "the stopped build was forgotten");
        let built = cache.system(&wing(8.0), 0.0, false, &limits, &Budget::unlimited());
        assert!(built.is_ok(), "with time, the same geometry builds");
        let flag = Arc::new(std::sync::atomic::AtomicBool::new(true));
        let cancelled = cache.system(
            &wing(7.0),
            0.0,
            false,
            &limits,
            &Budget::unlimited().cancelled_by(flag),
        );
        assert_eq!(
            cancelled.err(),
            Some(BuildError::Vlm(VlmError::Stopped(
                sailtrim_physics::Stopped::Cancelled
            )))
        );
        assert_eq!(cache.len(), 1);
    }
}
