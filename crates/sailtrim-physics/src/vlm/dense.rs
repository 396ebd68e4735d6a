//! The memory of the dense influence matrix: an anonymous mapping aligned
//! to 2 MiB and advised for transparent huge pages.
//!
//! Why: a fresh process touches every page of the N × N matrix once (the
//! assembly writes it, the LU factors it in place). With 4 KiB pages that is
//! one page fault per 512 entries — 1,800 at 960 panels — and on the
//! virtual machines the service runs on each fault costs microseconds
//! (about 15 % of a whole 960-panel `sailtrim vlm` process, measured).
//! Huge pages cut them 512-fold. Where the kernel gives none (THP off, or
//! a small matrix) the mapping is ordinary zeroed memory; nothing else
//! changes.

use faer::{MatMut, MatRef};
use memmap2::{Advice, MmapMut, MmapOptions};

use super::VlmError;

const HUGE_PAGE: usize = 2 << 20;

/// A square column-major `f64` matrix on its own mapping.
pub struct DenseMatrix {
    map: MmapMut,
    /// Byte offset of the 2 MiB-aligned start within `map`.
    offset: usize,
    n: usize,
}

impl DenseMatrix {
    /// An `n × n` matrix of zeros.
    pub fn zeros(n: usize) -> Result<DenseMatrix, VlmError> {
        let bytes = n
            .checked_mul(n)
            .and_then(|e| e.checked_mul(std::mem::size_of::<f64>()))
            .ok_or(VlmError::OutOfMemory { bytes: usize::MAX })?;
        // Small matrices stay on ordinary pages: a huge page would be
        // mostly unused. Larger ones get whole huge pages, the last one
        // included (the kernel gives one only where a whole aligned 2 MiB
        // lies inside the mapping), and room to align the start.
        let huge = bytes >= HUGE_PAGE / 2;
        let len = if huge {
            bytes.next_multiple_of(HUGE_PAGE) + HUGE_PAGE
        } else {
            bytes.max(1)
        };
        let map = MmapOptions::new()
            .len(len)
            .map_anon()
            .map_err(|_| VlmError::OutOfMemory { bytes })?;
        let mut offset = 0;
        if huge {
            // Advice only: without transparent huge pages the mapping is
            // used as it is.
            let _ = map.advise(Advice::HugePage);
            offset = (HUGE_PAGE - map.as_ptr() as usize % HUGE_PAGE) % HUGE_PAGE;
        }
        Ok(DenseMatrix { map, offset, n })
    }

    pub fn nrows(&self) -> usize {
        self.n
    }

    /// The storage, column by column.
    pub fn as_slice(&self) -> &[f64] {
        let bytes = self.n * self.n * std::mem::size_of::<f64>();
        bytemuck::cast_slice(&self.map[self.offset..self.offset + bytes])
    }

    pub fn as_slice_mut(&mut self) -> &mut [f64] {
        let bytes = self.n * self.n * std::mem::size_of::<f64>();
        bytemuck::cast_slice_mut(&mut self.map[self.offset..self.offset + bytes])
    }

    /// Column `j`.
    pub fn col_mut(&mut self, j: usize) -> &mut [f64] {
        let n = self.n;
        &mut self.as_slice_mut()[j * n..(j + 1) * n]
    }

    pub fn as_ref(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(self.as_slice(), self.n, self.n)
    }

    pub fn as_mut(&mut self) -> MatMut<'_, f64> {
        let n = self.n;
        MatMut::from_column_major_slice_mut(self.as_slice_mut(), n, n)
    }

    /// Whether the storage holds an `n × n` matrix.
    pub(crate) fn holds(&self, n: usize) -> bool {
        let needed = n
            .saturating_mul(n)
            .saturating_mul(std::mem::size_of::<f64>());
        self.map.len() - self.offset >= needed && n > 0
    }

    /// The same storage as an `n × n` matrix when it is large enough (its
    /// entries then unspecified), else a fresh one.
    pub(crate) fn reshaped(self, n: usize) -> Result<DenseMatrix, VlmError> {
        if self.holds(n) {
            Ok(DenseMatrix { n, ..self })
        } else {
            DenseMatrix::zeros(n)
        }
    }

    /// A copy on a mapping of its own.
    pub fn try_clone(&self) -> Result<DenseMatrix, VlmError> {
        let mut copy = DenseMatrix::zeros(self.n)?;
        copy.as_slice_mut().copy_from_slice(self.as_slice());
        Ok(copy)
    }

    /// A copy of the square matrix `m` (benches and tests build theirs with faer).
    pub fn copy_of(m: MatRef<'_, f64>) -> Result<DenseMatrix, VlmError> {
        let n = m.nrows();
        let mut d = DenseMatrix::zeros(n)?;
        for j in 0..n.min(m.ncols()) {
            for (i, v) in d.col_mut(j).iter_mut().enumerate() {
                *v = m[(i, j)];
            }
        }
        Ok(d)
    }

    /// Bytes mapped.
    pub(crate) fn mapped_bytes(&self) -> usize {
        self.map.len()
    }
}

impl std::fmt::Debug for DenseMatrix {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DenseMatrix({0} × {0})", self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_matrix_is_zeroed_column_major_and_reshapes_within_its_mapping() {
        for n in [1, 3, 600] {
            let mut m = DenseMatrix::zeros(n).expect("memory");
            assert!(m.as_slice().iter().all(|&v| v == 0.0));
            m.col_mut(n - 1)[0] = 7.0;
            assert_eq!(m.as_ref()[(0, n - 1)], 7.0);
            assert_eq!(m.as_slice().as_ptr() as usize % 8, 0);
        }
        let m = DenseMatrix::zeros(800).expect("memory");
        let bytes = m.mapped_bytes();
        let m = m.reshaped(500).expect("memory");
        assert_eq!((m.nrows(), m.mapped_bytes()), (500, bytes));
        let m = m.reshaped(900).expect("memory");
        assert_eq!(m.nrows(), 900);
    }
}
