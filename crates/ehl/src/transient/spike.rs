//! Following an outlet pressure spike from one time level to the next.
//!
//! On a grid of a few tens of nodes per Hertzian half-width the outlet spike of a
//! piezoviscous contact stands on one or two nodes, and its discrete shape (one peak node, or
//! two of about equal height) depends on where it falls between the nodes. From one time level
//! to the next the spike moves by a fraction of the spacing, so on a grid placed without
//! regard to it the spike changes its discrete shape from level to level: its height jumps by
//! up to a quarter between neighbouring levels, and a start extrapolated in time at fixed
//! points puts it on the node it has left (at 1025 nodes on the paper's flat history at 50°
//! of cam: 1.9 `p_H` at the start on a node where the level's solution holds 0.40 `p_H`).
//! From such a start the Newton steps creep, each taking a half to three quarters of the
//! change the node needs.
//!
//! Where the two previous levels hold a spike ([`position`]: the largest pressure above
//! [`SPIKE_PRESSURE`] `p_H`, at a node whose neighbours are pressurised), the entrainment
//! keeps its direction over the three levels, the spike has moved by at most
//! [`MAX_MOVE`] spacings, and the level's grid resolves it (spacing at most
//! [`MAX_SPACING`] half-widths):
//!
//! - the spike's position `s_k` (m) is the vertex of the parabola through the peak node and its
//!   two neighbours, and at the new level it is extrapolated linearly in time,
//!   `s = s_n + w (s_n − s_{n−1})`, `w = Δt_{n+1}/Δt_n`;
//! - the level's grid is moved towards −x by less than one spacing ([`grid_shift`]), so that
//!   `s` falls at the same fraction of a spacing past a node as `s_n` did on its grid: the
//!   spike keeps its discrete shape;
//! - within [`WINDOW`] nodes of `s` the start is the previous level's pressure moved with the
//!   spike, `p(x) = p_n(x − (s − s_n))`, instead of the extrapolation in time at fixed points.
//!
//! The flooded inlet of the level is tens of half-widths long and the move is under a
//! spacing, so the domain is the flooded one for every purpose. Nothing is done on a fixed
//! domain (`crate::TransientDomain::Fixed`, whose ends the user sets) or with
//! `TransientOptions::track_spike` off.

/// The largest pressure (over `p_H`) above which a level's peak is taken as an outlet spike.
pub const SPIKE_PRESSURE: f64 = 1.2;

/// The largest grid spacing (Hertzian half-widths) on which a spike is followed: below about
/// ten nodes per half-width (257 nodes on the paper's flooded domains) the spike is not a
/// feature of its own, and the move of the grid costs Newton steps instead of saving them.
pub const MAX_SPACING: f64 = 0.1;

/// The largest move of the spike between the two previous levels (their spacings): a larger
/// one is a spike that has changed sides (a reversal of the entrainment, two half-widths or
/// more) or appeared. Where the half-width changes fast the spike moves several spacings a
/// step as the contact grows or shrinks (at the end of the paper roller's event on 4097
/// nodes, 1.5–3.6 spacings a sub-step), and there a start that follows it matters most.
pub const MAX_MOVE: f64 = 8.0;

/// The nodes on each side of the predicted spike whose start is the moved previous pressure.
pub const WINDOW: usize = 6;

/// The position (m) of the outlet spike of a level with nodes `x` (m, uniform) and pressure
/// `p` (Pa), if it has one: the node of the largest pressure, if that exceeds
/// [`SPIKE_PRESSURE`] `p_h` and both its neighbours are pressurised, refined by the vertex of
/// the parabola through it and its neighbours (within half a spacing of it).
pub fn position(x: &[f64], p: &[f64], p_h: f64) -> Option<f64> {
    let (i, pm) = p
        .iter()
        .enumerate()
        .fold((0, 0.0), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
    if i == 0 || i + 1 >= p.len() || pm <= SPIKE_PRESSURE * p_h {
        return None;
    }
    let (a, b, c) = (p[i - 1], p[i], p[i + 1]);
    if !(a > 0.0 && c > 0.0) {
        return None;
    }
    // The vertex of the parabola through (−1, a), (0, b), (1, c): b is the largest, so the
    // curvature is negative (or zero where a = b = c: no refinement).
    let curvature = a - 2.0 * b + c;
    let offset = if curvature < 0.0 {
        (0.5 * (a - c) / curvature).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    Some(x[i] + offset * (x[1] - x[0]))
}

/// The move (in spacings, `0 ≤ δ < 1`) of a grid whose first node is `x0` and spacing `dx`
/// towards −x after which `s` falls at the fraction `phase` (`0 ≤ phase < 1`) of a spacing
/// past a node: `((s − (x0 − δ dx))/dx) mod 1 = phase`.
pub fn grid_shift(x0: f64, dx: f64, s: f64, phase: f64) -> f64 {
    (phase - self::phase(x0, dx, s)).rem_euclid(1.0)
}

/// The fraction of a spacing past a node at which `s` falls on a grid whose first node is
/// `x0` and spacing `dx`.
pub fn phase(x0: f64, dx: f64, s: f64) -> f64 {
    ((s - x0) / dx).rem_euclid(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The parabola's vertex: exact for samples of a parabola, at the node for a symmetric
    /// peak, none without a spike (below the threshold, at an end, or with a dry neighbour).
    #[test]
    fn the_position_is_the_vertex_of_the_peak() {
        let x: Vec<f64> = (0..9).map(|i| 1.0 + 0.5 * i as f64).collect();
        // p = 3 − (x − 3.3)² near x = 3.3 (nodes 4 at 3.0, 5 at 3.5).
        let p: Vec<f64> = x
            .iter()
            .map(|&v| (3.0 - (v - 3.3f64).powi(2)).max(0.1))
            .collect();
        let s = position(&x, &p, 1.0).expect("a spike");
        assert!((s - 3.3).abs() < 1e-12, "{s}");
        let sym = [0.0, 0.5, 1.0, 2.0, 1.0, 0.5, 0.0];
        let xs: Vec<f64> = (0..7).map(|i| i as f64).collect();
        assert_eq!(position(&xs, &sym, 1.0), Some(3.0));
        assert_eq!(position(&xs, &sym, 1.7), None);
        assert_eq!(
            position(&xs, &[0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0], 1.0),
            None
        );
        assert_eq!(
            position(&xs, &[0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 2.0], 1.0),
            None
        );
    }

    /// After the move the point falls at the asked fraction of a spacing past a node, and the
    /// move is less than one spacing.
    #[test]
    fn the_grid_shift_restores_the_phase() {
        for &(x0, dx, s, want) in &[
            (-4.5, 0.04, 0.2617, 0.3),
            (-4.5, 0.04, 0.2617, 0.0),
            (-30.0, 0.0371, -0.61, 0.95),
            (0.1, 0.5, 0.1, 0.25),
        ] {
            let d = grid_shift(x0, dx, s, want);
            assert!((0.0..1.0).contains(&d), "{d}");
            let got = phase(x0 - d * dx, dx, s);
            let diff = (got - want).abs();
            assert!(diff.min(1.0 - diff) < 1e-9, "{got} against {want}");
        }
    }
}
