//! What the Moes-map examples share: the map's cells, the contact and lubricant of a cell,
//! the short names of the solver's errors in their tables, and the command-line options
//! common to them.

use ehl::contact::paper_e_prime;
use ehl::{EhlError, LineContact, Lubricant, SteadyOptions, Viscosity};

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

/// The command line of a map example: the grids (the first argument that is not `key=value`),
/// `ms=`, `ls=` (comma lists of the map's M and L), `maxm=` (the largest M solved), `tol=`,
/// `ftol=` (the tolerances, into `opts`), and what is left for the example: its own
/// `key=value` options and the other plain arguments, in order.
pub struct MapArgs {
    pub grids: Vec<usize>,
    pub ms: Vec<f64>,
    pub ls: Vec<f64>,
    pub max_m: f64,
    pub opts: SteadyOptions,
    pub options: Vec<(String, String)>,
    pub positional: Vec<String>,
}

impl MapArgs {
    /// The process's arguments, with `grids` where none are given.
    pub fn parse(grids: &[usize]) -> Self {
        let mut a = Self {
            grids: grids.to_vec(),
            ms: MAP_M.to_vec(),
            ls: MAP_L.to_vec(),
            max_m: f64::INFINITY,
            opts: SteadyOptions::default(),
            options: Vec::new(),
            positional: Vec::new(),
        };
        for (i, arg) in std::env::args().skip(1).enumerate() {
            if let Some((k, v)) = arg.split_once('=') {
                let list =
                    || -> Vec<f64> { v.split(',').map(|x| x.parse().expect("number")).collect() };
                match k {
                    "ms" => a.ms = list(),
                    "ls" => a.ls = list(),
                    "maxm" => a.max_m = v.parse().expect("number"),
                    "tol" => a.opts.multigrid.tolerance = v.parse().expect("number"),
                    "ftol" => a.opts.multigrid.film_tolerance = v.parse().expect("number"),
                    _ => a.options.push((k.to_string(), v.to_string())),
                }
            } else if i == 0 {
                a.grids = arg
                    .split(',')
                    .map(|x| x.parse().expect("node count"))
                    .collect();
            } else {
                a.positional.push(arg);
            }
        }
        a
    }
}
