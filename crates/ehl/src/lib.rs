//! Line-contact elastohydrodynamic lubrication (EHL): steady and transient solvers.
//!
//! # Conventions
//! - SI units everywhere (m, Pa, Pa·s, m/s, N/m for loads per unit length).
//! - `x` along the rolling direction, the contact centre (smallest undeformed gap) at `x = 0`;
//!   the entrainment (mean) speed `u_e = (u_a + u_b)/2` is signed, positive towards `+x`, so for
//!   `u_e > 0` the inlet is at negative `x`.
//! - Dimensionless (Hertzian) variables `X = x/b`, `P = p/p_H`, `H = hR/b²` with
//!   `b = R√(8W/π)`, `p_H = E′b/(4R)`, `W = w/(E′R)`; Moes' `M`, `L` and film `H_M = (h/R)(2U)^{−1/2}`.
//! - Loads are per unit length of the line contact.
//!
//! # Layout
//! - [`lubricant`]: viscosity and density laws; [`contact`]: geometry, modulus and groups;
//! - [`elastic`]: the deflection integral (direct oracle, FFT); [`fluid`]: the interface
//!   through which the discrete equations see the lubricant;
//! - the discrete problem on one grid (Reynolds with cavitation, film, load balance and their
//!   linearisation), which both solvers consume: [`multigrid`], the Newton–multigrid solver,
//!   and the dense Newton–Raphson oracle (`ehl::newton`, selected by [`Solver::Newton`]);
//! - [`steady`] and [`transient`]: the drivers; [`formulas`]: film-thickness formulas;
//!   [`derived`]: extremes;
//! - [`traction`]: shear stress, friction force and coefficient of a solved profile;
//!   [`roughness`]: asperity contact (Greenwood–Tripp) for mixed lubrication; [`thermal`]:
//!   flash temperature and the inlet thermal factor.

pub mod contact;
pub mod derived;
pub mod elastic;
pub mod error;
pub mod fluid;
pub mod formulas;
pub mod lubricant;
pub mod multigrid;
mod newton;
mod problem;
pub(crate) mod quadrature;
pub mod roughness;
pub mod steady;
pub mod thermal;
pub mod traction;
pub mod transient;

pub use contact::LineContact;
pub use elastic::Elasticity;
pub use error::EhlError;
pub use lubricant::{Density, Lubricant, Viscosity};
pub use problem::WedgeOrder;
pub use steady::{Domain, Solver, SteadyOptions, SteadySolution, solve_steady};
pub use transient::{
    Start, StepResult, TimeLevel, TimeScheme, TransientDomain, TransientError, TransientOptions,
    TransientRun, solve_quasi_steady, solve_quasi_steady_observed, solve_transient,
    solve_transient_observed,
};
