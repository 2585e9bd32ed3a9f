//! A safety shield (issue 10 §4; the role of Nav2's collision monitor): whatever the
//! path-finder proposes, the robot never moves closer than `margin` to a known obstacle or
//! to a wall of the room.
//!
//! Not part of the paper: its experiments never use it. The node applies it to every
//! command (`safety_shield`); [`Shield::shield_step`] is the whole of what it does to the
//! step of a robot that moves to each step's target (slide, shorten, slow down or hold),
//! pure, so that `experiment evaluate`'s shield rows call the very same function.
//!
//! The rule, for a motion that starts at `p`: for each obstacle (and each wall) the robot
//! may not come closer than `min(margin, clearance at p)`. So a robot outside the margin
//! stops at its edge, and one already inside it (pushed there, or a new obstacle) may only
//! move away: it is never held forever where it stands only because it is inside.
//!
//! Motions are straight steps (holonomic) or the arcs a unicycle draws with a constant twist
//! (differential); both are checked on their path, the arc on chords fine enough that
//! the arc's sagitta is below a millimetre at the node's speeds.

use crate::world::geometry::{Point, Room};
use crate::world::scene::{ObstacleRef, Scene};

/// A motion that the margin stops within this distance (same units as the positions) counts
/// as blocked. Compared with the room left to the margin's edge, never with a step's own
/// length: a step the speed limit made short (0.5 mm per period at 1 kHz and 0.5 m/s) is
/// not blocked by anything (issue 26).
pub const BLOCKED_BELOW: f64 = 1e-3;

/// Chords per checked arc.
const ARC_CHORDS: usize = 32;

/// What limits a motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limiter {
    /// The obstacle (circle) at this index.
    Obstacle(usize),
    /// The segment (wall) at this index.
    Segment(usize),
    /// A wall of the room: 0 x0, 1 x1, 2 y0, 3 y1.
    Wall(usize),
}

impl std::fmt::Display for Limiter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Limiter::Obstacle(i) => write!(f, "obstacle {i}"),
            Limiter::Segment(i) => write!(f, "segment {i}"),
            Limiter::Wall(i) => write!(f, "wall {}", WALL_NAMES[(*i).min(3)]),
        }
    }
}

/// The walls' names, by [`Limiter::Wall`]'s index.
const WALL_NAMES: [&str; 4] = ["x0", "x1", "y0", "y1"];

impl Limiter {
    /// How far `from` is from what limits (an obstacle's edge or the wall), as the positions;
    /// None for an obstacle index out of `obstacles`.
    pub fn clearance<'a>(
        &self,
        from: Point,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
    ) -> Option<f64> {
        let obstacles = obstacles.into();
        match *self {
            Limiter::Obstacle(i) => obstacles
                .circles
                .get(i)
                .map(|c| (from - c.center).norm() - c.radius),
            Limiter::Segment(i) => obstacles.edge_distance(ObstacleRef::Segment(i), from),
            Limiter::Wall(i) => {
                let d = [
                    from.x - room.x0,
                    room.x1 - from.x,
                    from.y - room.y0,
                    room.y1 - from.y,
                ];
                d.get(i).copied()
            }
        }
    }
}

/// The shield's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shield {
    /// Clearance kept from every obstacle's edge and every wall (position units).
    pub margin: f64,
    /// Time to collision (s) under which the speed is scaled down in proportion.
    pub ttc_s: f64,
}

/// A straight step after the shield.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepVerdict {
    /// The step to make: the proposed one, shortened, or zero when blocked.
    pub step: Point,
    /// The part of the proposed step kept, in [0, 1].
    pub fraction: f64,
    /// Only ever with a `limiter`: the margin leaves less than [`BLOCKED_BELOW`] of it.
    pub blocked: bool,
    /// What shortened it (None: not shortened).
    pub limiter: Option<Limiter>,
}

/// A twist held for a time, in the world frame: a straight velocity (holonomic) or a
/// unicycle's forward speed and turn rate from a heading (differential).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    Straight { velocity: Point },
    Arc { yaw: f64, v: f64, w: f64 },
}

impl Motion {
    /// Where the robot is after `t` seconds, starting from `p`.
    pub fn at(&self, p: Point, t: f64) -> Point {
        match *self {
            Motion::Straight { velocity } => p + velocity * t,
            Motion::Arc { yaw, v, w } => {
                if (w * t).abs() < 1e-9 {
                    p + Point::new(yaw.cos(), yaw.sin()) * (v * t)
                } else {
                    let r = v / w;
                    let a = yaw + w * t;
                    p + Point::new(r * (a.sin() - yaw.sin()), r * (yaw.cos() - a.cos()))
                }
            }
        }
    }

    /// Linear speed.
    pub fn speed(&self) -> f64 {
        match *self {
            Motion::Straight { velocity } => velocity.norm(),
            Motion::Arc { v, .. } => v.abs(),
        }
    }
}

/// A twist after the shield: scale the proposed twist (linear and angular alike, which keeps
/// the arc's shape) by `scale`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwistVerdict {
    /// In [0, 1].
    pub scale: f64,
    /// The part of the horizon's path that keeps the margin, in [0, 1].
    pub fraction: f64,
    /// The time to collision at the proposed speed (s; infinite when none within `ttc_s`
    /// of travel).
    pub time_to_collision: f64,
    /// What the robot would collide with first (None when the time is infinite).
    pub collides_with: Option<Limiter>,
    /// Only ever with a `limiter`: the margin leaves less than [`BLOCKED_BELOW`] to go.
    pub blocked: bool,
    /// What keeps the horizon's path from its end (None: `fraction` is 1).
    pub limiter: Option<Limiter>,
}

/// The closest each obstacle and wall may come: per circle the centre distance, per segment
/// the distance from its axis, then the room's four walls (x0, x1, y0, y1) as clearances.
struct Floors {
    discs: Vec<f64>,
    bands: Vec<f64>,
    walls: [f64; 4],
}

impl Floors {
    /// `min(keep, clearance at p)` for each obstacle and wall.
    fn at(p: Point, obstacles: Scene<'_>, room: &Room, keep: f64) -> Floors {
        let discs = (obstacles.circles.iter())
            .map(|c| c.radius + keep.min((p - c.center).norm() - c.radius))
            .collect();
        let bands = (obstacles.segments.iter())
            .map(|s| s.radius + keep.min(s.edge_distance(p)))
            .collect();
        let walls =
            [p.x - room.x0, room.x1 - p.x, p.y - room.y0, room.y1 - p.y].map(|d| keep.min(d));
        Floors {
            discs,
            bands,
            walls,
        }
    }
}

/// First s in [0, 1] at which `a + s (b - a)` comes within `floor` of `c`'s centre, when
/// it starts at or outside that distance.
fn disc_entry(a: Point, b: Point, c: Point, floor: f64) -> Option<f64> {
    let d = b - a;
    let w = a - c;
    let aa = d.norm_squared();
    if aa == 0.0 {
        return None;
    }
    let half_b = w.dot(&d);
    let cc = w.norm_squared() - floor * floor;
    if cc <= 0.0 {
        // On the floor's circle (or within rounding of it): only moving outwards is allowed.
        return (half_b < 0.0).then_some(0.0);
    }
    let disc = half_b * half_b - aa * cc;
    if disc <= 0.0 {
        return None;
    }
    let s = (-half_b - disc.sqrt()) / aa;
    (0.0..=1.0).contains(&s).then_some(s)
}

/// First s in [0, 1] at which the segment comes within its floor of a wall.
/// Also which wall (0 x0, 1 x1, 2 y0, 3 y1).
fn wall_entry(a: Point, b: Point, room: &Room, walls: &[f64; 4]) -> Option<(f64, usize)> {
    let d = b - a;
    // (position along the axis, its rate, the wall's limit, sign: +1 for a lower bound).
    let limits = [
        (a.x, d.x, room.x0 + walls[0], 1.0),
        (a.x, d.x, room.x1 - walls[1], -1.0),
        (a.y, d.y, room.y0 + walls[2], 1.0),
        (a.y, d.y, room.y1 - walls[3], -1.0),
    ];
    limits
        .iter()
        .enumerate()
        .filter(|(_, (_, rate, _, sign))| rate * sign < 0.0)
        .map(|(i, (pos, rate, limit, _))| (((limit - pos) / rate).clamp(0.0, 1.0), i))
        .filter(|(s, _)| *s < 1.0)
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The inward normal of wall `i` (0 x0, 1 x1, 2 y0, 3 y1).
fn wall_normal(i: usize) -> Point {
    match i {
        0 => Point::new(1.0, 0.0),
        1 => Point::new(-1.0, 0.0),
        2 => Point::new(0.0, 1.0),
        _ => Point::new(0.0, -1.0),
    }
}

/// The part of the segment `a`–`b` before it breaks a floor, and what it breaks.
fn safe_part(
    a: Point,
    b: Point,
    obstacles: Scene<'_>,
    room: &Room,
    floors: &Floors,
) -> (f64, Option<Limiter>) {
    let mut best = (1.0, None);
    for (i, (c, floor)) in obstacles.circles.iter().zip(&floors.discs).enumerate() {
        if let Some(s) = disc_entry(a, b, c.center, *floor)
            && s < best.0
        {
            best = (s, Some(Limiter::Obstacle(i)));
        }
    }
    for (i, (w, floor)) in obstacles.segments.iter().zip(&floors.bands).enumerate() {
        if let Some(s) = w.entry(a, b, *floor)
            && s < best.0
        {
            best = (s, Some(Limiter::Segment(i)));
        }
    }
    if let Some((s, i)) = wall_entry(a, b, room, &floors.walls)
        && s < best.0
    {
        best = (s, Some(Limiter::Wall(i)));
    }
    best
}

/// The part of `motion` over `[0, horizon]` (as a fraction of the horizon) that keeps the
/// floors, checked on chords.
fn safe_time_fraction(
    p: Point,
    motion: &Motion,
    horizon: f64,
    obstacles: Scene<'_>,
    room: &Room,
    floors: &Floors,
) -> (f64, Option<Limiter>) {
    let chords = match motion {
        Motion::Straight { .. } => 1,
        Motion::Arc { .. } => ARC_CHORDS,
    };
    let mut a = p;
    for k in 0..chords {
        let b = motion.at(p, horizon * (k + 1) as f64 / chords as f64);
        let (s, limiter) = safe_part(a, b, obstacles, room, floors);
        if limiter.is_some() {
            return ((k as f64 + s) / chords as f64, limiter);
        }
        a = b;
    }
    (1.0, None)
}

impl Shield {
    /// A straight step from `from` (workspace units or metres, as the obstacles): the
    /// proposed one when it keeps the margin, else shortened to the last point that does,
    /// or zero (blocked) when the margin leaves less than [`BLOCKED_BELOW`] of it.
    pub fn limit_step<'a>(
        &self,
        from: Point,
        step: Point,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
    ) -> StepVerdict {
        let obstacles = obstacles.into();
        let floors = Floors::at(from, obstacles, room, self.margin);
        let (fraction, limiter) = safe_part(from, from + step, obstacles, room, &floors);
        let blocked = limiter.is_some() && step.norm() * fraction < BLOCKED_BELOW;
        StepVerdict {
            step: if blocked {
                Point::zeros()
            } else {
                step * fraction
            },
            fraction: if blocked { 0.0 } else { fraction },
            blocked,
            limiter,
        }
    }

    /// A twist held for `horizon` seconds from `from`: scaled so that the path it draws over
    /// the horizon keeps the margin, and further so that the time to collision is at least
    /// `ttc_s` (the speed falls in proportion to it). Blocked when the margin's edge is less
    /// than [`BLOCKED_BELOW`] along the path: that distance, `fraction` of the horizon's
    /// path, does not depend on the horizon (the control period), so neither does the
    /// shield, whatever the speed limit makes of a period's step (issue 26).
    pub fn limit_twist<'a>(
        &self,
        from: Point,
        motion: Motion,
        horizon: f64,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
    ) -> TwistVerdict {
        let obstacles = obstacles.into();
        let floors = Floors::at(from, obstacles, room, self.margin);
        let (fraction, limiter) =
            safe_time_fraction(from, &motion, horizon, obstacles, room, &floors);
        let (time_to_collision, collides_with) = self.collision(from, &motion, obstacles, room);
        let ttc_scale = (time_to_collision / self.ttc_s).min(1.0);
        let scale = fraction.min(ttc_scale);
        let blocked = limiter.is_some() && motion.speed() * horizon * fraction < BLOCKED_BELOW;
        TwistVerdict {
            scale: if blocked { 0.0 } else { scale },
            fraction,
            time_to_collision,
            collides_with,
            blocked,
            limiter,
        }
    }

    /// A blocked step turned along what blocks it: its part towards the obstacle's centre
    /// (or into the wall) taken away, so that the robot slides along the margin's edge
    /// instead of waiting there (the tangent leaves the margin's circle outwards). Not in
    /// the paper; the caller checks the slid step again.
    pub fn slide<'a>(
        &self,
        from: Point,
        step: Point,
        limiter: Limiter,
        obstacles: impl Into<Scene<'a>>,
    ) -> Point {
        let normal = match limiter {
            Limiter::Wall(i) => wall_normal(i),
            _ => match outward(from, limiter, obstacles.into()) {
                Some(n) => n,
                None => return Point::zeros(),
            },
        };
        let towards = step.dot(&normal);
        if towards >= 0.0 {
            return step;
        }
        step - normal * towards
    }

    /// Time (s) until `motion` from `from` touches an obstacle or wall (floors of zero, or
    /// the present clearance when already closer), looked for over `ttc_s`; infinite when
    /// none is touched in that time.
    pub fn time_to_collision<'a>(
        &self,
        from: Point,
        motion: &Motion,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
    ) -> f64 {
        let obstacles = obstacles.into();
        self.collision(from, motion, obstacles, room).0
    }

    /// [`Shield::time_to_collision`] and what the robot would collide with.
    fn collision(
        &self,
        from: Point,
        motion: &Motion,
        obstacles: Scene<'_>,
        room: &Room,
    ) -> (f64, Option<Limiter>) {
        if self.ttc_s <= 0.0 {
            return (f64::INFINITY, None);
        }
        let floors = Floors::at(from, obstacles, room, 0.0);
        match safe_time_fraction(from, motion, self.ttc_s, obstacles, room, &floors) {
            (f, Some(l)) => (f * self.ttc_s, Some(l)),
            (_, None) => (f64::INFINITY, None),
        }
    }
}

/// The outward part added to a slid step, as a share of its length (a 3° turn).
pub const SLIDE_OUTWARDS: f64 = 0.05;

impl Shield {
    /// The node's defaults (`safety_margin` 0.2 m, `safety_ttc_s` 1 s).
    pub const NODE_DEFAULT: Shield = Shield {
        margin: 0.2,
        ttc_s: 1.0,
    };
}

/// How a holonomic robot makes a step: the twist that makes it in one control period,
/// capped at `max_speed` (the node's `control_rate_hz` and `max_speed`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Holonomic {
    /// Control period (s).
    pub period: f64,
    pub max_speed: f64,
}

impl Holonomic {
    /// The node's defaults (`control_rate_hz` 20, `max_speed` 0.5 m/s).
    pub const NODE_DEFAULT: Holonomic = Holonomic {
        period: 1.0 / 20.0,
        max_speed: 0.5,
    };

    /// The velocity that makes `step` in one period, capped at `max_speed`.
    pub fn velocity(&self, step: Point) -> Point {
        let mut v = step / self.period;
        let speed = v.norm();
        if speed > self.max_speed {
            v *= self.max_speed / speed;
        }
        v
    }

    /// The straight motion that velocity draws (world frame).
    pub fn motion(&self, step: Point) -> Motion {
        Motion::Straight {
            velocity: self.velocity(step),
        }
    }
}

/// What the shield did to a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepAction {
    /// Nothing: the step goes out as proposed.
    Kept,
    /// Slid, shortened or slowed down.
    Changed,
    /// Held (zero step).
    Held,
}

/// A step-target robot's step after the shield ([`Shield::shield_step`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShieldedStep {
    /// The step to make (zero when held).
    pub step: Point,
    pub action: StepAction,
    /// The verdict on the proposed step's motion.
    pub first: TwistVerdict,
    /// The slid step tried, when the proposed one was blocked and something was left.
    pub slid: Option<Point>,
    /// Whether the slid step was taken (its motion not blocked).
    pub slid_taken: bool,
    /// The verdict that applies: the slid step's when taken, else `first`.
    pub verdict: TwistVerdict,
    /// The whole step's segment check (None when held).
    pub segment: Option<StepVerdict>,
}

impl Shield {
    /// For a blocked `proposed` step: slid along what blocked it ([`Shield::slide`]), or
    /// turned round an obstacle it heads straight at ([`around`]), plus a little outwards
    /// ([`SLIDE_OUTWARDS`]: the tangent of the margin's circle leaves it only just, and
    /// rounding can make it look inwards). None when nothing is left of it.
    pub fn slid_step<'a>(
        &self,
        from: Point,
        proposed: Point,
        limiter: Limiter,
        obstacles: impl Into<Scene<'a>>,
    ) -> Option<Point> {
        let obstacles = obstacles.into();
        let mut slid = self.slide(from, proposed, limiter, obstacles);
        if slid.norm() < BLOCKED_BELOW {
            slid = around(from, proposed, limiter, obstacles)?;
        }
        if let Some(n) = outward(from, limiter, obstacles) {
            slid += n * (SLIDE_OUTWARDS * slid.norm());
        }
        Some(slid)
    }

    /// The node's shield for a robot that moves to its step's target (issue 10 §4): the
    /// motion `motion_of(step)` checked over `horizon`; when blocked, the slid step
    /// ([`Shield::slid_step`]) if its motion is not; held when neither moves; otherwise the
    /// whole step's segment kept within the margin ([`Shield::limit_step`]) and scaled like
    /// the motion (time to collision). The node and `experiment evaluate` both call this.
    pub fn shield_step<'a>(
        &self,
        from: Point,
        step: Point,
        motion_of: &dyn Fn(Point) -> Motion,
        horizon: f64,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
    ) -> ShieldedStep {
        let obstacles = obstacles.into();
        let verdict_of = |s: Point| self.limit_twist(from, motion_of(s), horizon, obstacles, room);
        let first = verdict_of(step);
        let mut out = ShieldedStep {
            step,
            action: StepAction::Kept,
            first,
            slid: None,
            slid_taken: false,
            verdict: first,
            segment: None,
        };
        if first.blocked {
            out.slid = first
                .limiter
                .and_then(|l| self.slid_step(from, step, l, obstacles));
            if let Some(slid) = out.slid {
                let v = verdict_of(slid);
                if !v.blocked {
                    out.slid_taken = true;
                    out.step = slid;
                    out.verdict = v;
                    out.action = StepAction::Changed;
                }
            }
        }
        if out.verdict.blocked {
            out.step = Point::zeros();
            out.action = StepAction::Held;
            return out;
        }
        let seg = self.limit_step(from, out.step, obstacles, room);
        if seg.fraction < 1.0 {
            out.step = seg.step;
            out.action = StepAction::Changed;
        }
        out.segment = Some(seg);
        let k = out.verdict.scale;
        if k < 1.0 {
            out.step *= k;
            out.action = StepAction::Changed;
        }
        out
    }
}

/// A step straight at the centre of the obstacle that blocks it (nothing left to slide
/// along: the path-finder heading for a goal behind the obstacle's centre would be held
/// there for ever) turned a quarter counter-clockwise, so that the robot goes round it; a
/// fixed side, so that it does not dither between sides. None for walls and zero steps.
fn around(from: Point, step: Point, limiter: Limiter, obstacles: Scene<'_>) -> Option<Point> {
    let n = outward(from, limiter, obstacles)?;
    if step.norm() < BLOCKED_BELOW {
        return None;
    }
    Some(Point::new(-n.y, n.x) * step.norm())
}

/// The unit vector from the centre of the obstacle `limiter` (a segment's nearest point) to
/// `from` (None for walls).
fn outward(from: Point, limiter: Limiter, obstacles: Scene<'_>) -> Option<Point> {
    let at = match limiter {
        Limiter::Obstacle(i) => ObstacleRef::Circle(i),
        Limiter::Segment(i) => ObstacleRef::Segment(i),
        Limiter::Wall(_) => return None,
    };
    obstacles.outward(at, from)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::geometry::Circle;

    const ROOM: Room = Room::PAPER;

    fn shield() -> Shield {
        Shield {
            margin: 0.5,
            ttc_s: 1.0,
        }
    }

    #[test]
    fn a_step_far_from_everything_is_kept() {
        let v = shield().limit_step(
            Point::new(2.0, 2.0),
            Point::new(0.3, 0.0),
            &[Circle::new(8.0, 8.0, 1.0)],
            &ROOM,
        );
        assert_eq!(v.step, Point::new(0.3, 0.0));
        assert_eq!(v.limiter, None);
        assert!(!v.blocked);
    }

    #[test]
    fn a_step_towards_a_disc_stops_at_the_margin() {
        // From (2, 5) along +x towards a disc of radius 1 at (5, 5): its edge is at x = 4,
        // the margin at x = 3.5, so 1.5 of the 2.0 proposed are kept.
        let v = shield().limit_step(
            Point::new(2.0, 5.0),
            Point::new(2.0, 0.0),
            &[Circle::new(5.0, 5.0, 1.0)],
            &ROOM,
        );
        assert!((v.fraction - 0.75).abs() < 1e-12, "{v:?}");
        assert!((v.step - Point::new(1.5, 0.0)).norm() < 1e-12);
        assert_eq!(v.limiter, Some(Limiter::Obstacle(0)));
        // Passing by at 1.6 from the centre (clearance 0.6 > 0.5) is not shortened.
        let by = shield().limit_step(
            Point::new(2.0, 6.6),
            Point::new(6.0, 0.0),
            &[Circle::new(5.0, 5.0, 1.0)],
            &ROOM,
        );
        assert_eq!(by.fraction, 1.0);
    }

    #[test]
    fn a_diagonal_step_is_cut_where_it_first_meets_the_margin_circle() {
        // From (2.5, 2) towards +x+y: disc at (5, 5) r = 1, floor 1.5. Hand-worked:
        // w = (-2.5, -3), d = (4, 4); |w + s d|^2 = 2.25 → 32 s² - 44 s + 13 = 0,
        // s = (44 - sqrt(1936 - 1664)) / 64 = (44 - 16.4924...) / 64 = 0.429806...
        let v = shield().limit_step(
            Point::new(2.5, 2.0),
            Point::new(4.0, 4.0),
            &[Circle::new(5.0, 5.0, 1.0)],
            &ROOM,
        );
        let s = (44.0 - 272f64.sqrt()) / 64.0;
        assert!((v.fraction - s).abs() < 1e-12, "{} vs {s}", v.fraction);
        let end = Point::new(2.5, 2.0) + v.step;
        assert!(((end - Point::new(5.0, 5.0)).norm() - 1.5).abs() < 1e-9);
    }

    #[test]
    fn walls_keep_the_margin_too() {
        // From (9, 5) towards +x by 1: the wall x1 = 10 minus 0.5 → 0.5 kept.
        let v = shield().limit_step(Point::new(9.0, 5.0), Point::new(1.0, 0.0), &[], &ROOM);
        assert!((v.fraction - 0.5).abs() < 1e-12);
        assert_eq!(v.limiter, Some(Limiter::Wall(1)));
        // Along the wall it is not shortened.
        let along = shield().limit_step(Point::new(9.5, 5.0), Point::new(0.0, 1.0), &[], &ROOM);
        assert_eq!(along.fraction, 1.0);
    }

    #[test]
    fn at_the_margin_a_step_inwards_is_blocked_and_one_outwards_is_free() {
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let at = Point::new(3.5, 5.0);
        let inwards = shield().limit_step(at, Point::new(0.2, 0.0), &disc, &ROOM);
        assert!(inwards.blocked);
        assert_eq!(inwards.step, Point::zeros());
        let outwards = shield().limit_step(at, Point::new(-0.2, 0.1), &disc, &ROOM);
        assert_eq!(outwards.fraction, 1.0);
        // Inside the margin already (clearance 0.2): may not get closer, may go away.
        let inside = Point::new(3.8, 5.0);
        assert!(
            shield()
                .limit_step(inside, Point::new(0.1, 0.0), &disc, &ROOM)
                .blocked
        );
        assert_eq!(
            shield()
                .limit_step(inside, Point::new(-0.1, 0.0), &disc, &ROOM)
                .fraction,
            1.0
        );
    }

    #[test]
    fn an_arc_is_checked_on_its_path_not_its_chord() {
        // A unicycle at (2, 5) facing +x turning left at v = 1, w = 1 for π/2 s draws a
        // quarter circle of radius 1 about (2, 6) to (3, 6); its chord is the line
        // x - y + 3 = 0. A disc at (2.95, 5.05) of radius 0.1 is |(0.95, -0.95)| - 1 =
        // 0.3435 from the arc (clearance 0.2435 < margin 0.25: violated) but 0.9 / √2 =
        // 0.636 from the chord: the straight check passes, the arc check must not.
        let s = Shield {
            margin: 0.25,
            ttc_s: 0.0,
        };
        let disc = [Circle::new(2.95, 5.05, 0.1)];
        let arc = Motion::Arc {
            yaw: 0.0,
            v: 1.0,
            w: 1.0,
        };
        let horizon = std::f64::consts::FRAC_PI_2;
        let chord = s.limit_step(Point::new(2.0, 5.0), Point::new(1.0, 1.0), &disc, &ROOM);
        assert_eq!(chord.fraction, 1.0, "the chord keeps the margin");
        let v = s.limit_twist(Point::new(2.0, 5.0), arc, horizon, &disc, &ROOM);
        assert!(v.fraction < 1.0, "{v:?}");
        assert_eq!(v.limiter, Some(Limiter::Obstacle(0)));
        // Where the scaled twist takes the robot in the horizon keeps the margin.
        let end = arc.at(Point::new(2.0, 5.0), horizon * v.scale);
        // (to within the chords' sagitta, 0.3 mm here).
        assert!((end - disc[0].center).norm() - 0.1 >= 0.25 - 1e-3);
    }

    #[test]
    fn speed_falls_with_the_time_to_collision() {
        // Heading at 1 m/s for a disc whose edge is 0.8 m ahead: TTC 0.8 s < ttc_s 2 s,
        // so the twist is scaled to 0.4; with the margin 0.5 and a short horizon the margin
        // itself does not limit.
        let s = Shield {
            margin: 0.5,
            ttc_s: 2.0,
        };
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let m = Motion::Straight {
            velocity: Point::new(1.0, 0.0),
        };
        let v = s.limit_twist(Point::new(3.2, 5.0), m, 0.05, &disc, &ROOM);
        assert!((v.time_to_collision - 0.8).abs() < 1e-9, "{v:?}");
        assert!((v.scale - 0.4).abs() < 1e-9);
        assert_eq!(v.fraction, 1.0);
        // Moving away: no collision ahead, no scaling.
        let away = Motion::Straight {
            velocity: Point::new(-1.0, 0.0),
        };
        let v = s.limit_twist(Point::new(3.2, 5.0), away, 0.05, &disc, &ROOM);
        assert_eq!(v.scale, 1.0);
        assert!(v.time_to_collision.is_infinite());
    }

    #[test]
    fn a_blocked_step_slides_along_the_margin() {
        // At the margin left of a disc at (5, 5) (radius 1, margin 0.5): a step of (0.2, 0.2)
        // loses its +x part (towards the centre) and keeps (0, 0.2), which keeps the margin.
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let at = Point::new(3.5, 5.0);
        let v = shield().limit_step(at, Point::new(0.2, 0.2), &disc, &ROOM);
        assert!(v.blocked);
        let slid = shield().slide(at, Point::new(0.2, 0.2), Limiter::Obstacle(0), &disc);
        assert!((slid - Point::new(0.0, 0.2)).norm() < 1e-12);
        assert_eq!(shield().limit_step(at, slid, &disc, &ROOM).fraction, 1.0);
        // Into the wall x1: the x part goes.
        let w = shield().slide(
            Point::new(9.5, 5.0),
            Point::new(0.3, -0.1),
            Limiter::Wall(1),
            &[],
        );
        assert_eq!(w, Point::new(0.0, -0.1));
    }

    #[test]
    fn turning_in_place_is_never_blocked() {
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let spin = Motion::Arc {
            yaw: 0.0,
            v: 0.0,
            w: 1.0,
        };
        let v = shield().limit_twist(Point::new(3.6, 5.0), spin, 0.1, &disc, &ROOM);
        assert!(!v.blocked);
        assert_eq!(v.scale, 1.0);
    }

    /// Issue 26: at 1 kHz and 0.5 m/s a period's motion is 0.5 mm, below [`BLOCKED_BELOW`];
    /// far from everything nothing limits it, so it is not blocked.
    #[test]
    fn a_step_the_speed_limit_made_short_is_not_blocked_at_1_khz() {
        let h = Holonomic {
            period: 1e-3,
            max_speed: 0.5,
        };
        let paper = crate::world::workspace::Workspace::paper();
        let s = Shield::NODE_DEFAULT;
        let from = Point::new(3.0, 3.0);
        let step = Point::new(0.3, 0.3);
        let v = s.limit_twist(from, h.motion(step), h.period, &paper.obstacles, &ROOM);
        assert_eq!((v.blocked, v.limiter, v.scale), (false, None, 1.0), "{v:?}");
        let r = s.shield_step(
            from,
            step,
            &|d| h.motion(d),
            h.period,
            &paper.obstacles,
            &ROOM,
        );
        assert_eq!((r.action, r.step), (StepAction::Kept, step), "{r:?}");
        // A step shorter than BLOCKED_BELOW that nothing limits is kept too.
        let tiny = Point::new(1e-4, 0.0);
        assert_eq!(s.limit_step(from, tiny, &paper.obstacles, &ROOM).step, tiny);
    }

    /// Issue 26: a robot driven straight at a disc stops at the margin's edge at every
    /// control rate (up to [`BLOCKED_BELOW`]), slowed alike by the time to collision.
    #[test]
    fn the_margin_stops_a_robot_at_the_same_place_at_every_control_rate() {
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let ends: Vec<(Point, Limiter)> = [20.0, 50.0, 200.0, 1000.0]
            .iter()
            .map(|hz| {
                let h = Holonomic {
                    period: 1.0 / hz,
                    max_speed: 0.5,
                };
                let mut p = Point::new(1.0, 5.0);
                for _ in 0..(60.0 * hz) as usize {
                    let v = shield().limit_twist(
                        p,
                        h.motion(Point::new(1.0, 0.0)),
                        h.period,
                        &disc,
                        &ROOM,
                    );
                    if v.blocked {
                        return (p, v.limiter.expect("a blocked motion names its limiter"));
                    }
                    p += h.velocity(Point::new(1.0, 0.0)) * (h.period * v.scale);
                }
                panic!("never blocked at {hz} Hz: at {p:?}");
            })
            .collect();
        for (p, l) in ends {
            assert_eq!(l, Limiter::Obstacle(0));
            assert!((p.x - 3.5).abs() <= BLOCKED_BELOW && p.y == 5.0, "{p:?}");
        }
    }

    #[test]
    fn a_limiter_says_which_wall_and_how_near() {
        let at = Point::new(9.85, 5.0);
        assert_eq!(Limiter::Wall(1).to_string(), "wall x1");
        let d = Limiter::Wall(1).clearance(at, &[], &ROOM).unwrap();
        assert!((d - 0.15).abs() < 1e-12);
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        let d = Limiter::Obstacle(0).clearance(Point::new(3.5, 5.0), &disc, &ROOM);
        assert_eq!(d, Some(0.5));
        assert_eq!(Limiter::Obstacle(1).clearance(at, &disc, &ROOM), None);
    }

    /// The node's step-target shield on a holonomic robot at the node's speeds.
    fn step_target(s: &Shield, from: Point, step: Point, disc: &[Circle]) -> ShieldedStep {
        let h = Holonomic::NODE_DEFAULT;
        s.shield_step(from, step, &|d| h.motion(d), h.period, disc, &ROOM)
    }

    #[test]
    fn shield_step_shortens_the_whole_segment_then_scales_by_the_time_to_collision() {
        let s = Shield {
            margin: 0.5,
            ttc_s: 2.0,
        };
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        // From (2, 5) by 2 along +x: the margin keeps 1.5 (as limit_step); at 0.5 m/s the
        // edge is 4 s away, beyond ttc_s: no scaling.
        let v = step_target(&s, Point::new(2.0, 5.0), Point::new(2.0, 0.0), &disc);
        assert_eq!(v.action, StepAction::Changed);
        assert!((v.step - Point::new(1.5, 0.0)).norm() < 1e-12, "{v:?}");
        assert_eq!(v.verdict.scale, 1.0);
        // From (3.2, 5) by 0.1: the segment keeps the margin (its floor is 1.5 from the
        // centre), but the edge is 0.8 m = 1.6 s away at 0.5 m/s: scaled by 1.6 / 2.
        let v = step_target(&s, Point::new(3.2, 5.0), Point::new(0.1, 0.0), &disc);
        assert_eq!(v.segment.map(|g| g.fraction), Some(1.0));
        assert!((v.verdict.time_to_collision - 1.6).abs() < 1e-9, "{v:?}");
        assert!((v.step - Point::new(0.08, 0.0)).norm() < 1e-12, "{v:?}");
        // Far from everything: kept as proposed.
        let v = step_target(&s, Point::new(2.0, 2.0), Point::new(0.0, 0.3), &disc);
        assert_eq!((v.action, v.step), (StepAction::Kept, Point::new(0.0, 0.3)));
    }

    #[test]
    fn shield_step_slides_a_blocked_step_and_holds_one_with_nothing_left() {
        let disc = [Circle::new(5.0, 5.0, 1.0)];
        // At the margin left of the disc: (0.2, 0.2) loses its +x part and gains 5 % of the
        // rest outwards (-x).
        let v = step_target(&shield(), Point::new(3.5, 5.0), Point::new(0.2, 0.2), &disc);
        assert!(v.first.blocked && v.slid_taken, "{v:?}");
        assert_eq!(v.action, StepAction::Changed);
        let want = Point::new(-SLIDE_OUTWARDS * 0.2, 0.2);
        assert!((v.step - want).norm() < 1e-12, "{v:?}");
        // Straight at the centre: turned a quarter counter-clockwise (plus outwards).
        let v = step_target(&shield(), Point::new(3.5, 5.0), Point::new(0.2, 0.0), &disc);
        assert!(v.slid_taken);
        assert!((v.step - Point::new(-SLIDE_OUTWARDS * 0.2, -0.2)).norm() < 1e-12);
        // Straight into a wall at its margin: nothing to slide along, held.
        let v = step_target(&shield(), Point::new(9.5, 5.0), Point::new(0.3, 0.0), &[]);
        assert_eq!(v.action, StepAction::Held);
        assert_eq!((v.step, v.slid, v.segment), (Point::zeros(), None, None));
    }

    /// Walls seen as segments stop the robot at the margin, like circles (before segments
    /// the robot drove into a wall it could not see at full speed, issue 22).
    #[test]
    fn a_step_towards_a_wall_segment_stops_at_the_margin_and_slides_along_it() {
        use crate::world::segment::Segment;
        let wall = [Segment::new(Point::new(5.0, 3.0), Point::new(5.0, 7.0))];
        let scene = Scene::new(&[], &wall);
        let v = shield().limit_step(Point::new(4.0, 5.0), Point::new(2.0, 0.0), scene, &ROOM);
        assert_eq!(v.limiter, Some(Limiter::Segment(0)));
        let stop = 4.0 + v.step.x;
        assert!((stop - (5.0 - shield().margin)).abs() < 1e-9, "{v:?}");
        // At the margin, a step into it slides along the wall.
        let at = Point::new(5.0 - shield().margin, 5.0);
        let slid = shield().slide(at, Point::new(1.0, 1.0), Limiter::Segment(0), scene);
        assert!(
            slid.x.abs() < 1e-12 && (slid.y - 1.0).abs() < 1e-12,
            "{slid:?}"
        );
    }
}
