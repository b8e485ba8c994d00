//! `camehl steady`: one steady, isothermal, smooth line contact.
//!
//! Two ways to state the contact:
//! - dimensional: `--load-per-length` w (N/m), `--radius` R (m, reduced), `--speed` u_e (m/s,
//!   signed mean entrainment speed), `--e-prime` E′ (Pa) and the lubricant `--eta0` η₀ (Pa·s),
//!   `--alpha` α (1/Pa); defaults are the paper's oil and steel (η₀ = 0.0411 Pa·s,
//!   α = 2.42e-8 1/Pa, E = 200 GPa, ν = 0.3 on both bodies ⇒ E′ = 219.8 GPa) with
//!   R = 0.02 m, w = 1e5 N/m, u_e = 1 m/s (Moes M ≈ 5.3, L ≈ 11);
//! - dimensionless: `--moes-m M --moes-l L`; the load and speed are chosen for the given
//!   `--radius`, `--e-prime`, `--eta0` and `--alpha` (`U = ½(L/G)⁴`, `W = M√(2U)`); `L = 0`
//!   is the isoviscous case, with the speed from `--speed`.
//!
//! Flags are parsed by clap ([`Args`]) and validated into the library's types in a second
//! step ([`Args::validate`]); bad values are [`crate::util::InputError`]s (exit status 2) that
//! name the option, the value and the valid range. A solve that does not converge exits
//! with status 1 and prints the residual it reached.

use crate::bail_input;
use crate::groups::{Feed, blame};
use crate::output::Table;
use anyhow::Context;
use ehl::contact::paper_e_prime;
use ehl::derived::ContactGroups;
use ehl::multigrid::{MultigridOptions, auto_levels};
use ehl::{Density, Domain, Elasticity, LineContact, Lubricant, Solver, SteadyOptions, Viscosity};
use serde::Serialize;
use std::path::PathBuf;

/// Default reduced radius (m), also the reference radius of `--moes-m/--moes-l`.
const DEFAULT_RADIUS: f64 = 0.02;
/// Default load per unit length (N/m).
const DEFAULT_LOAD: f64 = 1e5;
/// Default mean entrainment speed (m/s).
const DEFAULT_SPEED: f64 = 1.0;

use spec::raw::{
    DensityName as DensityArg, MethodName as MethodArg, ViscosityName as ViscosityArg,
};

/// Solve one steady line contact and print its film, pressure and the formulas' predictions.
#[derive(Debug, Clone, clap::Args)]
#[command(
    after_help = "Dimensionless input: --moes-m/--moes-l keep --radius (default 0.02 m), --e-prime \
(default 219.8 GPa, steel E = 200 GPa, nu = 0.3), --eta0 (default 0.0411 Pa s) and --alpha \
(default 2.42e-8 1/Pa, the paper's oil) and choose the speed U = (L/G)^4/2 and load \
W = M (2U)^(1/2), G = alpha E'. L = 0 means isoviscous (viscosity constant), with the speed \
from --speed.",
    allow_negative_numbers = true
)]
pub struct Args {
    /// Load per unit length w (N/m), > 0.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "N_PER_M",
        conflicts_with = "moes_m"
    )]
    load_per_length: Option<f64>,
    /// Reduced radius of curvature R (m), > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "M", default_value_t = DEFAULT_RADIUS)]
    radius: f64,
    /// Mean entrainment speed u_e (m/s), non-zero; negative carries the fluid towards -x.
    #[arg(long, allow_hyphen_values = true, value_name = "M_PER_S")]
    speed: Option<f64>,
    /// Ambient viscosity eta0 (Pa s), > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "PA_S", default_value_t = Lubricant::PAPER_ETA0)]
    eta0: f64,
    /// Pressure-viscosity coefficient alpha (1/Pa), >= 0.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "PER_PA",
        default_value = "2.42e-8"
    )]
    alpha: f64,
    /// Reduced modulus E' (Pa), > 0 [default: 219.8e9, steel on steel].
    #[arg(long, allow_hyphen_values = true, value_name = "PA")]
    e_prime: Option<f64>,
    /// Pressure-viscosity law.
    #[arg(long, value_enum, default_value_t = ViscosityArg::Barus)]
    viscosity: ViscosityArg,
    /// Pressure-density law.
    #[arg(long, value_enum, default_value_t = DensityArg::Incompressible)]
    density: DensityArg,
    /// Rigid surfaces (no elastic deflection).
    #[arg(long)]
    rigid: bool,
    /// Moes load parameter M = W (2U)^(-1/2), > 0 (with --moes-l).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "M",
        requires = "moes_l"
    )]
    moes_m: Option<f64>,
    /// Moes lubricant parameter L = G (2U)^(1/4), >= 0 (with --moes-m); 0 = isoviscous.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "L",
        requires = "moes_m"
    )]
    moes_l: Option<f64>,
    /// Nodes on the finest grid, 2^k m + 1 (e.g. 257, 513, 1025).
    #[arg(long, value_name = "N", default_value_t = SteadyOptions::default().nodes)]
    nodes: usize,
    /// Domain XMIN,XMAX in Hertzian half-widths for u_e > 0 (mirrored for u_e < 0); must
    /// contain [-1, 1] [default: auto, -4.5,1.5 or wider upstream for thick films].
    #[arg(long, value_name = "XMIN,XMAX", allow_hyphen_values = true)]
    domain: Option<String>,
    /// Multigrid levels [default: coarsest grid of about 33 nodes].
    #[arg(long, value_name = "LEVELS")]
    levels: Option<usize>,
    /// Maximum Newton steps on the finest grid, >= 1.
    #[arg(long, value_name = "STEPS", default_value_t = MultigridOptions::default().max_iterations)]
    max_iterations: usize,
    /// Convergence tolerance on the relative residual and the relative load error, in
    /// [1e-14, 1e-3]. The solver also stops only when the estimated error of the films is below
    /// 1e-6 of the minimum film.
    #[arg(long, value_name = "TOL", default_value_t = MultigridOptions::default().tolerance)]
    tolerance: f64,
    /// Algorithm.
    #[arg(long, value_enum, default_value_t = MethodArg::Multigrid)]
    method: MethodArg,
    /// Print one JSON object to stdout instead of the summary.
    #[arg(long)]
    json: bool,
    /// Write the finest-grid profile as CSV: x_m, X, p_pa, P, h_m, H, viscosity_pa_s,
    /// density_ratio.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    #[command(flatten)]
    friction: crate::steady_friction::FrictionArgs,
    /// Configuration file (TOML, the sections of `camehl cycle`): every section is validated;
    /// `[lubricant]`, the modulus of `[materials]` and `[numerics] nodes, method,
    /// max_iterations, tolerance` replace the defaults of the flags not given.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
}

/// Validated settings.
#[derive(Debug)]
struct Settings {
    contact: LineContact,
    lubricant: Lubricant,
    options: SteadyOptions,
    friction: crate::steady_friction::FrictionSettings,
}

fn positive(name: &str, v: f64, unit: &str) -> anyhow::Result<f64> {
    if !(v.is_finite() && v > 0.0) {
        bail_input!("{name} = {v:?}: must be finite and > 0 {unit}");
    }
    Ok(v)
}

/// Parses `XMIN,XMAX`.
fn parse_domain(s: &str) -> anyhow::Result<(f64, f64)> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let parsed: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
    match parsed.as_deref() {
        Some(&[a, b]) if a.is_finite() && b.is_finite() => {
            if !(a < -1.0 && b > 1.0) {
                bail_input!(
                    "--domain = {s}: must contain the Hertzian contact, XMIN < -1 and XMAX > 1 (half-widths)"
                );
            }
            Ok((a, b))
        }
        _ => bail_input!(
            "--domain = {s}: must be two finite numbers XMIN,XMAX with XMIN < -1 < 1 < XMAX"
        ),
    }
}

impl Args {
    fn validate(&self) -> anyhow::Result<Settings> {
        if let Some(p) = &self.profile {
            crate::util::check_output_file("--profile", p)?;
        }
        let radius = positive("--radius", self.radius, "m")?;
        let eta0 = positive("--eta0", self.eta0, "Pa s")?;
        let e_prime = positive(
            "--e-prime",
            self.e_prime.unwrap_or_else(paper_e_prime),
            "Pa",
        )?;
        if !(self.alpha.is_finite() && self.alpha >= 0.0) {
            bail_input!("--alpha = {:?}: must be finite and >= 0 1/Pa", self.alpha);
        }
        if let Some(u) = self.speed
            && !(u.is_finite() && u != 0.0)
        {
            bail_input!(
                "--speed = {u:?}: must be finite and non-zero m/s (a steady film needs entrainment)"
            );
        }
        let speed = self.speed.unwrap_or(DEFAULT_SPEED);
        let mut viscosity = self.viscosity;
        let alpha = if viscosity == ViscosityArg::Constant || self.moes_l == Some(0.0) {
            0.0
        } else {
            self.alpha
        };
        // The contact from the options, and the groups it gives (`Err`: why they cannot be
        // represented). `v` = [w or M, L, R, u_e, E', eta0].
        let contact_of = |v: &[f64], moes: bool| -> Result<LineContact, String> {
            let c = if moes {
                let c = LineContact::from_moes(v[0], v[1], v[2], v[4], v[5], alpha, v[3].abs())
                    .map_err(|e| match e {
                        ehl::EhlError::InvalidParameter { name, value, .. } => {
                            format!("{name} = {}", crate::util::num(value))
                        }
                        other => other.to_string(),
                    })?;
                // The sign of the speed carries over (from_moes returns u_e > 0).
                LineContact {
                    entrainment_speed: c.entrainment_speed * v[3].signum(),
                    ..c
                }
            } else {
                LineContact::new(v[0], v[2], v[3], v[4]).map_err(|e| e.to_string())?
            };
            ContactGroups::new(
                c.load_per_length,
                c.radius,
                c.entrainment_speed,
                c.e_prime,
                v[5],
                alpha,
            )
            .check()
            .map_err(|(name, value)| format!("{name} = {}", crate::util::num(value)))?;
            Ok(c)
        };
        let (values, feeds, moes) = match (self.moes_m, self.moes_l) {
            (Some(m), Some(l)) => {
                if !(m.is_finite() && m > 0.0) {
                    bail_input!("--moes-m = {m:?}: must be finite and > 0");
                }
                if !(l.is_finite() && l >= 0.0) {
                    bail_input!("--moes-l = {l:?}: must be finite and >= 0 (0 = isoviscous)");
                }
                if l == 0.0 {
                    viscosity = ViscosityArg::Constant;
                } else if self.alpha == 0.0 || viscosity == ViscosityArg::Constant {
                    bail_input!(
                        "--moes-l = {l:?}: needs a piezoviscous fluid (--alpha > 0, --viscosity barus|roelands); use --moes-l 0 for isoviscous"
                    );
                }
                (
                    [m, l, radius, speed, e_prime, eta0],
                    vec![
                        ("--moes-l", l, if l == 0.0 { 0.0 } else { 10.0 }),
                        ("--moes-m", m, 5.0),
                    ],
                    true,
                )
            }
            _ => {
                let w = positive(
                    "--load-per-length",
                    self.load_per_length.unwrap_or(DEFAULT_LOAD),
                    "N/m",
                )?;
                (
                    [w, 0.0, radius, speed, e_prime, eta0],
                    vec![("--load-per-length", w, DEFAULT_LOAD)],
                    false,
                )
            }
        };
        let contact = match contact_of(&values, moes) {
            Ok(c) => c,
            Err(why) => {
                // Blame the option whose reference value makes the groups representable:
                // the Moes or load option first, then the dimensional ones.
                let mut all: Vec<(&str, f64, f64, usize)> = feeds
                    .iter()
                    .map(|&(o, v, r)| (o, v, r, if o == "--moes-l" { 1 } else { 0 }))
                    .collect();
                all.extend([
                    ("--speed", speed, DEFAULT_SPEED.copysign(speed), 3),
                    ("--radius", radius, DEFAULT_RADIUS, 2),
                    ("--eta0", eta0, Lubricant::PAPER_ETA0, 5),
                    ("--e-prime", e_prime, paper_e_prime(), 4),
                ]);
                let list: Vec<Feed<'_>> = all
                    .iter()
                    .map(|&(option, value, reference, _)| Feed {
                        option,
                        value,
                        reference,
                    })
                    .collect();
                let blamed = blame(&list, |vs| {
                    let mut v = values;
                    for (k, &(_, _, _, slot)) in all.iter().enumerate() {
                        v[slot] = vs[k];
                    }
                    contact_of(&v, moes).is_ok()
                });
                let given: Vec<String> = all
                    .iter()
                    .map(|(o, v, _, _)| format!("{o} {}", crate::util::num(*v)))
                    .collect();
                match blamed {
                    Some((k, bound)) => bail_input!(
                        "{} = {}: gives the contact a {why}, outside the range the solver \
                         can represent (each group within 1e-100..1e100); valid with the \
                         other options: {bound}",
                        all[k].0,
                        crate::util::num(all[k].1)
                    ),
                    None => bail_input!(
                        "{}: give the contact a {why}, outside the range the solver can \
                         represent; valid: options whose groups are within 1e-100..1e100",
                        given.join(", ")
                    ),
                }
            }
        };
        let law = match viscosity {
            ViscosityArg::Constant => Viscosity::Constant,
            ViscosityArg::Barus => Viscosity::Barus { alpha: self.alpha },
            ViscosityArg::Roelands => Viscosity::Roelands { alpha: self.alpha },
        };
        let density = match self.density {
            DensityArg::Incompressible => Density::Incompressible,
            DensityArg::DowsonHigginson => Density::DowsonHigginson,
        };
        let lubricant = match Lubricant::new(eta0, law, density) {
            Ok(l) => l,
            Err(e) => bail_input!("lubricant (--eta0, --alpha, --viscosity): {e}"),
        };
        let domain = match &self.domain {
            Some(s) => {
                let (a, b) = parse_domain(s)?;
                Domain::Fixed(a, b)
            }
            None => Domain::Auto,
        };
        let n = self.nodes;
        if n < 5 {
            bail_input!(
                "--nodes = {n}: must be >= 5 and of the form 2^k m + 1 (e.g. 257, 513, 1025)"
            );
        }
        let method = match self.method {
            MethodArg::Multigrid => Solver::Multigrid,
            MethodArg::Newton => Solver::Newton,
        };
        let max_levels = auto_levels(n, 5);
        if let Some(lv) = self.levels {
            if method == Solver::Newton {
                bail_input!(
                    "--levels = {lv}: must not be given with --method newton (single grid)"
                );
            }
            if lv < 1 || lv > max_levels {
                bail_input!(
                    "--levels = {lv}: with --nodes {n} must be between 1 and {max_levels} (nodes = 2^(levels-1) m + 1 with m >= 4)"
                );
            }
        } else if method == Solver::Multigrid && !(n - 1).is_multiple_of(2) {
            bail_input!(
                "--nodes = {n}: must be 2^k m + 1 with k >= 1 for the multigrid (e.g. 257, 513, 1025)"
            );
        }
        if self.max_iterations < 1 {
            bail_input!("--max-iterations = {}: must be >= 1", self.max_iterations);
        }
        check_resources(n, self.max_iterations, method, self.levels)?;
        if !(1e-14..=1e-3).contains(&self.tolerance) {
            bail_input!(
                "--tolerance = {:?}: must be between 1e-14 and 1e-3",
                self.tolerance
            );
        }
        let mut options = SteadyOptions::default();
        options.nodes = n;
        options.domain = domain;
        options.solver = method;
        options.elasticity = if self.rigid {
            Elasticity::Rigid
        } else {
            Elasticity::Elastic
        };
        options.multigrid.levels = self.levels;
        options.multigrid.max_iterations = self.max_iterations;
        options.multigrid.tolerance = self.tolerance;
        let friction = self.friction.validate(contact.e_prime)?;
        options.roughness = friction.roughness;
        Ok(Settings {
            contact,
            lubricant,
            options,
            friction,
        })
    }
}

/// Refuses a node or Newton-step count whose memory or worst-case work exceeds the budgets
/// ([`crate::limits`]), and a multigrid node count with a poor hierarchy.
fn check_resources(
    n: usize,
    steps: usize,
    solver: Solver,
    levels: Option<usize>,
) -> anyhow::Result<()> {
    use crate::limits::{Cost, check_budget, ehl_state_bytes, ehl_work_s, largest_good_at_most};
    let newton = solver == Solver::Newton;
    let mg = MultigridOptions::default();
    // The coarsest grid, factored densely at every Newton step.
    let coarse = |n: f64| match levels {
        Some(lv) => (n - 1.0) / 2f64.powi(lv as i32 - 1) + 1.0,
        None => crate::limits::MAX_COARSEST_NODES as f64,
    };
    let cost = |n: f64, steps: f64| {
        if newton {
            Cost {
                memory: ehl_state_bytes(n, true),
                work: ehl_work_s(n, ehl::steady::NEWTON_MAX_ITERATIONS as f64, 1.0, true),
            }
        } else {
            let nc = coarse(n);
            // Every Newton step up to its FGMRES limit of multigrid cycles.
            let cycles = steps * mg.krylov_iterations as f64;
            Cost {
                memory: ehl_state_bytes(n, false) + 16.0 * nc * nc,
                work: ehl_work_s(n, cycles, 1.0, false) + ehl_work_s(nc, steps, 1.0, true),
            }
        }
    };
    let c = steps as f64;
    // The node count is judged at no more than the default step limit, so that a large
    // --max-iterations is blamed on --max-iterations.
    let c_nodes = c.min(mg.max_iterations as f64);
    check_budget(
        "--nodes",
        &n.to_string(),
        n as f64,
        5.0,
        |v| cost(v, c_nodes),
        |v| match (newton, largest_good_at_most(v)) {
            (true, _) => format!("--nodes <= {}", v.floor()),
            (false, Some(g)) => format!("--nodes <= {g}"),
            (false, None) => "none".into(),
        },
    )?;
    if !newton && levels.is_none() {
        crate::limits::check_hierarchy("--nodes", n)?;
    }
    check_budget(
        "--max-iterations",
        &steps.to_string(),
        c,
        1.0,
        |v| cost(n as f64, v),
        |v| format!("--max-iterations <= {}", v.floor()),
    )
}

/// The `--json` object.
#[derive(Debug, Serialize)]
struct Report {
    h_central_m: f64,
    h_min_m: f64,
    x_h_min_m: f64,
    p_max_pa: f64,
    x_p_max_m: f64,
    p_spike_pa: Option<f64>,
    x_p_spike_m: Option<f64>,
    p_hertz_pa: f64,
    b_hertz_m: f64,
    moes_m: f64,
    moes_l: f64,
    h_central_moes: f64,
    h_min_moes: f64,
    load_per_length_n_per_m: f64,
    radius_m: f64,
    speed_m_per_s: f64,
    e_prime_pa: f64,
    eta0_pa_s: f64,
    alpha_per_pa: f64,
    hamrock_w: f64,
    hamrock_u: f64,
    hamrock_g: f64,
    rigid: bool,
    formulas: Formulas,
    solver: SolverReport,
    /// Whether the grid resolves the contact ([`ehl::derived::resolution`] with the solved
    /// central film).
    resolution: ResolutionReport,
    /// Traction, asperity contact and friction (`crate::steady_friction`).
    friction: crate::steady_friction::FrictionReport,
}

/// The `resolution` object of the JSON.
#[derive(Debug, Serialize)]
struct ResolutionReport {
    nodes_per_hertz_width: f64,
    nodes_per_inlet_length: f64,
    adequate: bool,
    /// The fewest nodes (a good multigrid count) that resolve it on the same domain.
    nodes_needed: Option<usize>,
}

/// Film-thickness formulas at the same contact (m). The Hamrock-group fits need G > 0:
/// `null` for an isoviscous fluid.
#[derive(Debug, Serialize)]
struct Formulas {
    pan_hamrock_h_min_m: Option<f64>,
    pan_hamrock_h_central_m: Option<f64>,
    dowson_higginson_h_min_m: Option<f64>,
    moes_h_central_m: f64,
}

#[derive(Debug, Serialize)]
struct SolverReport {
    nodes: usize,
    levels: usize,
    /// Newton steps on the finest grid.
    iterations: usize,
    /// Newton steps of the watchdog line search on the finest grid, besides `iterations`.
    watchdog_steps: usize,
    /// Multigrid cycles on the finest grid (Newton: its steps).
    cycles: usize,
    /// Work in units of one FFT deflection on the finest grid.
    work_units: f64,
    residual: f64,
    load_error: f64,
    /// Estimated algebraic error of the films, relative to the minimum film.
    film_error: f64,
    convergence_factor: f64,
    converged: bool,
    /// The algorithm that produced the solution.
    method: &'static str,
    domain: [f64; 2],
    residual_history: Vec<f64>,
}

/// Runs the subcommand.
pub fn run(args: &Args, given: &dyn Fn(&str) -> bool) -> anyhow::Result<()> {
    let (report, sol, eta0) = solve(args, given)?;
    if let Some(path) = &args.profile {
        profile_table(&sol, eta0)?
            .write_csv(path)
            .with_context(|| format!("writing --profile {}", path.display()))?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_summary(&report);
    }
    Ok(())
}

/// The `--json` object as a value and the profile table (the `--profile` columns).
pub(crate) fn solve_to_value(
    args: &Args,
    given: &dyn Fn(&str) -> bool,
) -> anyhow::Result<(serde_json::Value, Table)> {
    let (report, sol, eta0) = solve(args, given)?;
    Ok((serde_json::to_value(&report)?, profile_table(&sol, eta0)?))
}

/// Validates the flags (with `--config`), solves, and builds the report.
fn solve(
    args: &Args,
    given: &dyn Fn(&str) -> bool,
) -> anyhow::Result<(Report, ehl::SteadySolution, f64)> {
    let mut args = args.clone();
    if let Some(path) = args.config.clone() {
        let a = &mut args;
        let (spec, _) = crate::config::fill_shared(
            &path,
            given,
            crate::config::SharedFlags {
                eta0: &mut a.eta0,
                alpha: &mut a.alpha,
                viscosity: &mut a.viscosity,
                density: &mut a.density,
                e_prime: &mut a.e_prime,
                nodes: &mut a.nodes,
                method: &mut a.method,
            },
        )?;
        let n = &spec.raw().numerics;
        if !given("max_iterations")
            && let Some(v) = n.max_iterations
        {
            args.max_iterations = v;
        }
        if !given("tolerance")
            && let Some(v) = n.tolerance
        {
            args.tolerance = v;
        }
    }
    let args = &args;
    let s = args.validate()?;
    let sol = match ehl::solve_steady(&s.contact, &s.lubricant, &s.options) {
        Ok(sol) => sol,
        Err(e @ ehl::EhlError::InvalidParameter { .. }) => bail_input!("{e}"),
        Err(e @ ehl::EhlError::Unresolved { .. }) => {
            return Err(anyhow::Error::new(e).context("steady solve failed"));
        }
        Err(e) => {
            // The Moes point to four significant digits (the map's cells are named so).
            let short = |v: f64| format!("{v:.4e}").parse().unwrap_or(v).to_string();
            let (eta0, alpha) = (s.lubricant.eta0, s.lubricant.alpha());
            return Err(anyhow::Error::new(e).context(format!(
                "steady solve failed at Moes M = {}, L = {}, N = {} nodes",
                short(s.contact.moes_m(eta0)),
                short(s.contact.moes_l(eta0, alpha)),
                s.options.nodes
            )));
        }
    };
    if let Some(bad) = sol.h.iter().chain(&sol.p).find(|v| !v.is_finite()) {
        anyhow::bail!("steady solve returned a non-finite value ({bad})");
    }
    let sc = sol.scales;
    let r = sc.radius;
    let (w, u, g) = (sc.w_star, sc.u_star, sc.g);
    let hamrock = |f: fn(f64, f64, f64) -> f64| (g > 0.0).then(|| f(w, u, g) * r);
    let moes_hc = ehl::formulas::moes_h_central(sc.moes_m, sc.moes_l);
    let used = match sol.solver {
        Solver::Newton => "newton",
        Solver::Multigrid => "multigrid",
    };
    let x0 = sol.x[0] / sc.b;
    let x1 = sol.x[sol.x.len() - 1] / sc.b;
    if !(sol.summary.h_min.is_finite() && sol.summary.h_min > 0.0) {
        anyhow::bail!(
            "steady solve returned a film that is not a film (h_min = {} m)",
            crate::util::num(sol.summary.h_min)
        );
    }
    let res = sol.resolution;
    let resolution = ResolutionReport {
        nodes_per_hertz_width: res.nodes_per_hertz_width,
        nodes_per_inlet_length: res.nodes_per_inlet_length,
        adequate: res.adequate,
        nodes_needed: crate::limits::good_at_least(res.nodes_needed),
    };
    if !res.adequate {
        eprintln!(
            "warning: the grid does not resolve the contact: {:.1} intervals across the Hertz \
             zone and {:.1} across the inlet length (at least {} and {} wanted, \
             docs/reliability.md); the film may be far from the converged one. Use --nodes {}",
            res.nodes_per_hertz_width,
            res.nodes_per_inlet_length,
            ehl::derived::RESOLUTION_MIN_HERTZ,
            ehl::derived::RESOLUTION_MIN_INLET,
            resolution
                .nodes_needed
                .map_or_else(|| "(more than any accepted)".into(), |n| n.to_string())
        );
    }
    let report = Report {
        h_central_m: sol.summary.h_central,
        h_min_m: sol.summary.h_min,
        x_h_min_m: sol.summary.x_h_min,
        p_max_pa: sol.summary.p_max,
        x_p_max_m: sol.summary.x_p_max,
        p_spike_pa: sol.summary.spike.map(|s| s.0),
        x_p_spike_m: sol.summary.spike.map(|s| s.1),
        p_hertz_pa: sc.p_h,
        b_hertz_m: sc.b,
        moes_m: sc.moes_m,
        moes_l: sc.moes_l,
        h_central_moes: sc.moes_film(sol.summary.h_central),
        h_min_moes: sc.moes_film(sol.summary.h_min),
        load_per_length_n_per_m: s.contact.load_per_length,
        radius_m: r,
        speed_m_per_s: s.contact.entrainment_speed,
        e_prime_pa: s.contact.e_prime,
        eta0_pa_s: s.lubricant.eta0,
        alpha_per_pa: s.lubricant.alpha(),
        hamrock_w: w,
        hamrock_u: u,
        hamrock_g: g,
        rigid: s.options.elasticity == Elasticity::Rigid,
        formulas: Formulas {
            pan_hamrock_h_min_m: hamrock(ehl::formulas::pan_hamrock_h_min),
            pan_hamrock_h_central_m: hamrock(ehl::formulas::pan_hamrock_h_central),
            dowson_higginson_h_min_m: hamrock(ehl::formulas::dowson_higginson_h_min),
            moes_h_central_m: ehl::formulas::film_from_moes_h(moes_hc, u) * r,
        },
        solver: SolverReport {
            nodes: sol.info.nodes,
            levels: sol.info.levels,
            iterations: sol.info.iterations,
            watchdog_steps: sol.info.watchdog_steps,
            cycles: sol.info.cycles,
            work_units: sol.info.work_units,
            residual: sol.info.residual,
            load_error: sol.info.load_error,
            film_error: sol.info.film_error,
            convergence_factor: sol.info.convergence_factor,
            converged: sol.info.converged,
            method: used,
            domain: [x0.min(x1), x0.max(x1)],
            residual_history: sol.info.residual_history.clone(),
        },
        resolution,
        friction: crate::steady_friction::report(
            &sol,
            s.lubricant.eta0,
            s.contact.load_per_length,
            s.contact.entrainment_speed,
            &s.friction,
        )?,
    };
    Ok((report, sol, s.lubricant.eta0))
}

/// The finest-grid profile (the `--profile` columns).
fn profile_table(sol: &ehl::SteadySolution, eta0: f64) -> anyhow::Result<Table> {
    let mut t = Table::new()
        .f64("x_m")
        .f64("X")
        .f64("p_pa")
        .f64("P")
        .f64("h_m")
        .f64("H")
        .f64("viscosity_pa_s")
        .f64("density_ratio");
    let (xd, pd, hd) = (sol.x_dimless(), sol.p_dimless(), sol.h_dimless());
    for i in 0..sol.x.len() {
        t.push([
            sol.x[i].into(),
            xd[i].into(),
            sol.p[i].into(),
            pd[i].into(),
            sol.h[i].into(),
            hd[i].into(),
            (sol.eta_bar[i] * eta0).into(),
            sol.rho_bar[i].into(),
        ])
        .with_context(|| format!("profile row {i}"))?;
    }
    Ok(t)
}

fn opt(v: Option<f64>, scale: f64) -> String {
    v.map_or_else(
        || "n/a (isoviscous)".to_owned(),
        |v| format!("{:.4} µm", v * scale),
    )
}

fn print_summary(r: &Report) {
    let um = 1e6;
    println!(
        "Steady line contact{}",
        if r.rigid { " (rigid)" } else { "" }
    );
    println!(
        "  w = {:.4e} N/m, R = {:.4e} m, u_e = {:.4e} m/s, E' = {:.4e} Pa, eta0 = {:.4e} Pa s, alpha = {:.4e} 1/Pa",
        r.load_per_length_n_per_m,
        r.radius_m,
        r.speed_m_per_s,
        r.e_prime_pa,
        r.eta0_pa_s,
        r.alpha_per_pa
    );
    println!(
        "  W = {:.4e}, U = {:.4e}, G = {:.1}; Moes M = {:.4}, L = {:.4}",
        r.hamrock_w, r.hamrock_u, r.hamrock_g, r.moes_m, r.moes_l
    );
    println!(
        "  Hertz: b = {:.4} µm, p_H = {:.4} GPa",
        r.b_hertz_m * um,
        r.p_hertz_pa * 1e-9
    );
    println!("Film");
    println!(
        "  h_central = {:.4} µm (Moes H = {:.4})",
        r.h_central_m * um,
        r.h_central_moes
    );
    println!(
        "  h_min     = {:.4} µm (Moes H = {:.4}) at x = {:.4} µm (X = {:.4})",
        r.h_min_m * um,
        r.h_min_moes,
        r.x_h_min_m * um,
        r.x_h_min_m / r.b_hertz_m
    );
    println!(
        "  p_max     = {:.4} GPa at x = {:.4} µm (X = {:.4})",
        r.p_max_pa * 1e-9,
        r.x_p_max_m * um,
        r.x_p_max_m / r.b_hertz_m
    );
    if let (Some(p), Some(x)) = (r.p_spike_pa, r.x_p_spike_m) {
        println!(
            "  spike     = {:.4} GPa at X = {:.4}",
            p * 1e-9,
            x / r.b_hertz_m
        );
    }
    println!("Formulas");
    println!(
        "  Moes central             {:.4} µm",
        r.formulas.moes_h_central_m * um
    );
    println!(
        "  Pan-Hamrock central      {}",
        opt(r.formulas.pan_hamrock_h_central_m, um)
    );
    println!(
        "  Pan-Hamrock minimum      {}",
        opt(r.formulas.pan_hamrock_h_min_m, um)
    );
    println!(
        "  Dowson-Higginson minimum {}",
        opt(r.formulas.dowson_higginson_h_min_m, um)
    );
    let s = &r.solver;
    println!("Solver");
    println!(
        "  {} on {} nodes, {} level(s), domain X in [{:.3}, {:.3}]",
        s.method, s.nodes, s.levels, s.domain[0], s.domain[1],
    );
    println!(
        "  Newton steps = {} (+{} watchdog), cycles = {}, work = {:.0} FFT units, residual = {:.3e}, load error = {:.3e}, film error = {:.1e}, converged = {}",
        s.iterations,
        s.watchdog_steps,
        s.cycles,
        s.work_units,
        s.residual,
        s.load_error,
        s.film_error,
        s.converged
    );
    crate::steady_friction::print(&r.friction);
}
