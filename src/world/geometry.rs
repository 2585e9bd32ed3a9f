//! Plane geometry of the workspace: points, circular obstacles, the rectangular room, and
//! the distances that the encoding (Appendix A) and the step clearance (eq. 5) need.

use serde::{Deserialize, Serialize};

/// A point or a vector in workspace units.
pub type Point = nalgebra::Vector2<f64>;

/// A circular obstacle; `velocity` (units per step) is zero for a static one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Circle {
    pub center: Point,
    pub radius: f64,
    #[serde(default = "zero")]
    pub velocity: Point,
}

fn zero() -> Point {
    Point::zeros()
}

impl Circle {
    /// A static obstacle.
    pub fn new(x: f64, y: f64, radius: f64) -> Circle {
        Circle {
            center: Point::new(x, y),
            radius,
            velocity: Point::zeros(),
        }
    }

    /// Distance from the segment `a`–`b` to the disc's edge; negative when the segment
    /// enters the disc.
    pub fn segment_clearance(&self, a: Point, b: Point) -> f64 {
        segment_point_distance(a, b, self.center) - self.radius
    }

    /// True when `p` lies strictly inside the disc.
    pub fn contains(&self, p: Point) -> bool {
        (p - self.center).norm() < self.radius
    }

    /// Distance from `p` to the disc's edge; negative inside it.
    #[inline]
    pub fn edge_distance(&self, p: Point) -> f64 {
        (p - self.center).norm() - self.radius
    }
}

/// The obstacle whose edge is nearest to `p` (its index) and that distance (negative inside
/// it); None without obstacles.
pub fn nearest_edge(p: Point, obstacles: &[Circle]) -> Option<(usize, f64)> {
    obstacles
        .iter()
        .map(|o| o.edge_distance(p))
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// The axis-aligned rectangular room `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Room {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Room {
    /// The room of the paper's experiments: 10 × 10 units.
    pub const PAPER: Room = Room {
        x0: 0.0,
        y0: 0.0,
        x1: 10.0,
        y1: 10.0,
    };

    /// The room with every wall moved `by` inwards (where a round body's centre may go).
    pub fn shrunk(&self, by: f64) -> Room {
        Room {
            x0: self.x0 + by,
            y0: self.y0 + by,
            x1: self.x1 - by,
            y1: self.y1 - by,
        }
    }

    /// True when `p` is inside the room or on its walls.
    pub fn contains(&self, p: Point) -> bool {
        p.x >= self.x0 && p.x <= self.x1 && p.y >= self.y0 && p.y <= self.y1
    }

    /// Distance from the segment `a`–`b` to the nearest wall, when both ends are inside
    /// (the room is convex, so then the whole segment is); `None` when it leaves the room.
    #[inline]
    pub fn segment_clearance(&self, a: Point, b: Point) -> Option<f64> {
        if !(self.contains(a) && self.contains(b)) {
            return None;
        }
        // Exact comparisons in place of f64::min/max (which also handle NaN, and may return
        // either zero of a ±0 pair), where they give the same bits. The room contains both
        // ends, so no coordinate is NaN, nor any wall (comparisons with NaN fail). With the
        // walls' sum finite, the walls and hence the coordinates are finite, so the four
        // distances are differences of finite numbers: not NaN. With the four coordinates'
        // product non-zero, none is a zero: two coordinates that compare equal have the same
        // bits, and no distance is −0 (x − y is −0 only for x = −0, y = +0; the distances
        // subtract a wall from a coordinate or a coordinate from a wall, and a wall − a
        // coordinate = −0 needs the coordinate +0). So each min/max below has operands that
        // are not NaN and, when equal, identical: a comparison picks the same number.
        // Otherwise (a coordinate 0, an infinite wall, or a product that underflows) the
        // f64::min/max form runs.
        let walls = self.x0 + self.x1 + self.y0 + self.y1;
        if walls.abs() < f64::INFINITY && a.x * b.x * a.y * b.y != 0.0 {
            let left = lesser(a.x, b.x) - self.x0;
            let right = self.x1 - greater(a.x, b.x);
            let bottom = lesser(a.y, b.y) - self.y0;
            let top = self.y1 - greater(a.y, b.y);
            return Some(lesser(lesser(lesser(left, right), bottom), top));
        }
        let left = a.x.min(b.x) - self.x0;
        let right = self.x1 - a.x.max(b.x);
        let bottom = a.y.min(b.y) - self.y0;
        let top = self.y1 - a.y.max(b.y);
        Some(left.min(right).min(bottom).min(top))
    }

    /// Width and height.
    pub fn size(&self) -> (f64, f64) {
        (self.x1 - self.x0, self.y1 - self.y0)
    }
}

/// x < y ? x : y: `x.min(y)` for operands that are not NaN and are identical when equal.
#[inline(always)]
pub(crate) fn lesser(x: f64, y: f64) -> f64 {
    if x < y { x } else { y }
}

/// x > y ? x : y: `x.max(y)` for operands that are not NaN and are identical when equal.
#[inline(always)]
fn greater(x: f64, y: f64) -> f64 {
    if x > y { x } else { y }
}

/// Shortest distance from `p` to the segment `a`–`b` (a point when `a == b`).
pub fn segment_point_distance(a: Point, b: Point, p: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return (p - a).norm();
    }
    let pa = p - a;
    let dot = pa.dot(&ab);
    // t = clamp(dot / len2, 0, 1), without the division where the clamp decides it. With
    // len2 > 0 finite, ab is finite. dot ≤ 0 gives a quotient ≤ 0, clamped to ±0, and
    // a + ab·(±0) is a up to the sign of a zero coordinate, which p − (…) and then the
    // squares of the norm do not see: ‖p − a‖ is the same distance, bit for bit. dot ≥ len2
    // gives a quotient ≥ 1 (rounding is monotonic), clamped to exactly 1, and ab·1 = ab.
    // A NaN dot takes the division, as before.
    if len2.is_finite() {
        if dot <= 0.0 {
            return pa.norm();
        }
        if dot >= len2 {
            return (p - (a + ab)).norm();
        }
    }
    let t = (dot / len2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// The frame of the shortest path vector (robot → goal): its unit vector and the unit vector
/// to its left (D5). At the goal itself the SPV is taken as +x.
pub fn spv_frame(robot: Point, goal: Point) -> (Point, Point) {
    let (e1, e2, _) = spv_frame_and_distance(robot, goal);
    (e1, e2)
}

/// [`spv_frame`] and the SPV's length d, from its one norm (eq. 4 needs d too).
pub fn spv_frame_and_distance(robot: Point, goal: Point) -> (Point, Point, f64) {
    let spv = goal - robot;
    let d = spv.norm();
    let e1 = if d > 0.0 {
        spv / d
    } else {
        Point::new(1.0, 0.0)
    };
    (e1, Point::new(-e1.y, e1.x), d)
}

/// The 2-D cross product `u × v` (positive when `v` is counter-clockwise of `u`).
pub fn cross(u: Point, v: Point) -> f64 {
    u.x * v.y - u.y * v.x
}

/// eq. 5 (D6): Step clearance among circles only: the shortest distance from the segment
/// `from`–`to` to the circles' edges and the room's walls, or `None` when the segment
/// collides ([`crate::world::scene::step_clearance`] adds segments).
pub fn circles_step_clearance(
    from: Point,
    to: Point,
    obstacles: &[Circle],
    room: &Room,
) -> Option<f64> {
    let mut clear = room.segment_clearance(from, to)?;
    if clear != 0.0 && !clear.is_nan() {
        // The same minimum by comparison, without f64::min's NaN handling. An obstacle's
        // clearance c = ‖…‖ − radius is never −0: a norm is √(0 + x² + y²), never −0, and
        // x − y is −0 only for x = −0, y = +0. So `clear` stays neither NaN nor −0 (it starts
        // so and only takes a c < clear), and clear.min(c) is: clear for a NaN c, the smaller
        // of two different numbers, or one of two identical ones (equal non-zeros, or +0 and
        // +0) — what `if c < clear` picks.
        for o in obstacles {
            let c = o.segment_clearance(from, to);
            if c < 0.0 {
                return None;
            }
            if c < clear {
                clear = c;
            }
        }
        return Some(clear);
    }
    for o in obstacles {
        let c = o.segment_clearance(from, to);
        if c < 0.0 {
            return None;
        }
        clear = clear.min(c);
    }
    Some(clear)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_distance_interior_endpoint_and_degenerate() {
        let a = Point::new(0.0, 0.0);
        let b = Point::new(4.0, 0.0);
        assert_eq!(segment_point_distance(a, b, Point::new(2.0, 3.0)), 3.0);
        assert_eq!(segment_point_distance(a, b, Point::new(7.0, 4.0)), 5.0);
        assert_eq!(segment_point_distance(a, a, Point::new(3.0, 4.0)), 5.0);
    }

    /// segment_point_distance as written before its exact shortcuts (the reference).
    fn reference_distance(a: Point, b: Point, p: Point) -> f64 {
        let ab = b - a;
        let len2 = ab.norm_squared();
        if len2 == 0.0 {
            return (p - a).norm();
        }
        let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
        (p - (a + ab * t)).norm()
    }

    #[test]
    fn segment_distance_shortcuts_give_the_bits_of_the_formula_as_written() {
        use rand::RngExt;
        let mut rng = crate::rng::seeded(5);
        let edges = [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            1e300,
            f64::MAX,
            -f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            3.0,
        ];
        let c = |rng: &mut crate::rng::Rng, edge: bool| {
            if edge && rng.random_range(0..5) == 0 {
                edges[rng.random_range(0..edges.len())]
            } else {
                rng.random_range(-1.0..11.0)
            }
        };
        for i in 0..500_000 {
            let edge = i % 3 == 0;
            let a = Point::new(c(&mut rng, edge), c(&mut rng, edge));
            let b = match i % 5 {
                0 => a,
                1 => a + Point::new(1e-12, 0.0),
                _ => Point::new(c(&mut rng, edge), c(&mut rng, edge)),
            };
            // Also points whose projection is exactly an end.
            let p = match i % 4 {
                0 => a + Point::new(-(b - a).y, (b - a).x),
                1 => b + Point::new(-(b - a).y, (b - a).x),
                _ => Point::new(c(&mut rng, edge), c(&mut rng, edge)),
            };
            let (x, y) = (segment_point_distance(a, b, p), reference_distance(a, b, p));
            assert!(
                x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()),
                "{a:?} {b:?} {p:?}: {x} vs {y}"
            );
        }
    }

    /// Room::segment_clearance as written before its comparisons (the reference).
    pub(crate) fn reference_room_clearance(r: &Room, a: Point, b: Point) -> Option<f64> {
        if !(r.contains(a) && r.contains(b)) {
            return None;
        }
        let left = a.x.min(b.x) - r.x0;
        let right = r.x1 - a.x.max(b.x);
        let bottom = a.y.min(b.y) - r.y0;
        let top = r.y1 - a.y.max(b.y);
        Some(left.min(right).min(bottom).min(top))
    }

    #[test]
    fn room_clearance_comparisons_give_the_bits_of_min_and_max() {
        use rand::RngExt;
        let mut rng = crate::rng::seeded(6);
        let edges = [
            0.0,
            -0.0,
            10.0,
            1e-300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let rooms = [
            Room::PAPER,
            Room {
                x0: -0.0,
                y0: -5.0,
                x1: 0.0,
                y1: 5.0,
            },
            Room {
                x0: f64::NEG_INFINITY,
                y0: 0.0,
                x1: f64::INFINITY,
                y1: 10.0,
            },
        ];
        for i in 0..300_000 {
            let mut c = |edge: bool| {
                if edge && rng.random_range(0..4) == 0 {
                    edges[rng.random_range(0..edges.len())]
                } else {
                    rng.random_range(-1.0..11.0)
                }
            };
            let edge = i % 2 == 0;
            let a = Point::new(c(edge), c(edge));
            let b = if i % 5 == 0 {
                a
            } else {
                Point::new(c(edge), c(edge))
            };
            let r = &rooms[i % rooms.len()];
            let (x, y) = (r.segment_clearance(a, b), reference_room_clearance(r, a, b));
            assert_eq!(
                x.map(f64::to_bits),
                y.map(f64::to_bits),
                "{r:?} {a:?} {b:?}"
            );
        }
    }

    #[test]
    fn room_clearance_is_distance_to_nearest_wall_or_none_outside() {
        let r = Room::PAPER;
        let c = r.segment_clearance(Point::new(1.0, 2.0), Point::new(3.0, 9.5));
        assert_eq!(c, Some(0.5));
        assert_eq!(
            r.segment_clearance(Point::new(1.0, 2.0), Point::new(-0.1, 2.0)),
            None
        );
    }

    #[test]
    fn circle_clearance_negative_when_segment_enters_disc() {
        let c = Circle::new(5.0, 5.0, 1.0);
        let d = c.segment_clearance(Point::new(0.0, 5.5), Point::new(10.0, 5.5));
        assert!((d - -0.5).abs() < 1e-15);
        assert!(c.contains(Point::new(5.5, 5.0)));
        assert!(!c.contains(Point::new(6.0, 5.0)));
    }
}

#[cfg(test)]
/// The step clearance (eq. 5) against its plain reading.
mod step_clearance_tests {
    use super::*;
    use rand::RngExt;

    /// step_clearance as written before its comparisons (the reference).
    fn reference(from: Point, to: Point, obstacles: &[Circle], room: &Room) -> Option<f64> {
        let mut clear = room.segment_clearance(from, to)?;
        for o in obstacles {
            let c = o.segment_clearance(from, to);
            if c < 0.0 {
                return None;
            }
            clear = clear.min(c);
        }
        Some(clear)
    }

    #[test]
    fn step_clearance_comparisons_give_the_bits_of_min() {
        let mut rng = crate::rng::seeded(8);
        let edges = [0.0, -0.0, 10.0, f64::INFINITY, f64::NAN];
        for i in 0..200_000 {
            let mut c = |edge: bool| {
                if edge && rng.random_range(0..6) == 0 {
                    edges[rng.random_range(0..edges.len())]
                } else {
                    rng.random_range(-0.5..10.5)
                }
            };
            let edge = i % 2 == 0;
            let from = Point::new(c(false), c(false));
            let to = Point::new(c(false), c(false));
            let n = (i % 5) + 1;
            let obstacles: Vec<Circle> = (0..n)
                .map(|_| Circle::new(c(edge), c(edge), c(edge).abs() * 0.1))
                .collect();
            let room = if i % 3 == 0 {
                Room {
                    x0: -0.0,
                    ..Room::PAPER
                }
            } else {
                Room::PAPER
            };
            let (x, y) = (
                circles_step_clearance(from, to, &obstacles, &room),
                reference(from, to, &obstacles, &room),
            );
            assert_eq!(
                x.map(f64::to_bits),
                y.map(f64::to_bits),
                "{from:?} {to:?} {obstacles:?}"
            );
        }
    }
}
