//! The demo's core side (`reflex-nav demo`): what on-line learning left, judged as the
//! path-finder alone on the core simulator (no shield), and the figure of the demo's
//! episodes. The episodes themselves come from the node and the simulator over DDS
//! (`ros::demo`); here they are plain paths.

use crate::experiments::maps::outcome_colour;
use crate::figures::svg::{Figure, Panel, colour};
use crate::pathfinder::paths::{Outcome, run_path};
use crate::training::model::Model;
use crate::world::geometry::{Circle, Point};
use crate::world::workspace::Workspace;

/// Goals and qo-paths (eq. 13) of a model's deterministic paths from some starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AloneTally {
    pub goals: usize,
    pub qo_paths: usize,
}

/// `model`'s deterministic paths from `starts` in `ws`: the path-finder by itself (the
/// core simulator, no shield), judged as `reflex-nav run` paths.
pub fn alone(model: &Model, ws: &Workspace, starts: &[Point]) -> AloneTally {
    let agent = model.to_agent();
    let c = model.constants.criteria;
    let max = model.constants.strategy.max_path_steps;
    starts.iter().fold(
        AloneTally {
            goals: 0,
            qo_paths: 0,
        },
        |t, s| {
            let p = run_path(&agent, ws, *s, max);
            AloneTally {
                goals: t.goals + usize::from(p.outcome == Outcome::Goal),
                qo_paths: t.qo_paths + usize::from(p.qo(&c)),
            }
        },
    )
}

/// One episode as the figure draws it.
#[derive(Debug, Clone, Copy)]
pub struct DrawnEpisode<'a> {
    pub start: Point,
    pub outcome: Outcome,
    /// Positions, start first.
    pub path: &'a [Point],
    /// The target of the step that collided.
    pub collision_at: Option<Point>,
    /// The planner's waypoints (the goal alone without a planner).
    pub waypoints: &'a [Point],
    /// Where the obstacles and the goal were at the end (they move in dynamic workspaces).
    pub obstacles_end: &'a [Circle],
    pub goal_end: Point,
}

/// Colour of the planner's waypoints.
const WAYPOINT: &str = "#9467bd";

/// The demo's figure (`figures::svg`, as the experiments draw theirs): the room, the
/// obstacles (dashed where moving ones ended), the goal (where moving goals ended as dots),
/// the planner's waypoints, and each path from its start, coloured by outcome; a colliding
/// step is dashed.
pub fn figure(title: &str, ws: &Workspace, episodes: &[DrawnEpisode]) -> Figure {
    let reached = episodes
        .iter()
        .filter(|e| e.outcome == Outcome::Goal)
        .count();
    let mut panel = Panel::workspace(
        format!("{reached}/{} at the goal", episodes.len()),
        ws.room,
        &ws.obstacles,
        ws.goal,
    );
    panel.walls(&ws.segments);
    if ws.is_dynamic() {
        draw_ends(&mut panel, ws, episodes);
    }
    for e in episodes.iter().filter(|e| e.waypoints.len() > 1) {
        for w in e.waypoints {
            panel.dot(*w, 2.5, WAYPOINT);
        }
    }
    for e in episodes {
        draw_path(&mut panel, e);
    }
    let mut f = Figure::new(title);
    f.panels.push(panel);
    f.legend(colour::GOAL, "goal")
        .legend(colour::COLLISION, "collision")
        .legend(colour::TIMEOUT, "timeout");
    if episodes.iter().any(|e| e.waypoints.len() > 1) {
        f.legend(WAYPOINT, "waypoints");
    }
    f
}

/// Where moving obstacles (dashed) and a moving goal (a dot) ended.
fn draw_ends(panel: &mut Panel, ws: &Workspace, episodes: &[DrawnEpisode]) {
    for e in episodes {
        for o in e.obstacles_end {
            panel.obstacle(o, true);
        }
        if ws.goal_velocity != Point::zeros() {
            panel.dot(e.goal_end, 3.5, colour::GOAL_MARK);
        }
    }
}

/// One path from its start, coloured by outcome; the colliding step dashed.
fn draw_path(panel: &mut Panel, e: &DrawnEpisode) {
    let c = outcome_colour(e.outcome);
    panel.path(e.path, c, false);
    for q in e.path {
        panel.dot(*q, 1.6, c);
    }
    if let (Some(last), Some(hit)) = (e.path.last(), e.collision_at) {
        panel.path(&[*last, hit], c, true);
    }
    panel.start(e.start);
}
