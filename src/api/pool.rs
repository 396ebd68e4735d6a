//! The bounded solver pool: a fixed set of worker threads and a short queue.
//! CPU-bound work never runs on the async runtime; admission is decided at
//! once — when every worker and queue slot is taken the caller is told so
//! (and answers 503), instead of piling requests up.
//!
//! A batch unit (a sweep's) may also *park*: when its output cannot be
//! delivered (a streaming client that reads slowly) it leaves the worker and
//! waits on the async runtime until there is room. A parked unit gives its
//! admission back (a client that does not read must not hold slots that
//! other requests could use, nor make `/readyz` and the gauges say busy), and
//! is admitted again, as any batch unit, before its next step.

use std::future::Future;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::pin::Pin;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::sync::{Arc, Mutex};

use tokio::sync::oneshot;

type Job = Box<dyn FnOnce() + Send + 'static>;

/// Why a job did not produce its result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PoolError {
    #[error("every worker and queue slot is taken")]
    Overloaded,
    #[error("the job panicked")]
    Panicked,
    #[error("the pool is shut down")]
    Closed,
}

/// What a batch unit does after a step.
pub enum Step {
    /// Queue the next step.
    Continue,
    /// The unit is finished: give its admission back.
    Done,
    /// Leave the worker until the future resolves: `true` queues the next
    /// step, `false` ends the unit.
    Park(Pin<Box<dyn Future<Output = bool> + Send>>),
}

/// A fixed pool of solver threads behind a bounded admission count.
#[derive(Debug, Clone)]
pub struct SolverPool {
    sender: SyncSender<Job>,
    admitted: Arc<AtomicUsize>,
    /// Admitted units of batch jobs (sweeps), at most one per worker in all:
    /// the queue's slots always stay open to single requests.
    batch_units: Arc<AtomicUsize>,
    running: Arc<AtomicUsize>,
    workers: usize,
    capacity: usize,
}

impl SolverPool {
    /// `workers` threads and room for `queue` waiting jobs.
    pub fn new(workers: usize, queue: usize) -> SolverPool {
        let workers = workers.max(1);
        let capacity = workers + queue;
        let (sender, receiver) = sync_channel::<Job>(capacity);
        let receiver = Arc::new(Mutex::new(receiver));
        let running = Arc::new(AtomicUsize::new(0));
        for k in 0..workers {
            let receiver = Arc::clone(&receiver);
            let running = Arc::clone(&running);
            let spawned = std::thread::Builder::new()
                .name(format!("solver-{k}"))
                .spawn(move || worker(&receiver, &running));
            if let Err(e) = spawned {
                tracing::error!(error = %e, "could not start a solver thread");
            }
        }
        SolverPool {
            sender,
            admitted: Arc::new(AtomicUsize::new(0)),
            batch_units: Arc::new(AtomicUsize::new(0)),
            running,
            workers,
            capacity,
        }
    }

    pub fn workers(&self) -> usize {
        self.workers
    }

    /// Jobs admitted and not yet finished.
    pub fn in_flight(&self) -> usize {
        self.admitted.load(Ordering::SeqCst)
    }

    /// Jobs waiting for a worker.
    pub fn queue_depth(&self) -> usize {
        self.in_flight()
            .saturating_sub(self.running.load(Ordering::SeqCst))
    }

    /// True when a new job would be refused.
    pub fn is_full(&self) -> bool {
        self.in_flight() >= self.capacity
    }

    /// Runs `f` on a worker and waits for its result without blocking the runtime.
    pub async fn run<T, F>(&self, f: F) -> Result<T, PoolError>
    where
        T: Send + 'static,
        F: FnOnce() -> T + Send + 'static,
    {
        let admitted = Arc::clone(&self.admitted);
        if admitted.fetch_add(1, Ordering::SeqCst) >= self.capacity {
            admitted.fetch_sub(1, Ordering::SeqCst);
            return Err(PoolError::Overloaded);
        }
        let (tx, rx) = oneshot::channel();
        let span = tracing::Span::current();
        let job: Job = Box::new(move || {
            let _entered = span.enter();
            let result = catch_unwind(AssertUnwindSafe(f));
            admitted.fetch_sub(1, Ordering::SeqCst);
            let _ = tx.send(result.map_err(|_| PoolError::Panicked));
        });
        if self.sender.try_send(job).is_err() {
            self.admitted.fetch_sub(1, Ordering::SeqCst);
            return Err(PoolError::Overloaded);
        }
        rx.await.map_err(|_| PoolError::Closed)?
    }
}

impl SolverPool {
    /// Admits up to `slots` units of one batch job at once — at least one,
    /// else [`PoolError::Overloaded`] — and returns how many. All batches
    /// together hold at most one unit per worker. Each unit calls
    /// `step` on a worker with its own state from `init`, and queues itself
    /// again after every call, so that other jobs interleave with a long
    /// batch in arrival order; a unit ends when `step` returns
    /// [`Step::Done`], and waits off the workers on [`Step::Park`] (on the
    /// runtime of the caller; without one, a park ends the unit).
    pub fn run_batch<S, I, F>(
        &self,
        slots: usize,
        init: I,
        step: Arc<F>,
    ) -> Result<usize, PoolError>
    where
        S: Send + 'static,
        I: Fn() -> S,
        F: Fn(&mut S) -> Step + Send + Sync + 'static,
    {
        let gate = self.batch_gate();
        let mut admissions = Vec::new();
        while admissions.len() < slots.max(1) {
            match gate.admit() {
                Some(a) => admissions.push(a),
                None => break,
            }
        }
        if admissions.is_empty() {
            return Err(PoolError::Overloaded);
        }
        let admitted = admissions.len();
        let runtime = tokio::runtime::Handle::try_current().ok();
        for admission in admissions {
            let unit = BatchUnit {
                sender: self.sender.clone(),
                gate: gate.clone(),
                admission: Some(admission),
                state: init(),
                step: Arc::clone(&step),
                span: tracing::Span::current(),
                runtime: runtime.clone(),
            };
            unit.enqueue();
        }
        Ok(admitted)
    }
}

impl SolverPool {
    fn batch_gate(&self) -> BatchGate {
        BatchGate {
            admitted: Arc::clone(&self.admitted),
            batch_units: Arc::clone(&self.batch_units),
            workers: self.workers,
            capacity: self.capacity,
        }
    }
}

/// The admission rule of batch units: a place in the pool's capacity, and
/// at most one unit per worker over all batches.
#[derive(Clone)]
struct BatchGate {
    admitted: Arc<AtomicUsize>,
    batch_units: Arc<AtomicUsize>,
    workers: usize,
    capacity: usize,
}

impl BatchGate {
    fn admit(&self) -> Option<Admission> {
        if self.batch_units.fetch_add(1, Ordering::SeqCst) >= self.workers {
            self.batch_units.fetch_sub(1, Ordering::SeqCst);
            return None;
        }
        if self.admitted.fetch_add(1, Ordering::SeqCst) >= self.capacity {
            self.admitted.fetch_sub(1, Ordering::SeqCst);
            self.batch_units.fetch_sub(1, Ordering::SeqCst);
            return None;
        }
        Some(Admission {
            admitted: Arc::clone(&self.admitted),
            batch_units: Arc::clone(&self.batch_units),
        })
    }
}

/// How long a unit back from a park waits before asking for admission
/// again when the pool is full.
const READMIT_RETRY: std::time::Duration = std::time::Duration::from_millis(20);

/// A batch unit's admission, given back when the unit is dropped (it
/// finished, panicked, could not be queued, or its runtime shut down) or
/// parks.
struct Admission {
    admitted: Arc<AtomicUsize>,
    batch_units: Arc<AtomicUsize>,
}

impl Drop for Admission {
    fn drop(&mut self) {
        self.admitted.fetch_sub(1, Ordering::SeqCst);
        self.batch_units.fetch_sub(1, Ordering::SeqCst);
    }
}

/// One admitted unit of a batch: runs a step, then queues itself again.
struct BatchUnit<S, F> {
    sender: SyncSender<Job>,
    gate: BatchGate,
    /// `None` while parked.
    admission: Option<Admission>,
    state: S,
    step: Arc<F>,
    span: tracing::Span,
    runtime: Option<tokio::runtime::Handle>,
}

impl<S, F> BatchUnit<S, F>
where
    S: Send + 'static,
    F: Fn(&mut S) -> Step + Send + Sync + 'static,
{
    /// Puts the unit's next step on the queue. An admitted unit always has
    /// room (admissions never exceed the channel's capacity); if the pool is
    /// shut down the unit is dropped and its admission returned.
    fn enqueue(self) {
        let sender = self.sender.clone();
        let job: Job = Box::new(move || {
            let mut unit = self;
            let next = {
                let _entered = unit.span.clone().entered();
                catch_unwind(AssertUnwindSafe(|| (unit.step)(&mut unit.state)))
                    .unwrap_or(Step::Done)
            };
            match next {
                Step::Continue => unit.enqueue(),
                Step::Done => drop(unit),
                Step::Park(room) => match unit.runtime.clone() {
                    Some(runtime) => {
                        unit.admission = None;
                        runtime.spawn(async move {
                            if !room.await {
                                return;
                            }
                            // Back in line as any batch unit: the slots
                            // may have gone to other work meanwhile.
                            loop {
                                if let Some(a) = unit.gate.admit() {
                                    unit.admission = Some(a);
                                    unit.enqueue();
                                    return;
                                }
                                tokio::time::sleep(READMIT_RETRY).await;
                            }
                        });
                    }
                    None => drop(unit),
                },
            }
        });
        // On failure the job, and with it the unit's admission, is dropped.
        let _ = sender.try_send(job);
    }
}

fn worker(receiver: &Mutex<Receiver<Job>>, running: &AtomicUsize) {
    loop {
        let job = match receiver.lock() {
            Ok(r) => r.recv(),
            Err(_) => return,
        };
        let Ok(job) = job else { return };
        running.fetch_add(1, Ordering::SeqCst);
        job();
        running.fetch_sub(1, Ordering::SeqCst);
    }
}
