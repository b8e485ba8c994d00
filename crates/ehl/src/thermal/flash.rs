//! Flash temperature of the two surfaces of a line contact: Jaeger's (1942) moving band heat
//! source, with the frictional heat partitioned between the surfaces as Blok (1937) proposed.
//!
//! # The band source
//! A uniform heat flux `q` (W/m²) on the band `|x| ≤ b` enters a half-space (conductivity K,
//! W/(m·K); diffusivity κ = K/(ρc), m²/s) that moves past it at speed `V` (m/s). The steady
//! surface temperature rise is (Jaeger 1942; the moving line-source Green function
//! `(q′/πK) e^{Vξ/2κ} K₀(V|ξ|/2κ)` integrated over the band)
//!
//! ```text
//! T(X) = (q b / K) Θ(X, L),    Θ(X, L) = (1/π) ∫₋₁¹ e^{L(X−X′)} K₀(L|X−X′|) dX′
//!      = (1/(πL)) [G₊(L(1+X)) + G₋(L(1−X))],
//! G₊(z) = z eᶻ (K₀(z) + K₁(z)),   G₋(z) = z e⁻ᶻ (K₀(z) − K₁(z)),
//! ```
//!
//! with `X = x/b` positive downstream (the direction the surface moves) and the Péclet number
//! `L = V b/(2κ)`. The closed form follows from `d G±/dz = e^{±z} K₀(z)`, and its band mean from
//! `∫ z e^{±z} K₀ dz = z² e^{±z}(K₀ ∓ K₁)/3 ∓ z e^{±z} K₁/3`:
//!
//! ```text
//! Θ̄(L) = (1/(3πL²)) [Z (G₊(Z) + G₋(Z)) + Z cosh(Z) K₁(Z) − 1],   Z = 2L.
//! ```
//!
//! The maximum is where `dΘ/dX ∝ e^{z₁}K₀(z₁) − e^{−z₂}K₀(z₂) = 0` (`z₁ = L(1+X)`,
//! `z₂ = L(1−X)`), a strictly decreasing function of X: found by bisection.
//!
//! # Péclet regimes
//! - **High** (`L > 5`, fast source): each surface point is heated for `2b/V` and the heat
//!   goes straight in, `Θ ≈ √(2(1+X)/(πL))`: `Θ_max → 2/√(πL)` at the trailing edge (Blok's
//!   flash temperature `T_max = (2q/K)√(2κb/(πV))`), `Θ̄ → (4/3)/√(πL)`: ∝ `1/√Pe`.
//! - **Low** (`L < 0.1`, quasi-stationary): a stationary band on a half-space has no steady
//!   two-dimensional temperature (the rise grows like the logarithm of time), so the slow source
//!   is the logarithmic limit `Θ̄ → (2/π)(ln(1/L) + 3/2 − γ)`,
//!   `Θ_max → (2/π)(ln(1/L) + 1 + ln 2 − γ)` at `X = 0` (γ Euler's constant).
//! - In between, the closed form. The regime thresholds are Jaeger's (and Archard's 1959).
//!
//! A surface at rest relative to the contact (`V → 0`, e.g. the flat follower where `u_f = ω
//! l″` changes sign) would take an infinite steady rise: the Péclet number is floored at
//! [`FlashOptions::min_peclet`] (default 0.01) and the floor is reported.
//!
//! # Partition and result
//! The frictional heat per unit length `P′ = |F u_s|` (W/m) enters the band `2b` as the uniform
//! flux `q = P′/(2b)`; the fractions `α_a + α_b = 1` make the two **mean** band temperatures
//! equal (Blok's postulate, in Jaeger's mean-temperature form):
//! `α_a = f_b/(f_a + f_b)`, `f_i = b Θ̄(L_i)/K_i`, so `T̄ = q f_a f_b/(f_a + f_b)` on both
//! surfaces; each surface's maximum is `α_i q b Θ_max(L_i)/K_i`. Speeds are those of the
//! surfaces relative to the contact (`u_a`, `u_b` of `crate::traction`); their signs do not
//! matter.
//!
//! Neglected: heat carried by the oil and conducted across the film (all the heat enters the
//! solids); a non-uniform heat flux (the traction is not uniform over the band); the bulk
//! temperature of the bodies (the result is a rise over it); temperature-dependent properties.
//!
//! Defaults: steel, K = 46 W/(m·K), ρ = 7850 kg/m³, c = 460 J/(kg·K) (κ = 1.27e-5 m²/s),
//! typical of bearing and carburising steels (e.g. Incropera & DeWitt, *Fundamentals of Heat
//! and Mass Transfer*, Table A.1: chromium and carbon steels 37–60 W/(m·K)).
//!
//! # References
//! - Blok, H. (1937). Theoretical study of temperature rise at surfaces of actual contact under
//!   oiliness lubricating conditions. *Proc. General Discussion on Lubrication*, IMechE, 2,
//!   222–235.
//! - Jaeger, J. C. (1942). Moving sources of heat and the temperature at sliding contacts.
//!   *J. Proc. R. Soc. N. S. W.* 76, 203–224.
//! - Archard, J. F. (1959). The temperature of rubbing surfaces. *Wear* 2, 438–455.

use super::bessel::scaled_k0_xk1;
use crate::error::EhlError;
use std::f64::consts::PI;

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Thermal properties of a solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolidThermal {
    conductivity: f64,
    density: f64,
    specific_heat: f64,
}

impl SolidThermal {
    /// Steel (see the module docs): 46 W/(m·K), 7850 kg/m³, 460 J/(kg·K).
    pub const STEEL: SolidThermal = SolidThermal {
        conductivity: 46.0,
        density: 7850.0,
        specific_heat: 460.0,
    };

    /// A solid; every property finite and > 0 (W/(m·K), kg/m³, J/(kg·K)).
    pub fn new(
        conductivity_w_per_m_k: f64,
        density_kg_per_m3: f64,
        specific_heat_j_per_kg_k: f64,
    ) -> Result<Self, EhlError> {
        for (name, v, valid) in [
            (
                "conductivity_w_per_m_k",
                conductivity_w_per_m_k,
                "finite and > 0 W/(m·K)",
            ),
            (
                "density_kg_per_m3",
                density_kg_per_m3,
                "finite and > 0 kg/m³",
            ),
            (
                "specific_heat_j_per_kg_k",
                specific_heat_j_per_kg_k,
                "finite and > 0 J/(kg·K)",
            ),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(EhlError::invalid(name, v, valid));
            }
        }
        Ok(Self {
            conductivity: conductivity_w_per_m_k,
            density: density_kg_per_m3,
            specific_heat: specific_heat_j_per_kg_k,
        })
    }

    /// Conductivity K (W/(m·K)).
    pub fn conductivity(&self) -> f64 {
        self.conductivity
    }

    /// Diffusivity `κ = K/(ρc)` (m²/s).
    pub fn diffusivity(&self) -> f64 {
        self.conductivity / (self.density * self.specific_heat)
    }
}

/// The Péclet regime of a surface (thresholds of Jaeger 1942).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PecletRegime {
    /// `L < 0.1`: quasi-stationary, `T ∝ ln(1/L)`.
    Low,
    /// `0.1 ≤ L ≤ 5`.
    Intermediate,
    /// `L > 5`: fast source, `T ∝ 1/√L`.
    High,
}

impl PecletRegime {
    /// Regime of the Péclet number `L = V b/(2κ)`.
    pub fn of(peclet: f64) -> Self {
        if peclet < 0.1 {
            PecletRegime::Low
        } else if peclet > 5.0 {
            PecletRegime::High
        } else {
            PecletRegime::Intermediate
        }
    }

    /// `"low"`, `"intermediate"` or `"high"`.
    pub fn name(self) -> &'static str {
        match self {
            PecletRegime::Low => "low",
            PecletRegime::Intermediate => "intermediate",
            PecletRegime::High => "high",
        }
    }
}

/// `G₊(z) = z eᶻ(K₀ + K₁)` (G₊(0) = 1).
fn g_plus(z: f64) -> f64 {
    if z == 0.0 {
        return 1.0;
    }
    let (ek0, exk1) = scaled_k0_xk1(z);
    z * ek0 + exk1
}

/// `G₋(z) = z e⁻ᶻ(K₀ − K₁)` (G₋(0) = −1).
fn g_minus(z: f64) -> f64 {
    if z == 0.0 {
        return -1.0;
    }
    let (ek0, exk1) = scaled_k0_xk1(z);
    (-2.0 * z).exp() * (z * ek0 - exk1)
}

/// Dimensionless surface rise `Θ(X, L) = T K/(q b)` of the band source at `X = x/b ∈ [−1, 1]`
/// (downstream positive) and Péclet number `L > 0`.
pub fn band_rise(x_over_b: f64, peclet: f64) -> f64 {
    let x = x_over_b.clamp(-1.0, 1.0);
    (g_plus(peclet * (1.0 + x)) + g_minus(peclet * (1.0 - x))) / (PI * peclet)
}

/// Mean and maximum of [`band_rise`] over the band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandRise {
    /// `Θ̄ = ½ ∫₋₁¹ Θ dX`.
    pub mean: f64,
    /// `max Θ`.
    pub max: f64,
    /// Where the maximum is, `X = x/b`.
    pub x_of_max: f64,
}

/// [`BandRise`] at Péclet number `L > 0` (closed-form mean, bisection for the maximum).
pub fn band_rise_summary(peclet: f64) -> BandRise {
    let l = peclet;
    let z = 2.0 * l;
    let exk1 = scaled_k0_xk1(z).1;
    // Z cosh(Z) K₁(Z) = ½ (eᶻ Z K₁)(1 + e^{−2Z}).
    let zcoshk1 = 0.5 * exk1 * (1.0 + (-2.0 * z).exp());
    let mean = (z * (g_plus(z) + g_minus(z)) + zcoshk1 - 1.0) / (3.0 * PI * l * l);
    // dΘ/dX ∝ e^{z₁}K₀(z₁) − e^{−z₂}K₀(z₂), decreasing in X.
    let slope = |x: f64| {
        let (z1, z2) = (l * (1.0 + x), l * (1.0 - x));
        let a = scaled_k0_xk1(z1).0;
        let b = (-2.0 * z2).exp() * scaled_k0_xk1(z2).0;
        a - b
    };
    // To 1e-10 in X (35 halvings): Θ is flat at its maximum, so max Θ is then exact to
    // rounding.
    let (mut lo, mut hi) = (-1.0f64, 1.0f64);
    while hi - lo > 1e-10 {
        let mid = 0.5 * (lo + hi);
        if slope(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let x_of_max = 0.5 * (lo + hi);
    BandRise {
        mean,
        max: band_rise(x_of_max, l),
        x_of_max,
    }
}

/// Low-Péclet asymptote of the mean, `(2/π)(ln(1/L) + 3/2 − γ)`.
pub fn low_peclet_mean(peclet: f64) -> f64 {
    2.0 / PI * ((1.0 / peclet).ln() + 1.5 - EULER_GAMMA)
}

/// High-Péclet asymptote of the mean, `(4/3)/√(πL)`.
pub fn high_peclet_mean(peclet: f64) -> f64 {
    4.0 / 3.0 / (PI * peclet).sqrt()
}

/// Options of [`flash_temperature`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlashOptions {
    /// Floor of the Péclet number (see the module docs), in `[1e-6, 0.1]`.
    pub min_peclet: f64,
}

impl Default for FlashOptions {
    fn default() -> Self {
        Self { min_peclet: 0.01 }
    }
}

/// One surface's flash temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceFlash {
    /// Péclet number `L = |u| b/(2κ)` as given by the speed (before the floor).
    pub peclet: f64,
    /// Regime of the Péclet number used.
    pub regime: PecletRegime,
    /// The floor [`FlashOptions::min_peclet`] was applied.
    pub floored: bool,
    /// Fraction of the frictional heat entering this surface.
    pub heat_fraction: f64,
    /// Mean rise over the band (K).
    pub mean_rise_k: f64,
    /// Maximum rise (K).
    pub max_rise_k: f64,
}

/// Flash temperatures of both surfaces of a line contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlashTemperature {
    /// Uniform heat flux over the band, `P′/(2b)` (W/m²).
    pub heat_flux_w_per_m2: f64,
    /// Surface a (the cam).
    pub a: SurfaceFlash,
    /// Surface b (the follower).
    pub b: SurfaceFlash,
}

/// Flash temperature rises from the frictional power per unit length `power_w_per_m` (W/m,
/// ≥ 0), the Hertzian half-width `half_width_m` (m, > 0), the surface speeds relative to the
/// contact `u_a`, `u_b` (m/s, finite) and the two solids.
pub fn flash_temperature(
    power_w_per_m: f64,
    half_width_m: f64,
    u_a: f64,
    u_b: f64,
    solid_a: &SolidThermal,
    solid_b: &SolidThermal,
    opts: &FlashOptions,
) -> Result<FlashTemperature, EhlError> {
    if !(power_w_per_m.is_finite() && power_w_per_m >= 0.0) {
        return Err(EhlError::invalid(
            "frictional_power_w_per_m",
            power_w_per_m,
            "finite and >= 0 W/m",
        ));
    }
    if !(half_width_m.is_finite() && half_width_m > 0.0) {
        return Err(EhlError::invalid(
            "half_width_m",
            half_width_m,
            "finite and > 0 m",
        ));
    }
    for (name, u) in [("u_a", u_a), ("u_b", u_b)] {
        if !u.is_finite() {
            return Err(EhlError::invalid(name, u, "finite (m/s)"));
        }
    }
    if !(opts.min_peclet.is_finite() && (1e-6..=0.1).contains(&opts.min_peclet)) {
        return Err(EhlError::invalid(
            "min_peclet",
            opts.min_peclet,
            "in [1e-6, 0.1]",
        ));
    }
    let b = half_width_m;
    let q = power_w_per_m / (2.0 * b);
    let surf = |u: f64, s: &SolidThermal| {
        let pe = u.abs() * b / (2.0 * s.diffusivity());
        let used = pe.max(opts.min_peclet);
        let rise = band_rise_summary(used);
        (pe, used, rise, b / s.conductivity())
    };
    let (pe_a, used_a, ra, sa) = surf(u_a, solid_a);
    let (pe_b, used_b, rb, sb) = surf(u_b, solid_b);
    let (fa, fb) = (sa * ra.mean, sb * rb.mean);
    let alpha_a = fb / (fa + fb);
    let alpha_b = 1.0 - alpha_a;
    let mk = |pe: f64, used: f64, r: BandRise, s: f64, alpha: f64| SurfaceFlash {
        peclet: pe,
        regime: PecletRegime::of(used),
        floored: pe < used,
        heat_fraction: alpha,
        mean_rise_k: alpha * q * s * r.mean,
        max_rise_k: alpha * q * s * r.max,
    };
    Ok(FlashTemperature {
        heat_flux_w_per_m2: q,
        a: mk(pe_a, used_a, ra, sa, alpha_a),
        b: mk(pe_b, used_b, rb, sb, alpha_b),
    })
}

#[cfg(test)]
mod tests {
    use super::super::bessel::{scaled_integral, series};
    use super::*;
    use crate::quadrature::tanh_sinh;

    /// `eˣ K₀(x)` for the oracle (series below 2, integral above).
    fn k0_scaled(x: f64) -> f64 {
        if x <= 2.0 {
            x.exp() * series(x).2
        } else {
            scaled_integral(x).0
        }
    }

    /// Jaeger's integral by direct quadrature: `(1/π) ∫₋₁¹ e^{L(X−X′)} K₀(L|X−X′|) dX′`,
    /// split at the logarithmic singularity X′ = X (tanh–sinh on each side).
    fn jaeger_direct(x: f64, l: f64) -> f64 {
        let f = |xp: f64| {
            let d = x - xp;
            if d == 0.0 {
                return 0.0;
            }
            // e^{Ld} K₀(L|d|) = e^{L(d − |d|)} e^{L|d|} K₀(L|d|).
            (l * (d - d.abs())).exp() * k0_scaled(l * d.abs())
        };
        let mut s = 0.0;
        if x > -1.0 {
            s += tanh_sinh(f, -1.0, x, 6);
        }
        if x < 1.0 {
            s += tanh_sinh(f, x, 1.0, 6);
        }
        s / PI
    }

    /// The closed form against the direct quadrature of Jaeger's integral, at Péclet numbers
    /// from 1e-3 to 1000 and across the band (tolerance 1e-9 relative).
    #[test]
    fn closed_form_is_jaegers_integral() {
        for l in [1e-3, 0.05, 0.5, 2.0, 10.0, 50.0, 1000.0] {
            for x in [-1.0, -0.6, 0.0, 0.3, 0.9, 1.0] {
                let a = band_rise(x, l);
                let b = jaeger_direct(x, l);
                assert!((a / b - 1.0).abs() < 1e-9, "L {l} X {x}: {a} vs {b}");
            }
            // The closed-form mean against the quadrature of the closed-form profile.
            let m = tanh_sinh(|x| band_rise(x, l), -1.0, 1.0, 6) / 2.0;
            let s = band_rise_summary(l);
            assert!((s.mean / m - 1.0).abs() < 1e-10, "L {l}: {} vs {m}", s.mean);
            // The maximum is a maximum.
            for x in [s.x_of_max - 1e-3, s.x_of_max + 1e-3] {
                assert!(band_rise(x.clamp(-1.0, 1.0), l) <= s.max * (1.0 + 1e-14));
            }
        }
    }

    /// High-Péclet limit (fast source; Jaeger 1942, Blok 1937): `Θ_max → 2/√(πL)`,
    /// `Θ̄ → (4/3)/√(πL)`. The relative error of the closed form falls like 1/L (the mean:
    /// +1.4 % at L = 10, +0.17 % at 100, +0.018 % at 1000, +0.0019 % at 1e4) and like ln L/L
    /// (the maximum: −2.3 %, −0.36 %, −0.048 %, −0.0061 %); tolerances just above.
    #[test]
    fn high_peclet_limit() {
        let mut prev = f64::INFINITY;
        for (l, tol_mean, tol_max) in [
            (10.0, 0.016, 0.025),
            (100.0, 2e-3, 4e-3),
            (1000.0, 2e-4, 5.5e-4),
            (1e4, 2.1e-5, 6.5e-5),
        ] {
            let s = band_rise_summary(l);
            let e_mean = s.mean / high_peclet_mean(l) - 1.0;
            let e_max = s.max / (2.0 / (PI * l).sqrt()) - 1.0;
            assert!(e_mean > 0.0 && e_mean < tol_mean, "L {l}: mean {e_mean:e}");
            assert!(e_max < 0.0 && -e_max < tol_max, "L {l}: max {e_max:e}");
            assert!(e_mean.abs() < prev);
            prev = e_mean.abs();
            assert!(
                1.0 - s.x_of_max < 3.0 / l,
                "near the trailing edge: {}",
                s.x_of_max
            );
        }
        assert_eq!(PecletRegime::of(10.0), PecletRegime::High);
    }

    /// Low-Péclet limit: `Θ̄ → (2/π)(ln(1/L) + 3/2 − γ)` and `Θ_max → (2/π)(ln(1/L) + 1 +
    /// ln 2 − γ)` at the centre. The error falls faster than L: at L = 0.1 (the regime
    /// threshold) the mean is 0.4 % and the maximum 1.1 % above the asymptote; at L = 1e-3
    /// 2.3e-6 and 1.7e-5 absolute (on Θ ≈ 5); tolerances 2e-3 (L = 1e-3) and 2e-5 (1e-5).
    #[test]
    fn low_peclet_limit() {
        for (l, tol) in [(1e-3, 2e-3), (1e-5, 2e-5)] {
            let s = band_rise_summary(l);
            let d_mean = s.mean - low_peclet_mean(l);
            let max_asym = 2.0 / PI * ((1.0 / l).ln() + 1.0 + 2f64.ln() - EULER_GAMMA);
            let d_max = s.max - max_asym;
            assert!(d_mean.abs() < tol, "L {l}: {d_mean:e}");
            assert!(d_max.abs() < tol, "L {l}: {d_max:e}");
            assert!(s.x_of_max.abs() < 1e-2, "centre: {}", s.x_of_max);
        }
        assert_eq!(PecletRegime::of(0.05), PecletRegime::Low);
    }

    /// Blok's partition: equal mean rises on both surfaces, fractions summing to 1, the heat
    /// going mostly into the faster surface; with equal speeds and solids, half each and the
    /// rise of one surface taking q/2. A surface at rest is floored and reported.
    #[test]
    fn partition_and_flooring() {
        let s = SolidThermal::STEEL;
        let (p, b) = (2000.0, 2e-4);
        let f = flash_temperature(p, b, 10.0, 0.5, &s, &s, &FlashOptions::default()).unwrap();
        assert!((f.a.mean_rise_k / f.b.mean_rise_k - 1.0).abs() < 1e-12);
        assert!((f.a.heat_fraction + f.b.heat_fraction - 1.0).abs() < 1e-15);
        assert!(f.a.heat_fraction > 0.5);
        assert!(f.a.max_rise_k >= f.a.mean_rise_k);
        let g = flash_temperature(p, b, 4.0, -4.0, &s, &s, &FlashOptions::default()).unwrap();
        assert!((g.a.heat_fraction - 0.5).abs() < 1e-15);
        let q = p / (2.0 * b);
        let l = 4.0 * b / (2.0 * s.diffusivity());
        let expect = 0.5 * q * b / s.conductivity() * band_rise_summary(l).mean;
        assert!((g.a.mean_rise_k / expect - 1.0).abs() < 1e-12);
        let h = flash_temperature(p, b, 5.0, 0.0, &s, &s, &FlashOptions::default()).unwrap();
        assert!(h.b.floored && !h.a.floored && h.b.peclet == 0.0);
        assert!(h.b.mean_rise_k.is_finite() && h.b.regime == PecletRegime::Low);
        // No heat, no rise.
        let z = flash_temperature(0.0, b, 5.0, 1.0, &s, &s, &FlashOptions::default()).unwrap();
        assert_eq!(z.a.max_rise_k, 0.0);
    }

    #[test]
    fn rejects_bad_input() {
        let s = SolidThermal::STEEL;
        let o = FlashOptions::default();
        assert!(flash_temperature(-1.0, 1e-4, 1.0, 1.0, &s, &s, &o).is_err());
        assert!(flash_temperature(1.0, 0.0, 1.0, 1.0, &s, &s, &o).is_err());
        assert!(flash_temperature(1.0, 1e-4, f64::NAN, 1.0, &s, &s, &o).is_err());
        let bad = FlashOptions { min_peclet: 0.0 };
        assert!(flash_temperature(1.0, 1e-4, 1.0, 1.0, &s, &s, &bad).is_err());
        let e = SolidThermal::new(46.0, -1.0, 460.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("density"), "{e}");
        assert!((SolidThermal::STEEL.diffusivity() - 1.2739e-5).abs() < 1e-8);
    }
}
