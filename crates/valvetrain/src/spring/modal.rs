//! Modal solution of the spring wave equation (exact in space; `docs/formulation.md` §7).
//!
//! `y(ξ, t) = x_v(t) (1 − ξ/L) + Σ_{n=1}^{N} q_n(t) sin(nπξ/L)` satisfies both boundary
//! conditions; projecting Eq. (21) on the modes gives
//!
//! `q̈_n + β q̇_n + ω_n² q_n = −c_n (ẍ_v + β ẋ_v)`, `c_n = 2/(nπ)`, `ω_n = nπα′/L`,
//!
//! and the end forces `F_valve = F₀ + K x_v − K Σ nπ q_n`,
//! `F_seat = F₀ + K x_v − K Σ nπ (−1)ⁿ q_n` (N).
//!
//! Time integration is exact for a forcing linear over each step: the state `(q, q̇)` is
//! advanced with the exponential of the augmented 4×4 system matrix
//! (`[q, q̇, g, ġ]`, Van Loan 1978). Each step is split at the velocity steps of the end
//! motion, where the exact jump `q̇_n → q̇_n − c_n Δẋ_v` is applied (the `δ(t)` in `ẍ_v`);
//! the forcing is sampled one-sided at both ends of each sub-step, so the acceleration
//! jump there is also resolved.
//!
//! Modes above `N` respond quasi-statically, `q_n ≈ −c_n (ẍ_v + β ẋ_v)/ω_n²`; their sum is
//! added in closed form (static correction, "mode-acceleration method"), using
//! `Σ_{n>N} 1/n² = π²/6 − Σ_{n≤N} 1/n²` and `Σ_{n>N} (−1)ⁿ/n² = −π²/12 − Σ_{n≤N} (−1)ⁿ/n²`.
//!
//! Periodic state: each mode is linear with a periodic forcing, so one revolution maps the
//! state `s = (q_n, q̇_n)` to `Φ_n s + s_p,n`, `Φ_n = exp(M_h T)` its free response over the
//! revolution (`M_h = [[0, 1], [−ω_n², −β]]`) and `s_p,n` the state a revolution from rest
//! reaches. The first revolution runs from rest; the second starts from the fixed point
//! `(I − Φ_n)⁻¹ s_p,n`, and the third checks it: the runs stop as soon as two revolutions
//! repeat to the tolerance (`docs/formulation.md` §7), which from the fixed point they do to
//! rounding, however light the damping.
//!
//! Reference: Hanachi & Freudenstein, ASME J. Mech. Trans. Autom. Des. 108 (1986) 506–515;
//! Van Loan, IEEE Trans. Autom. Control 23 (1978) 395.

use super::{CoilSpring, EndMotion, SpringControl, SpringResponse, periodicity_measure};
use std::f64::consts::PI;

/// Rows `q` and `q̇` of `exp(M h)` for `M = [[0,1,0,0],[−ω²,−β,1,0],[0,0,0,1],[0,0,0,0]]`.
pub(crate) fn propagator(omega: f64, beta: f64, h: f64) -> [[f64; 4]; 2] {
    let mut m = [[0.0f64; 4]; 4];
    m[0][1] = h;
    m[1][0] = -omega * omega * h;
    m[1][1] = -beta * h;
    m[1][2] = h;
    m[2][3] = h;
    let e = expm4(m);
    [e[0], e[1]]
}

fn matmul(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for k in 0..4 {
            let aik = a[i][k];
            if aik != 0.0 {
                for j in 0..4 {
                    c[i][j] += aik * b[k][j];
                }
            }
        }
    }
    c
}

/// Matrix exponential by scaling and squaring with an 18-term Taylor series.
fn expm4(m: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let norm = m
        .iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut s = 0;
    while norm / f64::from(1u32 << s.min(30)) > 0.25 && s < 60 {
        s += 1;
    }
    let scale = 0.5f64.powi(s);
    let mut a = m;
    for row in &mut a {
        for v in row.iter_mut() {
            *v *= scale;
        }
    }
    let mut result = [[0.0; 4]; 4];
    let mut term = [[0.0; 4]; 4];
    for i in 0..4 {
        result[i][i] = 1.0;
        term[i][i] = 1.0;
    }
    for k in 1..=18 {
        term = matmul(&term, &a);
        for row in &mut term {
            for v in row.iter_mut() {
                *v /= k as f64;
            }
        }
        for i in 0..4 {
            for j in 0..4 {
                result[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..s {
        result = matmul(&result, &result);
    }
    result
}

/// Runs the modal model with `modes` modes (see the module docs).
pub fn simulate(
    spring: &CoilSpring,
    modes: usize,
    motion: &dyn EndMotion,
    control: &SpringControl,
) -> SpringResponse {
    let n_steps = control.steps_per_period;
    let period = motion.period_s();
    let dt = period / n_steps as f64;
    let beta = spring.beta_per_s();
    let k = spring.stiffness_n_per_m();
    let f0 = spring.preload_n();
    let ell = spring.wire_length_m();
    let alpha = spring.wave_speed_m_per_s();
    let omegas: Vec<f64> = (1..=modes).map(|n| spring.surge_omega(n)).collect();
    let c: Vec<f64> = (1..=modes).map(|n| 2.0 / (n as f64 * PI)).collect();
    let npi: Vec<f64> = (1..=modes).map(|n| n as f64 * PI).collect();
    let sign: Vec<f64> = (1..=modes)
        .map(|n| if n % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let full: Vec<[[f64; 4]; 2]> = omegas.iter().map(|&w| propagator(w, beta, dt)).collect();
    let (mut s_all, mut s_alt) = (0.0, 0.0);
    for n in 1..=modes {
        let inv = 1.0 / (n as f64 * n as f64);
        s_all += inv;
        s_alt += if n % 2 == 0 { inv } else { -inv };
    }
    let qs = 2.0 * k * ell * ell / (PI * PI * alpha * alpha);
    let tail_valve = qs * (PI * PI / 6.0 - s_all);
    let tail_seat = qs * (-PI * PI / 12.0 - s_alt);

    let mut events: Vec<(f64, f64)> = motion
        .velocity_steps()
        .into_iter()
        .map(|(t, dv)| (if t <= 1e-15 * period { period } else { t }, dv))
        .collect();
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    let delta = 1e-10 * period;
    let forcing = |t: f64| {
        let s = motion.at(t);
        -(s.a + beta * s.v)
    };

    let mut q = vec![0.0; modes];
    let mut qd = vec![0.0; modes];
    let forces = |q: &[f64], t: f64| {
        let s = motion.at(t);
        let (mut sv, mut ss) = (0.0, 0.0);
        for i in 0..q.len() {
            sv += npi[i] * q[i];
            ss += npi[i] * sign[i] * q[i];
        }
        let acc = s.a + beta * s.v;
        (
            f0 + k * s.x - k * sv + tail_valve * acc,
            f0 + k * s.x - k * ss + tail_seat * acc,
        )
    };

    let mut fv = vec![0.0; n_steps + 1];
    let mut fs = vec![0.0; n_steps + 1];
    let mut prev: Option<Vec<f64>> = None;
    let mut periods = 0;
    let mut measure = f64::INFINITY;
    let mut sub: Vec<(f64, f64, Option<f64>)> = Vec::with_capacity(4);
    loop {
        periods += 1;
        let (a0, b0) = forces(&q, 0.0);
        fv[0] = a0;
        fs[0] = b0;
        let mut ev = 0;
        for step in 0..n_steps {
            let t0 = step as f64 * dt;
            let t1 = if step + 1 == n_steps {
                period
            } else {
                (step + 1) as f64 * dt
            };
            sub.clear();
            let mut a = t0;
            while ev < events.len() && events[ev].0 <= t1 {
                sub.push((a, events[ev].0, Some(events[ev].1)));
                a = events[ev].0;
                ev += 1;
            }
            sub.push((a, t1, None));
            for &(ta, tb, jump) in &sub {
                let h = tb - ta;
                if h > 1e-12 * dt {
                    let ga = forcing(ta + delta);
                    let gb = forcing(tb - delta);
                    let slope = (gb - ga) / h;
                    let is_full = (h - dt).abs() <= 1e-9 * dt;
                    for i in 0..modes {
                        let p = if is_full {
                            full[i]
                        } else {
                            propagator(omegas[i], beta, h)
                        };
                        let (g, s) = (c[i] * ga, c[i] * slope);
                        let nq = p[0][0] * q[i] + p[0][1] * qd[i] + p[0][2] * g + p[0][3] * s;
                        let nqd = p[1][0] * q[i] + p[1][1] * qd[i] + p[1][2] * g + p[1][3] * s;
                        q[i] = nq;
                        qd[i] = nqd;
                    }
                }
                if let Some(dv) = jump {
                    for i in 0..modes {
                        qd[i] -= c[i] * dv;
                    }
                }
            }
            let (a1, b1) = forces(&q, t1);
            fv[step + 1] = a1;
            fs[step + 1] = b1;
        }
        if let Some(p) = &prev {
            measure = periodicity_measure(p, &fv);
        }
        if periods == 1 {
            // From rest, the revolution ends at the particular state `s_p`; the periodic
            // state is `(I − Φ)⁻¹ s_p` (see the module docs).
            periodic_start(&full, n_steps, &mut q, &mut qd);
        }
        let done =
            periods >= control.min_periods.max(2) && measure <= control.periodicity_tolerance;
        if done || periods >= control.max_periods {
            break;
        }
        prev = Some(fv.clone());
    }
    SpringResponse {
        period_s: period,
        force_valve_n: fv,
        force_seat_n: fs,
        periods_run: periods,
        periodicity: measure,
        converged: measure <= control.periodicity_tolerance,
    }
}

/// Replaces the state `(q, q̇)` that one revolution from rest has reached, `s_p`, by the
/// periodic state `s₀ = (I − Φ)⁻¹ s_p` of each mode, `Φ = exp(M_h T)` the free response over
/// the revolution (`M_h = [[0, 1], [−ω², −β]]`): the `n_steps`-th power of the free part of
/// the mode's full-step propagator `full` (`T = n_steps Δt`). A mode whose `I − Φ` is
/// singular to rounding (no damping and a whole number of free periods in `T`) keeps `s_p`,
/// and its revolutions go on as from rest.
fn periodic_start(full: &[[[f64; 4]; 2]], n_steps: usize, q: &mut [f64], qd: &mut [f64]) {
    for ((p, q), qd) in full.iter().zip(q.iter_mut()).zip(qd.iter_mut()) {
        let phi = power2([[p[0][0], p[0][1]], [p[1][0], p[1][1]]], n_steps);
        let (a, b) = (1.0 - phi[0][0], -phi[0][1]);
        let (c, d) = (-phi[1][0], 1.0 - phi[1][1]);
        let det = a * d - b * c;
        let scale = (a.abs() + b.abs()) * (c.abs() + d.abs());
        if !(det.is_finite() && det.abs() > 1e-9 * scale) {
            continue;
        }
        let (sq, sqd) = (*q, *qd);
        *q = (d * sq - b * sqd) / det;
        *qd = (a * sqd - c * sq) / det;
    }
}

/// `m^k` of a 2×2 matrix by repeated squaring.
fn power2(mut m: [[f64; 2]; 2], mut k: usize) -> [[f64; 2]; 2] {
    let mul = |a: [[f64; 2]; 2], b: [[f64; 2]; 2]| {
        [
            [
                a[0][0] * b[0][0] + a[0][1] * b[1][0],
                a[0][0] * b[0][1] + a[0][1] * b[1][1],
            ],
            [
                a[1][0] * b[0][0] + a[1][1] * b[1][0],
                a[1][0] * b[0][1] + a[1][1] * b[1][1],
            ],
        ]
    };
    let mut r = [[1.0, 0.0], [0.0, 1.0]];
    while k > 0 {
        if k & 1 == 1 {
            r = mul(r, m);
        }
        m = mul(m, m);
        k >>= 1;
    }
    r
}
