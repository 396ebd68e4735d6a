//! Where an analysis gets the factored lattice of a geometry: meshed and
//! factored for each request ([`BuildEach`]), or shared along a sweep
//! through a bounded cache ([`LatticeCache`]) so that every point of one
//! geometry uses one factorization.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, OnceLock};

use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Geometry, GeometryError, GeometryLimits};
use sailtrim_physics::vlm::{VlmError, VlmSystem};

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
    /// The lattice of `geometry` at Mach `mach`, meshed within `limits` and factored.
    fn system(
        &self,
        geometry: &Geometry,
        mach: f64,
        limits: &GeometryLimits,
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
        limits: &GeometryLimits,
    ) -> Result<Arc<VlmSystem>, BuildError> {
        build(geometry, mach, limits)
    }
}

/// Meshes `geometry` and factors its influence matrix.
pub fn build(
    geometry: &Geometry,
    mach: f64,
    limits: &GeometryLimits,
) -> Result<Arc<VlmSystem>, BuildError> {
    let lattice = Lattice::new(geometry, limits)?;
    Ok(Arc::new(VlmSystem::new(lattice, mach)?))
}

type Factored = Arc<OnceLock<Result<Arc<VlmSystem>, BuildError>>>;

/// What a cached system was built from.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    geometry: Geometry,
    mach: f64,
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
        limits: &GeometryLimits,
    ) -> Result<Arc<VlmSystem>, BuildError> {
        let key = Key {
            geometry: geometry.clone(),
            mach,
            max_panels: limits.max_panels,
        };
        let cell = {
            let Ok(mut entries) = self.entries.lock() else {
                return build(geometry, mach, limits);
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
        cell.get_or_init(|| build(geometry, mach, limits)).clone()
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
        g.to_geometry("").expect("valid").geometry
    }

    #[test]
    fn one_geometry_is_factored_once_and_the_cache_stays_bounded() {
        let cache = LatticeCache::new(2);
        let limits = GeometryLimits::default();
        let a = cache.system(&wing(8.0), 0.0, &limits).expect("valid");
        let again = cache.system(&wing(8.0), 0.0, &limits).expect("valid");
        assert!(
            Arc::ptr_eq(&a, &again),
            "the same geometry shares one factorization"
        );
        let other_mach = cache.system(&wing(8.0), 0.3, &limits).expect("valid");
        assert!(
            !Arc::ptr_eq(&a, &other_mach),
            "another Mach number is another system"
        );
        let _ = cache.system(&wing(7.0), 0.0, &limits).expect("valid");
        assert_eq!(cache.len(), 2);
        let evicted = cache.system(&wing(8.0), 0.0, &limits).expect("valid");
        assert!(!Arc::ptr_eq(&a, &evicted), "the oldest entry was dropped");
    }
}
