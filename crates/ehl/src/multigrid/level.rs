//! One grid level of the multigrid hierarchy: the grid, the unknowns and every work array,
//! allocated once when the hierarchy is built.

use crate::elastic::{Deflection, fft::FftDeflection, kernel};
use crate::lubricant::Rheology;
use crate::reynolds::{self, Coefficients};

/// Grid functions and scratch for one level.
pub(crate) struct Level {
    pub n: usize,
    pub dx: f64,
    pub x: Vec<f64>,
    /// Pressure P.
    pub p: Vec<f64>,
    /// Film H.
    pub h: Vec<f64>,
    pub rho: Vec<f64>,
    pub eta: Vec<f64>,
    pub eps: Vec<f64>,
    /// Deflection D = (1/π) K * P.
    pub d: Vec<f64>,
    /// FAS right-hand side of the film equation on coarse levels: `H = H₀ + cX²/2 − D + hcorr`
    /// with `hcorr` chosen so that the coarse film starts equal to the injected fine film
    /// (zero on the finest level).
    pub hcorr: Vec<f64>,
    /// Right-hand side f of `L(P) = f`.
    pub f: Vec<f64>,
    /// Residual scratch.
    pub r: Vec<f64>,
    /// The injected fine solution (FAS: the coarse correction is `P − P_old`).
    pub p_old: Vec<f64>,
    /// Jacobi-distributive changes.
    pub delta: Vec<f64>,
    /// Film constant H₀.
    pub h0: f64,
    /// Load target of this level (π/2 on the finest, FAS-corrected below).
    pub load_target: f64,
    /// Kernel `K_0, K_1, K_2` and its distributive second difference `K̃_m = K_m − ½(K_{m−1} + K_{m+1})`.
    pub k: [f64; 8],
    pub kt: [f64; 6],
    /// Relaxation kind per node (true: Gauss–Seidel).
    pub line_row: Vec<bool>,
    deflection: FftDeflection,
    /// `(Δ/Δ_ref)²`, `Δ_ref` the spacing of a 33-node grid on the domain: the line
    /// relaxation's Gauss–Seidel/distributive switch is taken at that scale, so that every
    /// level makes the same choice (at its own scale, every column of a fine grid would be
    /// Gauss–Seidel, and the dropped kernel tail made the sweep diverge at N = 1025).
    pub switch_scale: f64,
    /// Work arrays of the line relaxation.
    pub line: super::line::LineWork,
    /// Whether the line relaxation updates H₀ from the load balance on this level.
    pub h0_in_sweep: bool,
}

impl Level {
    pub fn new(n: usize, xa: f64, xb: f64) -> Self {
        let dx = (xb - xa) / (n - 1) as f64;
        let x = (0..n).map(|i| xa + i as f64 * dx).collect();
        let z = || vec![0.0; n];
        let mut k = [0.0; 8];
        for (m, v) in k.iter_mut().enumerate() {
            *v = kernel(m as i64, dx);
        }
        let mut kt = [0.0; 6];
        for (m, v) in kt.iter_mut().enumerate() {
            let left = if m == 0 { k[1] } else { k[m - 1] };
            *v = k[m] - 0.5 * (left + k[m + 1]);
        }
        Self {
            n,
            dx,
            x,
            p: z(),
            h: z(),
            rho: z(),
            eta: z(),
            eps: z(),
            d: z(),
            f: z(),
            hcorr: z(),
            r: z(),
            p_old: z(),
            delta: z(),
            line_row: vec![false; n],
            h0: 0.0,
            load_target: std::f64::consts::FRAC_PI_2,
            k,
            kt,
            deflection: FftDeflection::new(n),
            line: super::line::LineWork::new(n, dx),
            switch_scale: 1.0,
            h0_in_sweep: true,
        }
    }

    /// Recomputes the deflection, the film and the fluid properties from `p` and `h0`.
    pub fn update(&mut self, c: &Coefficients, rheo: &Rheology) {
        if c.elastic {
            self.deflection.apply(&self.p, self.dx, &mut self.d);
            reynolds::film(&self.x, self.h0, c.curvature, Some(&self.d), &mut self.h);
        } else {
            reynolds::film(&self.x, self.h0, c.curvature, None, &mut self.h);
        }
        for (h, a) in self.h.iter_mut().zip(&self.hcorr) {
            *h += a;
        }
        reynolds::fluid(
            &self.p,
            &self.h,
            c,
            rheo,
            &mut self.rho,
            &mut self.eta,
            &mut self.eps,
        );
    }

    /// `r = f − L(P)` at interior nodes (zero at the ends and, if `mask_cavitated`, where
    /// `P = 0`). Returns `(‖r‖₂, ‖scale‖₂)` over the active nodes, the scale being the size of
    /// the terms of the equation, for a relative residual.
    pub fn residual(&mut self, c: &Coefficients, mask_cavitated: bool) -> (f64, f64) {
        let n = self.n;
        self.r[0] = 0.0;
        self.r[n - 1] = 0.0;
        let (mut rr, mut ss) = (0.0, 0.0);
        for i in 1..n - 1 {
            let l = reynolds::operator_at(i, &self.p, &self.h, &self.rho, &self.eps, self.dx, c);
            let mut r = self.f[i] - l;
            if mask_cavitated && self.p[i] <= 0.0 {
                r = 0.0;
            } else {
                let em = 0.5 * (self.eps[i] + self.eps[i - 1]);
                let ep = 0.5 * (self.eps[i] + self.eps[i + 1]);
                let pois = (ep * (self.p[i + 1] - self.p[i]).abs()
                    + em * (self.p[i] - self.p[i - 1]).abs())
                    / (self.dx * self.dx);
                let wedge = c.u.abs() * self.rho[i] * self.h[i].abs() / self.dx;
                let sq = c.squeeze * self.rho[i] * self.h[i].abs() + self.f[i].abs();
                let s = pois + wedge + sq;
                ss += s * s;
                rr += r * r;
            }
            self.r[i] = r;
        }
        (rr.sqrt(), ss.sqrt())
    }

    /// The load `Δ Σ P`.
    pub fn load(&self) -> f64 {
        reynolds::load(&self.p, self.dx)
    }
}
