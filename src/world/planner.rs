//! A global planner for maze-like workspaces (§1, §6): A* on an occupancy grid of the room,
//! inflated by a safety margin, then shortened by line-of-sight; obstacles are circles and
//! segments (walls, boxes' sides), and for a round robot the grid is its configuration space
//! (every obstacle grown by its body, the room shrunk by it). Its waypoints are the
//! subgoals that the learned reflexes follow, the paper's hybrid of symbolic planning and
//! subsymbolic obstacle avoidance (Millán & Torras 1991b).

use crate::world::geometry::{Point, Room};
use crate::world::scene::{Scene, step_clearance};
use serde::{Deserialize, Serialize};

/// Planner settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlannerParams {
    /// Grid cell size in workspace units (default 0.1).
    pub resolution: f64,
    /// Clearance every planned segment keeps from obstacles and walls (default 0.5).
    pub margin: f64,
    /// Longest segment between waypoints (default 1.0). The path-finder's steps are at most
    /// the distance to its goal (eq. 4), so close subgoals keep its steps short near walls of
    /// obstacles.
    pub max_segment: f64,
    /// The robot's radius (default 0: a point); `margin` is kept beyond it.
    #[serde(default)]
    pub body: f64,
}

impl Default for PlannerParams {
    fn default() -> Self {
        PlannerParams {
            resolution: 0.1,
            margin: 0.5,
            max_segment: 1.0,
            body: 0.0,
        }
    }
}

/// Why no plan was made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PlanError {
    #[error("resolution, margin and max_segment must be finite and > 0, body finite and >= 0")]
    BadParams,
    #[error("the {0} is not in free space (inside an obstacle or within the margin of a wall)")]
    Blocked(&'static str),
    #[error("no collision-free route from the start to the goal with margin {0}")]
    NoRoute(f64),
}

struct Grid {
    room: Room,
    res: f64,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

impl Grid {
    fn new(room: &Room, obstacles: Scene<'_>, p: &PlannerParams) -> Grid {
        let (w, h) = room.size();
        let nx = (w / p.resolution).floor() as usize + 1;
        let ny = (h / p.resolution).floor() as usize + 1;
        let mut g = Grid {
            room: *room,
            res: p.resolution,
            nx,
            ny,
            free: vec![false; nx * ny],
        };
        for iy in 0..ny {
            for ix in 0..nx {
                let c = g.center(ix, iy);
                g.free[iy * nx + ix] =
                    step_clearance(c, c, obstacles, room).is_some_and(|d| d >= p.margin);
            }
        }
        g
    }

    fn center(&self, ix: usize, iy: usize) -> Point {
        Point::new(
            (self.room.x0 + ix as f64 * self.res).min(self.room.x1),
            (self.room.y0 + iy as f64 * self.res).min(self.room.y1),
        )
    }

    fn nearest_free(&self, p: Point) -> Option<(usize, usize)> {
        let ix = ((p.x - self.room.x0) / self.res)
            .round()
            .clamp(0.0, (self.nx - 1) as f64) as usize;
        let iy = ((p.y - self.room.y0) / self.res)
            .round()
            .clamp(0.0, (self.ny - 1) as f64) as usize;
        // Search the 5×5 neighbourhood: the exact point may fall just outside a free cell.
        let mut best: Option<((usize, usize), f64)> = None;
        for dy in -2i64..=2 {
            for dx in -2i64..=2 {
                let (x, y) = (ix as i64 + dx, iy as i64 + dy);
                if x < 0 || y < 0 || x >= self.nx as i64 || y >= self.ny as i64 {
                    continue;
                }
                let (x, y) = (x as usize, y as usize);
                if self.free[y * self.nx + x] {
                    let d = (self.center(x, y) - p).norm();
                    if best.is_none_or(|(_, bd)| d < bd) {
                        best = Some(((x, y), d));
                    }
                }
            }
        }
        best.map(|(c, _)| c)
    }
}

/// Plans from `start` to `goal`: the waypoints after the start, the goal last. Every segment
/// of start → waypoints keeps `margin` clearance (beyond the body). When the straight line
/// already keeps it, the plan is the goal alone: free space is the reflexes' job.
pub fn plan<'a>(
    room: &Room,
    obstacles: impl Into<Scene<'a>>,
    start: Point,
    goal: Point,
    p: &PlannerParams,
) -> Result<Vec<Point>, PlanError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let body_ok = p.body.is_finite() && p.body >= 0.0;
    if !(positive(p.resolution) && positive(p.margin) && positive(p.max_segment) && body_ok) {
        return Err(PlanError::BadParams);
    }
    let scene = obstacles.into();
    if p.body > 0.0 {
        let grown = scene.to_owned().grown_by(p.body);
        return plan_in(&room.shrunk(p.body), grown.scene(), start, goal, p);
    }
    plan_in(room, scene, start, goal, p)
}

/// [`plan`] in the configuration space (the obstacles and room as the body's centre sees
/// them).
fn plan_in(
    room: &Room,
    obstacles: Scene<'_>,
    start: Point,
    goal: Point,
    p: &PlannerParams,
) -> Result<Vec<Point>, PlanError> {
    let clear =
        |a: Point, b: Point| step_clearance(a, b, obstacles, room).is_some_and(|d| d >= p.margin);
    if clear(start, goal) {
        return Ok(vec![goal]);
    }
    let grid = Grid::new(room, obstacles, p);
    let s = grid
        .nearest_free(start)
        .ok_or(PlanError::Blocked("start"))?;
    let g = grid.nearest_free(goal).ok_or(PlanError::Blocked("goal"))?;
    let cells = astar(&grid, s, g).ok_or(PlanError::NoRoute(p.margin))?;
    // Line-of-sight shortening over start, cell centres, goal.
    let mut pts: Vec<Point> = Vec::with_capacity(cells.len() + 2);
    pts.push(start);
    pts.extend(cells.iter().map(|&(x, y)| grid.center(x, y)));
    pts.push(goal);
    let mut out = Vec::new();
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut j = pts.len() - 1;
        while j > i + 1 && !(clear(pts[i], pts[j]) && (pts[j] - pts[i]).norm() <= p.max_segment) {
            j -= 1;
        }
        out.push(pts[j]);
        i = j;
    }
    Ok(out)
}

/// A* over the grid's free cells, 8-connected, from cell `s` to cell `g`.
fn astar(grid: &Grid, s: (usize, usize), g: (usize, usize)) -> Option<Vec<(usize, usize)>> {
    let scale = 1000.0;
    let (cells, _) = pathfinding::directed::astar::astar(
        &s,
        |&(x, y)| {
            let mut next = Vec::with_capacity(8);
            for (dx, dy, cost) in [
                (1i64, 0i64, 1000u64),
                (-1, 0, 1000),
                (0, 1, 1000),
                (0, -1, 1000),
                (1, 1, 1414),
                (1, -1, 1414),
                (-1, 1, 1414),
                (-1, -1, 1414),
            ] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if nx < 0 || ny < 0 || nx >= grid.nx as i64 || ny >= grid.ny as i64 {
                    continue;
                }
                let (nx, ny) = (nx as usize, ny as usize);
                if grid.free[ny * grid.nx + nx] {
                    next.push(((nx, ny), cost));
                }
            }
            next
        },
        |&(x, y)| {
            let d = grid.center(x, y) - grid.center(g.0, g.1);
            (d.norm() / grid.res * scale) as u64
        },
        |&c| c == g,
    )?;
    Some(cells)
}

/// Follows waypoints in order: the current one is the path-finder's goal until the robot is
/// within `tolerance` of it; the last waypoint is the goal itself and is never skipped.
#[derive(Clone, Debug, PartialEq)]
pub struct Subgoals {
    pub waypoints: Vec<Point>,
    pub index: usize,
    pub tolerance: f64,
}

impl Subgoals {
    pub fn new(waypoints: Vec<Point>, tolerance: f64) -> Subgoals {
        Subgoals {
            waypoints,
            index: 0,
            tolerance,
        }
    }

    /// The subgoal for the robot at `robot`, advancing past the ones it has reached.
    pub fn current(&mut self, robot: Point) -> Option<Point> {
        while self.index + 1 < self.waypoints.len()
            && (self.waypoints[self.index] - robot).norm() < self.tolerance
        {
            self.index += 1;
        }
        self.waypoints.get(self.index).copied()
    }

    /// What a robot at `robot` heads for, and whether it is the last waypoint: the current
    /// subgoal, or `goal` itself for the last (the goal may have moved since the plan, Fig.
    /// 14B) and when there are no waypoints.
    pub fn heading(&mut self, robot: Point, goal: Point) -> (Point, bool) {
        let g = self.current(robot).unwrap_or(goal);
        let last = self.index + 1 >= self.waypoints.len();
        (if last { goal } else { g }, last)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::geometry::Circle;
    use crate::world::segment::Segment;

    fn length(start: Point, w: &[Point]) -> f64 {
        let mut at = start;
        w.iter().fold(0.0, |l, p| {
            let d = (p - at).norm();
            at = *p;
            l + d
        })
    }

    #[test]
    fn a_wall_blocks_the_grid_and_the_body_closes_a_narrow_gap() {
        // A wall from the floor up to y = 9, a 1-unit gap to the ceiling: around its top.
        let wall = [Segment::new(Point::new(5.0, 0.0), Point::new(5.0, 9.0))];
        let scene = Scene::new(&[], &wall);
        let (s, g) = (Point::new(2.0, 5.0), Point::new(8.0, 5.0));
        let p = PlannerParams {
            margin: 0.15,
            ..PlannerParams::default()
        };
        let w = plan(&Room::PAPER, scene, s, g, &p).expect("around the wall");
        assert!(w.iter().any(|q| q.y > 9.0), "{w:?}");
        assert!(length(s, &w) > 2.0 * (9.0f64 - 5.0).hypot(3.0));
        let mut at = s;
        for q in &w {
            assert!(step_clearance(at, *q, scene, &Room::PAPER).is_some_and(|c| c >= 0.15));
            at = *q;
        }
        // A body of 0.4 leaves 1 − 0.8 = 0.2 < 2 × 0.15 of the gap: no route.
        let big = PlannerParams { body: 0.4, ..p };
        assert_eq!(
            plan(&Room::PAPER, scene, s, g, &big),
            Err(PlanError::NoRoute(0.15))
        );
        // Circles only, as before segments: a slice of them still plans.
        let circles = [Circle::new(5.0, 5.0, 1.0)];
        assert!(plan(&Room::PAPER, &circles, s, g, &p).is_ok());
        let bad = PlannerParams { body: -0.1, ..p };
        assert_eq!(
            plan(&Room::PAPER, &circles, s, g, &bad),
            Err(PlanError::BadParams)
        );
    }
}
