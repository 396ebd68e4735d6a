//! Running a sweep. The points are cut into contiguous segments that run in
//! parallel on whatever threads the caller lends — the service's solver pool
//! or the command line's scoped threads — one point per [`SweepJob::step`].
//! Within a segment, a point that differs from the previous one only in the
//! control value starts its solver from the previous state (continuation);
//! every point of one geometry shares one factored lattice.
//!
//! Results go to a sink as they finish, so the service can stream them; the
//! sink saying "stop" (the client went away) cancels what is left, including
//! a lattice build in progress.

use std::collections::VecDeque;
use std::ops::Range;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use sailtrim_physics::analysis::Analysis;
use sailtrim_physics::equilibrium::State;
use sailtrim_physics::vlm::Budget;

use crate::lattices::LatticeCache;
use crate::run::{self, Run};
use crate::wire::convert::AnalysisLimits;
use crate::wire::diagnostics::{Failure, ProblemType};
use crate::wire::response::{AnalysisResponse, closed_form};
use crate::wire::sweep::{PointSummary, SweepOutput, SweepPlan, SweepResult};

/// How a sweep runs.
#[derive(Debug, Clone)]
pub struct SweepSettings {
    pub limits: AnalysisLimits,
    /// Longest one point may take, s.
    pub point_deadline_s: f64,
    /// The whole sweep's budget: points not started once it is spent are
    /// reported as past the deadline, and no point runs past its end.
    pub budget: Budget,
    /// Once set (the service is shutting down), points not started are
    /// reported as refused, so that a long sweep does not hold up the drain.
    pub stop: Option<Arc<AtomicBool>>,
}

/// Where results go; `false` means nobody is listening any more.
pub type Sink = Box<dyn Fn(SweepResult) -> bool + Send + Sync>;

/// A sweep in progress, shared by the threads that run it.
pub struct SweepJob {
    plan: SweepPlan,
    settings: SweepSettings,
    segments: Mutex<VecDeque<Range<usize>>>,
    segment_count: usize,
    cache: LatticeCache,
    /// Shared with every lattice build's [`Budget`].
    cancelled: Arc<AtomicBool>,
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
            cancelled: Arc::new(AtomicBool::new(false)),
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
                    Err(Failure::new(
                        ProblemType::Internal,
                        "the analysis of this point failed; the cause is in the service's log",
                    )),
                )
            }
        };
        if !(self.sink)(result) {
            self.cancel();
            return false;
        }
        true
    }

    /// The sweep's entry for point `i`. Every entry passes the same
    /// non-finite guard as a single answer: a number that is not one makes
    /// the point a failure, never a `null`.
    fn entry(
        &self,
        i: usize,
        outcome: Result<(AnalysisResponse, Analysis), Failure>,
    ) -> SweepResult {
        let point = &self.plan.points[i];
        let mut r = SweepResult {
            index: point.index,
            candidate: self.plan.label(point),
            coordinates: point.coordinates.clone(),
            result: None,
            summary: None,
            estimate: None,
            error: None,
        };
        let outcome = outcome.and_then(|(response, analysis)| {
            // The closed forms have no answer for some states the full
            // model reaches (e.g. a roll past the 45° optimum); the point
            // then has none.
            let estimate = closed_form(&analysis).map(run::checked).transpose()?;
            Ok((response, estimate))
        });
        match outcome {
            Ok((response, estimate)) => {
                r.estimate = estimate;
                match self.plan.output {
                    SweepOutput::Full => r.result = Some(response),
                    SweepOutput::Summary => match run::checked(PointSummary::of(&response)) {
                        Ok(summary) => r.summary = Some(summary),
                        Err(e) => {
                            r.estimate = None;
                            r.error = Some(e);
                        }
                    },
                }
            }
            Err(e) => r.error = Some(e),
        }
        r
    }

    fn run_point(&self, i: usize, previous: &mut Option<(usize, State)>) -> SweepResult {
        if self.settings.budget.check().is_err() {
            return self.entry(i, Err(Failure::deadline(self.settings.budget.allowed_s())));
        }
        if self
            .settings
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::SeqCst))
        {
            return self.entry(i, Err(Failure::shutting_down()));
        }
        let point = &self.plan.points[i];
        let request = match self.plan.request(point) {
            Ok(r) => r,
            Err(e) => return self.entry(i, Err(e.into())),
        };
        let mut budget = Budget::within(Duration::from_secs_f64(self.settings.point_deadline_s))
            .cancelled_by(Arc::clone(&self.cancelled));
        if let Some(d) = self.settings.budget.deadline() {
            budget = budget.ending_by(d);
        }
        // Continue from the previous point only along the control: another
        // design is a different problem, and a cold start is more reliable.
        let warm = previous
            .as_ref()
            .filter(|(j, _)| only_control_differs(&self.plan, *j, i))
            .map(|(_, s)| s);
        let run = Run {
            limits: &self.settings.limits,
            budget,
            systems: &self.cache,
            previous: warm,
            closed_form: self.plan.estimate,
        };
        let outcome = run::analysis(&request, &run);
        *previous = outcome
            .as_ref()
            .ok()
            .map(|(_, a)| (i, a.equilibrium.state.clone()));
        self.entry(i, outcome)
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
    progress: &(dyn Fn(&SweepResult) + Sync),
) -> Vec<SweepResult> {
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
    each: &(dyn Fn(SweepResult) + Sync),
) {
    std::thread::scope(|s| {
        let (tx, rx) = std::sync::mpsc::channel::<SweepResult>();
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
