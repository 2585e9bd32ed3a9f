//! What the robot has to keep clear of: circles (the paper's obstacles) and straight
//! segments (walls, boxes' sides, polygons' edges; [`Segment`]), as one borrowed view
//! ([`Scene`]) or one owned set ([`Obstacles`]); with eq. 5's step clearance over both.
//!
//! Circles come first everywhere a scene is walked, so a scene without segments gives the
//! paper's numbers bit for bit.

use crate::world::geometry::{Circle, Point, Room};
use crate::world::segment::Segment;

/// The obstacles of one decision: borrowed circles and segments.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Scene<'a> {
    pub circles: &'a [Circle],
    pub segments: &'a [Segment],
}

impl<'a> From<&'a [Circle]> for Scene<'a> {
    fn from(circles: &'a [Circle]) -> Scene<'a> {
        Scene {
            circles,
            segments: &[],
        }
    }
}

impl<'a> From<&'a Vec<Circle>> for Scene<'a> {
    fn from(circles: &'a Vec<Circle>) -> Scene<'a> {
        Scene::from(circles.as_slice())
    }
}

impl<'a, const N: usize> From<&'a [Circle; N]> for Scene<'a> {
    fn from(circles: &'a [Circle; N]) -> Scene<'a> {
        Scene::from(circles.as_slice())
    }
}

impl<'a> From<&'a Obstacles> for Scene<'a> {
    fn from(o: &'a Obstacles) -> Scene<'a> {
        o.scene()
    }
}

/// One obstacle of a scene, by its index among its kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObstacleRef {
    Circle(usize),
    Segment(usize),
}

impl std::fmt::Display for ObstacleRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ObstacleRef::Circle(i) => write!(f, "obstacle {i}"),
            ObstacleRef::Segment(i) => write!(f, "segment {i}"),
        }
    }
}

impl<'a> Scene<'a> {
    pub fn new(circles: &'a [Circle], segments: &'a [Segment]) -> Scene<'a> {
        Scene { circles, segments }
    }

    /// No obstacle at all.
    pub fn is_empty(&self) -> bool {
        self.circles.is_empty() && self.segments.is_empty()
    }

    /// The number of obstacles, circles and segments.
    pub fn len(&self) -> usize {
        self.circles.len() + self.segments.len()
    }

    /// Distance from `p` to the edge of obstacle `at` (negative inside); None when `at` is
    /// not in the scene.
    pub fn edge_distance(&self, at: ObstacleRef, p: Point) -> Option<f64> {
        match at {
            ObstacleRef::Circle(i) => self.circles.get(i).map(|c| c.edge_distance(p)),
            ObstacleRef::Segment(i) => self.segments.get(i).map(|s| s.edge_distance(p)),
        }
    }

    /// The unit vector from obstacle `at`'s nearest point (a circle's centre) towards `p`;
    /// None where it has no direction (at that point, or `at` not in the scene).
    pub fn outward(&self, at: ObstacleRef, p: Point) -> Option<Point> {
        let from = match at {
            ObstacleRef::Circle(i) => self.circles.get(i)?.center,
            ObstacleRef::Segment(i) => self.segments.get(i)?.nearest_point(p),
        };
        let v = p - from;
        (v.norm() > 0.0).then(|| v.normalize())
    }

    /// The obstacle whose edge is nearest to `p` and that distance (negative inside it);
    /// None without obstacles. Circles first: among equals the first circle wins, as
    /// [`crate::world::geometry::nearest_edge`] picks it.
    pub fn nearest_edge(&self, p: Point) -> Option<(ObstacleRef, f64)> {
        let circles = self
            .circles
            .iter()
            .enumerate()
            .map(|(i, c)| (ObstacleRef::Circle(i), c.edge_distance(p)));
        let segments = self
            .segments
            .iter()
            .enumerate()
            .map(|(i, s)| (ObstacleRef::Segment(i), s.edge_distance(p)));
        circles.chain(segments).min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// Distance from `p` to the nearest edge, +inf without obstacles.
    pub fn clearance(&self, p: Point) -> f64 {
        self.nearest_edge(p).map_or(f64::INFINITY, |(_, d)| d)
    }

    /// True when `p` is strictly inside an obstacle.
    pub fn contains(&self, p: Point) -> bool {
        self.circles.iter().any(|c| c.contains(p)) || self.segments.iter().any(|s| s.contains(p))
    }

    /// An owned copy.
    pub fn to_owned(&self) -> Obstacles {
        Obstacles {
            circles: self.circles.to_vec(),
            segments: self.segments.to_vec(),
        }
    }
}

/// An owned set of circles and segments.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Obstacles {
    pub circles: Vec<Circle>,
    pub segments: Vec<Segment>,
}

impl Obstacles {
    pub fn scene(&self) -> Scene<'_> {
        Scene::new(&self.circles, &self.segments)
    }

    /// Every obstacle grown by `by` (the body's radius: the configuration space of a round
    /// robot, in which the robot is a point). `by` = 0 keeps every number.
    pub fn grown_by(&self, by: f64) -> Obstacles {
        if by == 0.0 {
            return self.clone();
        }
        Obstacles {
            circles: self
                .circles
                .iter()
                .map(|c| Circle {
                    radius: c.radius + by,
                    ..*c
                })
                .collect(),
            segments: self.segments.iter().map(|s| s.grown(by)).collect(),
        }
    }
}

/// eq. 5 (D6): Step clearance: the shortest distance from the segment `from`–`to` to the
/// obstacles' edges (circles, then segments) and the room's walls, or `None` when the
/// segment collides: enters a circle, or touches a segment's capsule (a thin wall has no
/// inside to enter; a step that reaches it has hit it).
pub fn step_clearance<'a>(
    from: Point,
    to: Point,
    obstacles: impl Into<Scene<'a>>,
    room: &Room,
) -> Option<f64> {
    let scene = obstacles.into();
    let mut clear = crate::world::geometry::circles_step_clearance(from, to, scene.circles, room)?;
    for s in scene.segments {
        let c = s.segment_clearance(from, to);
        if c <= 0.0 {
            return None;
        }
        if c < clear {
            clear = c;
        }
    }
    Some(clear)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_of_circles_only_gives_the_circles_step_clearance_bit_for_bit() {
        let circles = [Circle::new(3.0, 3.0, 1.0), Circle::new(6.0, 5.0, 0.5)];
        let (a, b) = (Point::new(1.0, 1.0), Point::new(4.5, 2.2));
        let plain = crate::world::geometry::circles_step_clearance(a, b, &circles, &Room::PAPER);
        assert_eq!(step_clearance(a, b, &circles, &Room::PAPER), plain);
    }

    #[test]
    fn a_wall_across_the_step_collides_and_beside_it_bounds_the_clearance() {
        let walls = [Segment::new(Point::new(5.0, 0.0), Point::new(5.0, 6.0))];
        let scene = Scene::new(&[], &walls);
        let room = Room::PAPER;
        assert_eq!(
            step_clearance(Point::new(4.0, 3.0), Point::new(6.0, 3.0), scene, &room),
            None
        );
        let c = step_clearance(Point::new(4.0, 8.0), Point::new(6.0, 8.0), scene, &room);
        assert_eq!(c, Some(2.0));
    }

    #[test]
    fn growing_by_the_body_thickens_every_obstacle() {
        let o = Obstacles {
            circles: vec![Circle::new(0.0, 0.0, 1.0)],
            segments: vec![Segment::new(Point::new(2.0, 0.0), Point::new(2.0, 1.0))],
        };
        let g = o.grown_by(0.2);
        assert_eq!(g.circles[0].radius, 1.2);
        assert_eq!(g.segments[0].radius, 0.2);
        assert_eq!(o.grown_by(0.0), o);
        let (at, d) = g
            .scene()
            .nearest_edge(Point::new(1.6, 0.5))
            .expect("nearest");
        assert_eq!(at, ObstacleRef::Segment(0));
        assert!((d - 0.2).abs() < 1e-12);
    }
}
