//! What the integration tests of the cycle crate share.

use cycle::{CycleOptions, angle_grid};
use ehl::{Lubricant, TimeLevel, TransientOptions, TransientRun};
use valvetrain::{FollowerKind, ValveTrain};

/// The time levels of the paper's valve train with follower `kind` at the cycle's default
/// speed and angle step.
pub fn history(kind: FollowerKind) -> Vec<TimeLevel> {
    let train = ValveTrain::paper(kind);
    let opts = CycleOptions::default();
    let grid = angle_grid(&train, opts.step_deg).expect("grid");
    let h = train.contact_history(opts.rpm, &grid).expect("history");
    cycle::time_levels(&h).0
}

/// The transient run of `levels` with the paper's lubricant and steel, every level converged.
pub fn solve(levels: &[TimeLevel], opts: &TransientOptions) -> TransientRun {
    ehl::solve_transient(
        levels,
        ehl::contact::paper_e_prime(),
        &Lubricant::paper(),
        opts,
    )
    .expect("every level converges")
}
