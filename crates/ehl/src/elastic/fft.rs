//! Deflection by FFT convolution on a zero-padded grid, O(N log N).
//!
//! The sum `Σ_j k̂_{i−j} P_j` is a Toeplitz (discrete linear convolution) product. The interior
//! values `P_1 … P_{N−2}` are convolved by FFT: embedding the kernel `k̂_m`, `m = −(N−2) … N−2`,
//! in a circular buffer of length `M ≥ 2N − 3` (index `m` at `m`, index `−m` at `M − m`) and the
//! pressure zero-padded to `M`, the circular convolution equals the linear one for outputs
//! `0 … N−1` (no wrap-around). The two end values, zero in the solvers (`P_0 = P_{N−1} = 0`),
//! are added directly, so the product is exact for any input. With real FFTs (`realfft`):
//! `D = (1/π) Δ [ IFFT(FFT(k̂) · FFT(P)) / M + (ln Δ − 1) Σ_j P_j ]`. Convolving the interior
//! alone lets `M` be a power of two on the grids of the multigrid hierarchy
//! (`N = 2^k·32 + 1` gives `2N − 3 = 2^(k+6) − 1`).
//!
//! The kernel spectrum depends only on N (the Δ dependence is the scalar factor and the
//! constant term), so it is computed once per grid size: the plans and the spectrum of a size
//! are kept for the process (for up to [`SHARED_SIZES`] sizes) and shared by every operator of
//! that size, so that building the grids of a solve costs no FFT. Each operator's buffers are
//! allocated at construction and [`FftDeflection::apply`] allocates nothing.
//!
//! Accuracy: agrees with [`super::direct`] to ~1e-13 relative (tested); the M chosen is the
//! smallest 2^a·3^b ≥ 2N − 1 so the FFT stays on fast radices.

use super::{Deflection, kernel_hat};
use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock, PoisonError};

/// The most grid sizes whose plans and kernel spectra are kept for the process (a size beyond
/// them is planned for its operator alone).
pub const SHARED_SIZES: usize = 64;

/// What every operator of one grid size shares: the plans, the kernel and its spectrum.
struct Plan {
    m: usize,
    /// `k̂_m`, `m = 0 … N−1`, for the end-node contributions.
    kernel: Vec<f64>,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
    kernel_spectrum: Vec<Complex<f64>>,
}

impl Plan {
    fn new(n: usize) -> Self {
        let m = smooth_size((2 * n).saturating_sub(3).max(1)).max(2);
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(m);
        let inverse = planner.plan_fft_inverse(m);
        let mut buf = forward.make_input_vec();
        // Interior sources j = 1 … N−2 reach offsets |i − j| ≤ N − 2.
        for k in 0..n.saturating_sub(1).max(1) {
            buf[k] = kernel_hat(k as i64);
            if k > 0 {
                buf[m - k] = kernel_hat(-(k as i64));
            }
        }
        let kernel = (0..n).map(|k| kernel_hat(k as i64)).collect();
        let mut kernel_spectrum = forward.make_output_vec();
        let mut scratch = forward.make_scratch_vec();
        forward
            .process_with_scratch(&mut buf, &mut kernel_spectrum, &mut scratch)
            .expect("buffer sizes from the plan");
        Self {
            m,
            kernel,
            forward,
            inverse,
            kernel_spectrum,
        }
    }

    /// The shared plan of size `n` (made on first use).
    fn shared(n: usize) -> Arc<Self> {
        static PLANS: OnceLock<Mutex<HashMap<usize, Arc<Plan>>>> = OnceLock::new();
        let plans = PLANS.get_or_init(Default::default);
        if let Some(p) = plans.lock().unwrap_or_else(PoisonError::into_inner).get(&n) {
            return Arc::clone(p);
        }
        // Made outside the lock: another thread may make the same size meanwhile, and the
        // first one stored is kept.
        let made = Arc::new(Self::new(n));
        let mut map = plans.lock().unwrap_or_else(PoisonError::into_inner);
        if map.len() < SHARED_SIZES || map.contains_key(&n) {
            Arc::clone(map.entry(n).or_insert(made))
        } else {
            made
        }
    }
}

/// FFT-based deflection operator for a fixed number of nodes.
pub struct FftDeflection {
    n: usize,
    plan: Arc<Plan>,
    buf: Vec<f64>,
    spec: Vec<Complex<f64>>,
    scratch_fwd: Vec<Complex<f64>>,
    scratch_inv: Vec<Complex<f64>>,
}

impl std::fmt::Debug for FftDeflection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FftDeflection")
            .field("n", &self.n)
            .field("m", &self.plan.m)
            .finish()
    }
}

impl Clone for FftDeflection {
    fn clone(&self) -> Self {
        Self::new(self.n)
    }
}

/// Smallest 2^a 3^b ≥ n.
fn smooth_size(n: usize) -> usize {
    let mut best = usize::MAX;
    let mut p3 = 1usize;
    while p3 < 2 * n {
        let mut v = p3;
        while v < n {
            v *= 2;
        }
        best = best.min(v);
        p3 *= 3;
    }
    best
}

impl FftDeflection {
    /// Builds the operator (buffers; the plans and the kernel spectrum shared) for grids of
    /// `n ≥ 1` nodes.
    pub fn new(n: usize) -> Self {
        assert!(n >= 1);
        let plan = Plan::shared(n);
        let buf = plan.forward.make_input_vec();
        let spec = plan.forward.make_output_vec();
        let scratch_fwd = plan.forward.make_scratch_vec();
        let scratch_inv = plan.inverse.make_scratch_vec();
        Self {
            n,
            plan,
            buf,
            spec,
            scratch_fwd,
            scratch_inv,
        }
    }
}

impl Deflection for FftDeflection {
    fn len(&self) -> usize {
        self.n
    }

    fn apply(&mut self, p: &[f64], dx: f64, out: &mut [f64]) {
        self.apply_summed(p, dx, out);
    }
}

impl FftDeflection {
    /// [`Deflection::apply`], returning the sum `Σ_j P_j` it forms on the way (a load, to a
    /// factor Δ, that the caller need not sum again).
    pub fn apply_summed(&mut self, p: &[f64], dx: f64, out: &mut [f64]) -> f64 {
        assert_eq!(p.len(), self.n);
        assert_eq!(out.len(), self.n);
        let n = self.n;
        // The interior by FFT (the buffer's slot 0 holds node 0, set to zero), the ends below.
        self.buf[..n].copy_from_slice(p);
        self.buf[0] = 0.0;
        if n > 1 {
            self.buf[n - 1] = 0.0;
        }
        self.buf[n..].fill(0.0);
        let plan = &*self.plan;
        plan.forward
            .process_with_scratch(&mut self.buf, &mut self.spec, &mut self.scratch_fwd)
            .expect("buffer sizes from the plan");
        for (s, k) in self.spec.iter_mut().zip(&plan.kernel_spectrum) {
            *s *= *k;
        }
        // The DC and Nyquist bins of a real signal's spectrum have zero imaginary part.
        self.spec[0].im = 0.0;
        if plan.m.is_multiple_of(2) {
            let last = self.spec.len() - 1;
            self.spec[last].im = 0.0;
        }
        plan.inverse
            .process_with_scratch(&mut self.spec, &mut self.buf, &mut self.scratch_inv)
            .expect("buffer sizes from the plan");
        let sum: f64 = p.iter().sum();
        let scale = dx / (std::f64::consts::PI * plan.m as f64);
        let constant = dx * (dx.ln() - 1.0) * sum / std::f64::consts::PI;
        let ends = dx / std::f64::consts::PI;
        let (p0, pn) = (p[0], if n > 1 { p[n - 1] } else { 0.0 });
        for (i, (o, &c)) in out.iter_mut().zip(&self.buf[..n]).enumerate() {
            let mut v = c * scale + constant;
            // The end nodes directly (k̂ is even: k̂_{−m} = k̂_m).
            if p0 != 0.0 {
                v += ends * plan.kernel[i] * p0;
            }
            if pn != 0.0 && n > 1 {
                v += ends * plan.kernel[n - 1 - i] * pn;
            }
            *o = v;
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::super::direct::DirectDeflection;
    use super::*;

    /// A fixed-seed generator (64-bit LCG, Knuth MMIX constants) for reproducible pressures.
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
            / scale
    }

    /// FFT against the O(N²) oracle on random pressures, several N (tolerance 1e-12 relative
    /// to the largest deflection).
    #[test]
    fn matches_oracle_on_random_pressures() {
        let mut seed = 42;
        for &n in &[1usize, 2, 17, 33, 100, 257, 1025, 2049] {
            let p: Vec<f64> = (0..n).map(|_| lcg(&mut seed)).collect();
            let dx = 6.0 / (n.max(2) - 1) as f64;
            let mut a = vec![0.0; n];
            let mut b = vec![0.0; n];
            FftDeflection::new(n).apply(&p, dx, &mut a);
            DirectDeflection::new(n).apply(&p, dx, &mut b);
            let d = max_rel_diff(&a, &b);
            assert!(d < 1e-12, "n = {n}: {d:e}");
        }
    }

    /// Same on a Hertzian pressure P = √(1 − X²) on [−4.5, 1.5].
    #[test]
    fn matches_oracle_on_hertzian_pressure() {
        for &n in &[65usize, 513, 4097] {
            let dx = 6.0 / (n - 1) as f64;
            let p: Vec<f64> = (0..n)
                .map(|i| {
                    let x = -4.5 + i as f64 * dx;
                    (1.0 - x * x).max(0.0).sqrt()
                })
                .collect();
            let mut a = vec![0.0; n];
            let mut b = vec![0.0; n];
            let mut fft = FftDeflection::new(n);
            fft.apply(&p, dx, &mut a);
            // Reuse: a second call on the same operator must give the same answer.
            let mut a2 = vec![0.0; n];
            fft.apply(&p, dx, &mut a2);
            DirectDeflection::new(n).apply(&p, dx, &mut b);
            assert!(max_rel_diff(&a, &b) < 1e-12, "n = {n}");
            assert_eq!(a, a2);
        }
    }

    /// Operators of one size share their plans and kernel spectrum and give the same
    /// products, bit for bit, as an operator planned alone.
    #[test]
    fn operators_of_one_size_share_their_plan() {
        let n = 97;
        let (mut a, mut b) = (FftDeflection::new(n), FftDeflection::new(n));
        assert!(Arc::ptr_eq(&a.plan, &b.plan));
        let mut alone = FftDeflection {
            plan: Arc::new(Plan::new(n)),
            ..FftDeflection::new(n)
        };
        let mut seed = 7;
        let p: Vec<f64> = (0..n).map(|_| lcg(&mut seed)).collect();
        let (mut da, mut db, mut dc) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        a.apply(&p, 0.05, &mut da);
        b.apply(&p, 0.05, &mut db);
        alone.apply(&p, 0.05, &mut dc);
        assert_eq!(da, db);
        assert_eq!(da, dc);
    }

    #[test]
    fn smooth_sizes() {
        assert_eq!(smooth_size(1), 1);
        assert_eq!(smooth_size(2049), 2187);
        assert_eq!(smooth_size(2 * 1025 - 3), 2048);
        assert_eq!(smooth_size(4096), 4096);
        assert_eq!(smooth_size(65), 72);
    }
}
