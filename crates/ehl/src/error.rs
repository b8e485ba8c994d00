//! Typed errors of the EHL library. Every variant carries the data needed to act on it.

use thiserror::Error;

/// What can go wrong in the EHL library.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum EhlError {
    /// A parameter is outside its valid range.
    #[error("invalid {name} = {value}: must be {valid}")]
    InvalidParameter {
        /// The parameter's name (as the user would spell it).
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The valid range, in words.
        valid: &'static str,
    },
    /// The multigrid (or Newton) iteration did not reach its tolerance.
    #[error(
        "solver did not converge after {cycles} Newton steps: residual {residual:.3e}, load error {load_error:.3e} (tolerance {tolerance:.1e})"
    )]
    NotConverged {
        /// Newton steps performed on the finest grid.
        cycles: usize,
        /// Relative residual reached.
        residual: f64,
        /// Relative load-balance error reached.
        load_error: f64,
        /// The tolerance asked for.
        tolerance: f64,
    },
    /// The iteration did not converge, and the state it stopped at holds a pressurised node
    /// whose viscosity overflows double precision (`η/η₀ > 1.8e308`, `αp > 709.8` for
    /// Barus): at high Moes L on a fine grid the outlet pressure spike, a one-node feature
    /// whose height grows with the grid, reaches pressures no floating-point viscosity holds.
    /// The flow coefficient there is zero, as it is to double precision wherever `αp`
    /// exceeds about 700, and its logarithm and the face coefficients next to it stay finite,
    /// so the overflow does not change the equations; what failed is the iteration's path to
    /// a spike that high. No cell of the Moes map stops so up to 65537 nodes (M ≤ 200,
    /// `docs/steady.md`); M = 50, L = 30 converges there with one node of overflowing
    /// viscosity.
    #[error(
        "solver did not converge after {cycles} Newton steps: the viscosity overflows double precision where P >= {overflow_pressure:.3} p_H ({nodes} of the pressurised nodes; largest pressure P = {p_max:.3} p_H; an outlet pressure spike grows with the grid: solve on fewer nodes): residual {residual:.3e}, load error {load_error:.3e}"
    )]
    ViscosityOverflow {
        /// Newton steps performed on the finest grid.
        cycles: usize,
        /// Pressurised nodes whose viscosity overflows.
        nodes: usize,
        /// Least pressure, in Hertzian pressures, of a node whose viscosity overflows.
        overflow_pressure: f64,
        /// Largest pressure of the state, in Hertzian pressures.
        p_max: f64,
        /// Relative residual reached.
        residual: f64,
        /// Relative load-balance error reached.
        load_error: f64,
    },
    /// The iteration produced a non-finite value (it diverged).
    #[error("solver diverged after {cycles} Newton steps ({what} lost)")]
    Diverged {
        /// Cycles performed.
        cycles: usize,
        /// Which quantity became non-finite.
        what: &'static str,
    },
    /// The converged discrete film is not positive everywhere: the grid cannot resolve so thin
    /// a film (refine the grid or narrow the domain).
    #[error(
        "film collapsed (minimum dimensionless film {h_min:.3e} <= 0 on {nodes} nodes): refine the grid"
    )]
    FilmCollapsed {
        /// Minimum H reached.
        h_min: f64,
        /// Finest-grid nodes.
        nodes: usize,
    },
    /// The grid does not resolve the contact: the discrete problem on it has no film that
    /// carries the load (or none the solver can reach), so no film is reported.
    #[error(
        "the grid does not resolve the contact (Moes M = {moes_m:.4}, L = {moes_l:.4}) on {nodes} nodes ({}): about {nodes_needed} nodes are needed",
        .residual.map_or_else(|| "no converged state".to_string(), |r| format!("residual {r:.3e}"))
    )]
    Unresolved {
        /// Moes load parameter of the contact.
        moes_m: f64,
        /// Moes lubricant parameter.
        moes_l: f64,
        /// Nodes of the grid.
        nodes: usize,
        /// Relative residual the solver reached, when it stopped on one.
        residual: Option<f64>,
        /// Nodes that would resolve the contact on the same domain.
        nodes_needed: usize,
    },
    /// A time step of the transient solver failed.
    #[error("time step {step} (t = {time:.6e} s) failed: {source}")]
    StepFailed {
        /// Index of the time level.
        step: usize,
        /// Time of the level (s).
        time: f64,
        /// Why.
        #[source]
        source: Box<EhlError>,
    },
}

impl EhlError {
    pub(crate) fn invalid(name: &'static str, value: f64, valid: &'static str) -> Self {
        EhlError::InvalidParameter { name, value, valid }
    }
}
