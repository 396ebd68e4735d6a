//! The one budget of a piece of work: when it must stop, a flag that
//! cancels it, and how many threads it may use. Blocking work cannot be
//! stopped from outside, so every phase that can take long looks at the
//! budget itself — the mesh, the kernels and the LU of a lattice, each
//! Newton iteration, the optimum search between solves, the dynamics'
//! linearization and eigenproblem, and the simulation's steps — and stops
//! with [`Stopped`], which every error type of the crate carries as its own
//! variant. No other deadline type exists in the crate or at its edge.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Why work stopped before its answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum Stopped {
    /// The budget's deadline passed.
    #[error("the work ran past its deadline")]
    DeadlineExceeded,
    /// The budget's flag was set (the caller went away).
    #[error("the work was cancelled")]
    Cancelled,
}

/// How long work may take, a flag that cancels it, and its threads.
#[derive(Debug, Clone, Default)]
pub struct Budget {
    deadline: Option<Instant>,
    /// The length the deadline was given as, for messages (`None` when it
    /// was given as an instant).
    allowed: Option<Duration>,
    cancel: Option<Arc<AtomicBool>>,
    /// 0 and 1 both mean the calling thread alone.
    threads: usize,
}

impl PartialEq for Budget {
    fn eq(&self, other: &Budget) -> bool {
        self.deadline == other.deadline
            && self.allowed == other.allowed
            && self.threads == other.threads
            && match (&self.cancel, &other.cancel) {
                (None, None) => true,
                (Some(a), Some(b)) => Arc::ptr_eq(a, b),
                _ => false,
            }
    }
}

impl Budget {
    /// No deadline, no cancellation, one thread.
    pub fn unlimited() -> Budget {
        Budget::default()
    }

    /// Gives up at `deadline`.
    pub fn until(deadline: Instant) -> Budget {
        Budget {
            deadline: Some(deadline),
            ..Budget::default()
        }
    }

    /// Gives up `allowed` from now; the length is kept for messages.
    pub fn within(allowed: Duration) -> Budget {
        Budget {
            deadline: Instant::now().checked_add(allowed),
            allowed: Some(allowed),
            ..Budget::default()
        }
    }

    /// The same budget, ending at `deadline` if that is earlier.
    pub fn ending_by(mut self, deadline: Instant) -> Budget {
        if self.deadline.is_none_or(|d| deadline < d) {
            self.deadline = Some(deadline);
        }
        self
    }

    /// Lets the work run on up to `threads` threads (the calling one
    /// included): a single request on an otherwise idle machine. A pool that
    /// already runs one request per core leaves it at one.
    pub fn with_threads(mut self, threads: usize) -> Budget {
        self.threads = threads;
        self
    }

    /// Also gives up once `flag` is set (e.g. the client went away).
    pub fn cancelled_by(mut self, flag: Arc<AtomicBool>) -> Budget {
        self.cancel = Some(flag);
        self
    }

    /// The threads the work may use, at least 1.
    pub fn threads(&self) -> usize {
        self.threads.max(1)
    }

    /// When the work must stop, if ever.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// The deadline's length as it was given ([`Budget::within`]), s.
    pub fn allowed_s(&self) -> Option<f64> {
        self.allowed.map(|d| d.as_secs_f64())
    }

    /// [`Stopped::Cancelled`] once cancelled, [`Stopped::DeadlineExceeded`]
    /// past the deadline.
    pub fn check(&self) -> Result<(), Stopped> {
        if self
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
        {
            return Err(Stopped::Cancelled);
        }
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            return Err(Stopped::DeadlineExceeded);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_budget_stops_at_its_deadline_or_its_flag() {
        assert_eq!(Budget::unlimited().check(), Ok(()));
        assert_eq!(
            Budget::until(Instant::now()).check(),
            Err(Stopped::DeadlineExceeded)
        );
        let flag = Arc::new(AtomicBool::new(false));
        let b = Budget::within(Duration::from_secs(60)).cancelled_by(Arc::clone(&flag));
        assert_eq!(b.check(), Ok(()));
        assert_eq!(b.allowed_s(), Some(60.0));
        flag.store(true, Ordering::SeqCst);
        assert_eq!(b.check(), Err(Stopped::Cancelled));
    }

    #[test]
    fn ending_by_keeps_the_earlier_deadline() {
        let now = Instant::now();
        let later = now + Duration::from_secs(10);
        assert_eq!(Budget::until(now).ending_by(later).deadline(), Some(now));
        assert_eq!(Budget::until(later).ending_by(now).deadline(), Some(now));
        assert_eq!(Budget::unlimited().ending_by(now).deadline(), Some(now));
    }
}
