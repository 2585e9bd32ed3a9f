//! Seeded random robot worlds (beyond the paper; issue 22): a room whose four sides are walls
//! the robot sees, with circles, boxes and thin interior walls, a round body, a start and a
//! goal that the body cannot join in a straight line but can join around the obstacles. Two
//! kinds: *clutter* (circles and boxes) and *walls* (thin walls and a few boxes). One integer
//! seed names one world, as in [`crate::world::random_workspace`].

use crate::rng::{Rng, derive_seed, seeded};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::planner::{PlannerParams, plan};
use crate::world::random_workspace::RandomWorkspace;
use crate::world::scene::{Obstacles, step_clearance};
use crate::world::segment::{Segment, inside_polygon};
use crate::world::workspace::Workspace;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The stream that turns a robot-world seed into its generator.
const ROBOT_WORLD_STREAM: u64 = 0x0B0D_1E5A_3A11;

/// Start–goal pairs tried in one draw of the obstacles before they are drawn again.
const PAIRS_PER_DRAW: usize = 50;

/// What the obstacles of one kind of world look like; each `[min, max]` inclusive for
/// counts, U(min, max) for sizes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleMix {
    pub circles: [usize; 2],
    pub circle_radius: [f64; 2],
    pub boxes: [usize; 2],
    /// Each side of a box (turned by U(0°, 90°)).
    pub box_side: [f64; 2],
    /// Thin interior walls, of any direction.
    pub walls: [usize; 2],
    pub wall_length: [f64; 2],
}

/// A robot world generator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotWorldSpec {
    pub room: Room,
    pub mix: ObstacleMix,
    /// The body's radius.
    pub body: f64,
    /// Start and goal keep this much beyond the body from every obstacle and wall.
    pub endpoint_clearance: f64,
    pub min_start_goal: f64,
    /// The planner's margin beyond the body for the route that makes a world solvable.
    pub free_margin: f64,
    pub max_draws: usize,
}

/// The world named by `seed`: its one start is `workspace.training_starts[0]`, `shortest[0]`
/// the planner's route length (A* on a 0.1 grid, shortened by line of sight: an upper bound
/// of the body's shortest path). After `max_draws` unusable draws, an empty room's diagonal.
pub fn for_seed(spec: &RobotWorldSpec, seed: u64) -> RandomWorkspace {
    let mut rng = seeded(derive_seed(ROBOT_WORLD_STREAM, seed));
    for draws in 1..=spec.max_draws {
        if let Some((workspace, shortest)) = try_draw(spec, &mut rng) {
            return RandomWorkspace {
                seed,
                workspace,
                shortest: vec![shortest],
                draws,
            };
        }
    }
    let r = spec.room;
    let (s, g) = (
        Point::new(r.x0 + 1.0, r.y0 + 1.0),
        Point::new(r.x1 - 1.0, r.y1 - 1.0),
    );
    let mut workspace = world(spec, Vec::new(), Vec::new(), Vec::new());
    workspace.goal = g;
    workspace.training_starts = vec![s];
    RandomWorkspace {
        seed,
        workspace,
        shortest: vec![(g - s).norm()],
        draws: spec.max_draws,
    }
}

/// A workspace with the room's four sides as walls, then `segments`; goal and starts unset.
fn world(
    spec: &RobotWorldSpec,
    circles: Vec<Circle>,
    segments: Vec<Segment>,
    solids: Vec<Vec<Point>>,
) -> Workspace {
    let r = spec.room;
    let c = [
        Point::new(r.x0, r.y0),
        Point::new(r.x1, r.y0),
        Point::new(r.x1, r.y1),
        Point::new(r.x0, r.y1),
    ];
    let mut all: Vec<Segment> = (0..4).map(|i| Segment::new(c[i], c[(i + 1) % 4])).collect();
    all.extend(segments);
    Workspace {
        name: "robot world".into(),
        room: r,
        goal: c[2],
        goal_velocity: Point::zeros(),
        obstacles: circles,
        segments: all,
        solids,
        training_starts: Vec::new(),
    }
}

fn count(rng: &mut Rng, c: [usize; 2]) -> usize {
    rng.random_range(c[0]..=c[1])
}

fn size(rng: &mut Rng, s: [f64; 2]) -> f64 {
    if s[1] > s[0] {
        rng.random_range(s[0]..s[1])
    } else {
        s[0]
    }
}

fn anywhere(rng: &mut Rng, r: &Room) -> Point {
    Point::new(rng.random_range(r.x0..r.x1), rng.random_range(r.y0..r.y1))
}

/// A box's corners: sides `w` × `h` about `c`, turned by `yaw` (rad).
fn box_corners(c: Point, w: f64, h: f64, yaw: f64) -> Vec<Point> {
    let (s, co) = yaw.sin_cos();
    [(-w, -h), (w, -h), (w, h), (-w, h)]
        .iter()
        .map(|(x, y)| c + Point::new(co * x - s * y, s * x + co * y) * 0.5)
        .collect()
}

/// The obstacles of one draw: circles, interior walls and boxes (as their edges and
/// outlines).
fn obstacles(spec: &RobotWorldSpec, rng: &mut Rng) -> Workspace {
    let (m, r) = (spec.mix, spec.room);
    let circles: Vec<Circle> = (0..count(rng, m.circles))
        .map(|_| {
            let radius = size(rng, m.circle_radius);
            let c = anywhere(rng, &r);
            Circle::new(c.x, c.y, radius)
        })
        .collect();
    let mut segments = Vec::new();
    for _ in 0..count(rng, m.walls) {
        let (c, len) = (anywhere(rng, &r), size(rng, m.wall_length));
        let a = rng.random_range(0.0..std::f64::consts::PI);
        let half = Point::new(a.cos(), a.sin()) * (len / 2.0);
        segments.push(Segment::new(c - half, c + half));
    }
    let mut solids = Vec::new();
    for _ in 0..count(rng, m.boxes) {
        let c = anywhere(rng, &r);
        let (w, h) = (size(rng, m.box_side), size(rng, m.box_side));
        let yaw = rng.random_range(0.0..std::f64::consts::FRAC_PI_2);
        let corners = box_corners(c, w, h, yaw);
        segments.extend((0..4).map(|i| Segment::new(corners[i], corners[(i + 1) % 4])));
        solids.push(corners);
    }
    world(spec, circles, segments, solids)
}

/// A point `endpoint_clearance` beyond the body from every obstacle and wall, outside every
/// box; None after 200 tries.
fn clear_point(
    spec: &RobotWorldSpec,
    ws: &Workspace,
    grown: &Obstacles,
    rng: &mut Rng,
) -> Option<Point> {
    (0..200).find_map(|_| {
        let q = anywhere(rng, &spec.room);
        let ok = grown.scene().clearance(q) >= spec.endpoint_clearance
            && !ws.solids.iter().any(|s| inside_polygon(s, q));
        ok.then_some(q)
    })
}

/// One draw: the obstacles, then start–goal pairs until one is apart, blocked in a straight
/// line for the body, and joined by the planner; None when no pair is.
fn try_draw(spec: &RobotWorldSpec, rng: &mut Rng) -> Option<(Workspace, f64)> {
    let mut ws = obstacles(spec, rng);
    let grown = ws.scene().to_owned().grown_by(spec.body);
    let room = spec.room.shrunk(spec.body);
    let planner = PlannerParams {
        margin: spec.free_margin,
        max_segment: f64::MAX,
        body: spec.body,
        ..PlannerParams::default()
    };
    for _ in 0..PAIRS_PER_DRAW {
        let start = clear_point(spec, &ws, &grown, rng)?;
        let goal = clear_point(spec, &ws, &grown, rng)?;
        if (goal - start).norm() < spec.min_start_goal
            || step_clearance(start, goal, &grown, &room).is_some()
        {
            continue;
        }
        let Ok(route) = plan(&spec.room, ws.scene(), start, goal, &planner) else {
            continue;
        };
        let mut at = start;
        let length = route.iter().fold(0.0, |l, p| {
            let d = (p - at).norm();
            at = *p;
            l + d
        });
        ws.goal = goal;
        ws.training_starts = vec![start];
        return Some((ws, length));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(walls: bool) -> RobotWorldSpec {
        let mix = if walls {
            ObstacleMix {
                circles: [0, 0],
                circle_radius: [0.2, 0.5],
                boxes: [0, 2],
                box_side: [0.4, 1.2],
                walls: [3, 6],
                wall_length: [1.5, 4.0],
            }
        } else {
            ObstacleMix {
                circles: [3, 8],
                circle_radius: [0.2, 0.6],
                boxes: [2, 5],
                box_side: [0.3, 1.2],
                walls: [0, 0],
                wall_length: [1.5, 4.0],
            }
        };
        RobotWorldSpec {
            room: Room::PAPER,
            mix,
            body: 0.2,
            endpoint_clearance: 0.3,
            min_start_goal: 5.0,
            free_margin: 0.05,
            max_draws: 200,
        }
    }

    #[test]
    fn a_seed_names_one_world_and_its_rules_hold() {
        for walls in [false, true] {
            let s = spec(walls);
            for seed in 1..=20 {
                let w = for_seed(&s, seed);
                assert_eq!(w.workspace, for_seed(&s, seed).workspace);
                assert!(w.draws < s.max_draws, "seed {seed}: no usable draw");
                let ws = &w.workspace;
                let (start, goal) = (ws.training_starts[0], ws.goal);
                let c = ws.grown_by(0.2);
                for p in [start, goal] {
                    assert!(c.scene().clearance(p) >= 0.3, "{p:?}");
                    assert!(!ws.occupied(p));
                }
                assert!((goal - start).norm() >= 5.0);
                assert_eq!(step_clearance(start, goal, c.scene(), &c.room), None);
                assert!(w.shortest[0] > (goal - start).norm());
                let interior = ws.segments.len() - 4 - 4 * ws.solids.len();
                if walls {
                    assert!((3..=6).contains(&interior) && ws.obstacles.is_empty());
                    let long = |s: &Segment| (s.b - s.a).norm();
                    assert!(
                        ws.segments[4..4 + interior]
                            .iter()
                            .all(|s| { (1.5..=4.0).contains(&long(s)) })
                    );
                } else {
                    assert!(interior == 0 && (3..=8).contains(&ws.obstacles.len()));
                    assert!((2..=5).contains(&ws.solids.len()));
                }
            }
        }
        assert_ne!(
            for_seed(&spec(true), 1).workspace,
            for_seed(&spec(true), 2).workspace
        );
    }

    #[test]
    fn the_configuration_space_grows_obstacles_and_shrinks_the_room() {
        let w = for_seed(&spec(false), 3).workspace;
        let c = w.grown_by(0.2);
        assert_eq!(c.room, Room::PAPER.shrunk(0.2));
        assert!(c.segments.iter().all(|s| s.radius == 0.2));
        assert!((c.obstacles.iter().zip(&w.obstacles)).all(|(g, o)| g.radius == o.radius + 0.2));
        assert_eq!(w.grown_by(0.0), w);
    }
}
