//! Perceived obstacles kept steady from one scan to the next (issue 22, "Dithering"): each
//! scan's circles and walls are matched to the ones tracked so far (in the global frame,
//! where a static obstacle stays put while the robot turns), their positions and sizes
//! smoothed, and one not seen again kept for a short time. Without this the scan's noise
//! moves a circle by centimetres from scan to scan and the step flips with it.
//!
//! Pure: obstacles and the scan's time in, tracked obstacles out.

use crate::world::geometry::{Circle, Point};
use crate::world::scene::Obstacles;
use crate::world::segment::Segment;

/// How obstacles are tracked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParams {
    /// A new circle whose centre, or a new wall whose ends, lie within this (m) of a tracked
    /// one's (a wall's: of its line, with the extents overlapping) is that one (default 0.3).
    pub match_distance: f64,
    /// Weight of the new measurement in the tracked position and size, in (0, 1]
    /// (1: the newest scan alone; default 0.3).
    pub smoothing: f64,
    /// A tracked obstacle that no scan matches is kept this long (s, by the scans' stamps;
    /// default 0.5; 0: dropped at once).
    pub hold_s: f64,
}

impl Default for TrackParams {
    fn default() -> Self {
        TrackParams {
            match_distance: 0.3,
            smoothing: 0.3,
            hold_s: 0.5,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Track<T> {
    value: T,
    seen_at: f64,
}

/// The tracked circles and walls.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ObstacleTracker {
    circles: Vec<Track<Circle>>,
    walls: Vec<Track<Segment>>,
    last_at: Option<f64>,
}

impl ObstacleTracker {
    /// Folds in the obstacles `seen` at time `at` (s); returns every tracked obstacle, circles
    /// then walls. Time running backwards (a simulator reset, a replay) starts afresh.
    pub fn update(&mut self, seen: &Obstacles, at: f64, p: &TrackParams) -> Obstacles {
        if self.last_at.is_some_and(|t| at < t) {
            *self = ObstacleTracker::default();
        }
        self.last_at = Some(at);
        let a = p.smoothing.clamp(f64::MIN_POSITIVE, 1.0);
        fold(
            &mut self.circles,
            &seen.circles,
            at,
            p,
            circle_distance,
            |t, n| blend_circle(t, n, a),
        );
        fold(
            &mut self.walls,
            &seen.segments,
            at,
            p,
            wall_distance,
            |t, n| blend_wall(t, n, a, p.match_distance),
        );
        Obstacles {
            circles: self.circles.iter().map(|t| t.value).collect(),
            segments: self.walls.iter().map(|t| t.value).collect(),
        }
    }
}

/// Matches `seen` to `tracks` (nearest pairs first, each at most once, within
/// `match_distance` by `distance`), blends the matched, adds the new, drops the ones unseen
/// for longer than `hold_s`.
fn fold<T: Copy>(
    tracks: &mut Vec<Track<T>>,
    seen: &[T],
    at: f64,
    p: &TrackParams,
    distance: fn(&T, &T) -> f64,
    blend: impl Fn(&T, &T) -> T,
) {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, t) in tracks.iter().enumerate() {
        for (j, n) in seen.iter().enumerate() {
            let d = distance(&t.value, n);
            if d < p.match_distance {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (mut track_used, mut seen_used) = (vec![false; tracks.len()], vec![false; seen.len()]);
    for (_, i, j) in pairs {
        if !track_used[i] && !seen_used[j] {
            (track_used[i], seen_used[j]) = (true, true);
            tracks[i].value = blend(&tracks[i].value, &seen[j]);
            tracks[i].seen_at = at;
        }
    }
    tracks.retain(|t| at - t.seen_at <= p.hold_s);
    let new = seen.iter().zip(&seen_used).filter(|(_, used)| !**used);
    tracks.extend(new.map(|(n, _)| Track {
        value: *n,
        seen_at: at,
    }));
}

fn circle_distance(t: &Circle, n: &Circle) -> f64 {
    (t.center - n.center).norm()
}

fn blend_circle(t: &Circle, n: &Circle, a: f64) -> Circle {
    let c = t.center + (n.center - t.center) * a;
    Circle::new(c.x, c.y, t.radius + (n.radius - t.radius) * a)
}

/// `n` with its ends in the order of `t`'s.
fn aligned(t: &Segment, n: &Segment) -> Segment {
    if (n.b - n.a).dot(&(t.b - t.a)) < 0.0 {
        Segment {
            a: n.b,
            b: n.a,
            ..*n
        }
    } else {
        *n
    }
}

/// How far `n`'s ends lie from `t`'s line (infinite when their extents along it do not
/// overlap, or `t` has no direction).
fn wall_distance(t: &Segment, n: &Segment) -> f64 {
    let Some((dir, normal, len)) = frame(t) else {
        return f64::INFINITY;
    };
    let (sa, sb) = ((n.a - t.a).dot(&dir), (n.b - t.a).dot(&dir));
    if sa.max(sb) < 0.0 || sa.min(sb) > len {
        return f64::INFINITY;
    }
    let off = |q: Point| (q - t.a).dot(&normal).abs();
    off(n.a).max(off(n.b))
}

/// A segment's unit direction, unit normal and length; None for a point.
fn frame(s: &Segment) -> Option<(Point, Point, f64)> {
    let len = (s.b - s.a).norm();
    (len > 1e-12).then(|| {
        let dir = (s.b - s.a) / len;
        (dir, Point::new(-dir.y, dir.x), len)
    })
}

/// `t` moved towards `n` by `a`, end by end in `t`'s own frame: across the line always;
/// along it only for an end within `near` of `t`'s (farther, more or less of the wall is
/// in view now: the new extent is taken).
fn blend_wall(t: &Segment, n: &Segment, a: f64, near: f64) -> Segment {
    let Some((dir, normal, len)) = frame(t) else {
        return *n;
    };
    let n = aligned(t, n);
    let end = |q: Point, s_t: f64| {
        let (s, off) = ((q - t.a).dot(&dir), (q - t.a).dot(&normal));
        let s = if (s - s_t).abs() < near {
            s_t + (s - s_t) * a
        } else {
            s
        };
        t.a + dir * s + normal * (off * a)
    };
    Segment {
        a: end(n.a, 0.0),
        b: end(n.b, len),
        radius: t.radius + (n.radius - t.radius) * a,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::scan_obstacles::{Scan, ScanParams, detect};
    use crate::world::geometry::Room;
    use crate::world::laser::{LaserParams, cast};
    use crate::world::scene::Scene;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn a_circle_is_smoothed_held_for_a_while_and_a_far_one_is_new() {
        let tp = TrackParams::default();
        let mut tr = ObstacleTracker::default();
        let seen = |c: Vec<Circle>| Obstacles {
            circles: c,
            segments: vec![],
        };
        let first = tr.update(&seen(vec![Circle::new(1.0, 0.0, 0.5)]), 0.0, &tp);
        assert_eq!(first.circles, vec![Circle::new(1.0, 0.0, 0.5)]);
        // 0.1 farther: moved by 0.3 of it; a circle 1 m away is another obstacle.
        let out = tr.update(
            &seen(vec![Circle::new(3.0, 0.0, 0.2), Circle::new(1.1, 0.0, 0.6)]),
            0.1,
            &tp,
        );
        assert_eq!(out.circles.len(), 2);
        assert!((out.circles[0].center.x - 1.03).abs() < 1e-12);
        assert!((out.circles[0].radius - 0.53).abs() < 1e-12);
        assert_eq!(out.circles[1], Circle::new(3.0, 0.0, 0.2));
        // Unseen: held for hold_s, then gone.
        assert_eq!(tr.update(&seen(vec![]), 0.5, &tp).circles.len(), 2);
        assert_eq!(tr.update(&seen(vec![]), 0.7, &tp).circles.len(), 0);
        // Time backwards starts afresh.
        tr.update(&seen(vec![Circle::new(1.0, 0.0, 0.5)]), 5.0, &tp);
        let out = tr.update(&seen(vec![Circle::new(1.2, 0.0, 0.5)]), 1.0, &tp);
        assert_eq!(out.circles, vec![Circle::new(1.2, 0.0, 0.5)]);
    }

    #[test]
    fn a_wall_is_smoothed_across_and_takes_a_longer_extent_as_seen() {
        let tp = TrackParams::default();
        let mut tr = ObstacleTracker::default();
        let seen = |s: Segment| Obstacles {
            circles: vec![],
            segments: vec![s],
        };
        tr.update(&seen(Segment::new(p(2.0, 0.0), p(2.0, 2.0))), 0.0, &tp);
        // Seen reversed, 0.1 farther, its far end 1 m longer.
        let out = tr.update(&seen(Segment::new(p(2.1, 3.0), p(2.1, 0.0))), 0.1, &tp);
        let w = out.segments[0];
        assert!((w.a - p(2.03, 0.0)).norm() < 1e-12, "{w:?}");
        assert!((w.b - p(2.03, 3.0)).norm() < 1e-12, "{w:?}");
        // A wall across it is another one.
        let out = tr.update(&seen(Segment::new(p(0.0, 1.0), p(4.0, 1.0))), 0.2, &tp);
        assert_eq!(out.segments.len(), 2);
    }

    /// The perceived obstacles (world frame) of a noisy scan from `at` heading `yaw`.
    fn perceive(scene: Scene, at: Point, yaw: f64, rng: &mut crate::rng::Rng) -> Obstacles {
        let lp = LaserParams {
            noise_sd: 0.01,
            ..LaserParams::default()
        };
        let room = Room {
            x0: -20.0,
            y0: -20.0,
            x1: 20.0,
            y1: 20.0,
        };
        let ranges = cast(at, yaw, scene, &room, &lp, rng);
        let scan = Scan {
            angle_min: lp.angle_min(),
            angle_increment: lp.angle_increment(),
            range_min: lp.range_min,
            range_max: lp.range_max,
            ranges: &ranges,
        };
        let d = detect(&scan, &ScanParams::default());
        let (s, c) = yaw.sin_cos();
        let to_world = |q: Point| at + Point::new(c * q.x - s * q.y, s * q.x + c * q.y);
        Obstacles {
            circles: (d.circles.iter())
                .map(|k| {
                    let w = to_world(k.center);
                    Circle::new(w.x, w.y, k.radius)
                })
                .collect(),
            segments: (d.walls.iter())
                .map(|w| Segment {
                    a: to_world(w.a),
                    b: to_world(w.b),
                    radius: w.radius,
                })
                .collect(),
        }
    }

    /// Mean and largest move, from one scan to the next, of the perceived circle nearest to
    /// each true one and of the robot's distance to the nearest perceived wall.
    fn jitter(frames: &[Obstacles], truth: &[Circle], robot: Point) -> (f64, f64, f64) {
        let nearest = |o: &Obstacles, c: &Circle| {
            (o.circles.iter())
                .min_by(|x, y| circle_distance(x, c).total_cmp(&circle_distance(y, c)))
                .map(|k| k.center)
        };
        let wall = |o: &Obstacles| {
            (o.segments.iter())
                .map(|s| s.edge_distance(robot))
                .fold(f64::INFINITY, f64::min)
        };
        let (mut moves, mut wall_moves) = (Vec::new(), Vec::new());
        for w in frames.windows(2) {
            for c in truth {
                if let (Some(x), Some(y)) = (nearest(&w[0], c), nearest(&w[1], c)) {
                    moves.push((x - y).norm());
                }
            }
            wall_moves.push((wall(&w[0]) - wall(&w[1])).abs());
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let max = moves.iter().copied().fold(0.0, f64::max);
        (mean(&moves), max, mean(&wall_moves))
    }

    #[test]
    fn tracked_obstacles_move_less_than_a_turning_robots_raw_scan_circles() {
        // Two posts and a 4 m wall around a robot turning in place at 1.5 rad/s, scans at
        // 20 Hz with 1 cm range noise (issue 22's IR-SIM setup).
        let truth = [Circle::new(2.0, 1.0, 0.3), Circle::new(-1.5, 2.0, 0.5)];
        let walls = [Segment::new(p(3.0, -2.0), p(3.0, 2.0))];
        let scene = Scene::new(&truth, &walls);
        let robot = p(0.0, 0.0);
        let mut rng = crate::rng::seeded(7);
        let tp = TrackParams::default();
        let mut tracker = ObstacleTracker::default();
        let (mut raw, mut tracked) = (Vec::new(), Vec::new());
        for i in 0..60 {
            let o = perceive(scene, robot, 0.075 * i as f64, &mut rng);
            tracked.push(tracker.update(&o, 0.05 * i as f64, &tp));
            raw.push(o);
        }
        let (raw_mean, raw_max, raw_wall) = jitter(&raw, &truth, robot);
        let (t_mean, t_max, t_wall) = jitter(&tracked[10..], &truth, robot);
        println!(
            "scan to scan: circle centres raw mean {raw_mean:.4} m max {raw_max:.4} m, tracked \
             mean {t_mean:.4} m max {t_max:.4} m; distance to the wall raw {raw_wall:.4} m, \
             tracked {t_wall:.4} m"
        );
        assert!(
            raw_mean > 0.0 && raw_wall > 0.0,
            "noise moves the raw obstacles"
        );
        assert!(t_mean < 0.5 * raw_mean, "{t_mean} vs {raw_mean}");
        assert!(t_max < raw_max, "{t_max} vs {raw_max}");
        assert!(t_wall < 0.5 * raw_wall, "{t_wall} vs {raw_wall}");
        // Each true obstacle stays one tracked obstacle (no duplicates from unmatched scans).
        let last = tracked.last().expect("frames");
        assert_eq!(last.circles.len(), 2, "{:?}", last.circles);
        assert_eq!(last.segments.len(), 1, "{:?}", last.segments);
    }
}
