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

    /// True when `p` is inside the room or on its walls.
    pub fn contains(&self, p: Point) -> bool {
        p.x >= self.x0 && p.x <= self.x1 && p.y >= self.y0 && p.y <= self.y1
    }

    /// Distance from the segment `a`–`b` to the nearest wall, when both ends are inside
    /// (the room is convex, so then the whole segment is); `None` when it leaves the room.
    pub fn segment_clearance(&self, a: Point, b: Point) -> Option<f64> {
        if !(self.contains(a) && self.contains(b)) {
            return None;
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

/// Shortest distance from `p` to the segment `a`–`b` (a point when `a == b`).
pub fn segment_point_distance(a: Point, b: Point, p: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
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
