//! Command-line tests of `camehl steady`: the real binary in a temporary folder.
//!
//! The solved cases are ones the multigrid converges on quickly (Moes M = 5, L = 5 at
//! N = 257: 5 cycles, about 10 ms); the bad-input cases must exit with status 2 and name
//! the option, the value and the valid range.

use std::path::Path;
use std::process::{Command, Output};

fn camehl(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_camehl"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("runs camehl")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const FAST: [&str; 7] = ["steady", "--moes-m", "5", "--moes-l", "5", "--nodes", "257"];

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number: {v}"))
}

#[test]
fn json_gives_films_groups_formulas_and_solver_report() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = FAST.to_vec();
    args.push("--json");
    let o = camehl(&args, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    for key in [
        "h_central_m",
        "h_min_m",
        "x_h_min_m",
        "p_max_pa",
        "p_hertz_pa",
        "b_hertz_m",
        "moes_m",
        "moes_l",
        "h_central_moes",
        "h_min_moes",
    ] {
        assert!(num(&v, key).is_finite(), "{key}");
    }
    let f = &v["formulas"];
    for key in [
        "pan_hamrock_h_min_m",
        "pan_hamrock_h_central_m",
        "dowson_higginson_h_min_m",
        "moes_h_central_m",
    ] {
        assert!(num(f, key) > 0.0, "formulas.{key}");
    }
    let s = &v["solver"];
    for key in ["nodes", "levels", "iterations", "cycles"] {
        assert!(s[key].as_u64().is_some(), "solver.{key}: {s}");
    }
    assert!(num(s, "residual") < 1e-8 && num(s, "load_error").abs() < 1e-8);
    assert!(num(s, "film_error") < 1e-6 && num(s, "work_units") > 0.0);
    assert_eq!(s["converged"], true);
    assert_eq!(s["method"], "multigrid");
    assert_eq!(s["nodes"], 257);
    // The requested groups come back, and the films are consistent with each other.
    assert!((num(&v, "moes_m") - 5.0).abs() < 1e-9);
    assert!((num(&v, "moes_l") - 5.0).abs() < 1e-9);
    let (hc, hm) = (num(&v, "h_central_m"), num(&v, "h_min_m"));
    assert!(hm > 0.0 && hm < hc);
    let scale = num(&v, "h_central_moes") / hc;
    assert!((num(&v, "h_min_moes") / hm / scale - 1.0).abs() < 1e-12);
    // Moes H_c at M = 5, L = 5 within 5 % of his formula (see crates/ehl/tests/moes_map.rs).
    assert!((num(&v, "h_central_moes") / 4.105 - 1.0).abs() < 0.05);
    // p_H = E' b / (4R) with R = 0.02 m and steel.
    let ph = 219.78e9 * num(&v, "b_hertz_m") / (4.0 * 0.02);
    assert!((num(&v, "p_hertz_pa") / ph - 1.0).abs() < 1e-4);
}

#[test]
fn profile_csv_is_complete_and_positive() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = FAST.to_vec();
    args.extend(["--profile", "out/profile.csv"]);
    let o = camehl(&args, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.path().join("out/profile.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x_m,X,p_pa,P,h_m,H,viscosity_pa_s,density_ratio"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 257);
    for r in &rows {
        assert!(r.iter().all(|v| v.is_finite()));
        assert!(r[2] >= 0.0 && r[4] > 0.0, "p >= 0, h > 0: {r:?}");
        assert!(r[6] >= 0.0411 * (1.0 - 1e-12) && r[7] == 1.0);
    }
    // Summary text goes to stdout when --json is not given.
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("h_central") && out.contains("multigrid"),
        "{out}"
    );
}

#[test]
fn bad_input_exits_2_naming_option_and_range() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--radius", "0"], "--radius = 0"),
        (&["--radius", "-0.02"], "--radius = -0.02"),
        (&["--load-per-length", "0"], "--load-per-length = 0"),
        (&["--load-per-length", "-5"], "--load-per-length = -5"),
        (&["--load-per-length", "NaN"], "--load-per-length = NaN"),
        (&["--speed", "0"], "--speed = 0"),
        (&["--eta0", "inf"], "--eta0 = inf"),
        (&["--alpha", "-1e-8"], "--alpha = -1e-8"),
        (&["--domain", "-0.5,1.5"], "--domain = -0.5,1.5"),
        (&["--domain", "-4.5"], "--domain = -4.5"),
        (&["--nodes", "1000"], "--nodes = 1000"),
        (&["--nodes", "3"], "--nodes = 3"),
        (&["--nodes", "513", "--levels", "9"], "--levels = 9"),
        (&["--moes-m", "0", "--moes-l", "10"], "--moes-m = 0"),
        (&["--moes-m", "5", "--moes-l", "-1"], "--moes-l = -1"),
        (&["--max-iterations", "0"], "--max-iterations = 0"),
        (&["--tolerance", "0"], "--tolerance = 0"),
        (&["--tolerance", "NaN"], "--tolerance = NaN"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["steady"];
        args.extend_from_slice(extra);
        let o = camehl(&args, dir.path());
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
        assert!(err.contains("must"), "{extra:?} names no range: {err}");
    }
    // Usage errors from clap are status 2 too.
    for extra in [
        &["--bogus"][..],
        &["--moes-m", "5"],
        &["--viscosity", "honey"],
        &["--moes-m", "5", "--moes-l", "5", "--load-per-length", "1e5"],
    ] {
        let mut args = vec!["steady"];
        args.extend_from_slice(extra);
        let o = camehl(&args, dir.path());
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
    }
}

/// `--tolerance` reaches the solver: the residual and load error reported are below it.
#[test]
fn tolerance_is_honoured() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = FAST.to_vec();
    args.extend(["--tolerance", "1e-11", "--json"]);
    let o = camehl(&args, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s = &v["solver"];
    assert!(s["residual"].as_f64().unwrap() < 1e-11, "{s}");
    assert!(s["load_error"].as_f64().unwrap().abs() < 1e-11, "{s}");
}

#[test]
/// M = 100, L = 5 needs more than one Newton step on the finest grid at N = 1025 (a grid
/// that resolves it: on a coarser one the failure is reported as unresolved). The message
/// names the Moes point and the nodes.
fn non_convergence_exits_1_with_the_residual() {
    let dir = tempfile::tempdir().unwrap();
    let o = camehl(
        &[
            "steady",
            "--moes-m",
            "100",
            "--moes-l",
            "5",
            "--nodes",
            "1025",
            "--max-iterations",
            "1",
        ],
        dir.path(),
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("did not converge") && err.contains("residual"),
        "{err}"
    );
    // The message names the cell and the grid.
    assert!(err.contains("M = 100, L = 5, N = 1025 nodes"), "{err}");
    assert!(o.stdout.is_empty());
}

#[test]
fn negative_speed_mirrors_the_film() {
    let dir = tempfile::tempdir().unwrap();
    let run = |speed: &str| {
        let mut args = FAST.to_vec();
        args.extend(["--speed", speed, "--json"]);
        let o = camehl(&args, dir.path());
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let (a, b) = (run("1"), run("-1"));
    // The mirrored problem takes another sequence of iterates (the relaxation is not
    // bit-for-bit mirror symmetric), and both stop at a relative residual of 1e-8, which
    // allows ~1e-4 in the film (measured 7.7e-15 at N = 257).
    assert!((num(&a, "h_min_m") / num(&b, "h_min_m") - 1.0).abs() < 2e-4);
    assert!((num(&a, "x_h_min_m") + num(&b, "x_h_min_m")).abs() < 1e-3 * num(&a, "b_hertz_m"));
}

/// The `friction` object: smooth by default (no λ, no asperity load); with `--rq-a/--rq-b`
/// λ = h_min/σ and an asperity share; the coefficient is `(viscous + boundary)/w`; bad
/// roughness is refused naming the option.
#[test]
fn friction_object_smooth_and_rough() {
    let dir = tempfile::tempdir().unwrap();
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = FAST.to_vec();
        args.extend(["--json", "--sliding-speed", "0.5"]);
        args.extend(extra);
        let o = camehl(&args, dir.path());
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_slice(&o.stdout).expect("one JSON object")
    };
    let smooth = run(&[]);
    let f = &smooth["friction"];
    assert!(f["lambda_ratio"].is_null());
    assert_eq!(num(f, "asperity_load_n_per_m"), 0.0);
    assert!(num(f, "viscous_n_per_m") > 0.0);
    let w = num(&smooth, "load_per_length_n_per_m");
    let mu = num(f, "friction_coefficient");
    assert!((mu - num(f, "viscous_n_per_m") / w).abs() <= 1e-12 * mu);
    let rough = run(&["--rq-a", "2e-7", "--rq-b", "2e-7"]);
    let f = &rough["friction"];
    let sigma = num(f, "composite_roughness_m");
    assert!((sigma - 2e-7 * 2f64.sqrt()).abs() < 1e-18);
    let lambda = num(f, "lambda_ratio");
    assert!((lambda - num(&rough, "h_min_m") / sigma).abs() < 1e-12 * lambda);
    assert!(num(f, "asperity_load_n_per_m") > 0.0);
    assert!(num(f, "boundary_n_per_m") > 0.0);
    let mut args = FAST.to_vec();
    args.extend(["--rq-a", "-1e-7"]);
    let o = camehl(&args, dir.path());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--rq-a = -1e-7"), "{}", stderr(&o));
}
