//! The environmental reinforcement of a step (§3.3, eqs. 5–6, read as SPEC.md D6), with the
//! step clearance and the collision test it rests on.

use crate::pathfinder::constants::SignalConstants;
use crate::pathfinder::encoding::{Signals, encode_with_distance};
use crate::world::geometry::{Point, Room};
use crate::world::scene::{Scene, step_clearance};

/// What one step `from → to` earned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    /// eq. 6: the reinforcement z ∈ [−1, 1].
    pub z: f64,
    /// Shortest distance from the step's segment to any obstacle's edge or wall; 0 on collision.
    pub clearance: f64,
    /// The segment entered an obstacle (a circle's disc, a segment's capsule) or left the room.
    pub collision: bool,
    /// The step ended within goal_ε of the goal (eq. 1).
    pub goal_reached: bool,
    /// The encoding X of the configuration reached.
    pub signals: Signals,
}

/// eqs. 5–6 from the clearance and the new configuration's signals.
///
/// r = max(r¹, r⁴, 1 − step_clearance) (eq. 5); z = 1 at the goal, −r when r > 1 − rep_ε,
/// a − k_ar·r otherwise (eq. 6), with a = ia of the new configuration.
pub fn reinforcement_value(signals: &Signals, clearance: f64, k: &SignalConstants) -> f64 {
    let r = signals.r[0].max(signals.r[3]).max(1.0 - clearance);
    if r > 1.0 - k.rep_epsilon {
        -r
    } else {
        signals.ia - k.k_ar * r
    }
}

/// The outcome of the step `from → to` towards `goal` (D6): a collision gives z = −1 even if
/// the step ends at the goal; otherwise reaching the goal gives z = 1; otherwise eqs. 5–6.
#[inline(always)]
pub fn reinforce<'a>(
    from: Point,
    to: Point,
    goal: Point,
    obstacles: impl Into<Scene<'a>>,
    room: &Room,
    k: &SignalConstants,
) -> StepOutcome {
    let obstacles = obstacles.into();
    let (signals, distance) = encode_with_distance(to, goal, obstacles, k);
    let goal_reached = distance < k.goal_epsilon;
    match step_clearance(from, to, obstacles, room) {
        None => StepOutcome {
            z: -1.0,
            clearance: 0.0,
            collision: true,
            goal_reached,
            signals,
        },
        Some(clearance) => StepOutcome {
            z: if goal_reached {
                1.0
            } else {
                reinforcement_value(&signals, clearance, k)
            },
            clearance,
            collision: false,
            goal_reached,
            signals,
        },
    }
}
