//! `camehl transient` through the real binary: the CSV interface, its outputs and its errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const HEADER: &str = "t_s,load_per_length_n_per_m,radius_m,u_e_m_per_s";
const OUT_HEADER: &str =
    "t_s,h_central_m,h_min_m,x_h_min_m,p_max_pa,h0_m,load_error,cycles,converged,resolved";

fn camehl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_camehl"))
        .args(args)
        .output()
        .expect("run camehl")
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Six rows at constant conditions: w = 1e5 N/m, R = 0.02 m, u_e = 1 m/s, Δt = 10 µs.
fn constant_history() -> String {
    let mut s = format!("{HEADER}\n");
    for k in 0..6 {
        s += &format!("{:e},1e5,0.02,1\n", k as f64 * 1e-5);
    }
    s
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Parses an output CSV into (header, rows of cells).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_owned).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(str::to_owned).collect())
        .collect();
    (header, rows)
}

#[test]
fn constant_history_gives_finite_positive_films_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(dir.path(), "h.csv", &constant_history());
    let out = dir.path().join("out.csv");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out);
    assert_eq!(header.join(","), OUT_HEADER);
    assert_eq!(rows.len(), 6);
    let h_c0: f64 = rows[0][1].parse().unwrap();
    for (k, row) in rows.iter().enumerate() {
        let t: f64 = row[0].parse().unwrap();
        assert!((t - k as f64 * 1e-5).abs() < 1e-12);
        for col in [1, 2, 4] {
            let v: f64 = row[col].parse().unwrap();
            assert!(v.is_finite() && v > 0.0, "row {k} col {}: {v}", header[col]);
        }
        let h_c: f64 = row[1].parse().unwrap();
        let h_min: f64 = row[2].parse().unwrap();
        assert!(h_min <= h_c && h_c < 1e-5, "row {k}: {h_min} {h_c}");
        // Constant conditions: the film stays at its steady value, to the film tolerance of
        // a time level (1e-4 of the minimum film, `ehl::MultigridOptions::transient`).
        assert!((h_c / h_c0 - 1.0).abs() < 1e-4, "row {k}: {h_c} vs {h_c0}");
        assert_eq!(row[8], "true");
    }
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON on stdout");
    assert_eq!(json["levels"], 6);
    assert_eq!(json["levels_computed"], 6);
    assert_eq!(json["completed"], true);
    assert!(json["failure"].is_null());
    let h_min = json["h_min"]["value"].as_f64().unwrap();
    assert!(h_min > 0.0 && h_min < h_c0);
    assert!(json["h_min"]["x_m"].as_f64().unwrap().is_finite());
    assert!(json["p_max"]["value"].as_f64().unwrap() > 1e8);
}

#[test]
fn columns_in_any_order_with_sliding_speed_and_stdout_csv() {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(
        dir.path(),
        "h.csv",
        "u_s_m_per_s, radius_m ,u_e_m_per_s,t_s,load_per_length_n_per_m\n\
         0.1,0.02,1,0,1e5\n0.1,0.02,1,1e-5,1e5\n0.1,0.02,1,2e-5,1e5\n",
    );
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--scheme",
        "bdf1",
        "--domain",
        "-3.5,2.5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(OUT_HEADER));
    assert_eq!(lines.count(), 3);
}

#[test]
fn profiles_at_chosen_levels_and_at_every_level() {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(dir.path(), "h.csv", &constant_history());
    let some = dir.path().join("some");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--profiles",
        some.to_str().unwrap(),
        "--profiles-at",
        "0,5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&some)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names, ["profile_0.csv", "profile_5.csv"]);
    let (header, rows) = read_csv(&some.join("profile_5.csv"));
    assert_eq!(header.join(","), "x_m,p_pa,h_m");
    assert_eq!(rows.len(), 129);
    let p_max = rows
        .iter()
        .map(|r| r[1].parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!(p_max > 1e8);
    assert!(rows.iter().all(|r| r[2].parse::<f64>().unwrap() > 0.0));

    let all = dir.path().join("all");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--profiles",
        all.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(&all).unwrap().count(), 6);

    // A level beyond the history is bad input.
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--profiles",
        all.to_str().unwrap(),
        "--profiles-at",
        "6",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--profiles-at 6"), "{}", stderr(&o));
}

#[test]
fn rigid_pure_squeeze_from_rest_runs() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = format!("{HEADER}\n");
    for k in 0..8 {
        text += &format!("{:e},1e5,0.02,0\n", k as f64 * 1e-6);
    }
    let hist = write(dir.path(), "sq.csv", &text);
    let out = dir.path().join("sq_out.csv");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--rigid",
        "--viscosity",
        "constant",
        "--initial-h0",
        "1e-6",
        "--nodes",
        "129",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, rows) = read_csv(&out);
    assert_eq!(rows.len(), 8);
    let h0: Vec<f64> = rows.iter().map(|r| r[5].parse().unwrap()).collect();
    assert_eq!(h0[0], 1e-6);
    for k in 1..h0.len() {
        assert!(h0[k] > 0.0 && h0[k] < h0[k - 1], "film decays: {h0:?}");
    }
    // Against the closed form h₀(t) = [h₀(0)^{-1/2} + C t/2]^{-2}, C = w/(3√2 π η₀ R^{3/2}),
    // loosely (the first steps from rest are the least accurate).
    let c = 1e5 / (3.0 * 2f64.sqrt() * std::f64::consts::PI * 0.0411 * 0.02f64.powf(1.5));
    let t = 7e-6;
    let exact = (1e-6f64.powf(-0.5) + c * t / 2.0).powi(-2);
    assert!((h0[7] / exact - 1.0).abs() < 0.05, "{} vs {exact}", h0[7]);
}

#[test]
fn zero_entrainment_at_the_first_row_needs_an_initial_film() {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(
        dir.path(),
        "h.csv",
        &format!("{HEADER}\n0,1e5,0.02,0\n1e-6,1e5,0.02,0\n"),
    );
    let o = camehl(&["transient", "--history", hist.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("row 1") && e.contains("u_e_m_per_s") && e.contains("--initial-h0"),
        "{e}"
    );
}

/// Runs a bad history; expects exit status 2, every `needles` in the message, no output file.
fn expect_bad(text: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(dir.path(), "bad.csv", text);
    let out = dir.path().join("out.csv");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--out",
        out.to_str().unwrap(),
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{text:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{text:?}: message lacks {n:?}: {e}");
    }
    assert!(!out.exists(), "no output on bad input");
}

#[test]
fn bad_histories_name_the_row_and_the_column() {
    expect_bad(
        "t_s,load_per_length_n_per_m,u_e_m_per_s\n0,1e5,1\n",
        &["missing column", "`radius_m`"],
    );
    expect_bad(
        "0,1e5,0.02,1\n1e-5,1e5,0.02,1\n",
        &["missing columns", "`t_s`", "header"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,1e5,0.02,1\n2e-5,lots,0.02,1\n"),
        &["data row 3", "`load_per_length_n_per_m`", "not a number"],
    );
    expect_bad("", &["empty file"]);
    expect_bad(&format!("{HEADER}\n"), &["no data rows"]);
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,1e5,0.02,1\n2e-5,1e5,0.02,1\n2e-5,1e5,0.02,1\n"),
        &["data row 4", "`t_s`", "increase"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,1e5,0.02,1\n5e-6,1e5,0.02,1\n"),
        &["data row 3", "`t_s`"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,0,0.02,1\n"),
        &["data row 2", "`load_per_length_n_per_m`", "> 0"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,-1e5,0.02,1\n"),
        &["data row 2", "`load_per_length_n_per_m`"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,-0.02,1\n"),
        &["data row 1", "`radius_m`", "> 0"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,1e5,0.02,NaN\n"),
        &["data row 2", "`u_e_m_per_s`", "not a finite number"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,inf,1\n"),
        &["data row 1", "`radius_m`", "not a finite number"],
    );
    expect_bad(
        &format!("{HEADER},u_s_m_per_s\n0,1e5,0.02,1,\n"),
        &["data row 1", "`u_s_m_per_s`", "empty"],
    );
    expect_bad(
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-5,1e5,0.02\n"),
        &["data row 2"],
    );
    expect_bad(
        "t_s,t_s,load_per_length_n_per_m,radius_m,u_e_m_per_s\n0,0,1e5,0.02,1\n",
        &["`t_s`", "2 times"],
    );
}

#[test]
fn bad_flags_are_exit_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let hist = write(dir.path(), "h.csv", &constant_history());
    let h = hist.to_str().unwrap();
    for (args, needle) in [
        (vec!["--domain", "1,4"], "--domain"),
        (vec!["--domain", "-4"], "--domain"),
        (vec!["--domain", "-4,x"], "--domain"),
        (vec!["--eta0", "0"], "--eta0"),
        (vec!["--alpha", "-1e-8"], "--alpha"),
        (vec!["--e-prime", "-2e11"], "--e-prime"),
        (vec!["--initial-h0", "0"], "--initial-h0"),
        (vec!["--initial-h0", "-1e-6"], "--initial-h0"),
        (vec!["--nodes", "3"], "--nodes"),
        (vec!["--scheme", "rk4"], "rk4"),
    ] {
        let mut all = vec!["transient", "--history", h];
        all.extend(&args);
        let o = camehl(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    let o = camehl(&["transient", "--history", "/nonexistent/h.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("/nonexistent/h.csv"));
}

#[test]
fn a_failed_step_keeps_the_levels_before_it() {
    // The Newton–multigrid solver does not converge on this history (a 1000x load and 1e5x
    // speed jump at row 3, Moes M ≈ 2e8, far outside any cam): the run must stop at the
    // failing level with its time, row and residual, and keep the levels before it in
    // complete files.
    let dir = tempfile::tempdir().unwrap();
    let hist = write(
        dir.path(),
        "jump.csv",
        &format!("{HEADER}\n0,1e5,0.02,1\n1e-4,1e5,0.02,1\n2e-4,1e8,0.002,1e-5\n3e-4,1e5,0.02,1\n"),
    );
    let out = dir.path().join("out.csv");
    let o = camehl(&[
        "transient",
        "--history",
        hist.to_str().unwrap(),
        "--nodes",
        "129",
        "--method",
        "multigrid",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("history row") && e.contains("residual"), "{e}");
    let (header, rows) = read_csv(&out);
    assert_eq!(header.join(","), OUT_HEADER);
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["completed"], false);
    let computed = json["levels_computed"].as_u64().unwrap() as usize;
    assert_eq!(rows.len(), computed, "the levels before the failure");
    assert_eq!(
        json["failure"]["level"].as_u64().unwrap() as usize,
        computed
    );
    assert!(json["failure"]["residual"].as_f64().unwrap() > 0.0);
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names.len(), 2, "no temporary file left: {names:?}");
}

#[test]
fn newton_and_multigrid_give_the_same_films() {
    // A load that doubles and a speed that halves over four levels: `--method newton` (dense
    // Newton on every level, the oracle) and the default Newton–multigrid solve the same
    // discrete equations, so their films agree far below the discretisation error (1e-5
    // relative; the tolerances are 1e-8 on the residual and 1e-6 on the film error).
    let dir = tempfile::tempdir().unwrap();
    let hist = write(
        dir.path(),
        "ramp.csv",
        &format!(
            "{HEADER}\n0,1e5,0.02,2\n1e-4,1.3e5,0.02,1.6\n2e-4,1.7e5,0.02,1.3\n3e-4,2e5,0.02,1\n"
        ),
    );
    let films = |method: &str| -> Vec<f64> {
        let out = dir.path().join(format!("{method}.csv"));
        let o = camehl(&[
            "transient",
            "--history",
            hist.to_str().unwrap(),
            "--nodes",
            "129",
            "--method",
            method,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{method}: {}", stderr(&o));
        let (header, rows) = read_csv(&out);
        let col = header.iter().position(|h| h == "h_min_m").unwrap();
        rows.iter().map(|r| r[col].parse().unwrap()).collect()
    };
    let (a, b) = (films("multigrid"), films("newton"));
    assert_eq!(a.len(), 4);
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-5, "{a:?} vs {b:?}");
    }
}
