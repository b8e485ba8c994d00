//! Traction in the film: the shear stress at both surfaces, the viscous friction force per unit
//! length and the friction coefficient, from a solved pressure and film profile.
//!
//! # Equations
//!
//! Momentum balance across a thin film (any rheology): `∂τ/∂z = ∂p/∂x`, so the shear stress
//! `τ_xz` is linear across the gap `0 ≤ z ≤ h` (surface b at `z = 0`, surface a at `z = h`):
//!
//! ```text
//! τ(z) = τ_m + (z − h/2) ∂p/∂x          τ_m: the mid-plane (Couette) stress
//! τ_a = τ_m + (h/2) ∂p/∂x                (stress at surface a)
//! τ_b = τ_m − (h/2) ∂p/∂x                (stress at surface b)
//! ```
//!
//! The rheology ([`ShearRheology`]) gives the mid-plane stress from the viscosity η (Pa·s),
//! the mean shear rate `γ̇ = u_s/h` (1/s) and the pressure p (Pa): `τ_m = τ(η, u_s/h, p)`;
//! this is exact for a Newtonian fluid, and [`eyring::Eyring`] solves the Couette–Poiseuille
//! film exactly ([`ShearRheology::mid_plane_stress`]). A limiting shear stress
//! ([`limiting_shear::LimitingShear`]) also caps `|τ_a|`, `|τ_b|`.
//!
//! Forces per unit length (N/m), trapezoidal rule over the nodes of the uniform grid:
//!
//! ```text
//! F_c = ∫ θ τ_m dx            sliding (Couette) traction
//! F_p = ∫ (h/2) ∂p/∂x dx      rolling (Poiseuille) traction
//! F_a = ∫ τ_a dx,  F_b = ∫ τ_b dx       (= F_c ± F_p without a stress cap)
//! μ = F_c / w,     μ_rolling = F_p / w  (w the load per unit length)
//! ```
//!
//! # Conventions (those of the crate)
//! - `x` along the rolling direction, signed entrainment speed `u_e = (u_a + u_b)/2` (the inlet
//!   is upstream: at negative x for `u_e > 0`), sliding speed `u_s = u_a − u_b` (m/s). For the
//!   cam contact surface a is the cam and b the follower (`valvetrain`: `u_s = u_cam −
//!   u_follower`, speeds positive in the direction the cam surface moves on the base circle).
//! - **Where the traction is taken.** `τ_a` is the stress the film exerts on surface a in the
//!   `−x` direction (a drag on a surface moving towards `+x`); `τ_b` the stress it exerts on
//!   surface b in the `+x` direction. For `u_s > 0` (a faster) both are positive: the film
//!   holds a back and pulls b along. The Poiseuille part resists the rolling of both surfaces.
//!   For a flat surface b (the flat follower) [`TractionForces::on_b_n_per_m`] is the whole
//!   tangential force on the follower face and, by the equilibrium of the film, the net
//!   tangential force on the cam, whose curved face takes the difference `F_a − F_b` as the
//!   tangential part of the pressure. [`TractionForces::pressure_centre_m`] locates the line of
//!   action of the normal force (`valvetrain::torque` takes both).
//! - **Over which region.** The whole solution domain. Upstream of the outlet free boundary
//!   the film is full (the flooded inlet of the solvers). Downstream of it (the cavitated
//!   outlet, where `p = 0` after the pressurised zone) the film breaks into streamers that carry
//!   the rupture flow `u_e h_r` (Jakobsson–Floberg–Olsson mass balance), so the gap is filled to
//!   the fraction `θ = min(1, h_r/h)` and only that fluid shears: the Couette stress there is
//!   `θ τ_m`. `h_r` is the film at the first unpressurised node downstream of the pressurised
//!   zone; with no pressurised node, or at `u_e = 0` (pure squeeze, no outlet), `θ = 1`
//!   everywhere. The inlet of the domain contributes its full-film Couette traction, so the
//!   isoviscous friction depends on how far upstream the domain reaches.
//! - The pressure gradient is the second-order central difference (second-order one-sided at
//!   the two end nodes).
//!
//! # What is neglected
//! The flow in the Reynolds equation stays Newtonian (the rheology acts on the traction only,
//! not on the film it is computed from); isothermal (no shear heating of the film, see
//! `crate::thermal`); smooth surfaces (the asperity traction is `crate::roughness`'s); the
//! film is the solver's, so the Couette stress at a node with `h → 0` grows without bound.
//!
//! # References
//! - Johnson, K. L. & Tevaarwerk, J. L. (1977). Shear behaviour of elastohydrodynamic oil
//!   films. *Proc. R. Soc. Lond. A* 356, 215–236 (the Eyring traction model).
//! - Bair, S. & Winer, W. O. (1979). A rheological model for elastohydrodynamic contacts based
//!   on primary laboratory data. *J. Lubr. Technol.* 101, 258–265 (limiting shear stress).
//! - Jakobsson, B. & Floberg, L. (1957); Olsson, K. O. (1965): mass-conserving cavitation.

pub mod eyring;
pub mod limiting_shear;
pub mod newtonian;

use crate::error::EhlError;

/// A shear rheology: the Couette shear stress of the film as a function of the local state.
///
/// Implementations must be odd in the shear rate (`τ(−γ̇) = −τ(γ̇)`), increasing in it, and
/// return `τ = η γ̇` in the limit of small stress.
pub trait ShearRheology {
    /// Shear stress τ (Pa) at the Newtonian (low-shear) viscosity `eta` (Pa·s), the shear rate
    /// `shear_rate` (1/s, signed) and the pressure `pressure` (Pa).
    fn shear_stress(&self, eta: f64, shear_rate: f64, pressure: f64) -> f64;

    /// Mid-plane stress `τ_m` of a film of thickness `film` (m) between surfaces sliding at
    /// `sliding_speed` (m/s) under the pressure gradient `dp_dx` (Pa/m). The default is the
    /// stress at the mean shear rate `u_s/h`, exact for a Newtonian fluid.
    fn mid_plane_stress(
        &self,
        eta: f64,
        sliding_speed: f64,
        film: f64,
        dp_dx: f64,
        pressure: f64,
    ) -> f64 {
        let _ = dp_dx;
        self.shear_stress(eta, sliding_speed / film, pressure)
    }

    /// The largest `|τ|` the fluid transmits at `pressure` (Pa); infinite unless the model has
    /// a limiting shear stress.
    fn stress_cap(&self, pressure: f64) -> f64 {
        let _ = pressure;
        f64::INFINITY
    }
}

impl<R: ShearRheology + ?Sized> ShearRheology for &R {
    fn shear_stress(&self, eta: f64, shear_rate: f64, pressure: f64) -> f64 {
        (**self).shear_stress(eta, shear_rate, pressure)
    }
    fn mid_plane_stress(&self, eta: f64, u_s: f64, h: f64, dp_dx: f64, p: f64) -> f64 {
        (**self).mid_plane_stress(eta, u_s, h, dp_dx, p)
    }
    fn stress_cap(&self, pressure: f64) -> f64 {
        (**self).stress_cap(pressure)
    }
}

/// The rheologies of this module behind one type, for a choice made at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShearModel {
    /// [`newtonian::Newtonian`].
    Newtonian,
    /// [`eyring::Eyring`].
    Eyring(eyring::Eyring),
    /// Newtonian capped by a limiting shear stress.
    LimitedNewtonian(limiting_shear::LimitingShear<newtonian::Newtonian>),
    /// Eyring capped by a limiting shear stress.
    LimitedEyring(limiting_shear::LimitingShear<eyring::Eyring>),
}

impl ShearRheology for ShearModel {
    fn shear_stress(&self, eta: f64, shear_rate: f64, pressure: f64) -> f64 {
        match self {
            ShearModel::Newtonian => newtonian::Newtonian.shear_stress(eta, shear_rate, pressure),
            ShearModel::Eyring(m) => m.shear_stress(eta, shear_rate, pressure),
            ShearModel::LimitedNewtonian(m) => m.shear_stress(eta, shear_rate, pressure),
            ShearModel::LimitedEyring(m) => m.shear_stress(eta, shear_rate, pressure),
        }
    }
    fn mid_plane_stress(&self, eta: f64, u_s: f64, h: f64, dp_dx: f64, p: f64) -> f64 {
        match self {
            ShearModel::Newtonian => newtonian::Newtonian.mid_plane_stress(eta, u_s, h, dp_dx, p),
            ShearModel::Eyring(m) => m.mid_plane_stress(eta, u_s, h, dp_dx, p),
            ShearModel::LimitedNewtonian(m) => m.mid_plane_stress(eta, u_s, h, dp_dx, p),
            ShearModel::LimitedEyring(m) => m.mid_plane_stress(eta, u_s, h, dp_dx, p),
        }
    }
    fn stress_cap(&self, pressure: f64) -> f64 {
        match self {
            ShearModel::Newtonian | ShearModel::Eyring(_) => f64::INFINITY,
            ShearModel::LimitedNewtonian(m) => m.stress_cap(pressure),
            ShearModel::LimitedEyring(m) => m.stress_cap(pressure),
        }
    }
}

/// A solved profile on a uniform grid, in SI units.
#[derive(Debug, Clone, Copy)]
pub struct FilmProfile<'a> {
    /// Node positions x (m), uniform spacing, increasing.
    pub x: &'a [f64],
    /// Pressure p (Pa).
    pub p: &'a [f64],
    /// Film h (m), > 0.
    pub h: &'a [f64],
    /// Viscosity η (Pa·s) at each node (`η₀ η̄` of the solver), > 0.
    pub eta: &'a [f64],
}

/// The contact's kinematics and load, for [`film_traction`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionConditions {
    /// Sliding speed `u_s = u_a − u_b` (m/s).
    pub sliding_speed: f64,
    /// Entrainment speed `u_e = (u_a + u_b)/2` (m/s), signed: it fixes which side is the
    /// outlet (cavitated).
    pub entrainment_speed: f64,
    /// Load per unit length `w` (N/m), > 0, for the coefficients.
    pub load_per_length: f64,
}

/// Per-node results, reused between calls (no allocation once sized).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TractionProfile {
    /// Mid-plane (Couette) stress `τ_m` (Pa), before the fill fraction.
    pub tau_couette: Vec<f64>,
    /// Stress on surface a, positive in `−x` (Pa), `θ τ_m + (h/2) ∂p/∂x`, capped.
    pub tau_a: Vec<f64>,
    /// Stress on surface b, positive in `+x` (Pa), `θ τ_m − (h/2) ∂p/∂x`, capped.
    pub tau_b: Vec<f64>,
    /// Fraction of the gap filled with fluid θ (1 upstream of the outlet free boundary).
    pub fill: Vec<f64>,
    /// Pressure gradient ∂p/∂x (Pa/m).
    pub dp_dx: Vec<f64>,
}

impl TractionProfile {
    /// An empty profile; [`film_traction`] sizes it.
    pub fn new() -> Self {
        Self::default()
    }

    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.tau_couette,
            &mut self.tau_a,
            &mut self.tau_b,
            &mut self.fill,
            &mut self.dp_dx,
        ] {
            v.clear();
            v.resize(n, 0.0);
        }
    }
}

/// Integrated traction of one profile (per unit length of the line contact).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionForces {
    /// Sliding traction `F_c = ∫ θ τ_m dx` (N/m), the sign of `u_s`.
    pub couette_n_per_m: f64,
    /// Rolling traction `F_p = ∫ (h/2) ∂p/∂x dx` (N/m); positive when the pressure rises
    /// over the thicker (upstream) film, resisting the rolling of both surfaces.
    pub poiseuille_n_per_m: f64,
    /// Force on surface a, in `−x` (N/m): `∫ τ_a dx`.
    pub on_a_n_per_m: f64,
    /// Force on surface b, in `+x` (N/m): `∫ τ_b dx` (the follower for the cam contact).
    pub on_b_n_per_m: f64,
    /// Friction coefficient `μ = F_c / w`.
    pub friction_coefficient: f64,
    /// Rolling-friction coefficient `F_p / w`.
    pub rolling_coefficient: f64,
    /// Fluid load `∫ p dx` (N/m).
    pub fluid_load_n_per_m: f64,
    /// Centre of pressure `∫ p x dx / ∫ p dx` (m; 0 without pressure).
    pub pressure_centre_m: f64,
    /// Position of the outlet free boundary `x_r` (m), if the profile cavitates.
    pub rupture_x_m: Option<f64>,
    /// Largest sliding traction the fluid could transmit, `∫ θ τ_cap(p) dx` (N/m); infinite
    /// without a limiting shear stress.
    pub capacity_n_per_m: f64,
    /// Power dissipated by the sliding traction `F_c u_s` (W/m), the heat of the flash
    /// temperature.
    pub couette_power_w_per_m: f64,
}

fn check_finite_positive(name: &'static str, v: &[f64]) -> Result<(), EhlError> {
    for &s in v {
        if !(s.is_finite() && s > 0.0) {
            return Err(EhlError::invalid(name, s, "finite and > 0 at every node"));
        }
    }
    Ok(())
}

/// Shear stresses and traction of one profile.
///
/// Fills `out` (resized to the profile, allocation-free once large enough) and returns the
/// integrated forces. Refuses: arrays of different lengths or fewer than 3 nodes, a
/// non-uniform or decreasing grid, a non-finite pressure, a non-positive or non-finite film,
/// a non-positive viscosity, non-finite speeds, a non-positive load, and an infinite
/// viscosity (an overflowing viscosity law) where the surfaces slide and the rheology has no
/// limiting shear stress.
pub fn film_traction<R: ShearRheology + ?Sized>(
    profile: &FilmProfile<'_>,
    conditions: &TractionConditions,
    rheology: &R,
    out: &mut TractionProfile,
) -> Result<TractionForces, EhlError> {
    let FilmProfile { x, p, h, eta } = *profile;
    let n = x.len();
    if n < 3 {
        return Err(EhlError::invalid("nodes", n as f64, ">= 3"));
    }
    for (name, len) in [
        ("p.len", p.len()),
        ("h.len", h.len()),
        ("eta.len", eta.len()),
    ] {
        if len != n {
            return Err(EhlError::invalid(name, len as f64, "equal to x.len"));
        }
    }
    let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
    if !(dx.is_finite() && dx > 0.0) {
        return Err(EhlError::invalid("x spacing", dx, "finite and > 0 m"));
    }
    for i in 1..n {
        let d = x[i] - x[i - 1];
        if (d - dx).abs() > 1e-6 * dx {
            return Err(EhlError::invalid(
                "x spacing",
                d,
                "uniform (within 1e-6 of the mean spacing)",
            ));
        }
    }
    for &v in p {
        if !v.is_finite() {
            return Err(EhlError::invalid("p", v, "finite (Pa)"));
        }
    }
    check_finite_positive("h", h)?;
    // An infinite viscosity is a law that overflows double precision (Barus' at an outlet
    // spike): it transmits no Couette stress without sliding and the limiting stress with it.
    for &v in eta {
        if v.is_nan() || v <= 0.0 {
            return Err(EhlError::invalid("eta", v, "> 0 at every node (Pa s)"));
        }
    }
    let TractionConditions {
        sliding_speed: u_s,
        entrainment_speed: u_e,
        load_per_length: w,
    } = *conditions;
    if !u_s.is_finite() {
        return Err(EhlError::invalid("sliding_speed", u_s, "finite (m/s)"));
    }
    if !u_e.is_finite() {
        return Err(EhlError::invalid("entrainment_speed", u_e, "finite (m/s)"));
    }
    if !(w.is_finite() && w > 0.0) {
        return Err(EhlError::invalid(
            "load_per_length",
            w,
            "finite and > 0 N/m",
        ));
    }

    out.resize(n);
    // Pressure gradient: central inside, second-order one-sided at the ends.
    let inv2 = 0.5 / dx;
    out.dp_dx[0] = (-3.0 * p[0] + 4.0 * p[1] - p[2]) * inv2;
    out.dp_dx[n - 1] = (3.0 * p[n - 1] - 4.0 * p[n - 2] + p[n - 3]) * inv2;
    for i in 1..n - 1 {
        out.dp_dx[i] = (p[i + 1] - p[i - 1]) * inv2;
    }

    // Outlet free boundary and fill fraction.
    out.fill.fill(1.0);
    let mut rupture_x = None;
    if u_e != 0.0 {
        let pressurised = |i: usize| p[i] > 0.0;
        let rupture = if u_e > 0.0 {
            (0..n).rev().find(|&i| pressurised(i)).map(|i| i + 1)
        } else {
            (0..n)
                .find(|&i| pressurised(i))
                .and_then(|i| i.checked_sub(1))
        };
        if let Some(r) = rupture.filter(|&r| r < n) {
            rupture_x = Some(x[r]);
            let h_r = h[r];
            let range = if u_e > 0.0 { r..n } else { 0..r + 1 };
            for (f, &hi) in out.fill[range.clone()].iter_mut().zip(&h[range]) {
                *f = (h_r / hi).min(1.0);
            }
        }
    }

    let mut sums = [0.0f64; 7];
    for i in 0..n {
        let wgt = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
        let (pi, hi, ei, gi) = (p[i], h[i], eta[i], out.dp_dx[i]);
        let theta = out.fill[i];
        let tau_m = if u_s == 0.0 {
            0.0
        } else {
            rheology.mid_plane_stress(ei, u_s, hi, gi, pi)
        };
        if !tau_m.is_finite() {
            return Err(EhlError::invalid(
                "eta",
                ei,
                "finite where the surfaces slide, for a rheology without a limiting shear stress",
            ));
        }
        let cap = rheology.stress_cap(pi);
        let tau_c = theta * tau_m;
        let poiseuille = 0.5 * hi * gi;
        let ta = (tau_c + poiseuille).clamp(-cap, cap);
        let tb = (tau_c - poiseuille).clamp(-cap, cap);
        out.tau_couette[i] = tau_m;
        out.tau_a[i] = ta;
        out.tau_b[i] = tb;
        sums[0] += wgt * tau_c;
        sums[1] += wgt * poiseuille;
        sums[2] += wgt * ta;
        sums[3] += wgt * tb;
        sums[4] += wgt * pi;
        sums[5] += wgt * pi * x[i];
        sums[6] += wgt * theta * cap;
    }
    let [fc, fp, fa, fb, load, moment, capacity] = sums.map(|s| s * dx);
    let pressure_centre_m = if load != 0.0 { moment / load } else { 0.0 };
    Ok(TractionForces {
        couette_n_per_m: fc,
        poiseuille_n_per_m: fp,
        on_a_n_per_m: fa,
        on_b_n_per_m: fb,
        friction_coefficient: fc / w,
        rolling_coefficient: fp / w,
        fluid_load_n_per_m: load,
        pressure_centre_m,
        rupture_x_m: rupture_x,
        capacity_n_per_m: capacity,
        couette_power_w_per_m: fc * u_s,
    })
}

#[cfg(test)]
mod tests {
    use super::limiting_shear::LimitingShear;
    use super::newtonian::Newtonian;
    use super::*;

    fn grid(n: usize, a: f64, b: f64) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    /// Couette limit: rigid, isoviscous, parallel gap, no pressure. Plane Couette flow of a
    /// Newtonian fluid has the uniform stress `η u_s/h`, so `F = η u_s ℓ/h` (Newton's law of
    /// viscosity); the trapezoidal rule of a constant is exact, so the tolerance is rounding
    /// (1e-13 relative).
    #[test]
    fn couette_limit_is_exact() {
        let (eta, u_s, h, len) = (0.0411, 3.7, 2.5e-6, 1.2e-3);
        let x = grid(257, -len / 2.0, len / 2.0);
        let n = x.len();
        let (p, hh, ee) = (vec![0.0; n], vec![h; n], vec![eta; n]);
        let prof = FilmProfile {
            x: &x,
            p: &p,
            h: &hh,
            eta: &ee,
        };
        let cond = TractionConditions {
            sliding_speed: u_s,
            entrainment_speed: 5.0,
            load_per_length: 1e4,
        };
        let mut out = TractionProfile::new();
        let f = film_traction(&prof, &cond, &Newtonian, &mut out).unwrap();
        let exact = eta * u_s * len / h;
        assert!((f.couette_n_per_m / exact - 1.0).abs() < 1e-13, "{f:?}");
        assert!((f.on_a_n_per_m / exact - 1.0).abs() < 1e-13);
        assert!((f.on_b_n_per_m / exact - 1.0).abs() < 1e-13);
        assert_eq!(f.poiseuille_n_per_m, 0.0);
        assert_eq!(f.rupture_x_m, None);
        assert!((f.friction_coefficient - exact / 1e4).abs() < 1e-15);
        assert!((f.couette_power_w_per_m - exact * u_s).abs() < 1e-9 * exact * u_s);
        // Per-node stress: η u_s / h everywhere.
        assert!(
            out.tau_a
                .iter()
                .all(|&t| (t / (eta * u_s / h) - 1.0).abs() < 1e-14)
        );
        // Reversing the sliding reverses the traction.
        let rev = TractionConditions {
            sliding_speed: -u_s,
            ..cond
        };
        let g = film_traction(&prof, &rev, &Newtonian, &mut out).unwrap();
        assert!((g.couette_n_per_m + f.couette_n_per_m).abs() < 1e-12 * exact);
    }

    /// Poiseuille part: for a linear pressure ramp in a parallel gap the wall stresses are
    /// `τ_m ± (h/2) dp/dx` exactly (the momentum balance `∂τ/∂z = ∂p/∂x` of the thin film,
    /// integrated across the gap). The central difference of a linear ramp is exact:
    /// tolerance rounding (1e-9 relative).
    #[test]
    fn poiseuille_part_of_a_pressure_ramp() {
        let (eta, u_s, h) = (0.05, 1.0, 1e-6);
        let x = grid(101, 0.0, 1e-3);
        let n = x.len();
        let g = 2e11; // Pa/m
        let p: Vec<f64> = x.iter().map(|&xi| 1e6 + g * xi).collect();
        let (hh, ee) = (vec![h; n], vec![eta; n]);
        let prof = FilmProfile {
            x: &x,
            p: &p,
            h: &hh,
            eta: &ee,
        };
        // u_e = 0: no outlet, full film.
        let cond = TractionConditions {
            sliding_speed: u_s,
            entrainment_speed: 0.0,
            load_per_length: 1e5,
        };
        let mut out = TractionProfile::new();
        let f = film_traction(&prof, &cond, &Newtonian, &mut out).unwrap();
        let tm = eta * u_s / h;
        for i in 0..n {
            assert!(
                (out.dp_dx[i] / g - 1.0).abs() < 1e-9,
                "{i} {}",
                out.dp_dx[i]
            );
            assert!((out.tau_a[i] - (tm + 0.5 * h * g)).abs() < 1e-6 * tm);
            assert!((out.tau_b[i] - (tm - 0.5 * h * g)).abs() < 1e-6 * tm);
        }
        let len = 1e-3;
        assert!((f.poiseuille_n_per_m - 0.5 * h * g * len).abs() < 1e-9 * 0.5 * h * g * len);
        assert!((f.on_a_n_per_m - f.on_b_n_per_m - 2.0 * f.poiseuille_n_per_m).abs() < 1e-9);
        // Centre of pressure of a ramp on [0, ℓ]: ∫p x/∫p, exact for a linear p under the
        // trapezoid rule up to O(Δ²): (p0 ℓ²/2 + g ℓ³/3)/(p0 ℓ + g ℓ²/2).
        let (p0, l) = (1e6, len);
        let xc = (p0 * l * l / 2.0 + g * l.powi(3) / 3.0) / (p0 * l + g * l * l / 2.0);
        assert!(
            (f.pressure_centre_m / xc - 1.0).abs() < 1e-3,
            "{}",
            f.pressure_centre_m
        );
    }

    /// The cavitated outlet: downstream of the last pressurised node the fill fraction is
    /// `h_r/h` (JFO flux continuity `u_e h_r = u_e θ h`), so the Couette traction there is
    /// `η u_s h_r / h²`; upstream it is the full film. Checked against a direct sum (1e-12).
    #[test]
    fn cavitated_outlet_shears_only_its_fluid() {
        let (eta, u_s, r) = (0.04, 2.0, 0.01);
        let x = grid(201, -1e-3, 1e-3);
        let n = x.len();
        let h: Vec<f64> = x.iter().map(|&xi| 1e-6 + xi * xi / (2.0 * r)).collect();
        // A pressure bump on [-0.5 mm, 0.2 mm]: zero downstream of x = 0.2 mm.
        let p: Vec<f64> = x
            .iter()
            .map(|&xi| {
                if (-0.5e-3..0.2e-3).contains(&xi) {
                    1e7 * (1.0 - ((xi + 0.15e-3) / 0.35e-3).powi(2)).max(0.0)
                } else {
                    0.0
                }
            })
            .collect();
        let e = vec![eta; n];
        let prof = FilmProfile {
            x: &x,
            p: &p,
            h: &h,
            eta: &e,
        };
        let cond = TractionConditions {
            sliding_speed: u_s,
            entrainment_speed: 1.0,
            load_per_length: 1e3,
        };
        let mut out = TractionProfile::new();
        let f = film_traction(&prof, &cond, &Newtonian, &mut out).unwrap();
        let last = (0..n).rev().find(|&i| p[i] > 0.0).unwrap();
        let rup = last + 1;
        assert_eq!(f.rupture_x_m, Some(x[rup]));
        let dx = x[1] - x[0];
        let mut expect = 0.0;
        for i in 0..n {
            let wgt = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
            let theta = if i >= rup {
                (h[rup] / h[i]).min(1.0)
            } else {
                1.0
            };
            expect += wgt * theta * eta * u_s / h[i];
        }
        expect *= dx;
        assert!((f.couette_n_per_m / expect - 1.0).abs() < 1e-12);
        assert!(out.fill[..rup].iter().all(|&t| t == 1.0));
        assert!(out.fill[rup + 1..].iter().all(|&t| t < 1.0));
        // Mirror image for u_e < 0: the outlet is at negative x.
        let xm: Vec<f64> = x.iter().map(|v| -v).rev().collect();
        let pm: Vec<f64> = p.iter().rev().copied().collect();
        let hm: Vec<f64> = h.iter().rev().copied().collect();
        let prof_m = FilmProfile {
            x: &xm,
            p: &pm,
            h: &hm,
            eta: &e,
        };
        let cond_m = TractionConditions {
            entrainment_speed: -1.0,
            ..cond
        };
        let g = film_traction(&prof_m, &cond_m, &Newtonian, &mut out).unwrap();
        assert!((g.couette_n_per_m / f.couette_n_per_m - 1.0).abs() < 1e-12);
        assert_eq!(g.rupture_x_m, Some(-x[rup]));
    }

    /// The run-time choice dispatches to the models unchanged (exact).
    #[test]
    fn shear_model_dispatches() {
        use super::eyring::Eyring;
        use super::limiting_shear::LimitingShear;
        let (eta, rate, p) = (2.0, 5e6, 3e8);
        let e = Eyring::default();
        let le = LimitingShear::with_defaults(e);
        assert_eq!(
            ShearModel::Newtonian.shear_stress(eta, rate, p),
            Newtonian.shear_stress(eta, rate, p)
        );
        assert_eq!(
            ShearModel::Eyring(e).mid_plane_stress(eta, 1.0, 1e-6, 1e12, p),
            e.mid_plane_stress(eta, 1.0, 1e-6, 1e12, p)
        );
        assert_eq!(ShearModel::LimitedEyring(le).stress_cap(p), le.limit(p));
        assert_eq!(ShearModel::Eyring(e).stress_cap(p), f64::INFINITY);
        let ln = LimitingShear::with_defaults(Newtonian);
        assert_eq!(
            ShearModel::LimitedNewtonian(ln).shear_stress(1e6, rate, p),
            ln.limit(p)
        );
    }

    /// A viscosity that overflows (`η = ∞` at one node, as Barus' law gives at a high outlet
    /// spike): without sliding no Couette stress, so the forces are those of the finite
    /// profile with that node's viscosity replaced (the Poiseuille term does not involve η);
    /// with sliding, the limiting shear stress at that node, and a refusal naming `eta` for
    /// the Newtonian rheology, whose stress would be infinite.
    #[test]
    fn an_infinite_viscosity_transmits_the_limit_or_nothing() {
        let x = grid(9, 0.0, 1e-3);
        let p: Vec<f64> = (0..9).map(|i| 1e8 * (1.0 + i as f64)).collect();
        let h = vec![1e-6; 9];
        let mut eta = vec![0.1; 9];
        let mut finite = eta.clone();
        eta[4] = f64::INFINITY;
        finite[4] = 1e300;
        let rolling = TractionConditions {
            sliding_speed: 0.0,
            entrainment_speed: 1.0,
            load_per_length: 1e5,
        };
        let lim = LimitingShear::with_defaults(Newtonian);
        let mut out = TractionProfile::new();
        fn prof<'a>(x: &'a [f64], p: &'a [f64], h: &'a [f64], e: &'a [f64]) -> FilmProfile<'a> {
            FilmProfile { x, p, h, eta: e }
        }
        let a = film_traction(&prof(&x, &p, &h, &eta), &rolling, &lim, &mut out).unwrap();
        let b = film_traction(&prof(&x, &p, &h, &finite), &rolling, &lim, &mut out).unwrap();
        assert_eq!(a.couette_n_per_m, 0.0);
        assert_eq!(a.poiseuille_n_per_m, b.poiseuille_n_per_m);
        let sliding = TractionConditions {
            sliding_speed: 1.0,
            ..rolling
        };
        let a = film_traction(&prof(&x, &p, &h, &eta), &sliding, &lim, &mut out).unwrap();
        assert_eq!(out.tau_couette[4], lim.limit(p[4]));
        let b = film_traction(&prof(&x, &p, &h, &finite), &sliding, &lim, &mut out).unwrap();
        assert_eq!(a.couette_n_per_m, b.couette_n_per_m);
        let e = film_traction(&prof(&x, &p, &h, &eta), &sliding, &Newtonian, &mut out).unwrap_err();
        assert!(e.to_string().contains("eta = inf"), "{e}");
    }

    #[test]
    fn rejects_bad_input() {
        let x = grid(5, 0.0, 1.0);
        let ok = vec![1.0; 5];
        let cond = TractionConditions {
            sliding_speed: 1.0,
            entrainment_speed: 1.0,
            load_per_length: 1.0,
        };
        let mut out = TractionProfile::new();
        let run = |x: &[f64], p: &[f64], h: &[f64], e: &[f64], c: &TractionConditions| {
            let prof = FilmProfile { x, p, h, eta: e };
            film_traction(&prof, c, &Newtonian, &mut TractionProfile::new())
        };
        assert!(run(&x, &ok, &ok, &ok, &cond).is_ok());
        let mut bad = ok.clone();
        bad[2] = 0.0;
        let e = run(&x, &ok, &bad, &ok, &cond).unwrap_err().to_string();
        assert!(e.contains('h') && e.contains('0'), "{e}");
        assert!(run(&x, &ok, &ok, &bad, &cond).is_err());
        bad[2] = f64::NAN;
        assert!(run(&x, &bad, &ok, &ok, &cond).is_err());
        assert!(run(&x, &ok[..4], &ok, &ok, &cond).is_err());
        let mut xs = x.clone();
        xs[2] += 0.1;
        assert!(run(&xs, &ok, &ok, &ok, &cond).is_err());
        let c2 = TractionConditions {
            load_per_length: 0.0,
            ..cond
        };
        assert!(
            run(&x, &ok, &ok, &ok, &c2)
                .unwrap_err()
                .to_string()
                .contains("load")
        );
        let c3 = TractionConditions {
            sliding_speed: f64::INFINITY,
            ..cond
        };
        assert!(run(&x, &ok, &ok, &ok, &c3).is_err());
        let prof = FilmProfile {
            x: &x[..2],
            p: &ok[..2],
            h: &ok[..2],
            eta: &ok[..2],
        };
        assert!(film_traction(&prof, &cond, &Newtonian, &mut out).is_err());
    }
}
