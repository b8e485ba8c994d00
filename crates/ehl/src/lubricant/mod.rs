//! Lubricant rheology: pressure–viscosity and pressure–density laws.
//!
//! A [`Lubricant`] is the ambient viscosity `η₀` (Pa·s) together with a [`Viscosity`] law
//! `η(p)/η₀` and a [`Density`] law `ρ(p)/ρ₀`, both functions of the gauge pressure `p` (Pa,
//! `p ≥ 0`). The solver works with the dimensionless ratios `η̄ = η/η₀` and `ρ̄ = ρ/ρ₀`. The laws
//! are enums so that more (Tait–Doolittle, shear thinning) can be added as variants, each in its
//! own file.
//!
//! Conventions: isothermal, Newtonian; pressure in Pa; `α` in 1/Pa (= m²/N).

pub mod barus;
pub mod dowson_higginson;
pub mod roelands;

use crate::error::EhlError;

/// Pressure–viscosity law `η(p)/η₀`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// Isoviscous: `η = η₀`.
    Constant,
    /// Barus (1893): `η = η₀ exp(α p)`; see [`barus`].
    Barus {
        /// Pressure–viscosity coefficient α (1/Pa).
        alpha: f64,
    },
    /// Roelands (1966) with `z` chosen so that the initial slope equals α; see [`roelands`].
    Roelands {
        /// Pressure–viscosity coefficient α (1/Pa) at p = 0.
        alpha: f64,
    },
}

/// Pressure–density law `ρ(p)/ρ₀`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Density {
    /// `ρ = ρ₀`.
    Incompressible,
    /// Dowson & Higginson (1966); see [`dowson_higginson`].
    DowsonHigginson,
}

/// A Newtonian, isothermal lubricant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lubricant {
    /// Ambient (p = 0) dynamic viscosity η₀ (Pa·s).
    pub eta0: f64,
    /// Pressure–viscosity law.
    pub viscosity: Viscosity,
    /// Pressure–density law.
    pub density: Density,
}

impl Lubricant {
    /// The paper's mineral oil: η₀ = 0.0411 Pa·s, α = 2.42e-8 1/Pa, Barus, incompressible
    /// (Jang 2008, Table 1).
    pub const PAPER_ETA0: f64 = 0.0411;
    /// Pressure–viscosity coefficient of the paper's oil (1/Pa).
    pub const PAPER_ALPHA: f64 = 2.42e-8;

    /// Builds a lubricant, refusing non-finite or non-positive η₀ and negative or non-finite α.
    pub fn new(eta0: f64, viscosity: Viscosity, density: Density) -> Result<Self, EhlError> {
        if !(eta0.is_finite() && eta0 > 0.0) {
            return Err(EhlError::invalid("eta0", eta0, "finite and > 0 Pa·s"));
        }
        match viscosity {
            Viscosity::Constant => {}
            Viscosity::Barus { alpha } | Viscosity::Roelands { alpha } => {
                if !(alpha.is_finite() && alpha >= 0.0) {
                    return Err(EhlError::invalid("alpha", alpha, "finite and >= 0 1/Pa"));
                }
            }
        }
        if let Viscosity::Roelands { alpha } = viscosity {
            roelands::z_from_alpha(eta0, alpha)?;
        }
        Ok(Self {
            eta0,
            viscosity,
            density,
        })
    }

    /// The paper's oil with a Barus law and constant density.
    pub fn paper() -> Self {
        Self {
            eta0: Self::PAPER_ETA0,
            viscosity: Viscosity::Barus {
                alpha: Self::PAPER_ALPHA,
            },
            density: Density::Incompressible,
        }
    }

    /// The pressure–viscosity coefficient α (1/Pa), zero for an isoviscous fluid. Used for the
    /// material parameter `G = α E′`.
    pub fn alpha(&self) -> f64 {
        match self.viscosity {
            Viscosity::Constant => 0.0,
            Viscosity::Barus { alpha } | Viscosity::Roelands { alpha } => alpha,
        }
    }

    /// Dimensionless viscosity `η(p)/η₀` at gauge pressure `p` (Pa).
    pub fn eta_ratio(&self, p: f64) -> f64 {
        self.rheology().eta_ratio(p)
    }

    /// Dimensionless density `ρ(p)/ρ₀` at gauge pressure `p` (Pa).
    pub fn rho_ratio(&self, p: f64) -> f64 {
        self.rheology().rho_ratio(p)
    }

    /// Precomputed constants for fast evaluation inside the solver's sweeps.
    pub fn rheology(&self) -> Rheology {
        let visc = match self.viscosity {
            Viscosity::Constant => ViscLaw::Constant,
            Viscosity::Barus { alpha } => ViscLaw::Barus { alpha },
            Viscosity::Roelands { alpha } => {
                let z = roelands::z_from_alpha(self.eta0, alpha).unwrap_or(0.0);
                ViscLaw::Roelands {
                    a: self.eta0.ln() + roelands::LN_ETA_INF_NEG,
                    z,
                }
            }
        };
        Rheology {
            visc,
            density: self.density,
        }
    }
}

/// Rheology with its constants resolved (no logarithms of η₀ in the hot loop).
#[derive(Debug, Clone, Copy)]
pub struct Rheology {
    visc: ViscLaw,
    density: Density,
}

#[derive(Debug, Clone, Copy)]
enum ViscLaw {
    Constant,
    Barus { alpha: f64 },
    Roelands { a: f64, z: f64 },
}

impl Rheology {
    #[inline]
    pub fn eta_ratio(&self, p: f64) -> f64 {
        let p = p.max(0.0);
        match self.visc {
            ViscLaw::Constant => 1.0,
            ViscLaw::Barus { alpha } => barus::eta_ratio(alpha, p),
            ViscLaw::Roelands { a, z } => roelands::eta_ratio_with(a, z, p),
        }
    }

    /// `ln(η/η₀)` at gauge pressure `p` (Pa): finite where [`Self::eta_ratio`] overflows,
    /// clamped at `p = 0` as it is.
    #[inline]
    pub fn ln_eta_ratio(&self, p: f64) -> f64 {
        let p = p.max(0.0);
        match self.visc {
            ViscLaw::Constant => 0.0,
            ViscLaw::Barus { alpha } => alpha * p,
            ViscLaw::Roelands { a, z } => a * ((1.0 + p / roelands::P0).powf(z) - 1.0),
        }
    }

    #[inline]
    pub fn rho_ratio(&self, p: f64) -> f64 {
        match self.density {
            Density::Incompressible => 1.0,
            Density::DowsonHigginson => dowson_higginson::rho_ratio(p.max(0.0)),
        }
    }

    /// `d ln(η̄)/dp` (1/Pa) at gauge pressure `p`: the right derivative at `p = 0`, zero for
    /// `p < 0` (where [`Self::eta_ratio`] is clamped). Used by the Newton Jacobian.
    #[inline]
    pub fn d_ln_eta_dp(&self, p: f64) -> f64 {
        if p < 0.0 {
            return 0.0;
        }
        match self.visc {
            ViscLaw::Constant => 0.0,
            ViscLaw::Barus { alpha } => alpha,
            ViscLaw::Roelands { a, z } => roelands::d_ln_eta_dp_with(a, z, p),
        }
    }

    /// `dρ̄/dp` (1/Pa) at gauge pressure `p`: the right derivative at `p = 0`, zero for `p < 0`.
    #[inline]
    pub fn d_rho_dp(&self, p: f64) -> f64 {
        if p < 0.0 {
            return 0.0;
        }
        match self.density {
            Density::Incompressible => 0.0,
            Density::DowsonHigginson => dowson_higginson::d_rho_dp(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_parameters() {
        assert!(Lubricant::new(-1.0, Viscosity::Constant, Density::Incompressible).is_err());
        assert!(Lubricant::new(f64::NAN, Viscosity::Constant, Density::Incompressible).is_err());
        let e = Lubricant::new(
            0.04,
            Viscosity::Barus { alpha: -1e-8 },
            Density::Incompressible,
        )
        .unwrap_err();
        assert!(e.to_string().contains("alpha"), "{e}");
    }

    /// The analytic derivatives against central differences (relative 1e-6).
    #[test]
    fn derivatives_match_finite_differences() {
        for v in [
            Viscosity::Constant,
            Viscosity::Barus { alpha: 2e-8 },
            Viscosity::Roelands { alpha: 2e-8 },
        ] {
            for d in [Density::Incompressible, Density::DowsonHigginson] {
                let r = Lubricant::new(0.04, v, d).unwrap().rheology();
                for p in [1e6, 1e8, 5e8, 1.2e9] {
                    let h = 1e-4 * p;
                    let fd_eta =
                        ((r.eta_ratio(p + h)).ln() - (r.eta_ratio(p - h)).ln()) / (2.0 * h);
                    let fd_rho = (r.rho_ratio(p + h) - r.rho_ratio(p - h)) / (2.0 * h);
                    let (a, b) = (r.d_ln_eta_dp(p), r.d_rho_dp(p));
                    assert!(
                        (a - fd_eta).abs() <= 1e-6 * a.abs().max(1e-12),
                        "{v:?} {p}: {a} {fd_eta}"
                    );
                    assert!(
                        (b - fd_rho).abs() <= 1e-6 * b.abs().max(1e-18),
                        "{d:?} {p}: {b} {fd_rho}"
                    );
                }
            }
        }
    }

    #[test]
    fn laws_at_zero_pressure_are_unity() {
        for v in [
            Viscosity::Constant,
            Viscosity::Barus { alpha: 2e-8 },
            Viscosity::Roelands { alpha: 2e-8 },
        ] {
            for d in [Density::Incompressible, Density::DowsonHigginson] {
                let l = Lubricant::new(0.04, v, d).unwrap();
                assert!((l.eta_ratio(0.0) - 1.0).abs() < 1e-14);
                assert!((l.rho_ratio(0.0) - 1.0).abs() < 1e-14);
            }
        }
    }
}
