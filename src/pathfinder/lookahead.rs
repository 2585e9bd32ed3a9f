//! The steps the deterministic path-finder would take next from a point: its step generator
//! (eqs. 3–10, D5 and the model's step bound) rolled forward on a still picture of the
//! obstacles, following the subgoals as the path loop does. What a controller shows as its
//! local plan; nothing here moves or learns.

use crate::pathfinder::agent::Agent;
use crate::world::geometry::{Point, Room};
use crate::world::planner::Subgoals;
use crate::world::scene::{Scene, step_clearance};

/// Why a look-ahead ended before its last step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LookAheadEnd {
    /// All the steps asked for were taken.
    Steps,
    /// Within the model's goal ε of the last waypoint.
    Goal,
    /// The next step would collide (not taken).
    Collision,
    /// The next step is zero or not finite (not taken).
    NoStep,
}

/// The points a look-ahead visits after its start, and why it ended.
#[derive(Clone, Debug, PartialEq)]
pub struct LookAhead {
    pub points: Vec<Point>,
    pub end: LookAheadEnd,
}

/// Up to `steps` deterministic steps of `agent` from `start`, heading for the subgoals of
/// `plan` in order (switching within its tolerance, as the node does), among `obstacles` and
/// inside `room`; all in the agent's workspace units. Ends early at the goal, before a step
/// that would collide (eq. 5's clearance `None`), or at a step that is zero or not finite.
pub fn look_ahead(
    agent: &Agent,
    start: Point,
    plan: &Subgoals,
    obstacles: Scene<'_>,
    room: &Room,
    steps: usize,
) -> LookAhead {
    let mut plan = plan.clone();
    let eps = agent.constants.signals.goal_epsilon;
    let mut points = Vec::with_capacity(steps);
    let mut robot = start;
    let Some(&goal) = plan.waypoints.last() else {
        return LookAhead {
            points,
            end: LookAheadEnd::NoStep,
        };
    };
    for _ in 0..steps {
        if (goal - robot).norm() < eps {
            return LookAhead {
                points,
                end: LookAheadEnd::Goal,
            };
        }
        let subgoal = plan.current(robot).unwrap_or(goal);
        let step = agent.decide_step(robot, subgoal, obstacles);
        let to = robot + step;
        let end = if !(to.x.is_finite() && to.y.is_finite()) || step.norm() == 0.0 {
            Some(LookAheadEnd::NoStep)
        } else if step_clearance(robot, to, obstacles, room).is_none() {
            Some(LookAheadEnd::Collision)
        } else {
            None
        };
        if let Some(end) = end {
            return LookAhead { points, end };
        }
        points.push(to);
        robot = to;
    }
    let end = if (goal - robot).norm() < eps {
        LookAheadEnd::Goal
    } else {
        LookAheadEnd::Steps
    };
    LookAhead { points, end }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pathfinder::paths::run_path;
    use crate::training::model::Model;
    use crate::world::geometry::Circle;
    use crate::world::workspace::Workspace;

    fn model(file: &str) -> Agent {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        Model::load(&path).unwrap().to_agent()
    }

    /// Without the escape, the look-ahead is the path loop's deterministic path.
    #[test]
    fn the_look_ahead_is_the_path_loops_deterministic_path() {
        let agent = model("config/models/paper.yaml");
        let ws = Workspace::paper();
        let start = Point::new(1.0, 1.0);
        let path = run_path(&agent, &ws, start, 40);
        let plan = Subgoals::new(vec![ws.goal], 0.5);
        let scene = Scene::new(&ws.obstacles, &ws.segments);
        let got = look_ahead(&agent, start, &plan, scene, &ws.room, 40);
        assert_eq!(got.points[..], path.points[1..], "{got:?}");
        let want = match path.outcome {
            crate::pathfinder::paths::Outcome::Goal => LookAheadEnd::Goal,
            _ => LookAheadEnd::Steps,
        };
        assert_eq!(got.end, want);
    }

    #[test]
    fn the_look_ahead_follows_the_subgoals_and_stops_before_a_collision() {
        let agent = model("config/models/general.yaml");
        let circles = [Circle::new(5.0, 5.0, 1.0)];
        let scene = Scene::new(&circles, &[]);
        let plan = Subgoals::new(vec![Point::new(2.0, 8.0), Point::new(8.0, 8.0)], 0.5);
        let start = Point::new(2.0, 2.0);
        let got = look_ahead(&agent, start, &plan, scene, &Room::PAPER, 60);
        let (mut at, mut sg) = (start, plan.clone());
        for p in &got.points {
            let subgoal = sg.current(at).unwrap();
            assert_eq!(*p, at + agent.decide_step(at, subgoal, scene));
            at = *p;
        }
        assert!(sg.index == 1, "the first waypoint was passed: {got:?}");
        // The paper's model (no step bound) inside an obstacle: its step collides, and is
        // not taken.
        let paper = model("config/models/paper.yaml");
        let inside = look_ahead(&paper, Point::new(5.0, 5.0), &plan, scene, &Room::PAPER, 5);
        assert!(inside.points.is_empty(), "{inside:?}");
        assert_eq!(inside.end, LookAheadEnd::Collision);
        let none = look_ahead(&agent, start, &plan, scene, &Room::PAPER, 0);
        assert_eq!((none.points.len(), none.end), (0, LookAheadEnd::Steps));
    }
}
