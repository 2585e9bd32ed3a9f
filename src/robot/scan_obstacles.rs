//! Obstacles from a planar laser scan, the way the `obstacle_detector` package
//! (Przybyla, 2017) builds them: group consecutive points, split each group into straight
//! segments by iterative end-point fit, merge collinear neighbours, put a circle on each
//! short segment, keep each long one as a wall ([`Detection::walls`]), and merge circles
//! that contain or overlap each other.
//!
//! Pure: a scan (ranges and angles) in, walls and circles in the scan's own frame out.
//! No ROS types: the node's adapter turns a `sensor_msgs/LaserScan` into a [`Scan`] and
//! the obstacles into the global frame through TF.

use crate::world::geometry::{Circle, Point, segment_point_distance};
use crate::world::segment::Segment as Wall;

/// The detector's parameters; the defaults are `obstacle_detector`'s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanParams {
    /// A group with fewer points is dropped (default 5).
    pub min_group_points: usize,
    /// Consecutive points closer than `max_group_distance + range · distance_proportion`
    /// (m) are in one group (default 0.1).
    pub max_group_distance: f64,
    /// Growth of the grouping distance with the range (m per m; default 0.00628, about
    /// the gap between two beams 0.36° apart).
    pub distance_proportion: f64,
    /// A group whose farthest point lies more than this (m) from the line through its end
    /// points is split there (default 0.2).
    pub max_split_distance: f64,
    /// Two segments whose nearest end points are closer than this (m) may merge
    /// (default 0.2).
    pub max_merge_separation: f64,
    /// ... if all four end points lie within this (m) of the line fitted to both
    /// (default 0.2).
    pub max_merge_spread: f64,
    /// A segment whose circle would be at least this large (m) stays a segment (a wall,
    /// [`Detection::walls`]); circles merge only below it (obstacle_detector's 0.6, here 1.0).
    pub max_circle_radius: f64,
    /// Added to every circle's radius and every wall's half-thickness (m;
    /// obstacle_detector's 0.25, here 0.1: see [`ScanParams::default`]). The scan's own
    /// allowance (noise, the fit); the robot's size is the node's `robot_radius`, counted
    /// once for every source of obstacles.
    pub radius_enlargement: f64,
    /// How a short segment becomes a circle.
    pub circle_fit: CircleFit,
}

/// How a segment's circle is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CircleFit {
    /// obstacle_detector's: the circumcircle of the equilateral triangle on the segment
    /// (radius length/√3). Of an arc of a larger circle seen up close it makes a smaller
    /// circle nearer the sensor.
    Triangle,
    /// The least-squares (Kåsa) circle through the segment's points when they curve away
    /// from the sensor, fit it four times closer than the segment's line, and it is smaller
    /// than `max_circle_radius`; else [`CircleFit::Triangle`]:
    /// an arc of a round obstacle gives that obstacle's own circle, whatever part is seen.
    LeastSquares,
}

impl Default for ScanParams {
    /// obstacle_detector's defaults but three, for the path-finder's obstacles (radius up to
    /// 1 m: the paper's 0.75, `experiment evaluate`'s 0.3–1.0) and a point robot behind the
    /// safety shield (docs/node.md, "Scan circles"):
    /// - `max_circle_radius` 1.0 (0.6): with 0.6 the arc of a 0.75 obstacle seen from less
    ///   than about 0.5 m splits into pieces longer than 1.04 m, which stay segments and
    ///   are dropped: the obstacle vanished just before the robot reached it.
    /// - `circle_fit` least squares (the triangle): the triangle's circles of a 0.75 arc
    ///   sit about 0.25 nearer the robot than the true circle, two or three per obstacle, so
    ///   the path-finder (trained on true circles) and the shield saw other obstacles.
    /// - `radius_enlargement` 0.1 (0.25): 0.25 is obstacle_detector's allowance for a robot's
    ///   size; the shield keeps `safety_margin` (0.2) on top, and with both the gaps of the
    ///   paper's workspace (1.5 m) shrank to under 0.5 m and the robot stalled from (3, 3).
    fn default() -> Self {
        ScanParams {
            min_group_points: 5,
            max_group_distance: 0.1,
            distance_proportion: 0.00628,
            max_split_distance: 0.2,
            max_merge_separation: 0.2,
            max_merge_spread: 0.2,
            max_circle_radius: 1.0,
            radius_enlargement: 0.1,
            circle_fit: CircleFit::LeastSquares,
        }
    }
}

impl ScanParams {
    /// obstacle_detector's own defaults (what issue 10 started from).
    pub fn obstacle_detector() -> Self {
        ScanParams {
            max_circle_radius: 0.6,
            radius_enlargement: 0.25,
            circle_fit: CircleFit::Triangle,
            ..ScanParams::default()
        }
    }
}

/// A planar scan: beam `i` points at `angle_min + i · angle_increment` (rad) and measured
/// `ranges[i]` (m). Beams that are NaN, infinite, below `range_min` or not below
/// `range_max` (no return) are ignored.
#[derive(Debug, Clone, Copy)]
pub struct Scan<'a> {
    pub angle_min: f64,
    pub angle_increment: f64,
    pub range_min: f64,
    pub range_max: f64,
    pub ranges: &'a [f32],
}

/// A straight piece of the scan and the points it was fitted to.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub first: Point,
    pub last: Point,
    points: Vec<Point>,
}

impl Segment {
    pub fn length(&self) -> f64 {
        (self.last - self.first).norm()
    }
}

/// What one scan gives, in the scan's frame: every straight piece fitted (`segments`),
/// the circles of the short ones and the long ones as walls (capsules of radius
/// `radius_enlargement`), as obstacle_detector keeps both.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Detection {
    pub segments: Vec<Segment>,
    pub circles: Vec<Circle>,
    pub walls: Vec<Wall>,
}

/// Segments, circles and walls of `scan`.
pub fn detect(scan: &Scan, p: &ScanParams) -> Detection {
    let mut segments = Vec::new();
    for group in groups(scan, p) {
        split(&group, p, &mut segments);
    }
    merge_segments(&mut segments, p);
    let mut circles: Vec<Circle> = segments.iter().filter_map(|s| circle_of(s, p)).collect();
    merge_circles(&mut circles, p);
    let walls = segments.iter().filter_map(|s| wall_of(s, p)).collect();
    Detection {
        segments,
        circles,
        walls,
    }
}

/// A segment too long for a circle (its circle would be `max_circle_radius` or more) as a
/// wall `radius_enlargement` thick on each side.
fn wall_of(s: &Segment, p: &ScanParams) -> Option<Wall> {
    let len = s.length();
    (len >= 1e-9 && len / 3f64.sqrt() >= p.max_circle_radius)
        .then(|| Wall::new(s.first, s.last).grown(p.radius_enlargement))
}

/// The scan's valid points, grouped: a point joins the group of the point before it when
/// the gap is under `max_group_distance + range · distance_proportion`.
fn groups(scan: &Scan, p: &ScanParams) -> Vec<Vec<Point>> {
    let mut out = Vec::new();
    let mut group: Vec<Point> = Vec::new();
    for (i, &r) in scan.ranges.iter().enumerate() {
        let r = f64::from(r);
        if !r.is_finite() || r < scan.range_min || r >= scan.range_max {
            continue;
        }
        let a = scan.angle_min + i as f64 * scan.angle_increment;
        let pt = Point::new(r * a.cos(), r * a.sin());
        if let Some(prev) = group.last()
            && (pt - prev).norm() >= p.max_group_distance + r * p.distance_proportion
        {
            out.push(std::mem::take(&mut group));
        }
        group.push(pt);
    }
    if !group.is_empty() {
        out.push(group);
    }
    join_across_the_seam(scan, p, &mut out);
    out
}

/// A scan of a full turn sees round past its first beam: its last group goes on into its
/// first when their ends are near (else a wall behind the robot, where the scan starts, would
/// be two short pieces, circles, that change as the robot turns).
fn join_across_the_seam(scan: &Scan, p: &ScanParams, groups: &mut Vec<Vec<Point>>) {
    let turn = scan.angle_increment.abs() * (scan.ranges.len() as f64 + 1.5);
    if groups.len() < 2 || turn < std::f64::consts::TAU {
        return;
    }
    let (Some(&last), Some(&first)) = (groups[groups.len() - 1].last(), groups[0].first()) else {
        return;
    };
    if (first - last).norm() < p.max_group_distance + first.norm() * p.distance_proportion {
        let mut tail = groups.pop().unwrap_or_default();
        tail.append(&mut groups[0]);
        groups[0] = tail;
    }
}

/// Iterative end-point fit: a group of at least `min_group_points` becomes one segment,
/// or is split at its point farthest from the line through its ends (the point belongs to
/// both halves) when that is over `max_split_distance`.
fn split(points: &[Point], p: &ScanParams, out: &mut Vec<Segment>) {
    if points.len() < p.min_group_points.max(2) {
        return;
    }
    let (a, b) = (points[0], points[points.len() - 1]);
    let (far, dist) = points
        .iter()
        .enumerate()
        .map(|(i, &q)| (i, line_distance(a, b, q)))
        .fold((0, -1.0), |best, x| if x.1 > best.1 { x } else { best });
    if dist > p.max_split_distance && far > 0 && far < points.len() - 1 {
        split(&points[..=far], p, out);
        split(&points[far..], p, out);
    } else {
        out.push(fit(points.to_vec()));
    }
}

/// Distance from `q` to the line through `a` and `b` (to `a` when they coincide).
fn line_distance(a: Point, b: Point, q: Point) -> f64 {
    let d = b - a;
    let len = d.norm();
    if len < 1e-12 {
        return (q - a).norm();
    }
    (d.x * (q.y - a.y) - d.y * (q.x - a.x)).abs() / len
}

/// The total-least-squares line through `points`, cut at the projections of the first and
/// last point.
fn fit(points: Vec<Point>) -> Segment {
    let n = points.len() as f64;
    let mean = points.iter().sum::<Point>() / n;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for q in &points {
        let d = q - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    // Direction of largest spread: the principal axis of the scatter matrix.
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let dir = Point::new(angle.cos(), angle.sin());
    let project = |q: Point| mean + dir * (q - mean).dot(&dir);
    Segment {
        first: project(points[0]),
        last: project(points[points.len() - 1]),
        points,
    }
}

/// Merges pairs of segments whose ends are within `max_merge_separation` and whose four
/// ends lie within `max_merge_spread` of the line fitted to both, until none merge.
fn merge_segments(segments: &mut Vec<Segment>, p: &ScanParams) {
    'again: loop {
        for i in 0..segments.len() {
            for j in i + 1..segments.len() {
                if let Some(m) = merged(&segments[i], &segments[j], p) {
                    segments[i] = m;
                    segments.remove(j);
                    continue 'again;
                }
            }
        }
        return;
    }
}

fn merged(s: &Segment, t: &Segment, p: &ScanParams) -> Option<Segment> {
    let near = [
        segment_point_distance(s.first, s.last, t.first),
        segment_point_distance(s.first, s.last, t.last),
        segment_point_distance(t.first, t.last, s.first),
        segment_point_distance(t.first, t.last, s.last),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    if near >= p.max_merge_separation {
        return None;
    }
    let mut points = s.points.clone();
    points.extend_from_slice(&t.points);
    let m = fit(points);
    let spread_ok = [s.first, s.last, t.first, t.last]
        .iter()
        .all(|&q| line_distance(m.first, m.last, q) < p.max_merge_spread);
    spread_ok.then_some(m)
}

/// The circle of a segment: the circumcircle of the equilateral triangle standing on the
/// segment away from the sensor (radius length/√3), enlarged by `radius_enlargement`;
/// none when that radius is not under `max_circle_radius`.
fn circle_of(s: &Segment, p: &ScanParams) -> Option<Circle> {
    let len = s.length();
    let r = len / 3f64.sqrt();
    if r >= p.max_circle_radius || len < 1e-9 {
        return None;
    }
    let mid = 0.5 * (s.first + s.last);
    let d = (s.last - s.first) / len;
    let mut n = Point::new(-d.y, d.x);
    if n.dot(&mid) < 0.0 {
        n = -n;
    }
    let fitted = match p.circle_fit {
        CircleFit::LeastSquares => kasa(&s.points)
            .filter(|c| c.radius >= r && c.radius < p.max_circle_radius)
            .filter(|c| (c.center - mid).dot(&n) > 0.0)
            .filter(|c| fits_better_than_its_line(c, s)),
        CircleFit::Triangle => None,
    };
    let c = fitted.unwrap_or_else(|| {
        let center = mid + n * (0.5 * r);
        Circle::new(center.x, center.y, r)
    });
    Some(Circle::new(
        c.center.x,
        c.center.y,
        c.radius + p.radius_enlargement,
    ))
}

/// Whether the points lie on `c` much closer than on the segment's line: an arc of a round
/// obstacle does, a wall (a line) or a group mixing two objects does not.
fn fits_better_than_its_line(c: &Circle, s: &Segment) -> bool {
    let worst = |f: &dyn Fn(Point) -> f64| s.points.iter().map(|q| f(*q)).fold(0.0, f64::max);
    let on_line = worst(&|q| line_distance(s.first, s.last, q));
    let on_circle = worst(&|q| ((q - c.center).norm() - c.radius).abs());
    on_circle < 0.25 * on_line
}

/// The algebraic least-squares circle (Kåsa 1976): x² + y² + D x + E y + F = 0 fitted to
/// `points` (centred first for conditioning); None for fewer than 3 points or a line.
fn kasa(points: &[Point]) -> Option<Circle> {
    if points.len() < 3 {
        return None;
    }
    let m = points.iter().sum::<Point>() / points.len() as f64;
    // Normal equations of [x y 1]·[D E F]ᵀ = −(x² + y²) over the centred points.
    let (mut a, mut b) = ([[0.0f64; 3]; 3], [0.0f64; 3]);
    for q in points {
        let (x, y) = (q.x - m.x, q.y - m.y);
        let row = [x, y, 1.0];
        let z = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * z;
        }
    }
    let sol = nalgebra::Matrix3::from_fn(|i, j| a[i][j])
        .lu()
        .solve(&nalgebra::Vector3::new(b[0], b[1], b[2]))?;
    let (cx, cy) = (-0.5 * sol[0], -0.5 * sol[1]);
    let r2 = cx * cx + cy * cy - sol[2];
    (r2.is_finite() && r2 > 0.0).then(|| Circle::new(cx + m.x, cy + m.y, r2.sqrt()))
}

/// Merges circles until none merge: a circle inside another goes; two that overlap become
/// the smallest circle around both when its radius, less the enlargement, is under
/// `max_circle_radius`.
fn merge_circles(circles: &mut Vec<Circle>, p: &ScanParams) {
    'again: loop {
        for i in 0..circles.len() {
            for j in i + 1..circles.len() {
                if let Some(c) = merged_circle(&circles[i], &circles[j], p) {
                    circles[i] = c;
                    circles.remove(j);
                    continue 'again;
                }
            }
        }
        return;
    }
}

fn merged_circle(a: &Circle, b: &Circle, p: &ScanParams) -> Option<Circle> {
    let d = (b.center - a.center).norm();
    if d + a.radius <= b.radius {
        return Some(*b);
    }
    if d + b.radius <= a.radius {
        return Some(*a);
    }
    if d >= a.radius + b.radius {
        return None;
    }
    let r = 0.5 * (d + a.radius + b.radius);
    if r - p.radius_enlargement >= p.max_circle_radius {
        return None;
    }
    let center = a.center + (b.center - a.center) * ((r - a.radius) / d);
    Some(Circle::new(center.x, center.y, r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A scan from the origin of `n` beams over [-π, π) that sees `circles` (first hit).
    fn scan_of(circles: &[Circle], n: usize, range_max: f64) -> Vec<f32> {
        (0..n)
            .map(|i| {
                let a = -PI + i as f64 * 2.0 * PI / n as f64;
                let d = Point::new(a.cos(), a.sin());
                circles
                    .iter()
                    .filter_map(|c| {
                        let b = d.dot(&c.center);
                        let disc = b * b - (c.center.norm_squared() - c.radius * c.radius);
                        (disc >= 0.0 && b - disc.sqrt() > 0.0).then(|| b - disc.sqrt())
                    })
                    .fold(f64::INFINITY, f64::min)
                    .min(range_max) as f32
            })
            .collect()
    }

    fn scan(ranges: &[f32], n: usize) -> Scan<'_> {
        Scan {
            angle_min: -PI,
            angle_increment: 2.0 * PI / n as f64,
            range_min: 0.05,
            range_max: 12.0,
            ranges,
        }
    }

    #[test]
    fn a_small_post_gives_one_circle_around_it() {
        // Radius 0.2 at (2, 1): its visible arc is one segment (sagitta under 0.2).
        let post = Circle::new(2.0, 1.0, 0.2);
        let ranges = scan_of(&[post], 720, 12.0);
        let d = detect(&scan(&ranges, 720), &ScanParams::obstacle_detector());
        assert_eq!(d.circles.len(), 1, "{:?}", d.circles);
        let c = d.circles[0];
        // The equilateral-triangle circle of the visible chord (length ≈ 0.4), enlarged.
        assert!((c.center - post.center).norm() < 0.1, "{c:?}");
        assert!(
            c.radius > 0.2 + 0.25 - 0.05 && c.radius < 0.2 + 0.25 + 0.05,
            "{c:?}"
        );
    }

    #[test]
    fn the_papers_obstacle_is_covered_on_the_side_the_laser_sees() {
        // Radius 0.75 at 3 m: split into pieces; every visible surface point lies inside a
        // circle, none of them farther than 0.75 + 0.25 + 0.3 from the true centre.
        let o = Circle::new(3.0, 0.0, 0.75);
        let ranges = scan_of(&[o], 720, 12.0);
        let s = scan(&ranges, 720);
        let d = detect(&s, &ScanParams::obstacle_detector());
        assert!(!d.circles.is_empty());
        for c in &d.circles {
            assert!((c.center - o.center).norm() < 0.5, "{c:?}");
        }
        for (i, &r) in ranges.iter().enumerate() {
            if r < 12.0 {
                let a = s.angle_min + i as f64 * s.angle_increment;
                let q = Point::new(f64::from(r) * a.cos(), f64::from(r) * a.sin());
                assert!(d.circles.iter().any(|c| c.contains(q)), "{q:?} uncovered");
            }
        }
    }

    #[test]
    fn the_papers_obstacle_seen_up_close_is_its_own_circle_and_does_not_vanish() {
        // Radius 0.75, edge 0.45 from the sensor (where the demo's robot collided from
        // (3, 3)): obstacle_detector's 0.6 keeps no circle of its arc's pieces, which are
        // over 1.04 long; the defaults fit the true circle, enlarged by 0.1.
        let o = Circle::new(1.2, 0.2, 0.75);
        let ranges = scan_of(&[o], 720, 12.0);
        let s = scan(&ranges, 720);
        let old = detect(&s, &ScanParams::obstacle_detector());
        assert!(
            old.circles
                .iter()
                .all(|c| (c.center - o.center).norm() > 1.0),
            "{:?}",
            old.circles
        );
        let d = detect(&s, &ScanParams::default());
        assert_eq!(d.circles.len(), 1, "{:?}", d.circles);
        let c = d.circles[0];
        assert!((c.center - o.center).norm() < 1e-6, "{c:?}");
        assert!((c.radius - (0.75 + 0.1)).abs() < 1e-6, "{c:?}");
        // From farther away, every piece gives the same circle, merged into one.
        let far = Circle::new(3.0, -1.0, 0.75);
        let d = detect(
            &scan(&scan_of(&[far], 720, 12.0), 720),
            &ScanParams::default(),
        );
        assert_eq!(d.circles.len(), 1, "{:?}", d.circles);
        assert!((d.circles[0].center - far.center).norm() < 1e-6);
    }

    #[test]
    fn the_least_squares_circle_by_hand() {
        // Five points of the circle of radius 2 about (1, -1); three points on a line: none.
        let pts: Vec<Point> = [0.0f64, 0.3, 0.6, 0.9, 1.2]
            .iter()
            .map(|a| Point::new(1.0 + 2.0 * a.cos(), -1.0 + 2.0 * a.sin()))
            .collect();
        let c = kasa(&pts).unwrap();
        assert!((c.center - Point::new(1.0, -1.0)).norm() < 1e-9 && (c.radius - 2.0).abs() < 1e-9);
        let line = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 2.0),
        ];
        assert!(
            kasa(&line).is_none_or(|c| c.radius > 1e6),
            "{:?}",
            kasa(&line)
        );
        assert!(kasa(&pts[..2]).is_none());
    }

    #[test]
    fn a_wall_is_a_segment_not_a_circle() {
        // The line x = 2 seen over ±60°: one long segment, no circle.
        let n = 720;
        let ranges: Vec<f32> = (0..n)
            .map(|i| {
                let a = -PI + i as f64 * 2.0 * PI / n as f64;
                if a.abs() < PI / 3.0 {
                    (2.0 / a.cos()) as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        let d = detect(&scan(&ranges, n), &ScanParams::default());
        assert!(d.circles.is_empty(), "{:?}", d.circles);
        assert_eq!(d.segments.len(), 1);
        // Kept as a wall, as thick as the enlargement, where the face is.
        assert_eq!(d.walls.len(), 1);
        assert_eq!(
            (d.walls[0].a, d.walls[0].b),
            (d.segments[0].first, d.segments[0].last)
        );
        assert_eq!(d.walls[0].radius, ScanParams::default().radius_enlargement);
        let s = &d.segments[0];
        assert!((s.first.x - 2.0).abs() < 1e-6 && (s.last.x - 2.0).abs() < 1e-6);
        // Its ends are the outermost beams under ±60° (0.5° apart, 0.07 m there).
        assert!(
            (s.length() - 2.0 * 2.0 * (PI / 3.0).tan()).abs() < 0.15,
            "{}",
            s.length()
        );
    }

    #[test]
    fn a_wall_behind_the_robot_where_the_scan_starts_is_one_wall_not_two_pieces() {
        // The line x = -2 over ±60° about -π: the first and last beams both hit it.
        let n = 720;
        let ranges: Vec<f32> = (0..n)
            .map(|i| {
                let a = -PI + i as f64 * 2.0 * PI / n as f64;
                let back = PI - a.abs(); // angle from straight behind
                if back < PI / 3.0 {
                    (2.0 / back.cos()) as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        let d = detect(&scan(&ranges, n), &ScanParams::default());
        assert!(d.circles.is_empty(), "{:?}", d.circles);
        assert_eq!(d.walls.len(), 1, "{:?}", d.walls);
        let w = d.walls[0];
        assert!(
            (w.a.x + 2.0).abs() < 1e-6 && (w.b.x + 2.0).abs() < 1e-6,
            "{w:?}"
        );
        assert!((w.a.y - w.b.y).abs() > 6.0, "{w:?}");
    }

    #[test]
    fn invalid_beams_and_small_groups_are_ignored() {
        let post = Circle::new(2.0, 1.0, 0.2);
        let mut ranges = scan_of(&[post], 720, 12.0);
        // Garbage beams away from the post: NaN, -inf, below range_min, a lone point.
        ranges[0] = f32::NAN;
        ranges[1] = f32::NEG_INFINITY;
        ranges[2] = 0.01;
        ranges[3] = 1.0;
        ranges[4] = 13.0;
        let d = detect(&scan(&ranges, 720), &ScanParams::obstacle_detector());
        assert_eq!(d.circles.len(), 1, "{:?}", d.circles);
        assert!((d.circles[0].center - post.center).norm() < 0.1);
    }

    #[test]
    fn grouping_splitting_and_merging_by_hand() {
        // Beams 0.01 rad apart at range 1 are one group (gap 0.01 < 0.1 + 0.00628); a jump
        // to range 1.2 (gap 0.2) starts another.
        let p = ScanParams::obstacle_detector();
        let ranges = [1.0f32, 1.0, 1.0, 1.2, 1.2];
        let s = Scan {
            angle_min: 0.0,
            angle_increment: 0.01,
            range_min: 0.05,
            range_max: 12.0,
            ranges: &ranges,
        };
        let g = groups(&s, &p);
        assert_eq!(g.iter().map(Vec::len).collect::<Vec<_>>(), vec![3, 2]);
        // An L of points: the corner is the farthest from the chord, so two segments.
        let mut l: Vec<Point> = (0..10).map(|i| Point::new(1.0, 0.1 * i as f64)).collect();
        l.extend((1..10).map(|i| Point::new(1.0 + 0.1 * i as f64, 0.9)));
        let mut out = Vec::new();
        split(&l, &p, &mut out);
        assert_eq!(out.len(), 2);
        assert!((out[0].last - Point::new(1.0, 0.9)).norm() < 0.02);
        // Two collinear pieces 0.1 apart merge into one.
        let a = fit((0..6).map(|i| Point::new(1.0, 0.05 * i as f64)).collect());
        let b = fit((0..6)
            .map(|i| Point::new(1.0, 0.35 + 0.05 * i as f64))
            .collect());
        let mut v = vec![a, b];
        merge_segments(&mut v, &p);
        assert_eq!(v.len(), 1);
        assert!((v[0].length() - 0.6).abs() < 1e-9);
        // Overlapping small circles merge into the one around both; far ones do not.
        let m = merged_circle(&Circle::new(0.0, 0.0, 0.3), &Circle::new(0.4, 0.0, 0.3), &p);
        assert_eq!(m, Some(Circle::new(0.2, 0.0, 0.5)));
        assert_eq!(
            merged_circle(&Circle::new(0.0, 0.0, 0.3), &Circle::new(1.0, 0.0, 0.3), &p),
            None
        );
        // A segment 0.6 long at x = 2, facing the sensor: centre 0.6/√3/2 behind it.
        let s = fit(vec![Point::new(2.0, -0.3), Point::new(2.0, 0.3)]);
        let c = circle_of(&s, &p).unwrap();
        let r = 0.6 / 3f64.sqrt();
        assert!(
            (c.center - Point::new(2.0 + r / 2.0, 0.0)).norm() < 1e-9,
            "{c:?}"
        );
        assert!((c.radius - (r + 0.25)).abs() < 1e-9);
    }
}
