//! `camehl transient`: the transient line-contact EHL film through a history of time levels.
//!
//! Reads `--history FILE.csv` (one row per time level: `t_s`, `load_per_length_n_per_m`,
//! `radius_m`, `u_e_m_per_s`, optional `u_s_m_per_s`; any column order; header required),
//! runs [`ehl::solve_transient`] and writes one row per level to `--out FILE.csv` (or to
//! stdout when neither `--out` nor `--json` is given), the profiles to `--profiles DIR`
//! (`profile_<k>.csv`, k the 0-based level index), and a JSON summary to stdout with
//! `--json`.
//!
//! Exit status: 2 for bad input (the message names the 1-based data row and the column),
//! 1 when a step fails. On a failed step, the levels computed before it are written
//! completely (every file is written atomically) and the step's time and residual are
//! reported on stderr.

use crate::bail_input;
use crate::output::Table;
use crate::util::{InputError, echo, num};
use anyhow::Context;
use ehl::{
    Density, EhlError, Elasticity, Lubricant, Solver, Start, TimeLevel, TimeScheme,
    TransientOptions, TransientRun, Viscosity,
};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Flags of `camehl transient`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// History of the contact conditions: CSV with a header and columns t_s,
    /// load_per_length_n_per_m, radius_m, u_e_m_per_s and optionally u_s_m_per_s (any order).
    #[arg(long, value_name = "FILE.csv")]
    history: PathBuf,
    /// Pressure–viscosity law.
    #[arg(long, value_enum, default_value_t = ViscosityArg::Barus)]
    viscosity: ViscosityArg,
    /// Pressure–density law.
    #[arg(long, value_enum, default_value_t = DensityArg::Incompressible)]
    density: DensityArg,
    /// Rigid bodies (no elastic deflection).
    #[arg(long)]
    rigid: bool,
    /// Ambient viscosity η₀ (Pa·s).
    #[arg(long, default_value_t = Lubricant::PAPER_ETA0, allow_hyphen_values = true)]
    eta0: f64,
    /// Pressure–viscosity coefficient α (1/Pa); unused with --viscosity constant.
    #[arg(long, default_value = "2.42e-8", allow_hyphen_values = true)]
    alpha: f64,
    /// Reduced modulus E′ (Pa); default: steel on steel (E = 200 GPa, ν = 0.3).
    #[arg(long, value_name = "PA", allow_hyphen_values = true)]
    e_prime: Option<f64>,
    /// Grid nodes (the cycle study's default, docs/cycle.md).
    #[arg(long, default_value_t = ehl::TransientOptions::default().nodes)]
    nodes: usize,
    /// Domain of each level: `flooded` (a fully flooded inlet sized from the level's film
    /// and entrainment direction), or a fixed XMIN,XMAX in its Hertzian half-widths.
    #[arg(
        long,
        value_name = "flooded|XMIN,XMAX",
        default_value = "flooded",
        allow_hyphen_values = true
    )]
    domain: String,
    /// Time discretisation.
    #[arg(long, value_enum, default_value_t = SchemeArg::Bdf2)]
    scheme: SchemeArg,
    /// Solver of each time level: Newton–multigrid, or dense Newton on every level (exact,
    /// O(N³): the oracle).
    #[arg(long, value_enum, default_value_t = MethodArg::Multigrid)]
    method: MethodArg,
    /// Start from rest with this film constant h₀ (m) instead of the steady solution of the
    /// first row (needed when the first row has u_e = 0).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    initial_h0: Option<f64>,
    /// One row per time level: t_s, h_central_m, h_min_m, x_h_min_m, p_max_pa, h0_m,
    /// load_error, cycles, converged, resolved.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Folder for the profiles: `profile_<k>.csv` (x_m, p_pa, h_m) per level k (0-based).
    #[arg(long, value_name = "DIR")]
    profiles: Option<PathBuf>,
    /// Only these levels' profiles (0-based indices, comma separated); default: every level.
    #[arg(
        long,
        value_name = "K,K,...",
        value_delimiter = ',',
        requires = "profiles"
    )]
    profiles_at: Vec<usize>,
    /// Print a JSON summary to stdout.
    #[arg(long)]
    json: bool,
    /// Configuration file (TOML, the sections of `camehl cycle`): every section is validated;
    /// `[lubricant]`, the modulus of `[materials]` and `[numerics] nodes, scheme, method` and
    /// the fixed domain replace the defaults of the flags not given.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
}

use spec::raw::{
    DensityName as DensityArg, MethodName as MethodArg, SchemeName as SchemeArg,
    ViscosityName as ViscosityArg,
};

/// Column names of the history file.
const T: &str = "t_s";
const W: &str = "load_per_length_n_per_m";
const R: &str = "radius_m";
const UE: &str = "u_e_m_per_s";
const US: &str = "u_s_m_per_s";

/// Runs the subcommand.
pub fn run(mut args: Args, given: &dyn Fn(&str) -> bool) -> anyhow::Result<()> {
    apply_config(&mut args, given)?;
    let levels = read_history(&args.history)?;
    let c = compute(&args, &levels)?;
    let (run, failure, table, summary) = (c.run, c.failure, c.table, c.summary);
    if let Some(out) = &args.out {
        table.write_csv(out)?;
    }
    if let Some(dir) = &args.profiles {
        write_profiles(dir, &run)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else if args.out.is_none() {
        print!("{}", String::from_utf8(table.to_csv()?)?);
    }

    match failure {
        None => Ok(()),
        Some(_) => {
            let f = summary.failure.as_ref().expect("failure summarised");
            let residual = f
                .residual
                .map_or_else(|| "n/a".to_owned(), |r| format!("{r:.3e}"));
            let kept = match &args.out {
                Some(p) => format!(
                    "the {} levels before it are in {}",
                    run.steps.len(),
                    p.display()
                ),
                None => format!("{} levels were computed before it", run.steps.len()),
            };
            anyhow::bail!(
                "time step at t = {:e} s (history row {}) failed, residual {residual}: {}; {kept}",
                f.t_s,
                f.level + 1,
                f.message
            )
        }
    }
}

/// A solved history: the run (complete, or up to the failed step), the failure, the step
/// table (the `--out` columns) and the `--json` summary.
pub(crate) struct Computed {
    pub run: TransientRun,
    pub failure: Option<EhlError>,
    pub table: Table,
    pub summary: Summary,
}

/// Fills the flags not given from `--config`.
pub(crate) fn apply_config(args: &mut Args, given: &dyn Fn(&str) -> bool) -> anyhow::Result<()> {
    let Some(path) = args.config.clone() else {
        return Ok(());
    };
    let (spec, ehl) = crate::config::fill_shared(
        &path,
        given,
        crate::config::SharedFlags {
            eta0: &mut args.eta0,
            alpha: &mut args.alpha,
            viscosity: &mut args.viscosity,
            density: &mut args.density,
            e_prime: &mut args.e_prime,
            nodes: &mut args.nodes,
            method: &mut args.method,
        },
    )?;
    if !given("scheme")
        && let Some(v) = spec.raw().numerics.scheme
    {
        args.scheme = v;
    }
    if !given("domain")
        && let ehl::TransientDomain::Fixed(a, b) = ehl.transient.domain
    {
        args.domain = format!("{a},{b}");
    }
    Ok(())
}

/// Validates the options against the history and solves it.
pub(crate) fn compute(args: &Args, levels: &[TimeLevel]) -> anyhow::Result<Computed> {
    let (lubricant, e_prime, opts) = options(args, levels)?;

    let result = ehl::solve_transient(levels, e_prime, &lubricant, &opts);
    let (run, failure) = match result {
        Ok(run) => (run, None),
        // Parameters the library refuses before stepping are bad input.
        Err(ehl::TransientError {
            source: e @ EhlError::InvalidParameter { .. },
            ..
        }) => bail_input!("{e}"),
        Err(e) => (e.run, Some(e.source)),
    };
    // Whether the grid resolves each computed level (from its solved central film).
    let resolution: Vec<ehl::derived::Resolution> =
        run.steps.iter().map(|s| s.resolution).collect();
    let unresolved: Vec<usize> = (0..resolution.len())
        .filter(|&k| !resolution[k].adequate)
        .collect();
    if let Some(need) = unresolved.iter().map(|&k| resolution[k].nodes_needed).max() {
        eprintln!(
            "warning: the grid does not resolve the contact at {} of {} levels (first: history \
             row {}; docs/reliability.md): their films may be far from the converged ones. Use \
             --nodes {}",
            unresolved.len(),
            resolution.len(),
            unresolved[0] + 1,
            crate::limits::good_at_least(need)
                .map_or_else(|| "(more than any accepted)".into(), |n| n.to_string())
        );
    }

    let table = step_table(&run, &resolution)?;
    let mut summary = summarize(levels, &run, failure.as_ref());
    summary.unresolved_levels = unresolved;
    Ok(Computed {
        run,
        failure,
        table,
        summary,
    })
}

/// Validates the flags into the library's lubricant, modulus and options.
fn options(
    args: &Args,
    levels: &[TimeLevel],
) -> anyhow::Result<(Lubricant, f64, TransientOptions)> {
    if !(args.eta0.is_finite() && args.eta0 > 0.0) {
        bail_input!("--eta0 = {:?}: must be finite and > 0 Pa·s", args.eta0);
    }
    if !(args.alpha.is_finite() && args.alpha >= 0.0) {
        bail_input!("--alpha = {:?}: must be finite and >= 0 1/Pa", args.alpha);
    }
    let viscosity = match args.viscosity {
        ViscosityArg::Constant => Viscosity::Constant,
        ViscosityArg::Barus => Viscosity::Barus { alpha: args.alpha },
        ViscosityArg::Roelands => Viscosity::Roelands { alpha: args.alpha },
    };
    let density = match args.density {
        DensityArg::Incompressible => Density::Incompressible,
        DensityArg::DowsonHigginson => Density::DowsonHigginson,
    };
    let lubricant = Lubricant::new(args.eta0, viscosity, density)
        .map_err(|e| InputError(format!("lubricant: {e}")))?;
    let e_prime = args.e_prime.unwrap_or_else(ehl::contact::paper_e_prime);
    if !(e_prime.is_finite() && e_prime > 0.0) {
        bail_input!("--e-prime = {e_prime:?}: must be finite and > 0 Pa");
    }
    if args.nodes < 5 {
        bail_input!("--nodes = {}: must be >= 5", args.nodes);
    }
    for (k, l) in levels.iter().enumerate() {
        let groups = ehl::derived::ContactGroups::new(
            l.load_per_length,
            l.radius,
            l.u_e,
            e_prime,
            args.eta0,
            lubricant.alpha(),
        );
        if let Err((name, value)) = groups.check() {
            bail_input!(
                "history row {}: {W} = {}, {R} = {}, {UE} = {} with --e-prime {}, --eta0 {} \
                 and --alpha {} give the contact a {name} = {}, outside the range the solver \
                 can represent (each group within 1e-100..1e100)",
                k + 1,
                num(l.load_per_length),
                num(l.radius),
                num(l.u_e),
                num(e_prime),
                num(args.eta0),
                num(lubricant.alpha()),
                num(value)
            );
        }
    }
    check_resources(args, levels.len())?;
    if let Some(p) = &args.out {
        crate::util::check_output_file("--out", p)?;
    }
    if let Some(d) = &args.profiles {
        crate::util::check_output_dir("--profiles", d)?;
    }
    let domain = parse_domain(&args.domain)?;
    if let Some(h0) = args.initial_h0 {
        if !(h0.is_finite() && h0 > 0.0) {
            bail_input!("--initial-h0 = {h0:?}: must be finite and > 0 m");
        }
    } else if levels[0].u_e == 0.0 {
        bail_input!(
            "history row 1, column `{UE}` = 0: the run starts from the steady solution of the \
             first row, which needs u_e != 0; give --initial-h0 M to start a pure squeeze from rest"
        );
    }
    if let Some(&k) = args.profiles_at.iter().find(|&&k| k >= levels.len()) {
        bail_input!(
            "--profiles-at {k}: the history has {} levels (0-based indices 0..={})",
            levels.len(),
            levels.len() - 1
        );
    }
    let mut opts = TransientOptions::default();
    opts.nodes = args.nodes;
    opts.domain = domain;
    opts.scheme = match args.scheme {
        SchemeArg::Bdf1 => TimeScheme::Bdf1,
        SchemeArg::Bdf2 => TimeScheme::Bdf2,
    };
    opts.elasticity = if args.rigid {
        Elasticity::Rigid
    } else {
        Elasticity::Elastic
    };
    opts.solver = match args.method {
        MethodArg::Newton => Solver::Newton,
        MethodArg::Multigrid => Solver::Multigrid,
    };
    opts.start = match args.initial_h0 {
        Some(h0) => Start::FilmConstant(h0),
        None => Start::Steady,
    };
    opts.profiles_at = args.profiles_at.clone();
    opts.keep_all_profiles = args.profiles.is_some() && args.profiles_at.is_empty();
    Ok((lubricant, e_prime, opts))
}

/// Refuses a node count whose memory or worst-case work over the history's levels exceeds the
/// budgets ([`crate::limits`]), and a
/// multigrid node count with a poor hierarchy.
fn check_resources(args: &Args, levels: usize) -> anyhow::Result<()> {
    use crate::limits::{Cost, check_budget, ehl_state_bytes, ehl_work_s, largest_good_at_most};
    let newton = matches!(args.method, MethodArg::Newton);
    let mg = TransientOptions::default().multigrid;
    let steps = mg.max_iterations as f64;
    let cycles = steps * mg.krylov_iterations as f64;
    let kept = if args.profiles.is_none() {
        0.0
    } else if args.profiles_at.is_empty() {
        levels as f64
    } else {
        args.profiles_at.len() as f64
    };
    let cost = |n: f64| {
        let nc = crate::limits::MAX_COARSEST_NODES as f64;
        Cost {
            memory: 2.0 * ehl_state_bytes(n, newton)
                + kept * n * crate::limits::BYTES_PER_PROFILE_NODE,
            work: if newton {
                ehl_work_s(n, steps, levels as f64, true)
            } else {
                ehl_work_s(n, cycles, levels as f64, false)
                    + ehl_work_s(nc, steps, levels as f64, true)
            },
        }
    };
    check_budget(
        "--nodes",
        &args.nodes.to_string(),
        args.nodes as f64,
        5.0,
        cost,
        |v| match (newton, largest_good_at_most(v)) {
            (true, _) => format!("--nodes <= {} for {levels} levels", v.floor()),
            (false, Some(g)) => format!("--nodes <= {g} for {levels} levels"),
            (false, None) => "none".into(),
        },
    )?;
    if !newton {
        crate::limits::check_hierarchy("--nodes", args.nodes)?;
    }
    Ok(())
}

/// `flooded`, or `XMIN,XMAX` in Hertzian half-widths, XMIN < 0 < XMAX (the contact centre
/// inside).
fn parse_domain(s: &str) -> anyhow::Result<ehl::TransientDomain> {
    if s.trim() == "flooded" {
        return Ok(ehl::TransientDomain::Flooded);
    }
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let parsed: Vec<Option<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
    match parsed.as_slice() {
        [Some(a), Some(b)] if a.is_finite() && b.is_finite() && *a < 0.0 && *b > 0.0 => {
            Ok(ehl::TransientDomain::Fixed(*a, *b))
        }
        _ => bail_input!(
            "--domain = {s:?}: must be `flooded` or XMIN,XMAX in Hertzian half-widths, finite, with XMIN < 0 < XMAX"
        ),
    }
}

/// Reads and validates the history CSV. Errors name the 1-based data row and the column.
pub(crate) fn read_history(path: &Path) -> anyhow::Result<Vec<TimeLevel>> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) => bail_input!("--history {}: cannot read: {e}", path.display()),
    };
    parse_history(&path.display().to_string(), &bytes)
}

/// Parses and validates the bytes of a history CSV named `name` in the messages.
pub(crate) fn parse_history(name: &str, bytes: &[u8]) -> anyhow::Result<Vec<TimeLevel>> {
    let name = echo(name);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .flexible(false)
        .from_reader(bytes);
    let headers = match reader.headers() {
        Ok(h) => h.clone(),
        Err(e) => bail_input!("{name}: cannot read the header: {}", echo(&e.to_string())),
    };
    if headers.is_empty() || headers.iter().all(str::is_empty) {
        bail_input!(
            "{name}: empty file: a header row with the columns {T}, {W}, {R}, {UE} (and optionally {US}) is required"
        );
    }
    let find = |col: &str| -> anyhow::Result<Option<usize>> {
        let hits: Vec<usize> = headers
            .iter()
            .enumerate()
            .filter(|(_, h)| *h == col)
            .map(|(j, _)| j)
            .collect();
        match hits.as_slice() {
            [] => Ok(None),
            [j] => Ok(Some(*j)),
            _ => bail_input!(
                "{name}: column `{}` appears {} times in the header",
                echo(col),
                hits.len()
            ),
        }
    };
    let mut required = [0usize; 4];
    let mut missing = Vec::new();
    for (slot, col) in required.iter_mut().zip([T, W, R, UE]) {
        match find(col)? {
            Some(j) => *slot = j,
            None => missing.push(col),
        }
    }
    if !missing.is_empty() {
        let have = echo(&headers.iter().collect::<Vec<&str>>().join(", "));
        bail_input!(
            "{name}: missing column{} {} (header has: {}; the first line must be the header)",
            if missing.len() > 1 { "s" } else { "" },
            missing
                .iter()
                .map(|c| format!("`{c}`"))
                .collect::<Vec<_>>()
                .join(", "),
            have
        );
    }
    let us = find(US)?;
    for h in headers.iter() {
        if ![T, W, R, UE, US].contains(&h) {
            eprintln!("note: {name}: ignoring column `{}`", echo(h));
        }
    }
    let [jt, jw, jr, jue] = required;

    let mut levels: Vec<TimeLevel> = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let row = i + 1;
        let record = match record {
            Ok(r) => r,
            Err(e) => bail_input!("{name}: data row {row}: {}", echo(&e.to_string())),
        };
        let value = |j: usize, col: &str| -> anyhow::Result<f64> {
            let cell = record.get(j).unwrap_or("");
            if cell.is_empty() {
                bail_input!("{name}: data row {row}, column `{col}`: empty value");
            }
            match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(v) => bail_input!(
                    "{name}: data row {row}, column `{col}`: {v:?} is not a finite number"
                ),
                Err(_) => {
                    bail_input!(
                        "{name}: data row {row}, column `{col}`: {:?} is not a number",
                        echo(cell)
                    )
                }
            }
        };
        let t = value(jt, T)?;
        let w = value(jw, W)?;
        let r = value(jr, R)?;
        let u_e = value(jue, UE)?;
        let u_s = match us {
            Some(j) => value(j, US)?,
            None => 0.0,
        };
        if let Some(prev) = levels.last()
            && t <= prev.t
        {
            bail_input!(
                "{name}: data row {row}, column `{T}`: time {t:?} s is not after the previous row's {:?} s (times must increase strictly)",
                prev.t
            );
        }
        if w <= 0.0 {
            bail_input!("{name}: data row {row}, column `{W}`: load {w:?} N/m must be > 0");
        }
        if r <= 0.0 {
            bail_input!("{name}: data row {row}, column `{R}`: radius {r:?} m must be > 0");
        }
        levels.push(TimeLevel {
            t,
            load_per_length: w,
            radius: r,
            u_e,
            u_s,
        });
    }
    if levels.is_empty() {
        bail_input!("{name}: no data rows after the header (at least one time level is needed)");
    }
    Ok(levels)
}

/// One row per computed level.
fn step_table(
    run: &TransientRun,
    resolution: &[ehl::derived::Resolution],
) -> anyhow::Result<Table> {
    let mut t = Table::new()
        .f64("t_s")
        .f64("h_central_m")
        .f64("h_min_m")
        .f64("x_h_min_m")
        .f64("p_max_pa")
        .f64("h0_m")
        .f64("load_error")
        .f64("cycles")
        .bool("converged")
        .bool("resolved");
    for (k, s) in run.steps.iter().enumerate() {
        if !(s.h_min.is_finite() && s.h_min > 0.0) {
            anyhow::bail!(
                "level {k} (t = {} s): the solver returned a film that is not a film (h_min = {} m)",
                num(s.t),
                num(s.h_min)
            );
        }
        t.push([
            s.t.into(),
            s.h_central.into(),
            s.h_min.into(),
            s.x_h_min.into(),
            s.p_max.into(),
            s.h0.into(),
            s.load_error.into(),
            (s.cycles as f64).into(),
            s.converged.into(),
            resolution[k].adequate.into(),
        ])
        .with_context(|| format!("level at t = {} s", s.t))?;
    }
    Ok(t)
}

fn write_profiles(dir: &Path, run: &TransientRun) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    for prof in &run.profiles {
        let mut t = Table::new().f64("x_m").f64("p_pa").f64("h_m");
        for ((&x, &p), &h) in prof.x.iter().zip(&prof.p).zip(&prof.h) {
            t.push([x.into(), p.into(), h.into()])
                .with_context(|| format!("profile of level {}", prof.level))?;
        }
        t.write_csv(&dir.join(format!("profile_{}.csv", prof.level)))?;
    }
    Ok(())
}

/// The `--json` summary.
#[derive(Serialize, Debug)]
pub(crate) struct Summary {
    /// Time levels in the history.
    levels: usize,
    /// Levels computed (all of them unless a step failed).
    levels_computed: usize,
    /// Whether every level was computed.
    completed: bool,
    /// Reference speed of the scaling (m/s).
    u_ref_m_per_s: f64,
    /// Smallest film over the run, where and when.
    h_min: Option<Extreme>,
    /// Largest pressure over the run and when.
    p_max: Option<Extreme>,
    /// Levels that did not converge (by the library's report).
    not_converged: Vec<usize>,
    /// Levels whose grid does not resolve the contact (0-based; `resolved` in the CSV).
    unresolved_levels: Vec<usize>,
    /// The step that failed, if any.
    pub(crate) failure: Option<Failure>,
}

#[derive(Serialize, Debug)]
struct Extreme {
    value: f64,
    t_s: f64,
    /// 0-based level index.
    level: usize,
    /// Position (m), for the film minimum.
    #[serde(skip_serializing_if = "Option::is_none")]
    x_m: Option<f64>,
}

#[derive(Serialize, Debug)]
pub(crate) struct Failure {
    /// 0-based level index (history row `level + 1`).
    pub(crate) level: usize,
    pub(crate) t_s: f64,
    pub(crate) residual: Option<f64>,
    pub(crate) message: String,
}

fn summarize(levels: &[TimeLevel], run: &TransientRun, failure: Option<&EhlError>) -> Summary {
    let argbest = |better: &dyn Fn(f64, f64) -> bool, key: &dyn Fn(usize) -> f64| {
        (0..run.steps.len()).reduce(|a, b| if better(key(b), key(a)) { b } else { a })
    };
    let i_h = argbest(&|a, b| a < b, &|k| run.steps[k].h_min);
    let i_p = argbest(&|a, b| a > b, &|k| run.steps[k].p_max);
    let failure = failure.map(|e| {
        let (level, t_s, source) = match e {
            EhlError::StepFailed { step, time, source } => (*step, *time, source.as_ref()),
            other => (
                run.steps.len(),
                levels[run.steps.len().min(levels.len() - 1)].t,
                other,
            ),
        };
        let residual = match source {
            EhlError::NotConverged { residual, .. }
            | EhlError::ViscosityOverflow { residual, .. } => Some(*residual),
            EhlError::Unresolved { residual, .. } => *residual,
            _ => None,
        };
        Failure {
            level,
            t_s,
            residual,
            message: source.to_string(),
        }
    });
    Summary {
        levels: levels.len(),
        levels_computed: run.steps.len(),
        completed: failure.is_none(),
        u_ref_m_per_s: run.u_ref,
        h_min: i_h.map(|k| Extreme {
            value: run.steps[k].h_min,
            t_s: run.steps[k].t,
            level: k,
            x_m: Some(run.steps[k].x_h_min),
        }),
        p_max: i_p.map(|k| Extreme {
            value: run.steps[k].p_max,
            t_s: run.steps[k].t,
            level: k,
            x_m: None,
        }),
        not_converged: run
            .steps
            .iter()
            .enumerate()
            .filter(|(_, s)| !s.converged)
            .map(|(k, _)| k)
            .collect(),
        unresolved_levels: Vec::new(),
        failure,
    }
}
