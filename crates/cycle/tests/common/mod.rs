//! What the integration tests of the cycle crate share.

use cycle::{CycleOptions, angle_grid};
use ehl::TimeLevel;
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
