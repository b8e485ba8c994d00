//! What the Moes-map examples share: the map's cells, the contact and lubricant of a cell,
//! and the short names of the solver's errors in their tables.

use ehl::contact::paper_e_prime;
use ehl::{EhlError, LineContact, Lubricant, Viscosity};

/// The map's Moes M.
pub const MAP_M: [f64; 13] = [
    0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0,
];

/// The map's Moes L.
pub const MAP_L: [f64; 7] = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0];

/// The cell (M, L): the paper's oil and steel (Barus, incompressible), `R = 0.02 m`, unit
/// entrainment speed; `L = 0` isoviscous.
pub fn moes_cell(m: f64, l: f64) -> (LineContact, Lubricant) {
    let paper = Lubricant::paper();
    let lub = if l == 0.0 {
        Lubricant::new(paper.eta0, Viscosity::Constant, paper.density).expect("valid")
    } else {
        paper
    };
    let c = LineContact::from_moes(
        m,
        l,
        0.02,
        paper_e_prime(),
        paper.eta0,
        Lubricant::PAPER_ALPHA,
        1.0,
    )
    .expect("valid Moes point");
    (c, lub)
}

/// The table name of a failed solve (`nc` not converged, `ov` viscosity overflow, `un`
/// unresolved, `fc` film collapsed, `dv` diverged); `None` for any other error.
pub fn error_kind(e: &EhlError) -> Option<&'static str> {
    match e {
        EhlError::NotConverged { .. } => Some("nc"),
        EhlError::Unresolved { .. } => Some("un"),
        EhlError::ViscosityOverflow { .. } => Some("ov"),
        EhlError::FilmCollapsed { .. } => Some("fc"),
        EhlError::Diverged { .. } => Some("dv"),
        _ => None,
    }
}
