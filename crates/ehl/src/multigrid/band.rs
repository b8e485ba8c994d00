//! Banded LU factorisation with partial pivoting, factored once and solved many times.
//!
//! A matrix of `m` rows with `w` sub- and `w` super-diagonals is stored by rows with room for
//! the fill-in of the row exchanges (`2w` super-diagonals in U): row `r` holds the columns
//! `r − w ..= r + 2w` at offsets `0 ..= 3w`, so column `c` of row `r` is at `c + w − r`.
//! Gaussian elimination with partial pivoting among the `w + 1` candidate rows records, at
//! each step `i`, the row exchanged with `i` and the `w` multipliers; a solve replays the same
//! operations on the right-hand side and back-substitutes with U (Golub & Van Loan, *Matrix
//! Computations*, 4th ed., §4.3.5). Factoring costs `O(m w²)`, a solve `O(m w)`; nothing is
//! allocated after construction. The half-bandwidth is a compile-time constant, so that the
//! loops of a solve have fixed lengths.

/// The register window of a solve: at least `2W` entries.
const WINDOW: usize = 8;

/// A banded matrix of half-bandwidth `W` and, once factored, its LU factors.
pub(crate) struct BandLu<const W: usize> {
    m: usize,
    a: Vec<f64>,
    /// The `W` multipliers of each elimination step (zero beyond the last row).
    mult: Vec<f64>,
    /// `1/U_ii`.
    inv_diag: Vec<f64>,
    piv: Vec<usize>,
    /// The right-hand side of a solve, with `2W` trailing zeros so that every row of the
    /// back-substitution reads a full window.
    x: Vec<f64>,
}

impl<const W: usize> BandLu<W> {
    /// Row width of the storage, `3W + 1`.
    const WIDTH: usize = 3 * W + 1;

    /// Storage for up to `m_max` rows.
    pub fn new(m_max: usize) -> Self {
        Self {
            m: 0,
            a: vec![0.0; m_max * Self::WIDTH],
            mult: vec![0.0; m_max * W],
            inv_diag: vec![0.0; m_max],
            piv: vec![0; m_max],
            x: vec![0.0; m_max + 2 * W],
        }
    }

    /// Clears the matrix for `m` rows.
    pub fn reset(&mut self, m: usize) {
        assert!(m * Self::WIDTH <= self.a.len());
        self.m = m;
        let len = m * Self::WIDTH;
        self.a[..len].fill(0.0);
    }

    /// Sets entry `(r, c)`, `|c − r| ≤ W`.
    #[inline]
    pub fn set(&mut self, r: usize, c: usize, v: f64) {
        debug_assert!(c + W >= r && c <= r + W);
        self.a[r * Self::WIDTH + c + W - r] = v;
    }

    /// Row `r`'s entries in columns `r − W ..= r + W` (before factoring: the matrix; the
    /// caller keeps to columns inside the matrix).
    #[inline]
    pub fn row_mut(&mut self, r: usize) -> &mut [f64] {
        let o = r * Self::WIDTH;
        &mut self.a[o..o + 2 * W + 1]
    }

    /// Entry `(r, c)` as stored (before factoring: the matrix).
    #[cfg(test)]
    pub fn get(&self, r: usize, c: usize) -> f64 {
        self.a[r * Self::WIDTH + c + W - r]
    }

    /// Factors in place; false if a pivot vanishes or is not finite.
    ///
    /// Every row operation spans the pivot row's `2W + 1` columns `i ..= i + 2W`; past the
    /// last column the storage holds zeros, which the operations leave zero, so that the
    /// loops have fixed lengths.
    pub fn factor(&mut self) -> bool {
        let (m, wd) = (self.m, Self::WIDTH);
        for i in 0..m {
            let last = (i + W).min(m - 1);
            let mut piv = i;
            let mut best = self.a[i * wd + W].abs();
            for r in i + 1..=last {
                let v = self.a[r * wd + W + i - r].abs();
                if v > best {
                    best = v;
                    piv = r;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return false;
            }
            self.piv[i] = piv;
            if piv != i {
                let (top, bottom) = self.a.split_at_mut(piv * wd);
                let ra = &mut top[i * wd + W..i * wd + 3 * W + 1];
                let o = W + i - piv;
                ra.swap_with_slice(&mut bottom[o..o + 2 * W + 1]);
            }
            let (top, bottom) = self.a.split_at_mut((i + 1) * wd);
            let prow = &top[i * wd + W..i * wd + 3 * W + 1];
            let d = prow[0];
            self.inv_diag[i] = 1.0 / d;
            let mult = &mut self.mult[i * W..(i + 1) * W];
            mult.fill(0.0);
            for r in i + 1..=last {
                let o = (r - i - 1) * wd + W + i - r;
                let row = &mut bottom[o..o + 2 * W + 1];
                let f = row[0] / d;
                mult[r - i - 1] = f;
                if f != 0.0 {
                    row[0] = 0.0;
                    for (x, y) in row[1..].iter_mut().zip(&prow[1..]) {
                        *x -= f * y;
                    }
                }
            }
        }
        true
    }

    /// Solves `A x = b` in place with the factors (`b` at least `m` long; its first `m`
    /// entries are used).
    pub fn solve(&mut self, b: &mut [f64]) {
        let (m, wd) = (self.m, Self::WIDTH);
        let x = &mut self.x[..m + 2 * W];
        x[..m].copy_from_slice(&b[..m]);
        x[m..].fill(0.0);
        // Row exchanges and multipliers (the multipliers past the last row are zero, and so
        // is the padding they touch). The rows `i … i + W` that step `i` touches are kept in
        // `win` (registers), so that the chain from one step to the next is one product and
        // no store-to-load round trip. (The exchanges below are written out for `W ≤ 3`.)
        const { assert!(2 * W <= WINDOW && W <= 3) };
        let mut win = [0.0; WINDOW];
        win[..W].copy_from_slice(&x[..W]);
        for (i, (&piv, mult)) in self.piv[..m]
            .iter()
            .zip(self.mult.chunks_exact(W))
            .enumerate()
        {
            win[W] = x[i + W];
            // The exchange with constant indices: a swap at a variable index would keep the
            // window in memory, and the chain would pass through a store and a load.
            match piv - i {
                0 => {}
                1 => win.swap(0, 1),
                2 => win.swap(0, 2),
                3 => win.swap(0, 3),
                _ => unreachable!("a pivot lies within the band"),
            }
            let xi = win[0];
            x[i] = xi;
            for k in 0..W {
                win[k] = win[k + 1] - mult[k] * xi;
            }
        }
        // Back-substitution with U (row i: columns i … i + 2W; the entries past the last
        // column are zero and meet the zero padding), the last 2W values solved in `win`
        // (`win[k]` is `x[i + 1 + k]`).
        let mut win = [0.0; WINDOW];
        for i in (0..m).rev() {
            let row = &self.a[i * wd + W..i * wd + 3 * W + 1];
            // The terms of the nodes solved earlier first, the one just solved last: the
            // chain from one row to the next is one product (the solve is latency-bound).
            let mut s = x[i];
            for k in (2..=2 * W).rev() {
                s -= row[k] * win[k - 1];
            }
            s -= row[1] * win[0];
            let xi = s * self.inv_diag[i];
            b[i] = xi;
            for k in (1..2 * W).rev() {
                win[k] = win[k - 1];
            }
            win[0] = xi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the exact solution of a banded system that needs pivoting (zero diagonal
    /// entries), solved twice with the same factors (tolerance 1e-12).
    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let (m, w) = (14usize, 3usize);
        let entry = |r: usize, c: usize| -> f64 {
            let o = c as isize - r as isize;
            if o.unsigned_abs() > w {
                0.0
            } else if o == 0 {
                if r.is_multiple_of(3) {
                    0.0
                } else {
                    4.0 + r as f64 * 0.1
                }
            } else {
                1.0 / (1.0 + (o * o) as f64) * if (r + c).is_multiple_of(2) { 1.0 } else { -1.3 }
            }
        };
        let mut lu = BandLu::<3>::new(m);
        lu.reset(m);
        for r in 0..m {
            for c in r.saturating_sub(w)..=(r + w).min(m - 1) {
                lu.set(r, c, entry(r, c));
            }
        }
        assert_eq!(lu.get(4, 5), entry(4, 5));
        assert!(lu.factor());
        for shift in [0.2, -1.7] {
            let x: Vec<f64> = (0..m).map(|i| (i as f64 * 0.7).sin() + shift).collect();
            let mut b = vec![0.0; m];
            for (r, br) in b.iter_mut().enumerate() {
                for (c, xc) in x.iter().enumerate() {
                    *br += entry(r, c) * xc;
                }
            }
            lu.solve(&mut b);
            for i in 0..m {
                assert!((b[i] - x[i]).abs() < 1e-12, "{i}: {} vs {}", b[i], x[i]);
            }
        }
    }
}
