//! Splitting one system's build across the threads its [`Budget`](super::Budget)
//! lends: the kernels by rows, the LU's trailing updates and the unit solves
//! by columns. Scoped threads, so the borrowed lattice and matrix need no
//! sharing machinery; the first part always runs on the calling thread, so
//! one thread (the service's pool, a sweep's workers) spawns nothing.
//!
//! Every part computes what the sequential build computes for its rows or
//! columns, in the same order; only faer's choice of product kernel, which
//! follows a block's shape, can change the last bits, so the answer does not
//! depend on the number of threads beyond rounding
//! (`system.rs`: `a_build_on_several_threads_gives_the_sequential_answer`).

use std::ops::Range;

use faer::MatMut;

/// `count` items in at most `parts` consecutive ranges of nearly equal size
/// (fewer when there are fewer items than parts; none when `count` is 0).
pub(super) fn ranges(count: usize, parts: usize) -> Vec<Range<usize>> {
    let parts = parts.clamp(1, count.max(1));
    let (size, extra) = (count / parts, count % parts);
    let mut start = 0;
    (0..parts)
        .map(|p| {
            let end = start + size + usize::from(p < extra);
            let r = start..end;
            start = end;
            r
        })
        .filter(|r| !r.is_empty())
        .collect()
}

/// Runs `work` on each item of `parts`, the first on this thread and the
/// others on scoped threads, and returns their results in order (the first
/// error, if any). A panic in a part is a bug and goes on unwinding here.
pub(super) fn run<P, R, E>(
    parts: Vec<P>,
    work: impl Fn(P) -> Result<R, E> + Sync,
) -> Result<Vec<R>, E>
where
    P: Send,
    R: Send,
    E: Send,
{
    let mut parts = parts.into_iter();
    let Some(first) = parts.next() else {
        return Ok(Vec::new());
    };
    let work = &work;
    std::thread::scope(|scope| {
        let others: Vec<_> = parts.map(|p| scope.spawn(move || work(p))).collect();
        let mut results = vec![work(first)];
        for handle in others {
            results.push(
                handle
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
            );
        }
        results.into_iter().collect()
    })
}

/// `data` cut into consecutive pieces of whole `stride`-long records, one
/// per range of [`ranges`]`(data.len() / stride, parts)`, each with the
/// index of its first record.
pub(super) fn record_parts<T>(
    data: &mut [T],
    stride: usize,
    parts: usize,
) -> Vec<(usize, &mut [T])> {
    let records = data.len().checked_div(stride).unwrap_or(0);
    let mut rest = data;
    let mut out = Vec::new();
    for r in ranges(records, parts) {
        let (piece, tail) = rest.split_at_mut(r.len() * stride);
        out.push((r.start, piece));
        rest = tail;
    }
    out
}

/// `m` cut into consecutive groups of columns, one per range of
/// [`ranges`]`(m.ncols(), parts)`, each with the index of its first column.
pub(super) fn column_parts(m: MatMut<'_, f64>, parts: usize) -> Vec<(usize, MatMut<'_, f64>)> {
    let mut rest = m;
    let mut out = Vec::new();
    for r in ranges(rest.ncols(), parts) {
        let (piece, tail) = rest.split_at_col_mut(r.len());
        out.push((r.start, piece));
        rest = tail;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_cover_every_item_once_in_order() {
        for count in [0, 1, 2, 5, 608] {
            for parts in [0, 1, 2, 3, 7, 1000] {
                let r = ranges(count, parts);
                let flat: Vec<usize> = r.iter().flat_map(|r| r.clone()).collect();
                assert_eq!(flat, (0..count).collect::<Vec<_>>(), "{count} in {parts}");
                assert!(r.len() <= parts.max(1));
                if let (Some(lo), Some(hi)) = (
                    r.iter().map(|r| r.len()).min(),
                    r.iter().map(|r| r.len()).max(),
                ) {
                    assert!(hi - lo <= 1);
                }
            }
        }
    }

    #[test]
    fn parts_run_in_order_and_the_first_error_wins() {
        let squares = run(vec![1, 2, 3], |x| Ok::<_, ()>(x * x));
        assert_eq!(squares, Ok(vec![1, 4, 9]));
        let failed = run(vec![1, 2, 3], |x| if x > 1 { Err(x) } else { Ok(x) });
        assert_eq!(failed, Err(2));
        let mut data = vec![0usize; 10];
        let pieces = record_parts(&mut data, 2, 3);
        assert_eq!(
            pieces
                .iter()
                .map(|(i, p)| (*i, p.len()))
                .collect::<Vec<_>>(),
            vec![(0, 4), (2, 4), (4, 2)]
        );
        run(pieces, |(first, piece)| {
            piece.iter_mut().for_each(|x| *x = first);
            Ok::<_, ()>(())
        })
        .expect("no errors");
        assert_eq!(data, vec![0, 0, 0, 0, 2, 2, 2, 2, 4, 4]);
    }
}
