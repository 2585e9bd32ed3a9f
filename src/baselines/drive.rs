//! The path loop of the baselines: a controller's displacements from a start, counted and
//! ended as the path-finder's paths are ([`PathResult`]: goal, collision or `max_steps`;
//! the reinforcement of eqs. 5–6 judges each step, D6, D11). The path-finder's own loop,
//! which also learns, is [`crate::pathfinder::paths`].

use crate::pathfinder::constants::SignalConstants;
use crate::pathfinder::paths::PathResult;
use crate::pathfinder::reinforcement::reinforce;
use crate::world::geometry::Point;
use crate::world::planner::Subgoals;
use crate::world::scene::Scene;
use crate::world::workspace::Workspace;

/// Drives a controller from `start` in `ws` (a static workspace). With `subgoals` the
/// controller heads for the planner's waypoints in turn (§6), the path ending only at the
/// goal itself. The controller maps (robot, goal it heads for, obstacles) to a
/// displacement.
pub fn drive(
    ws: &Workspace,
    start: Point,
    max_steps: usize,
    k: &SignalConstants,
    subgoals: Option<Subgoals>,
    controller: &mut dyn FnMut(Point, Point, Scene<'_>) -> Point,
) -> PathResult {
    drive_until(ws, start, max_steps, k, subgoals, &mut |r, g, o| {
        Some(controller(r, g, o))
    })
}

/// A controller that may give up: (robot, goal it heads for, obstacles) to a displacement
/// or None.
pub type Giving<'a> = dyn FnMut(Point, Point, Scene<'_>) -> Option<Point> + 'a;

/// [`drive`] for a controller that may give up (None): the path then ends where it is, as
/// a timeout (not at the goal, no collision).
pub fn drive_until(
    ws: &Workspace,
    start: Point,
    max_steps: usize,
    k: &SignalConstants,
    mut subgoals: Option<Subgoals>,
    controller: &mut Giving<'_>,
) -> PathResult {
    let mut robot = start;
    let mut r = PathResult::begin(start, ws.goal, true);
    while r.steps < max_steps {
        let (target, last) = match subgoals.as_mut() {
            Some(sg) => sg.heading(robot, ws.goal),
            None => (ws.goal, true),
        };
        let Some(step) = controller(robot, target, ws.scene()) else {
            break;
        };
        let to = robot + step;
        let out = reinforce(robot, to, target, ws.scene(), &ws.room, k);
        let ended = r.add_step(robot, to, &out, last);
        robot = to;
        if ended {
            break;
        }
    }
    r.end()
}
