//! Beyond the paper (issue 24): a way out of the path-finder's sinks and cycles. A
//! memoryless reactive policy can stop between two obstacles (its outputs cancel) or go round
//! a loop for ever; both show as no progress towards the goal. After `patience` steps
//! without getting `min_progress` closer than ever before, the robot follows the boundary of
//! the obstacle nearest to it (the side whose tangent points more to the goal) at a standoff,
//! like a Bug algorithm, until it is closer to the goal than where it got stuck and the
//! path-finder's own step leads closer again; then the path-finder drives again. A follow
//! that lasts `max_follow` steps turns to the other side once, then gives up (the
//! path-finder drives, its progress counted afresh).
//!
//! The boundary followed is the one the follow began at (issue 22: following whichever
//! boundary was nearest each step carried the robot from the interior wall it was stuck at
//! onto the room's sides, round the room away from the goal). It is remembered by the
//! obstacle and the point of its edge last followed, so that a scene perceived afresh each
//! tick still names it; another obstacle takes over only where it blocks the follow: nearer
//! than the standoff and than the boundary followed (a box's next side, a wall joined to
//! another).
//!
//! Pure and deterministic: the caller passes in the path-finder's step and what is
//! perceived; the memory is this struct. A model drives with it when its constants say
//! `strategy.escape` (absent in the paper's model and every experiment of the paper); the
//! path loop applies it to paths that do not learn ([`crate::pathfinder::paths`]), and the
//! node to its steps.
//!
//! The defaults were chosen on the validation workspaces (seeds 500000–500199 of
//! `evaluate`'s generator, never the evaluation's) by a rule stated before the runs: the
//! highest success, then SPL, then fewer collisions, among patience 6/8/12, standoff
//! 0.25/0.35/0.5 and step 0.2/0.25 (docs/evaluate-notes.md, "The escape").

pub use crate::pathfinder::constants::EscapeParams;
use crate::world::geometry::{Point, Room};
use crate::world::scene::{ObstacleRef, Scene, step_clearance};

/// What the escape did with a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EscapeAction {
    /// The path-finder's step, as proposed.
    Reflex,
    /// A boundary-following step in its place.
    Follow,
    /// Following, but no direction was free: no step.
    Held,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Reflex,
    /// `hit`: the best distance to the goal when the follow began; `side` +1
    /// counter-clockwise round the obstacle, −1 clockwise; `turned`: the other side tried;
    /// `along`: the boundary followed (None: none yet, the nearest is taken).
    Follow {
        hit: f64,
        side: f64,
        steps: usize,
        turned: bool,
        along: Option<Along>,
    },
}

/// The boundary followed: its obstacle and the point of its edge nearest to the robot at
/// the last following step.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Along {
    at: ObstacleRef,
    contact: Point,
}

/// The escape's memory over one path.
#[derive(Debug, Clone, PartialEq)]
pub struct Escape {
    pub params: EscapeParams,
    best: f64,
    since: usize,
    mode: Mode,
}

/// Turns tried, towards the outward normal, when a following step is not free (15° each).
const TURNS: usize = 12;

impl Escape {
    pub fn new(params: EscapeParams) -> Escape {
        Escape {
            params,
            best: f64::INFINITY,
            since: 0,
            mode: Mode::Reflex,
        }
    }

    /// A new path (or a new subgoal): no memory.
    pub fn reset(&mut self) {
        *self = Escape::new(self.params);
    }

    /// True while following a boundary.
    pub fn following(&self) -> bool {
        matches!(self.mode, Mode::Follow { .. })
    }

    /// The obstacle whose boundary is being followed, if any.
    pub fn followed(&self) -> Option<ObstacleRef> {
        match self.mode {
            Mode::Follow { along, .. } => along.map(|a| a.at),
            Mode::Reflex => None,
        }
    }

    /// The step to take at `robot` for `goal`, given the path-finder's `proposed` step and
    /// what is perceived.
    pub fn step(
        &mut self,
        robot: Point,
        goal: Point,
        obstacles: Scene<'_>,
        room: &Room,
        proposed: Point,
    ) -> (Point, EscapeAction) {
        let dist = (goal - robot).norm();
        if dist < self.best - self.params.min_progress {
            (self.best, self.since) = (dist, 0);
        } else {
            self.since += 1;
        }
        if let Mode::Follow { hit, .. } = self.mode
            && dist < hit - self.params.min_progress
            && (goal - robot - proposed).norm() < dist
        {
            self.leave(dist);
        }
        if self.mode == Mode::Reflex && self.since >= self.params.patience {
            self.mode = Mode::Follow {
                hit: self.best,
                side: side_towards(robot, goal, obstacles),
                steps: 0,
                turned: false,
                along: None,
            };
        }
        match self.mode {
            Mode::Reflex => (proposed, EscapeAction::Reflex),
            Mode::Follow { .. } => self.follow(robot, obstacles, room, dist),
        }
    }

    /// Back to the path-finder, its progress counted from `dist`.
    fn leave(&mut self, dist: f64) {
        (self.best, self.since, self.mode) = (dist, 0, Mode::Reflex);
    }

    /// One following step, counting it against `max_follow`.
    fn follow(
        &mut self,
        robot: Point,
        obstacles: Scene<'_>,
        room: &Room,
        dist: f64,
    ) -> (Point, EscapeAction) {
        let Mode::Follow {
            hit,
            side,
            steps,
            turned,
            along,
        } = self.mode
        else {
            return (Point::zeros(), EscapeAction::Held);
        };
        let (side, steps, turned) = if steps < self.params.max_follow {
            (side, steps + 1, turned)
        } else if !turned {
            (-side, 0, true)
        } else {
            self.leave(dist);
            return (Point::zeros(), EscapeAction::Held);
        };
        let at = self.boundary(robot, obstacles, along);
        let step = at.and_then(|at| self.boundary_step(robot, obstacles, room, side, at));
        self.mode = Mode::Follow {
            hit,
            side,
            steps,
            turned,
            along: step.map(|(_, a)| a).or(along),
        };
        match step {
            Some((s, _)) => (s, EscapeAction::Follow),
            None => (Point::zeros(), EscapeAction::Held),
        }
    }

    /// The boundary to follow now: the one followed (found again by its edge point, the
    /// scene may be perceived afresh), unless another obstacle blocks the follow, nearer to
    /// the robot than the standoff and than it; the nearest when none is followed yet or
    /// it is gone.
    fn boundary(
        &self,
        robot: Point,
        obstacles: Scene<'_>,
        along: Option<Along>,
    ) -> Option<ObstacleRef> {
        let (nearest, d) = obstacles.nearest_edge(robot)?;
        let Some(at) = along.and_then(|a| self.found_again(obstacles, a)) else {
            return Some(nearest);
        };
        let edge = obstacles.edge_distance(at, robot)?;
        Some(if d < self.params.standoff && d < edge {
            nearest
        } else {
            at
        })
    }

    /// The remembered obstacle if its edge still passes within the standoff of the point
    /// last followed, else the obstacle whose edge does, nearest; None if none does.
    fn found_again(&self, obstacles: Scene<'_>, a: Along) -> Option<ObstacleRef> {
        let near = |d: f64| d.abs() <= self.params.standoff;
        if obstacles.edge_distance(a.at, a.contact).is_some_and(near) {
            return Some(a.at);
        }
        obstacles
            .nearest_edge(a.contact)
            .filter(|(_, d)| near(*d))
            .map(|(at, _)| at)
    }

    /// Along obstacle `at`'s boundary on `side`, steered to the standoff, turned outwards
    /// until the step is free, with the boundary point followed; None when no turn is free.
    fn boundary_step(
        &self,
        robot: Point,
        obstacles: Scene<'_>,
        room: &Room,
        side: f64,
        at: ObstacleRef,
    ) -> Option<(Point, Along)> {
        let edge = obstacles.edge_distance(at, robot)?;
        let n = obstacles.outward(at, robot)?;
        let along = Along {
            at,
            contact: robot - n * edge,
        };
        let tangent = Point::new(-n.y, n.x) * side;
        let pull = ((self.params.standoff - edge) / self.params.standoff).clamp(-1.0, 1.0);
        let dir = (tangent + n * pull).normalize();
        let length = self.params.step.min(edge.max(0.0) + self.params.standoff);
        (0..=TURNS).find_map(|i| {
            let towards_n = -side * (i as f64) * std::f64::consts::PI / TURNS as f64;
            let d = rotate(dir, towards_n) * length;
            step_clearance(robot, robot + d, obstacles, room)
                .filter(|c| *c > 0.0)
                .map(|_| (d, along))
        })
    }
}

/// +1 when turning counter-clockwise round the nearest obstacle heads more to the goal.
fn side_towards(robot: Point, goal: Point, obstacles: Scene<'_>) -> f64 {
    let n = obstacles
        .nearest_edge(robot)
        .and_then(|(at, _)| obstacles.outward(at, robot));
    match n {
        Some(n) if Point::new(-n.y, n.x).dot(&(goal - robot)) < 0.0 => -1.0,
        _ => 1.0,
    }
}

fn rotate(v: Point, a: f64) -> Point {
    let (s, c) = a.sin_cos();
    Point::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::geometry::Circle;
    use crate::world::segment::Segment;

    /// A policy that pushes straight at the goal and stops at the obstacle's edge: the sink
    /// the path-finder falls into in front of an obstacle.
    fn push(robot: Point, goal: Point, obstacles: Scene<'_>) -> Point {
        let d = (goal - robot).normalize() * 0.2;
        if step_clearance(robot, robot + d, obstacles, &Room::PAPER).is_some_and(|c| c > 0.05) {
            d
        } else {
            Point::zeros()
        }
    }

    #[test]
    fn a_robot_held_in_front_of_an_obstacle_goes_round_it_to_the_goal() {
        let circles = [Circle::new(5.0, 5.0, 1.5)];
        let scene = Scene::from(&circles);
        let (mut robot, goal) = (Point::new(2.0, 5.0), Point::new(8.0, 5.0));
        let mut esc = Escape::new(EscapeParams::default());
        let mut followed = 0;
        for _ in 0..400 {
            let (s, a) = esc.step(robot, goal, scene, &Room::PAPER, push(robot, goal, scene));
            followed += usize::from(a == EscapeAction::Follow);
            assert!(step_clearance(robot, robot + s, scene, &Room::PAPER).is_some());
            robot += s;
            if (goal - robot).norm() < 0.1 {
                break;
            }
        }
        assert!((goal - robot).norm() < 0.1, "stuck at {robot:?}");
        assert!(
            followed > 5,
            "it went round by following ({followed} steps)"
        );
    }

    #[test]
    fn progress_keeps_the_path_finder_driving() {
        let scene = Scene::default();
        let mut esc = Escape::new(EscapeParams::default());
        let (mut robot, goal) = (Point::new(1.0, 1.0), Point::new(9.0, 9.0));
        for _ in 0..30 {
            let p = (goal - robot).normalize() * 0.2;
            let (s, a) = esc.step(robot, goal, scene, &Room::PAPER, p);
            assert_eq!((s, a), (p, EscapeAction::Reflex));
            robot += s;
        }
    }

    #[test]
    fn a_follow_keeps_to_the_wall_it_hit_when_the_room_side_is_nearer() {
        // Issue 22: held in front of an interior wall, the escape follows it; a room side
        // nearer than the wall but beyond the standoff does not take over, one within the
        // standoff (it blocks the follow) does.
        let walls = [
            Segment::new(Point::new(5.0, 3.0), Point::new(5.0, 7.0)),
            Segment::new(Point::new(0.0, 1.0), Point::new(10.0, 1.0)),
        ];
        let scene = Scene::new(&[], &walls);
        let goal = Point::new(8.0, 5.0);
        let mut esc = Escape::new(EscapeParams::default());
        let at = |esc: &mut Escape, robot: Point| {
            let (s, _) = esc.step(robot, goal, scene, &Room::PAPER, Point::zeros());
            (s, esc.followed())
        };
        for _ in 0..=EscapeParams::default().patience {
            at(&mut esc, Point::new(4.6, 5.0));
        }
        assert_eq!(esc.followed(), Some(ObstacleRef::Segment(0)));
        let robot = Point::new(4.0, 2.0);
        let (s, followed) = at(&mut esc, robot);
        assert_eq!(
            followed,
            Some(ObstacleRef::Segment(0)),
            "the room side is nearer"
        );
        assert!(
            s.dot(&(Point::new(5.0, 3.0) - robot)) > 0.0,
            "back to the wall: {s:?}"
        );
        let (_, followed) = at(&mut esc, Point::new(4.0, 1.2));
        assert_eq!(
            followed,
            Some(ObstacleRef::Segment(1)),
            "within the standoff"
        );
    }
}
