//! Straight obstacles — a wall, a box's side, a polygon's edge — as the points within
//! `radius` of the segment `a`–`b` (a capsule; radius 0 is a thin wall). Not in the paper,
//! whose obstacles are circles: how the encoding reads them is README's reading S1
//! ([`crate::pathfinder::encoding`]). A body of radius ρ turns a thin wall into a capsule
//! of radius ρ (configuration space).

use crate::world::geometry::{Circle, Point, cross, segment_point_distance};
use serde::{Deserialize, Serialize};

/// The points within `radius` of the segment `a`–`b`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    pub a: Point,
    pub b: Point,
    /// Half the thickness (default 0: a thin wall).
    #[serde(default)]
    pub radius: f64,
}

impl Segment {
    /// A thin wall from `a` to `b`.
    pub fn new(a: Point, b: Point) -> Segment {
        Segment { a, b, radius: 0.0 }
    }

    /// The same segment, `by` thicker on each side (configuration space for a body of
    /// radius `by`).
    pub fn grown(&self, by: f64) -> Segment {
        Segment {
            radius: self.radius + by,
            ..*self
        }
    }

    /// The point of `a`–`b` nearest to `p`.
    pub fn nearest_point(&self, p: Point) -> Point {
        nearest_on(self.a, self.b, p)
    }

    /// Distance from `p` to the capsule's edge; negative inside it.
    #[inline]
    pub fn edge_distance(&self, p: Point) -> f64 {
        segment_point_distance(self.a, self.b, p) - self.radius
    }

    /// True when `p` lies strictly inside the capsule.
    pub fn contains(&self, p: Point) -> bool {
        self.edge_distance(p) < 0.0
    }

    /// Distance from the segment `from`–`to` to the capsule's edge; negative when the
    /// segment enters it (eq. 5's clearance for a straight obstacle).
    pub fn segment_clearance(&self, from: Point, to: Point) -> f64 {
        closest_points(from, to, self.a, self.b).2 - self.radius
    }

    /// First s in [0, 1] at which `from + s (to − from)` comes within `floor` of `a`–`b`,
    /// when `from` is farther than `floor`; when it is not, 0 if the motion heads closer
    /// (only moving away is allowed), else None. The capsule is convex: its first point on
    /// the line is the first point on one of its two end discs or its two long sides.
    pub fn entry(&self, from: Point, to: Point, floor: f64) -> Option<f64> {
        let d = to - from;
        let near = self.nearest_point(from);
        if (from - near).norm_squared() <= floor * floor {
            return (d.dot(&(from - near)) < 0.0).then_some(0.0);
        }
        let sides = self.side_entries(from, d, floor);
        [
            disc_entry(from, d, self.a, floor),
            disc_entry(from, d, self.b, floor),
            sides,
        ]
        .into_iter()
        .flatten()
        .filter(|s| (0.0..=1.0).contains(s))
        .min_by(f64::total_cmp)
    }

    /// First s ≥ 0 at which `from + s d` crosses one of the two sides at ±`floor` from the
    /// segment, within the segment's extent.
    fn side_entries(&self, from: Point, d: Point, floor: f64) -> Option<f64> {
        let ab = self.b - self.a;
        let len = ab.norm();
        if len == 0.0 {
            return None;
        }
        let n = Point::new(-ab.y, ab.x) / len;
        let (offset, rate) = ((from - self.a).dot(&n), d.dot(&n));
        if rate == 0.0 {
            return None;
        }
        // The side facing `from` is the one it meets first.
        let s = (offset.signum() * floor - offset) / rate;
        let along = (from + d * s - self.a).dot(&ab) / (len * len);
        (s >= 0.0 && (0.0..=1.0).contains(&along)).then_some(s)
    }

    /// Circles of the capsule's radius plus `grow` along the segment, at most `spacing`
    /// apart, first and last on the ends: a chain that covers the capsule (for comparing
    /// S1 with the reading of a wall as circles).
    pub fn covering_circles(&self, spacing: f64, grow: f64) -> Vec<Circle> {
        let len = (self.b - self.a).norm();
        let n = (len / spacing.max(1e-9)).ceil().max(1.0) as usize;
        (0..=n)
            .map(|i| {
                let c = self.a + (self.b - self.a) * (i as f64 / n as f64);
                Circle::new(c.x, c.y, self.radius + grow)
            })
            .collect()
    }
}

/// True when `p` is inside the closed polygon `outline` (even–odd rule; on an edge counts
/// as either).
pub fn inside_polygon(outline: &[Point], p: Point) -> bool {
    let mut inside = false;
    for (i, a) in outline.iter().enumerate() {
        let b = outline[(i + 1) % outline.len()];
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
    }
    inside
}

/// The point of `a`–`b` nearest to `p`.
pub fn nearest_on(a: Point, b: Point, p: Point) -> Point {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return a;
    }
    a + ab * ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
}

/// First t ≥ 0 at which `from + t d` is within `r` of `c` (from outside); None if never.
fn disc_entry(from: Point, d: Point, c: Point, r: f64) -> Option<f64> {
    let aa = d.norm_squared();
    if aa == 0.0 {
        return None;
    }
    let w = from - c;
    let half_b = w.dot(&d);
    let cc = w.norm_squared() - r * r;
    let disc = half_b * half_b - aa * cc;
    if disc < 0.0 {
        return None;
    }
    let t = (-half_b - disc.sqrt()) / aa;
    (t >= 0.0).then_some(t)
}

/// The closest points of the segments `p0`–`p1` and `q0`–`q1` (on the first, on the
/// second) and their distance; where they cross, the crossing point twice and 0.
pub fn closest_points(p0: Point, p1: Point, q0: Point, q1: Point) -> (Point, Point, f64) {
    if let Some(x) = crossing(p0, p1, q0, q1) {
        return (x, x, 0.0);
    }
    let candidates = [
        (p0, nearest_on(q0, q1, p0)),
        (p1, nearest_on(q0, q1, p1)),
        (nearest_on(p0, p1, q0), q0),
        (nearest_on(p0, p1, q1), q1),
    ];
    candidates
        .into_iter()
        .map(|(p, q)| (p, q, (p - q).norm()))
        .min_by(|x, y| x.2.total_cmp(&y.2))
        .unwrap_or((p0, q0, (p0 - q0).norm()))
}

/// The point where the segments cross (touching included), if they do and are not parallel.
fn crossing(p0: Point, p1: Point, q0: Point, q1: Point) -> Option<Point> {
    let (r, s) = (p1 - p0, q1 - q0);
    let denom = cross(r, s);
    if denom == 0.0 {
        return None; // parallel (or degenerate): the endpoint candidates decide
    }
    let t = cross(q0 - p0, s) / denom;
    let u = cross(q0 - p0, r) / denom;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then(|| p0 + r * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn distances_to_a_wall_by_hand() {
        let w = Segment::new(p(0.0, 0.0), p(4.0, 0.0));
        assert_eq!(w.edge_distance(p(2.0, 3.0)), 3.0);
        assert_eq!(w.edge_distance(p(7.0, 4.0)), 5.0);
        assert_eq!(w.grown(0.5).edge_distance(p(2.0, 3.0)), 2.5);
        assert!(w.grown(0.5).contains(p(4.2, 0.1)));
        assert!(!w.contains(p(2.0, 0.0)), "a thin wall has no inside");
    }

    #[test]
    fn segment_clearance_is_zero_where_a_step_crosses_a_thin_wall() {
        let w = Segment::new(p(0.0, -1.0), p(0.0, 1.0));
        assert_eq!(w.segment_clearance(p(-1.0, 0.0), p(1.0, 0.0)), 0.0);
        assert_eq!(w.segment_clearance(p(-3.0, 0.0), p(-1.0, 0.0)), 1.0);
        assert!(w.grown(0.2).segment_clearance(p(-1.0, 0.0), p(1.0, 0.0)) < 0.0);
        // Parallel, beside it: the endpoints decide.
        assert_eq!(w.segment_clearance(p(2.0, -1.0), p(2.0, 1.0)), 2.0);
    }

    #[test]
    fn entry_on_the_long_side_the_end_disc_and_from_inside() {
        let w = Segment::new(p(0.0, 0.0), p(4.0, 0.0));
        // Straight down onto the side at y = 0.5 from (2, 3): s = 2.5 / 4.
        let s = w
            .entry(p(2.0, 3.0), p(2.0, -1.0), 0.5)
            .expect("meets the side");
        assert!((s - 0.625).abs() < 1e-12, "{s}");
        // Along the axis onto the end disc of (4, 0): from (6, 0) to (2, 0), entry at x = 4.5.
        let s = w
            .entry(p(6.0, 0.0), p(2.0, 0.0), 0.5)
            .expect("meets the end");
        assert!((s - 0.375).abs() < 1e-12, "{s}");
        // Passing beside it.
        assert_eq!(w.entry(p(-1.0, 2.0), p(5.0, 2.0), 0.5), None);
        // From within the floor: only moving away is allowed.
        assert_eq!(w.entry(p(2.0, 0.3), p(2.0, 0.0), 0.5), Some(0.0));
        assert_eq!(w.entry(p(2.0, 0.3), p(2.0, 1.0), 0.5), None);
        // Beyond the step's end: no entry.
        assert_eq!(w.entry(p(2.0, 3.0), p(2.0, 2.0), 0.5), None);
    }

    #[test]
    fn covering_circles_cover_the_capsule_end_to_end() {
        let w = Segment::new(p(0.0, 0.0), p(1.0, 0.0)).grown(0.1);
        let c = w.covering_circles(0.25, 0.0);
        assert_eq!(c.len(), 5);
        assert_eq!(c[0].center, p(0.0, 0.0));
        assert_eq!(c[4].center, p(1.0, 0.0));
        assert!(c.iter().all(|c| c.radius == 0.1));
    }

    #[test]
    fn closest_points_of_crossing_and_apart_segments() {
        let (a, b, d) = closest_points(p(-1.0, 0.0), p(1.0, 0.0), p(0.0, -1.0), p(0.0, 1.0));
        assert_eq!((a, b, d), (p(0.0, 0.0), p(0.0, 0.0), 0.0));
        let (a, b, d) = closest_points(p(0.0, 0.0), p(4.0, 0.0), p(2.0, 1.0), p(2.0, 3.0));
        assert_eq!((a, b, d), (p(2.0, 0.0), p(2.0, 1.0), 1.0));
    }
}
