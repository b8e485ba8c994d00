//! The lubricant as the discrete equations see it: one interface for every fluid model.
//!
//! The Reynolds equation needs, at each node, the density ratio `ρ̄ = ρ/ρ₀`, the viscosity
//! ratio `η̄ = η/η₀` and the flow factor `φ` that multiplies the Newtonian Poiseuille flow, so
//! that the dimensionless flow coefficient is `ε = ρ̄ φ H³/(η̄ λ)` (`docs/formulation.md` §6),
//! together with their derivatives for the Newton and multigrid linearisations. A [`Fluid`]
//! returns all of them from the local state: gauge pressure `p` (Pa), film `h` (m) and sliding
//! speed `u_s` (m/s). The solvers call nothing else, so a new rheology (a shear-thinning flow
//! factor, a Tait–Doolittle viscosity) is a new implementation of this trait, not an edit of
//! the solvers.
//!
//! Conventions: pressures below zero are treated as zero (the laws are clamped, and their
//! derivatives there are zero); at `p = 0` the right derivative is returned.
//!
//! The one implementation here is the Newtonian, isothermal fluid of [`crate::lubricant`]
//! (`φ = 1`): its laws are Barus or Roelands for the viscosity and incompressible or
//! Dowson–Higginson for the density.

use crate::lubricant::Rheology;

/// The fluid's properties at one point, with their derivatives (SI, per Pa and per m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluidState {
    /// Density ratio `ρ̄ = ρ/ρ₀`.
    pub rho: f64,
    /// `dρ̄/dp` (1/Pa).
    pub d_rho_dp: f64,
    /// Viscosity ratio `η̄ = η/η₀`.
    pub eta: f64,
    /// `ln η̄` (finite where `η̄` overflows).
    pub ln_eta: f64,
    /// `d ln η̄/dp` (1/Pa).
    pub d_ln_eta_dp: f64,
    /// Flow factor `φ` multiplying the Newtonian Poiseuille flow (1 for a Newtonian fluid).
    pub flow: f64,
    /// `d ln φ/dp` (1/Pa).
    pub d_ln_flow_dp: f64,
    /// `d ln φ/dh` (1/m).
    pub d_ln_flow_dh: f64,
}

/// A lubricant model for the discrete equations.
pub trait Fluid: Sync {
    /// The properties at gauge pressure `p` (Pa), film `h` (m) and sliding speed `u_s` (m/s).
    fn state(&self, p: f64, h: f64, u_s: f64) -> FluidState;

    /// The same fluid as the concrete [`Rheology`], where it is one: the solvers' loops over
    /// the nodes then call it directly (inlined) instead of through the trait object.
    fn as_rheology(&self) -> Option<&Rheology> {
        None
    }
}

impl Fluid for Rheology {
    #[inline]
    fn state(&self, p: f64, _h: f64, _u_s: f64) -> FluidState {
        FluidState {
            rho: self.rho_ratio(p),
            d_rho_dp: self.d_rho_dp(p),
            eta: self.eta_ratio(p),
            ln_eta: self.ln_eta_ratio(p),
            d_ln_eta_dp: self.d_ln_eta_dp(p),
            flow: 1.0,
            d_ln_flow_dp: 0.0,
            d_ln_flow_dh: 0.0,
        }
    }

    fn as_rheology(&self) -> Option<&Rheology> {
        Some(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lubricant::{Density, Lubricant, Viscosity};

    /// The Newtonian fluid returns the laws of [`Rheology`] and a unit flow factor.
    #[test]
    fn newtonian_state_is_the_rheology() {
        let r = Lubricant::new(
            0.04,
            Viscosity::Roelands { alpha: 2e-8 },
            Density::DowsonHigginson,
        )
        .unwrap()
        .rheology();
        for p in [0.0, 1e8, 6e8] {
            let s = r.state(p, 1e-6, 3.0);
            assert_eq!(s.rho, r.rho_ratio(p));
            assert_eq!(s.eta, r.eta_ratio(p));
            assert_eq!(s.d_ln_eta_dp, r.d_ln_eta_dp(p));
            assert_eq!(s.d_rho_dp, r.d_rho_dp(p));
            assert_eq!((s.flow, s.d_ln_flow_dp, s.d_ln_flow_dh), (1.0, 0.0, 0.0));
        }
    }
}
