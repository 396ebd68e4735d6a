//! Running a sweep. The points are cut into contiguous segments that run in
//! parallel on whatever threads the caller lends — the service's solver pool
//! or the command line's scoped threads — one point per [`SweepJob::step`].
//! Within a segment, a point that differs from the previous one only in the
//! control value starts its solver from the previous state (continuation);
//! every point of one geometry shares one factored lattice.
//!
//! Results go to a sink as they finish, so the service can stream them; the
//! sink saying "stop" (the client went away) cancels what is left.

use std::collections::VecDeque;
use std::ops::Range;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

use sailtrim_physics::equilibrium::State;
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::VlmSystem;

use crate::wire::InputError;
use crate::wire::analysis::{AnalysisLimits, SystemSource, analyze_from, build_system};
use crate::wire::estimate;
use crate::wire::geometry::GeometryDto;
use crate::wire::sweep::{PointErrorDto, PointSummaryDto, SweepOutput, SweepPlan, SweepResultDto};

/// How a sweep runs.
#[derive(Debug, Clone)]
pub struct SweepSettings {
    pub limits: AnalysisLimits,
    /// Longest one point may take, s.
    pub point_deadline_s: f64,
    /// Points not started by then are reported as past the deadline.
    pub deadline: Option<Instant>,
    /// Once set (the service is shutting down), points not started are
    /// reported as refused, so that a long sweep does not hold up the drain.
    pub stop: Option<Arc<AtomicBool>>,
}

/// Where results go; `false` means nobody is listening any more.
pub type Sink = Box<dyn Fn(SweepResultDto) -> bool + Send + Sync>;

/// A sweep in progress, shared by the threads that run it.
pub struct SweepJob {
    plan: SweepPlan,
    settings: SweepSettings,
    segments: Mutex<VecDeque<Range<usize>>>,
    segment_count: usize,
    cache: LatticeCache,
    cancelled: AtomicBool,
    sink: Sink,
}

/// One thread's place in the sweep: its segment and the state to continue from.
#[derive(Debug, Default)]
pub struct Slot {
    segment: Range<usize>,
    previous: Option<(usize, State)>,
}

impl SweepJob {
    /// Cuts the points into segments; `parallelism` sizes the lattice cache.
    pub fn new(
        plan: SweepPlan,
        settings: SweepSettings,
        parallelism: usize,
        sink: Sink,
    ) -> SweepJob {
        // Segments of a fixed length, cut where a row along the control
        // ends, so that which points continue from a neighbour (and so the
        // last digits of every answer) does not depend on the thread count.
        let mut segments: VecDeque<Range<usize>> = VecDeque::new();
        for i in 0..plan.points.len() {
            match segments.back_mut() {
                Some(r) if r.len() < SEGMENT && only_control_differs(&plan, i - 1, i) => r.end += 1,
                _ => segments.push_back(i..i + 1),
            }
        }
        SweepJob {
            segment_count: segments.len(),
            segments: Mutex::new(segments),
            cache: LatticeCache::new(2 * parallelism.max(1) + 2),
            plan,
            settings,
            cancelled: AtomicBool::new(false),
            sink,
        }
    }

    pub fn points(&self) -> usize {
        self.plan.points.len()
    }

    /// Segments to share out: more threads than this would idle.
    pub fn segments(&self) -> usize {
        self.segment_count
    }

    /// Stops handing out points.
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::SeqCst);
    }

    /// Runs the slot's next point; `false` when there is nothing left to do.
    pub fn step(&self, slot: &mut Slot) -> bool {
        if self.cancelled.load(Ordering::SeqCst) {
            return false;
        }
        if slot.segment.is_empty() {
            let next = match self.segments.lock() {
                Ok(mut q) => q.pop_front(),
                Err(_) => None,
            };
            match next {
                Some(r) => {
                    slot.segment = r;
                    slot.previous = None;
                }
                None => return false,
            }
        }
        let i = slot.segment.start;
        slot.segment.start += 1;
        let result = match catch_unwind(AssertUnwindSafe(|| self.run_point(i, &mut slot.previous)))
        {
            Ok(r) => r,
            Err(_) => {
                tracing::error!(point = i, "a sweep point panicked");
                slot.previous = None;
                self.entry(
                    i,
                    Err(PointErrorDto {
                        kind: "/problems/internal".into(),
                        title: "Internal error".into(),
                        detail:
                            "the analysis of this point failed; the cause is in the service's log"
                                .into(),
                        errors: Vec::new(),
                        diagnostics: None,
                    }),
                )
            }
        };
        if !(self.sink)(result) {
            self.cancel();
            return false;
        }
        true
    }

    fn entry(
        &self,
        i: usize,
        outcome: Result<
            (
                Option<crate::wire::analysis::AnalysisResponse>,
                Option<estimate::EstimateResponse>,
            ),
            PointErrorDto,
        >,
    ) -> SweepResultDto {
        let point = &self.plan.points[i];
        let mut r = SweepResultDto {
            index: point.index,
            candidate: self.plan.label(point),
            coordinates: point.coordinates.clone(),
            result: None,
            summary: None,
            estimate: None,
            error: None,
        };
        match outcome {
            Ok((analysis, estimate)) => {
                r.estimate = estimate;
                match (self.plan.output, analysis) {
                    (SweepOutput::Full, Some(a)) => r.result = Some(a),
                    (SweepOutput::Summary, Some(a)) => r.summary = Some(PointSummaryDto::of(&a)),
                    (_, None) => {}
                }
            }
            Err(e) => r.error = Some(e),
        }
        r
    }

    fn run_point(&self, i: usize, previous: &mut Option<(usize, State)>) -> SweepResultDto {
        let now = Instant::now();
        if self.settings.deadline.is_some_and(|d| now >= d) {
            return self.entry(i, Err(PointErrorDto::deadline()));
        }
        if self
            .settings
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::SeqCst))
        {
            return self.entry(i, Err(PointErrorDto::shutting_down()));
        }
        let point = &self.plan.points[i];
        let request = match self.plan.request(point) {
            Ok(r) => r,
            Err(e) => return self.entry(i, Err(PointErrorDto::from_input(e))),
        };
        let limits = &self.settings.limits;
        let mut problem = match request.to_problem_with(limits, &self.cache) {
            Ok(p) => p,
            Err(e) => return self.entry(i, Err(PointErrorDto::from_input(e))),
        };
        // The closed forms have no answer for some states the full model
        // reaches (e.g. a roll past the 45° optimum); the point then has none.
        let estimate = if self.plan.estimate {
            estimate::closed_forms(&problem.problem).ok()
        } else {
            None
        };
        let mut deadline = now + Duration::from_secs_f64(self.settings.point_deadline_s);
        if let Some(d) = self.settings.deadline {
            deadline = deadline.min(d);
        }
        problem.options.deadline = Some(deadline);
        // Continue from the previous point only along the control: another
        // design is a different problem, and a cold start is more reliable.
        let warm = previous
            .as_ref()
            .filter(|(j, _)| only_control_differs(&self.plan, *j, i))
            .map(|(_, s)| s);
        match analyze_from(&problem, warm) {
            Ok((analysis, state)) => {
                *previous = Some((i, state));
                self.entry(i, Ok((Some(analysis), estimate)))
            }
            Err(e) => {
                *previous = None;
                self.entry(i, Err(PointErrorDto::from_analysis(e)))
            }
        }
    }
}

/// Points per segment: long enough to continue along the control, short
/// enough to share a 1-D sweep between threads.
const SEGMENT: usize = 25;

/// Whether point `b` differs from point `a` only in the control value.
fn only_control_differs(plan: &SweepPlan, a: usize, b: usize) -> bool {
    let (pa, pb) = (&plan.points[a], &plan.points[b]);
    pa.candidate == pb.candidate
        && pa.coordinates.len() == pb.coordinates.len()
        && pa
            .coordinates
            .iter()
            .all(|(k, v)| k == "/control/value" || pb.coordinates.get(k) == Some(v))
}

/// Runs a whole sweep on `threads` scoped threads of this process (the
/// command line; the service uses its pool instead).
pub fn run_local(job: &SweepJob, threads: usize) {
    let threads = threads.clamp(1, job.segments().max(1));
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                let mut slot = Slot::default();
                while job.step(&mut slot) {}
            });
        }
    });
}

/// Runs a sweep here and returns its results in input order; `progress`
/// hears of each finished point.
pub fn run_collect(
    plan: SweepPlan,
    settings: SweepSettings,
    threads: usize,
    progress: &(dyn Fn(&SweepResultDto) + Sync),
) -> Vec<SweepResultDto> {
    let results = Mutex::new(Vec::with_capacity(plan.points.len()));
    run_collect_with(plan, settings, threads, &|r| {
        progress(&r);
        if let Ok(mut v) = results.lock() {
            v.push(r);
        }
    });
    let mut results = results.into_inner().unwrap_or_default();
    results.sort_by_key(|r| r.index);
    results
}

/// Runs a sweep here, handing each result to `each` on one thread as the
/// points finish (in any order).
pub fn run_collect_with(
    plan: SweepPlan,
    settings: SweepSettings,
    threads: usize,
    each: &(dyn Fn(SweepResultDto) + Sync),
) {
    std::thread::scope(|s| {
        let (tx, rx) = std::sync::mpsc::channel::<SweepResultDto>();
        let job = SweepJob::new(
            plan,
            settings,
            threads,
            Box::new(move |r| tx.send(r).is_ok()),
        );
        s.spawn(move || {
            for r in rx {
                each(r);
            }
        });
        run_local(&job, threads);
    });
}

type Factored = Arc<OnceLock<Result<Arc<VlmSystem>, InputError>>>;

/// The factored lattices of the geometries met most recently. Bounded in
/// count: a sweep over the geometry itself must not keep every system. (A
/// system keeps its unit solutions, not its LU: about 2 MB at 4000 panels.)
pub struct LatticeCache {
    entries: Mutex<VecDeque<(String, Factored)>>,
    capacity: usize,
}

impl LatticeCache {
    pub fn new(capacity: usize) -> LatticeCache {
        LatticeCache {
            entries: Mutex::new(VecDeque::new()),
            capacity: capacity.max(1),
        }
    }
}

impl SystemSource for LatticeCache {
    fn system(
        &self,
        geometry: &GeometryDto,
        mach: Option<f64>,
        limits: &GeometryLimits,
    ) -> Result<Arc<VlmSystem>, InputError> {
        let Ok(key) = serde_json::to_string(&(geometry, mach, limits.max_panels)) else {
            return build_system(geometry, mach, limits);
        };
        let cell = {
            let Ok(mut entries) = self.entries.lock() else {
                return build_system(geometry, mach, limits);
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
        cell.get_or_init(|| build_system(geometry, mach, limits))
            .clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wing(span_m: f64) -> GeometryDto {
        let mut g = crate::reference::sail_geometry();
        if let Some(p) = g.parametric.as_mut() {
            p.wing.span_m = span_m;
        }
        g
    }

    #[test]
    fn one_geometry_is_factored_once_and_the_cache_stays_bounded() {
        let cache = LatticeCache::new(2);
        let limits = GeometryLimits::default();
        let a = cache.system(&wing(8.0), None, &limits).expect("valid");
        let again = cache.system(&wing(8.0), None, &limits).expect("valid");
        assert!(
            Arc::ptr_eq(&a, &again),
            "the same geometry shares one factorization"
        );
        let other_mach = cache.system(&wing(8.0), Some(0.3), &limits).expect("valid");
        assert!(
            !Arc::ptr_eq(&a, &other_mach),
            "another Mach number is another system"
        );
        let _ = cache.system(&wing(7.0), None, &limits).expect("valid");
        assert_eq!(cache.entries.lock().map(|e| e.len()).unwrap_or(0), 2);
        let evicted = cache.system(&wing(8.0), None, &limits).expect("valid");
        assert!(!Arc::ptr_eq(&a, &evicted), "the oldest entry was dropped");
    }
}
