//! Resource limits, checked before anything is allocated: every node, step, angle and cycle
//! count is refused (exit status 2, naming the option and the largest value accepted) when its
//! estimated memory or worst-case work exceeds the budget.
//!
//! # Budgets
//! - **Memory**: [`MEMORY_BUDGET_BYTES`] (4 GiB) for the largest arrays of one run, or
//!   `CAMEHL_MEMORY_BUDGET_GIB` from the environment (a number of GiB in [0.01, 1024]).
//! - **Work**: [`WORK_BUDGET_S`] (4 h) of estimated worst-case solver time, every solve
//!   running to its cycle limit, at the costs below.
//!
//! # Estimates (measured on the development machine, `docs/reliability.md`)
//! - EHL solver state: [`BYTES_PER_NODE`] per finest-grid node, all grid levels, the FFT
//!   deflection and the line relaxation included (peak RSS of `camehl steady` grows by
//!   1.40 KiB per node from 65 537 to 262 145 nodes and of `camehl transient` by 2.73 KiB, so
//!   the estimate is low by those factors); a dense Newton
//!   Jacobian, 8N² bytes, twice for its factorisation.
//! - A kept profile (x, p, h): 24 bytes per node and level, and 16 more while its `.npy` files
//!   are rendered.
//! - A valve-train angle: [`BYTES_PER_ANGLE`] (the contact-history row, its CSV text and the
//!   cam-profile point).
//! - A multigrid cycle: [`SECONDS_PER_NODE_CYCLE`] per node; a Newton iteration:
//!   [`SECONDS_PER_NEWTON_N3`]·N³, the order of the dense solves of BENCHMARKS.md
//!   (`cargo bench -p ehl --bench newton`: a whole solve of several steps, 0.28 s at
//!   N = 1025 and 4.2 s at 2049).
//!
//! # Grids
//! The multigrid halves `N − 1` down to a coarsest grid of 33–66 nodes, solved directly (a
//! dense Newton). A node count whose halving stops on a larger grid (4099 = 2·2049 + 1: a
//! coarsest grid of 2050 nodes) costs that dense solve at every cycle; such counts are refused
//! with the nearest good ones named ([`check_hierarchy`]). The good counts are
//! `N = 2^k·m + 1` with `m ≤ 65`, and every `N ≤ 66`.

use crate::bail_input;

/// Default memory budget of one run (bytes).
pub const MEMORY_BUDGET_BYTES: f64 = 4.0 * GIB;
/// Worst-case work budget of one run (estimated seconds).
pub const WORK_BUDGET_S: f64 = spec::WORK_BUDGET_S;
/// EHL solver state per finest-grid node (bytes).
pub const BYTES_PER_NODE: f64 = 1024.0;
/// A kept profile: x, p, h (bytes per node).
pub const BYTES_PER_PROFILE_NODE: f64 = 24.0;
/// A valve-train angle: row, CSV text and cam-profile point (bytes).
pub const BYTES_PER_ANGLE: f64 = 1024.0;
/// Cost of one multigrid cycle per finest node (s).
pub const SECONDS_PER_NODE_CYCLE: f64 = 2e-6;
/// Cost of one Newton iteration per N³ (s).
pub const SECONDS_PER_NEWTON_N3: f64 = 5e-11;
/// Largest coarsest grid of a good multigrid hierarchy (nodes).
pub const MAX_COARSEST_NODES: usize = 66;

const GIB: f64 = 1024.0 * 1024.0 * 1024.0;

/// The memory budget in force (bytes): [`MEMORY_BUDGET_BYTES`] or the environment's
/// `CAMEHL_MEMORY_BUDGET_GIB`.
pub fn memory_budget() -> anyhow::Result<f64> {
    match std::env::var("CAMEHL_MEMORY_BUDGET_GIB") {
        Err(_) => Ok(MEMORY_BUDGET_BYTES),
        Ok(s) => match s.trim().parse::<f64>() {
            Ok(g) if (0.01..=1024.0).contains(&g) => Ok(g * GIB),
            _ => bail_input!(
                "CAMEHL_MEMORY_BUDGET_GIB = {:?}: must be a number of GiB in [0.01, 1024]",
                crate::util::echo(&s)
            ),
        },
    }
}

/// Bytes in a short human form.
pub fn bytes(b: f64) -> String {
    if b >= 1e6 * GIB {
        format!("{:.3e} GiB", b / GIB)
    } else if b >= GIB {
        format!("{:.1} GiB", b / GIB)
    } else {
        format!("{:.1} MiB", b / (1024.0 * 1024.0))
    }
}

/// Seconds in a short human form.
pub fn duration(s: f64) -> String {
    spec::duration(s)
}

/// The coarsest grid of the automatic hierarchy of `n` nodes (halving `n − 1` while the next
/// grid keeps at least 33 nodes).
pub fn coarsest(n: usize) -> usize {
    let mut m = n;
    while m >= 3 && (m - 1).is_multiple_of(2) && (m - 1) / 2 + 1 >= 33 {
        m = (m - 1) / 2 + 1;
    }
    m
}

/// Whether `n` gives a good hierarchy (coarsest grid ≤ [`MAX_COARSEST_NODES`]).
pub fn good_hierarchy(n: usize) -> bool {
    coarsest(n) <= MAX_COARSEST_NODES
}

/// The good node counts nearest to `n` (largest below, smallest above; `None` at the ends).
pub fn nearest_good(n: usize) -> (Option<usize>, Option<usize>) {
    let below = (5..=n).rev().find(|&k| good_hierarchy(k));
    let above = (n..n.saturating_mul(2).max(n + 2))
        .find(|&k| good_hierarchy(k))
        .filter(|&k| k > n || !good_hierarchy(n));
    (below.filter(|&k| k < n), above.filter(|&k| k > n))
}

/// The smallest good node count `≥ n` (`None` past `usize` range).
pub fn good_at_least(n: usize) -> Option<usize> {
    if n <= MAX_COARSEST_NODES {
        return Some(n.max(5));
    }
    let mut best: Option<usize> = None;
    let mut p = 1usize;
    while let Some(base) = p.checked_mul(33) {
        for m in 33..=65usize {
            if let Some(c) = p.checked_mul(m).and_then(|v| v.checked_add(1))
                && c >= n
                && best.is_none_or(|b| c < b)
            {
                best = Some(c);
            }
        }
        if base > n {
            break;
        }
        p = p.checked_mul(2)?;
    }
    best
}

/// The largest good node count `≤ limit`.
pub fn largest_good_at_most(limit: f64) -> Option<usize> {
    let limit = limit.min(usize::MAX as f64 / 4.0).floor() as usize;
    if limit < 5 {
        return None;
    }
    // The good counts above 66 are 2^k·m + 1 with 33 ≤ m ≤ 65: search those.
    let mut best = (5..=limit.min(66)).max();
    let mut p = 1usize;
    while p <= limit {
        for m in 33..=65usize {
            if let Some(n) = p.checked_mul(m).and_then(|v| v.checked_add(1))
                && n <= limit
                && best.is_none_or(|b| n > b)
            {
                best = Some(n);
            }
        }
        p = match p.checked_mul(2) {
            Some(v) => v,
            None => break,
        };
    }
    best
}

/// Refuses a multigrid node count with a poor hierarchy, naming the nearest good ones.
pub fn check_hierarchy(option: &str, n: usize) -> anyhow::Result<()> {
    if good_hierarchy(n) {
        return Ok(());
    }
    let (below, above) = nearest_good(n);
    let names: Vec<String> = [below, above]
        .iter()
        .flatten()
        .map(usize::to_string)
        .collect();
    bail_input!(
        "{option} = {n}: the multigrid would stop halving at a coarsest grid of {} nodes, \
         solved by a dense Newton at every cycle; valid: 2^k m + 1 with m <= 65 (a coarsest \
         grid of at most {MAX_COARSEST_NODES} nodes), nearest {}",
        coarsest(n),
        names.join(" and ")
    )
}

/// What one run would use: memory (bytes) and worst-case work (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    pub memory: f64,
    pub work: f64,
}

/// Refuses `option = value_text` when the cost of its `size` exceeds a budget. The message
/// gives the estimate, the budget and the accepted limit: `accepted(v)` of the largest size
/// `v ≤ size` whose cost fits (bisection over `lo..size`; `cost` must grow with the size,
/// which is the option's value itself for a count, or the number of angles for a step).
pub fn check_budget(
    option: &str,
    value_text: &str,
    size: f64,
    lo: f64,
    cost: impl Fn(f64) -> Cost,
    accepted: impl Fn(f64) -> String,
) -> anyhow::Result<()> {
    let value = size;
    let budget = memory_budget()?;
    let fits = |v: f64| {
        let c = cost(v);
        c.memory <= budget && c.work <= WORK_BUDGET_S
    };
    let c = cost(value);
    if c.memory <= budget && c.work <= WORK_BUDGET_S {
        return Ok(());
    }
    let what = if c.memory > budget {
        format!(
            "needs about {} of memory, over the budget of {}",
            bytes(c.memory),
            bytes(budget)
        )
    } else {
        format!(
            "could take {} of solver time in the worst case, over the budget of {}",
            duration(c.work),
            duration(WORK_BUDGET_S)
        )
    };
    let largest = if fits(lo) {
        let (mut a, mut b) = (lo, value);
        for _ in 0..200 {
            let mid = if b / a.max(f64::MIN_POSITIVE) > 4.0 && a > 0.0 {
                (a * b).sqrt()
            } else {
                0.5 * (a + b)
            };
            if fits(mid) {
                a = mid;
            } else {
                b = mid;
            }
        }
        format!("with the other settings, valid: {}", accepted(a))
    } else {
        format!(
            "even {} does not fit with the other settings: reduce them",
            accepted(lo)
        )
    };
    bail_input!("{option} = {value_text}: the run {what} (docs/reliability.md); {largest}")
}

/// Cost of the EHL solver state at `n` nodes, dense Newton (`newton`) or multigrid.
pub fn ehl_state_bytes(n: f64, newton: bool) -> f64 {
    BYTES_PER_NODE * n + if newton { 16.0 * n * n } else { 0.0 }
}

/// Worst-case work of `solves` solves of up to `cycles` cycles (or Newton iterations) each.
pub fn ehl_work_s(n: f64, cycles: f64, solves: f64, newton: bool) -> f64 {
    let per = if newton {
        SECONDS_PER_NEWTON_N3 * n * n * n
    } else {
        SECONDS_PER_NODE_CYCLE * n
    };
    per * cycles * solves
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn good_hierarchies_are_recognised() {
        for n in [5, 17, 33, 65, 97, 129, 257, 513, 1025, 4097, 16385, 12289] {
            assert!(good_hierarchy(n), "{n}");
        }
        assert_eq!(coarsest(4099), 2050);
        assert!(!good_hierarchy(4099));
        assert!(!good_hierarchy(4098));
        assert!(good_hierarchy(131) && coarsest(131) == 66);
        assert!(!good_hierarchy(135) && coarsest(135) == 68);
        assert_eq!(nearest_good(4099), (Some(4097), Some(4161)));
        for n in [5usize, 60, 67, 577, 1000, 1025, 4099, 30_000] {
            let brute = (n..).find(|&k| good_hierarchy(k));
            assert_eq!(good_at_least(n), brute, "{n}");
        }
        for limit in [5usize, 66, 67, 1000, 1025, 4098, 30_000, 65_000] {
            let brute = (5..=limit).rev().find(|&k| good_hierarchy(k));
            assert_eq!(largest_good_at_most(limit as f64), brute, "{limit}");
        }
        assert_eq!(largest_good_at_most(4.0), None);
        let e = check_hierarchy("--nodes", 4099).unwrap_err().to_string();
        assert!(
            e.contains("4097") && e.contains("4161") && e.contains("2050"),
            "{e}"
        );
    }

    #[test]
    fn budgets_name_the_largest_accepted_value() {
        let cost = |n: f64| Cost {
            memory: ehl_state_bytes(n, false),
            work: 0.0,
        };
        let nodes = |v: f64| format!("--nodes <= {}", largest_good_at_most(v).unwrap());
        let e = check_budget("--nodes", "100000000", 1e8, 5.0, cost, nodes)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--nodes = 100000000") && e.contains("GiB"),
            "{e}"
        );
        assert!(e.contains("valid: --nodes <= 4128769"), "{e}");
        assert!(check_budget("--nodes", "1025", 1025.0, 5.0, cost, nodes).is_ok());
    }
}
