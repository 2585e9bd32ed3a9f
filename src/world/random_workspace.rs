//! Seeded random non-maze-like workspaces (beyond the paper): circles of mixed radii in a
//! room, a goal and starts at least `min_endpoint_clearance` from every obstacle and
//! `min_start_goal` from each other; a workspace where some start has no path
//! `free_margin` clear of obstacles and walls (on a `grid`) is drawn again. One integer seed
//! names one workspace, so that training (`train --curriculum`) and evaluation
//! (`experiment evaluate`) can use disjoint seed ranges of the same generator.

use crate::rng::{Rng, derive_seed, seeded};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::workspace::Workspace;
use rand::RngExt;
use std::collections::BinaryHeap;

/// The stream that turns a workspace seed into its generator (shared by every user).
const WORKSPACE_STREAM: u64 = 0x05EE_D0F5_AACE;

/// What a random workspace looks like.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneratorSpec {
    pub room: Room,
    /// Obstacles per workspace (inclusive).
    pub obstacles: [usize; 2],
    /// Radii drawn from U(min, max).
    pub radius: [f64; 2],
    pub min_endpoint_clearance: f64,
    pub min_start_goal: f64,
    /// Starts per workspace.
    pub starts: usize,
    pub free_margin: f64,
    pub grid: f64,
    pub max_draws: usize,
    /// Starts put where the reactive path-finder collides (None: every start as `pick`).
    pub blocked: Option<BlockedStarts>,
}

/// A share of a curriculum's starts drawn in the geometry of the general model's collisions
/// (docs/RESULTS.md, "Diagnosis first"): an obstacle on or near the straight line to the goal,
/// its edge `ahead` in front of the robot — the case the paper names as not handled (§5.2.3:
/// "an obstacle lies in between the goal and the current robot configuration and is very
/// close to the latter"). Such starts are rare among `pick`'s uniform ones, so training seldom
/// sees the one situation where a full-length step (eq. 4: the perception range) collides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockedStarts {
    /// Probability that a start is drawn this way (else as `pick`).
    pub share: f64,
    /// The obstacle's edge lies U(ahead[0], ahead[1]) behind the start, seen from the goal.
    pub ahead: [f64; 2],
    /// Lateral offset of the start from the goal–centre line, U(−offset, offset) × radius:
    /// below 1 the straight line to the goal runs through the obstacle, above 1 some pass
    /// just beside it.
    pub offset: f64,
}

/// One random workspace: its starts are `workspace.training_starts`.
#[derive(Clone, Debug)]
pub struct RandomWorkspace {
    pub seed: u64,
    pub workspace: Workspace,
    /// Shortest path length from each start on the grid (16-connected; an upper bound of the
    /// true geodesic by a few per cent).
    pub shortest: Vec<f64>,
    /// Draws it took to find a non-maze-like workspace.
    pub draws: usize,
}

/// The workspace named by `seed`.
pub fn for_seed(spec: &GeneratorSpec, seed: u64) -> RandomWorkspace {
    let mut rng = seeded(derive_seed(WORKSPACE_STREAM, seed));
    let mut w = draw(spec, &mut rng);
    w.seed = seed;
    w
}

fn point_clear(p: Point, obstacles: &[Circle], m: f64) -> bool {
    obstacles.iter().all(|o| o.edge_distance(p) >= m)
}

fn pick(spec: &GeneratorSpec, obstacles: &[Circle], rng: &mut Rng) -> Option<Point> {
    let r = spec.room;
    for _ in 0..200 {
        let q = Point::new(
            rng.random_range(r.x0 + 0.5..r.x1 - 0.5),
            rng.random_range(r.y0 + 0.5..r.y1 - 0.5),
        );
        if point_clear(q, obstacles, spec.min_endpoint_clearance) {
            return Some(q);
        }
    }
    None
}

/// A start in the failure geometry of [`BlockedStarts`] behind one of the obstacles, still
/// obeying `pick`'s rules (room margin, clearance) and `min_start_goal`; None after 200 tries.
fn pick_blocked(
    spec: &GeneratorSpec,
    b: &BlockedStarts,
    obstacles: &[Circle],
    goal: Point,
    rng: &mut Rng,
) -> Option<Point> {
    if obstacles.is_empty() {
        return None;
    }
    let r = spec.room;
    for _ in 0..200 {
        let o = obstacles[rng.random_range(0..obstacles.len())];
        let e = rng.random_range(b.ahead[0]..=b.ahead[1]);
        let lateral = rng.random_range(-b.offset..=b.offset) * o.radius;
        let away = o.center - goal;
        let len = away.norm();
        if len < 1e-9 {
            continue;
        }
        let u = away / len;
        let n = Point::new(-u.y, u.x);
        let q = o.center + u * (o.radius + e) + n * lateral;
        let inside =
            q.x >= r.x0 + 0.5 && q.x <= r.x1 - 0.5 && q.y >= r.y0 + 0.5 && q.y <= r.y1 - 0.5;
        if inside
            && point_clear(q, obstacles, spec.min_endpoint_clearance)
            && (goal - q).norm() >= spec.min_start_goal
        {
            return Some(q);
        }
    }
    None
}

/// One draw: obstacles, goal, starts, or None when the draw is not usable.
fn try_draw(spec: &GeneratorSpec, rng: &mut Rng) -> Option<(Workspace, Vec<f64>)> {
    let room = spec.room;
    let n = rng.random_range(spec.obstacles[0]..=spec.obstacles[1]);
    let obstacles: Vec<Circle> = (0..n)
        .map(|_| {
            let r = rng.random_range(spec.radius[0]..spec.radius[1]);
            Circle::new(
                rng.random_range(room.x0..room.x1),
                rng.random_range(room.y0..room.y1),
                r,
            )
        })
        .collect();
    let goal = pick(spec, &obstacles, rng)?;
    let mut starts = Vec::with_capacity(spec.starts);
    for _ in 0..spec.starts {
        // No draw is spent here without `blocked`: evaluate's workspaces stay as they were.
        let blocked = match &spec.blocked {
            Some(b) if rng.random_bool(b.share) => pick_blocked(spec, b, &obstacles, goal, rng),
            _ => None,
        };
        let s = match blocked {
            Some(s) => s,
            None => pick(spec, &obstacles, rng)?,
        };
        if (goal - s).norm() < spec.min_start_goal {
            return None;
        }
        starts.push(s);
    }
    let ws = Workspace {
        name: "random".into(),
        room,
        goal,
        goal_velocity: Point::zeros(),
        obstacles,
        segments: Vec::new(),
        solids: Vec::new(),
        training_starts: starts,
    };
    let grid = Grid::new(&ws, spec.grid, spec.free_margin);
    let shortest = ws
        .training_starts
        .iter()
        .map(|s| grid.shortest(*s, goal))
        .collect::<Option<Vec<f64>>>()?;
    Some((ws, shortest))
}

/// Draws until a usable workspace (at most `max_draws` times; then an empty room).
pub fn draw(spec: &GeneratorSpec, rng: &mut Rng) -> RandomWorkspace {
    for draws in 1..=spec.max_draws {
        if let Some((workspace, shortest)) = try_draw(spec, rng) {
            return RandomWorkspace {
                seed: 0,
                workspace,
                shortest,
                draws,
            };
        }
    }
    // Every draw was maze-like: an empty room with the corners' diagonal.
    let r = spec.room;
    let (s, g) = (
        Point::new(r.x0 + 1.0, r.y0 + 1.0),
        Point::new(r.x1 - 1.0, r.y1 - 1.0),
    );
    RandomWorkspace {
        seed: 0,
        workspace: Workspace {
            name: "random".into(),
            room: r,
            goal: g,
            goal_velocity: Point::zeros(),
            obstacles: Vec::new(),
            segments: Vec::new(),
            solids: Vec::new(),
            training_starts: vec![s; spec.starts.max(1)],
        },
        shortest: vec![(g - s).norm(); spec.starts.max(1)],
        draws: spec.max_draws,
    }
}

/// The free-space grid of a workspace: cells whose centre is `margin` clear of every
/// obstacle and wall.
struct Grid {
    x0: f64,
    y0: f64,
    h: f64,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

const MOVES: [(i64, i64); 16] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
    (2, 1),
    (1, 2),
    (-1, 2),
    (-2, 1),
    (-2, -1),
    (-1, -2),
    (1, -2),
    (2, -1),
];

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

impl Grid {
    fn new(ws: &Workspace, h: f64, margin: f64) -> Grid {
        let r = ws.room;
        let nx = ((r.x1 - r.x0) / h).round().max(1.0) as usize;
        let ny = ((r.y1 - r.y0) / h).round().max(1.0) as usize;
        let mut free = vec![false; nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                let p = Point::new(r.x0 + (i as f64 + 0.5) * h, r.y0 + (j as f64 + 0.5) * h);
                let wall = (p.x - r.x0).min(r.x1 - p.x).min(p.y - r.y0).min(r.y1 - p.y);
                free[j * nx + i] = wall > margin && point_clear(p, &ws.obstacles, margin + 1e-12);
            }
        }
        Grid {
            x0: r.x0,
            y0: r.y0,
            h,
            nx,
            ny,
            free,
        }
    }

    fn cell(&self, p: Point) -> Option<(usize, usize)> {
        let i = ((p.x - self.x0) / self.h).floor();
        let j = ((p.y - self.y0) / self.h).floor();
        if i < 0.0 || j < 0.0 || i as usize >= self.nx || j as usize >= self.ny {
            return None;
        }
        Some((i as usize, j as usize))
    }

    fn is_free(&self, i: i64, j: i64) -> bool {
        i >= 0
            && j >= 0
            && (i as usize) < self.nx
            && (j as usize) < self.ny
            && self.free[j as usize * self.nx + i as usize]
    }

    fn centre(&self, i: usize, j: usize) -> Point {
        Point::new(
            self.x0 + (i as f64 + 0.5) * self.h,
            self.y0 + (j as f64 + 0.5) * self.h,
        )
    }

    /// A move from (ui, uj) by (di, dj) stays in free cells (knight moves need both cells
    /// they cross, diagonals both side cells).
    fn move_ok(&self, ui: i64, uj: i64, di: i64, dj: i64) -> bool {
        if !self.is_free(ui + di, uj + dj) {
            return false;
        }
        if di.abs() + dj.abs() == 3 {
            let (si, sj) = (di.signum(), dj.signum());
            let (c1, c2) = if di.abs() == 2 {
                ((ui + si, uj), (ui + si, uj + sj))
            } else {
                ((ui, uj + sj), (ui + si, uj + sj))
            };
            self.is_free(c1.0, c1.1) && self.is_free(c2.0, c2.1)
        } else if di != 0 && dj != 0 {
            self.is_free(ui + di, uj) && self.is_free(ui, uj + dj)
        } else {
            true
        }
    }

    /// Dijkstra over 16 neighbours from `a` to `b`.
    fn shortest(&self, a: Point, b: Point) -> Option<f64> {
        let (ai, aj) = self.cell(a)?;
        let (bi, bj) = self.cell(b)?;
        if !self.is_free(ai as i64, aj as i64) || !self.is_free(bi as i64, bj as i64) {
            return None;
        }
        let mut dist = vec![f64::INFINITY; self.nx * self.ny];
        let start = aj * self.nx + ai;
        let target = bj * self.nx + bi;
        dist[start] = 0.0;
        let mut heap = BinaryHeap::new();
        heap.push(Item(0.0, start));
        while let Some(Item(d, u)) = heap.pop() {
            if u == target {
                // From the exact endpoints to the cell centres.
                let ends = (a - self.centre(ai, aj)).norm() + (b - self.centre(bi, bj)).norm();
                return Some((d + ends).max((b - a).norm()));
            }
            if d > dist[u] {
                continue;
            }
            let (ui, uj) = ((u % self.nx) as i64, (u / self.nx) as i64);
            for (di, dj) in MOVES {
                if !self.move_ok(ui, uj, di, dj) {
                    continue;
                }
                let v = (uj + dj) as usize * self.nx + (ui + di) as usize;
                let nd = d + self.h * ((di * di + dj * dj) as f64).sqrt();
                if nd < dist[v] {
                    dist[v] = nd;
                    heap.push(Item(nd, v));
                }
            }
        }
        None
    }
}

/// The evaluation's generator as config/experiments.yaml's `evaluate` ships it, in `room`,
/// with `starts` starts per workspace (copied: the core may not read the experiments'
/// settings; tests/online_repair.rs checks it against them).
pub fn evaluation_spec(room: Room, starts: usize) -> GeneratorSpec {
    GeneratorSpec {
        room,
        obstacles: [3, 12],
        radius: [0.3, 1.0],
        min_endpoint_clearance: 0.5,
        min_start_goal: 3.0,
        starts,
        free_margin: 0.05,
        grid: 0.1,
        max_draws: 1000,
        blocked: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(starts: usize) -> GeneratorSpec {
        evaluation_spec(Room::PAPER, starts)
    }

    #[test]
    fn a_seed_names_one_workspace_and_its_rules_hold() {
        let s = spec(3);
        let a = for_seed(&s, 7);
        assert_eq!(a.workspace, for_seed(&s, 7).workspace);
        assert_ne!(a.workspace, for_seed(&s, 8).workspace);
        let w = &a.workspace;
        assert!((3..=12).contains(&w.obstacles.len()));
        assert_eq!(w.training_starts.len(), 3);
        for (st, sh) in w.training_starts.iter().zip(&a.shortest) {
            assert!((w.goal - st).norm() >= 3.0);
            assert!(point_clear(*st, &w.obstacles, 0.5));
            assert!(*sh >= (w.goal - st).norm());
        }
    }

    fn seg_dist(p: Point, a: Point, b: Point) -> f64 {
        let ab = b - a;
        let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
        (p - (a + ab * t)).norm()
    }

    #[test]
    fn blocked_starts_have_an_obstacle_across_the_line_just_ahead() {
        let mut s = spec(4);
        s.min_endpoint_clearance = 0.2;
        s.blocked = Some(BlockedStarts {
            share: 1.0,
            ahead: [0.5, 2.0],
            offset: 0.9,
        });
        let (mut blocked, mut all) = (0, 0);
        for seed in 1..=40 {
            let w = for_seed(&s, seed);
            assert_eq!(w.workspace, for_seed(&s, seed).workspace);
            let ws = &w.workspace;
            for st in &ws.training_starts {
                all += 1;
                assert!((ws.goal - st).norm() >= 3.0);
                assert!(point_clear(*st, &ws.obstacles, 0.2));
                // Through an obstacle whose edge is 0.5 to 2 (plus the lateral offset's
                // share) in front: the line passes within 0.9 r of its centre.
                blocked += usize::from(ws.obstacles.iter().any(|o| {
                    let edge = o.edge_distance(*st);
                    let far = ((o.radius + 2.0).powi(2) + (0.9 * o.radius).powi(2)).sqrt();
                    seg_dist(o.center, *st, ws.goal) <= 0.9 * o.radius + 1e-9
                        && edge >= 0.5 - 1e-9
                        && edge <= far - o.radius + 1e-9
                }));
            }
        }
        // A start falls back to a uniform one only when 200 tries found no such place.
        assert!(blocked * 10 >= all * 9, "{blocked} of {all}");
        // Uniform starts rarely are: the generator without `blocked`.
        let plain = spec(4);
        let mut uniform = 0;
        for seed in 1..=40 {
            let ws = for_seed(&plain, seed).workspace;
            uniform += ws
                .training_starts
                .iter()
                .filter(|st| {
                    ws.obstacles.iter().any(|o| {
                        let edge = o.edge_distance(**st);
                        seg_dist(o.center, **st, ws.goal) <= 0.9 * o.radius && edge <= 2.5
                    })
                })
                .count();
        }
        assert!(uniform * 2 < blocked, "{uniform} vs {blocked}");
    }

    #[test]
    fn shortest_path_goes_around_a_wall_of_obstacles() {
        let mut ws = Workspace::paper();
        ws.obstacles = vec![Circle::new(5.0, 5.0, 2.0)];
        let g = Grid::new(&ws, 0.1, 0.05);
        let d = g
            .shortest(Point::new(1.0, 5.0), Point::new(9.0, 5.0))
            .unwrap_or(0.0);
        // Straight line 8; around a radius-2 disc: at least 2·√(4² − 2²)·… > 8.5.
        assert!(d > 8.5 && d < 10.5, "{d}");
    }
}
