//! Quantities derived from a film and pressure profile: central and minimum film, maximum
//! pressure and the outlet pressure spike.
//!
//! Conventions: `h_c` is the film at `x = 0` (the geometric centre of the contact, where the
//! undeformed gap is smallest), interpolated linearly between nodes; the outlet is the side
//! `x·sign(u_e) > 0`; the spike is the largest local pressure maximum on the outlet side,
//! reported when one exists (none for pure squeeze, where no side is the outlet).
//!
//! Every reported value is bounded by the nodal solution. `p_max` and the spike height are the
//! largest nodal pressures and `h_c` lies between its two neighbouring nodes. The positions
//! are refined to the vertex of the parabola through the extreme node and its neighbours,
//! within half a cell of that node. `h_min` is refined to that vertex only where the grid
//! resolves the constriction, i.e. where the parabola's second difference is at most the
//! nodal minimum itself (`a − 2b + c ≤ b`): the vertex then lies between `7b/8` and `b`, and
//! the minimum converges smoothly under refinement instead of jumping with the alignment of
//! the nodes. Elsewhere the nodal minimum is reported: where the film has a constriction the
//! grid does not resolve, the parabola through a thin node between two thick ones dips far
//! below zero (a positive nodal film of 4.8e-9 m between two thick nodes gives a vertex at
//! -4.4e-8 m: `an_unresolved_constriction_gives_the_nodal_minimum`).

/// Film and pressure extremes of one profile (in the units of the arrays given).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmSummary {
    /// Film at x = 0.
    pub h_central: f64,
    /// Minimum film.
    pub h_min: f64,
    /// Position of the minimum film.
    pub x_h_min: f64,
    /// Maximum pressure.
    pub p_max: f64,
    /// Position of the maximum pressure.
    pub x_p_max: f64,
    /// Outlet pressure spike `(height, position)`, if the profile has a local maximum on the
    /// outlet side.
    pub spike: Option<(f64, f64)>,
}

impl FilmSummary {
    /// Scales lengths by `lx`, films by `lh` and pressures by `lp`.
    pub fn scaled(&self, lx: f64, lh: f64, lp: f64) -> Self {
        Self {
            h_central: self.h_central * lh,
            h_min: self.h_min * lh,
            x_h_min: self.x_h_min * lx,
            p_max: self.p_max * lp,
            x_p_max: self.x_p_max * lx,
            spike: self.spike.map(|(p, x)| (p * lp, x * lx)),
        }
    }
}

/// The extremum at node `i`: its nodal value, and the position of the vertex of the parabola
/// through nodes `i − 1, i, i + 1` (the node itself at an end of the grid or where the three
/// values are collinear). For a node that is a discrete extremum the vertex lies within half a
/// cell of it; the offset is clamped to half a cell in any case, so the position stays between
/// the neighbours' midpoints.
fn extremum(x: &[f64], v: &[f64], i: usize) -> (f64, f64) {
    if i == 0 || i + 1 >= v.len() {
        return (v[i], x[i]);
    }
    let (a, b, c) = (v[i - 1], v[i], v[i + 1]);
    let den = a - 2.0 * b + c;
    let t = 0.5 * (a - c) / den;
    if !t.is_finite() {
        return (b, x[i]);
    }
    let dx = x[i + 1] - x[i];
    (b, x[i] + t.clamp(-0.5, 0.5) * dx)
}

/// The vertex value of the parabola through the minimum node `i` and its neighbours, where it
/// resolves the constriction (`0 < a − 2b + c ≤ b`); `None` elsewhere (module docs).
fn resolved_minimum(v: &[f64], i: usize) -> Option<f64> {
    if i == 0 || i + 1 >= v.len() {
        return None;
    }
    let (a, b, c) = (v[i - 1], v[i], v[i + 1]);
    let den = a - 2.0 * b + c;
    (b > 0.0 && den > 0.0 && den <= b).then(|| b - (a - c) * (a - c) / (8.0 * den))
}

/// The side of the contact the lubricant leaves by: the sign of the entrainment speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outlet {
    /// `u_e > 0`: the outlet is at `x > 0`.
    PositiveX,
    /// `u_e < 0`: the outlet is at `x < 0`.
    NegativeX,
    /// `u_e = 0` (pure squeeze): no side is the outlet.
    Neither,
}

impl Outlet {
    /// The outlet of an entrainment speed `u` (any units).
    pub fn of_speed(u: f64) -> Self {
        if u > 0.0 {
            Self::PositiveX
        } else if u < 0.0 {
            Self::NegativeX
        } else {
            Self::Neither
        }
    }

    /// `+1`, `−1` or `0`.
    fn sign(self) -> f64 {
        match self {
            Self::PositiveX => 1.0,
            Self::NegativeX => -1.0,
            Self::Neither => 0.0,
        }
    }
}

/// Summarises a profile on a uniform grid; the outlet spike is looked for on the `outlet`
/// side (none for pure squeeze).
pub fn summarize(x: &[f64], p: &[f64], h: &[f64], outlet: Outlet) -> FilmSummary {
    let u_sign = outlet.sign();
    let n = x.len();
    let h_central = crate::problem::interp_at(x, h, 0.0);
    let imin = (0..n).min_by(|&a, &b| h[a].total_cmp(&h[b])).unwrap_or(0);
    let (h_node, x_h_min) = extremum(x, h, imin);
    let h_min = resolved_minimum(h, imin).unwrap_or(h_node);
    let imax = (0..n).max_by(|&a, &b| p[a].total_cmp(&p[b])).unwrap_or(0);
    let (p_max, x_p_max) = extremum(x, p, imax);
    let mut spike: Option<(f64, f64)> = None;
    if u_sign != 0.0 {
        for i in 1..n.saturating_sub(1) {
            if x[i] * u_sign > 0.0
                && p[i] > 0.0
                && p[i] >= p[i - 1]
                && p[i] > p[i + 1]
                && p[i - 1] > 0.0
            {
                let cand = extremum(x, p, i);
                if spike.is_none_or(|s| cand.0 > s.0) {
                    spike = Some(cand);
                }
            }
        }
    }
    FilmSummary {
        h_central,
        h_min,
        x_h_min,
        p_max,
        x_p_max,
        spike,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A resolved minimum is the vertex of the parabola: exact for a parabolic film whose
    /// vertex falls between nodes (1e-14).
    #[test]
    fn a_resolved_minimum_is_the_vertex() {
        let x = grid(21, -1.0, 1.0);
        let f = |x: f64| 0.3 + 2.0 * (x - 0.037).powi(2);
        let h: Vec<f64> = x.iter().map(|&v| f(v)).collect();
        let p = vec![0.0; 21];
        let s = summarize(&x, &p, &h, Outlet::PositiveX);
        assert!((s.h_min - 0.3).abs() < 1e-14, "{}", s.h_min);
        assert!((s.x_h_min - 0.037).abs() < 1e-12);
    }

    fn grid(n: usize, a: f64, b: f64) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    /// Three nodes around an unresolved constriction on a 129-node grid (X = 0.9375,
    /// 0.984375, 1.03125; a thin node of 4.8e-9 m between two thick ones): the parabola
    /// through them has its vertex at -4.4e-8 m, below zero; the minimum reported is the
    /// nodal one.
    #[test]
    fn an_unresolved_constriction_gives_the_nodal_minimum() {
        let x = [0.890625, 0.9375, 0.984375, 1.03125, 1.078125];
        let h = [
            3.850090938259124e-08,
            3.84960353931331e-08,
            4.8054740868301535e-09,
            4.865010573426977e-07,
            1.6949185782930585e-06,
        ];
        let p = [0.9, 0.5, 0.1, 0.0, 0.0];
        let s = summarize(&x, &p, &h, Outlet::PositiveX);
        assert_eq!(s.h_min, h[2]);
        let dx = x[1] - x[0];
        assert!((s.x_h_min - x[2]).abs() <= 0.5 * dx, "{}", s.x_h_min);
        assert_eq!(s.p_max, 0.9);
        assert_eq!(s.x_p_max, x[0], "an end node is its own position");
    }

    /// Random positive profiles: the minimum lies between 7/8 of the smallest node and that
    /// node, the maximum is the largest node, positions within half a cell of their node, the
    /// central film between its neighbours.
    #[test]
    fn extremes_are_bounded_by_the_nodes() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..2000 {
            let n = 3 + (next() * 40.0) as usize;
            let x = grid(n, -2.0 - next(), 1.0 + next());
            let dx = x[1] - x[0];
            // Films spanning ten decades, pressures with zeros.
            let h: Vec<f64> = (0..n).map(|_| 10f64.powf(-10.0 * next())).collect();
            let p: Vec<f64> = (0..n).map(|_| (next() - 0.3).max(0.0)).collect();
            let s = summarize(
                &x,
                &p,
                &h,
                if case % 3 == 0 {
                    Outlet::Neither
                } else {
                    Outlet::PositiveX
                },
            );
            let hmin = h.iter().copied().fold(f64::INFINITY, f64::min);
            let pmax = p.iter().copied().fold(0.0, f64::max);
            assert!(
                s.h_min <= hmin && s.h_min >= 0.875 * hmin,
                "case {case}: {} vs {hmin}",
                s.h_min
            );
            assert!(s.h_min > 0.0);
            assert_eq!(s.p_max, pmax, "case {case}");
            let i = h.iter().position(|&v| v == hmin).unwrap();
            assert!(
                (s.x_h_min - x[i]).abs() <= 0.5 * dx * (1.0 + 1e-12),
                "case {case}"
            );
            let j = (0..n).rev().find(|&k| x[k] <= 0.0).unwrap();
            let (lo, hi) = (h[j].min(h[j + 1]), h[j].max(h[j + 1]));
            assert!(s.h_central >= lo && s.h_central <= hi, "case {case}");
            if let Some((ps, xs)) = s.spike {
                assert!(ps <= pmax && xs > -0.5 * dx, "case {case}");
            }
        }
    }

    /// On a sampled parabola the vertex is found exactly (to rounding), between nodes, and the
    /// resolved minimum is its value.
    #[test]
    fn the_position_of_a_smooth_minimum_is_refined() {
        let x = grid(41, -2.0, 2.0);
        let h: Vec<f64> = x.iter().map(|v| 1.0 + (v - 0.337).powi(2)).collect();
        let p: Vec<f64> = x
            .iter()
            .map(|v| (1.0 - (v + 0.21).powi(2)).max(0.0))
            .collect();
        let s = summarize(&x, &p, &h, Outlet::PositiveX);
        assert!((s.x_h_min - 0.337).abs() < 1e-12, "{}", s.x_h_min);
        assert!((s.x_p_max + 0.21).abs() < 1e-12, "{}", s.x_p_max);
        assert!((s.h_min - 1.0).abs() < 1e-14, "{}", s.h_min);
    }
}

/// The scales and dimensionless groups of a line contact, as the solvers form them
/// (`docs/formulation.md` §2–3), computed from the dimensional inputs without solving: a
/// caller checks them ([`ContactGroups::check`]) before it allocates or solves anything.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactGroups {
    /// Hamrock `W = w/(E′R)`.
    pub w_star: f64,
    /// Hamrock `U = η₀|u_e|/(E′R)` (0 for pure squeeze).
    pub u_star: f64,
    /// Hamrock `G = αE′`.
    pub g: f64,
    /// Hertzian half-width `b = R√(8W/π)` (m).
    pub b: f64,
    /// Hertzian pressure `p_H = E′b/(4R)` (Pa).
    pub p_h: f64,
    /// Film scale `b²/R` (m per unit of H).
    pub film_scale: f64,
    /// Reynolds coefficient `λ = 12|u_e|η₀R²/(b³p_H)` (`None` for `u_e = 0`).
    pub lambda: Option<f64>,
    /// Moes `M = W(2U)^{−1/2}` (`None` for `u_e = 0`).
    pub moes_m: Option<f64>,
    /// Moes `L = G(2U)^{1/4}` (`None` for `u_e = 0`).
    pub moes_l: Option<f64>,
    /// Moes' central film in Hertzian units `H = πH_M/(8M)` (`None` for `u_e = 0`).
    pub h_central_estimate: Option<f64>,
}

/// Smallest and largest magnitude accepted for a group by [`ContactGroups::check`]: the
/// solvers form products and quotients of up to three groups, which stay far inside the range
/// of `f64` (1e±308) when each group is within 1e±100.
pub const GROUP_RANGE: (f64, f64) = (1e-100, 1e100);

impl ContactGroups {
    /// The groups of load per length `w` (N/m), reduced radius `r` (m), entrainment speed
    /// `u_e` (m/s), reduced modulus `e_prime` (Pa), viscosity `eta0` (Pa·s) and
    /// pressure–viscosity coefficient `alpha` (1/Pa).
    pub fn new(w: f64, r: f64, u_e: f64, e_prime: f64, eta0: f64, alpha: f64) -> Self {
        let w_star = w / (e_prime * r);
        let u_star = eta0 * u_e.abs() / (e_prime * r);
        let g = alpha * e_prime;
        let b = r * (8.0 * w_star / std::f64::consts::PI).sqrt();
        let p_h = e_prime * b / (4.0 * r);
        let moving = u_e != 0.0;
        let moes_m = moving.then(|| w_star / (2.0 * u_star).sqrt());
        let moes_l = moving.then(|| g * (2.0 * u_star).powf(0.25));
        Self {
            w_star,
            u_star,
            g,
            b,
            p_h,
            film_scale: b * b / r,
            lambda: moving.then(|| 12.0 * u_e.abs() * eta0 * r * r / (b * b * b * p_h)),
            moes_m,
            moes_l,
            h_central_estimate: moes_m.zip(moes_l).map(|(m, l)| {
                std::f64::consts::PI * crate::formulas::moes_h_central(m, l) / (8.0 * m)
            }),
        }
    }

    /// The first group outside [`GROUP_RANGE`] (or not finite), by name and value; `G` and
    /// `L` may be 0 (an isoviscous fluid).
    pub fn check(&self) -> Result<(), (&'static str, f64)> {
        let (lo, hi) = GROUP_RANGE;
        let ok = |v: f64| v.is_finite() && (lo..=hi).contains(&v.abs());
        let ok0 = |v: f64| v == 0.0 || ok(v);
        let required = [
            ("W (load group)", self.w_star),
            ("Hertzian half-width b (m)", self.b),
            ("Hertzian pressure p_H (Pa)", self.p_h),
            ("film scale b^2/R (m)", self.film_scale),
        ];
        for (name, v) in required {
            if !ok(v) {
                return Err((name, v));
            }
        }
        if !ok0(self.g) {
            return Err(("G (material group)", self.g));
        }
        let moving = [
            ("U (speed group)", Some(self.u_star)),
            ("Reynolds coefficient lambda", self.lambda),
            ("Moes M", self.moes_m),
            ("Moes central film H", self.h_central_estimate),
        ];
        for (name, v) in moving {
            if let Some(v) = v
                && !(self.moes_m.is_none() && name.starts_with('U'))
                && !ok(v)
            {
                return Err((name, v));
            }
        }
        if let Some(l) = self.moes_l
            && !ok0(l)
        {
            return Err(("Moes L", l));
        }
        Ok(())
    }
}

/// Whether a grid resolves a contact's two length scales: the Hertz zone `[−1, 1]` and the
/// inlet's pressure build-up, whose length in half-widths is `√(2H)` (`H = hR/b²` the central
/// film: the rigid gap `H + X²/2` doubles over that distance from the contact's edge).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolution {
    /// Grid intervals across the Hertz zone, `2/ΔX`.
    pub nodes_per_hertz_width: f64,
    /// Grid intervals across the inlet length, `√(2H)/ΔX`.
    pub nodes_per_inlet_length: f64,
    /// Both at least their thresholds ([`RESOLUTION_MIN_HERTZ`], [`RESOLUTION_MIN_INLET`]).
    pub adequate: bool,
    /// The fewest nodes on the same domain that meet both thresholds.
    pub nodes_needed: usize,
}

/// Least intervals across the Hertz zone.
pub const RESOLUTION_MIN_HERTZ: f64 = 16.0;

/// Least intervals across the inlet length `√(2H)`. Measured with `camehl steady` (central
/// film against the same contact on 2049 nodes): the error falls roughly as the inverse
/// square of this count, and from 16 intervals on it is within 1 % on the cases tried
/// (M = 1 … 200, L = 0 … 11; `docs/reliability.md`), while 4 intervals lose 1–20 % and
/// 1–1.5 lose 60–68 %.
pub const RESOLUTION_MIN_INLET: f64 = 16.0;

/// The resolution of a grid of `nodes` nodes on `domain` (half-widths) for a contact whose
/// central film is `h_central` (Hertzian units; an estimate such as Moes' before solving).
pub fn resolution(domain: (f64, f64), nodes: usize, h_central: f64) -> Resolution {
    let span = (domain.1 - domain.0).abs();
    let dx = span / (nodes.max(2) - 1) as f64;
    let inlet = (2.0 * h_central.max(0.0)).sqrt();
    let hertz = 2.0 / dx;
    let per_inlet = inlet / dx;
    let need_hertz = RESOLUTION_MIN_HERTZ * span / 2.0;
    let need_inlet = if inlet > 0.0 {
        RESOLUTION_MIN_INLET * span / inlet
    } else {
        f64::INFINITY
    };
    let need = need_hertz.max(need_inlet).ceil() + 1.0;
    Resolution {
        nodes_per_hertz_width: hertz,
        nodes_per_inlet_length: per_inlet,
        adequate: hertz >= RESOLUTION_MIN_HERTZ && per_inlet >= RESOLUTION_MIN_INLET,
        nodes_needed: if need.is_finite() && need < usize::MAX as f64 {
            need as usize
        } else {
            usize::MAX
        },
    }
}

#[cfg(test)]
mod resolution_tests {
    use super::*;

    /// The under-resolved contact (`--load-per-length 2106.97 --radius 0.256367
    /// --speed=-0.0023035 --eta0 0.00063425 --alpha 1.2124e-8 --e-prime 4.5359e9 --viscosity
    /// constant`): Moes' central film H = 0.0139 on the domain [-1.5, 4.5]. Its central film
    /// is 0.35x Moes on 65 nodes, 0.84x on 129 and 0.97x on 1025 (as on 2049).
    #[test]
    fn the_under_resolved_example_is_flagged_until_it_converges() {
        let h = 0.0139;
        let r65 = resolution((-1.5, 4.5), 65, h);
        assert!(!r65.adequate);
        assert!((r65.nodes_per_inlet_length - 1.78).abs() < 0.01);
        assert!(!resolution((-1.5, 4.5), 129, h).adequate);
        assert!(!resolution((-1.5, 4.5), 257, h).adequate);
        assert!(resolution((-1.5, 4.5), 1025, h).adequate);
        let need = r65.nodes_needed;
        assert!(resolution((-1.5, 4.5), need, h).adequate);
        assert!(!resolution((-1.5, 4.5), need - 2, h).adequate);
        assert!((570..590).contains(&need), "{need}");
    }

    #[test]
    fn the_hertz_zone_needs_its_own_nodes() {
        // A thick film (H = 20): the inlet length is long, the Hertz zone sets the need.
        let r = resolution((-4.5, 1.5), 33, 20.0);
        assert!(!r.adequate && r.nodes_per_inlet_length >= 16.0);
        assert_eq!(r.nodes_needed, 49);
        assert!(resolution((-4.5, 1.5), 49, 20.0).adequate);
        // No film: nothing resolves it.
        assert_eq!(resolution((-4.5, 1.5), 1025, 0.0).nodes_needed, usize::MAX);
    }
}
