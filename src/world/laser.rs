//! A simulated planar laser: beams from a pose, each the distance to the first circle,
//! segment (wall) or room wall it meets (ray–circle and ray–capsule intersection), with optional Gaussian
//! noise from a seeded generator; no return within range is +inf (REP-117).

use crate::rng::Rng;
use crate::world::geometry::{Circle, Point, Room};
use crate::world::scene::Scene;
use rand_distr::{Distribution, Normal};

/// The laser's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaserParams {
    /// Beams over a full turn, the first pointing backwards (-π) (default 720: 0.5°).
    pub beams: usize,
    /// Nearest measurable range (m, default 0.05).
    pub range_min: f64,
    /// Farthest measurable range (m, default 12: the paper's room diagonal is 14.1).
    pub range_max: f64,
    /// Standard deviation of the range noise (m, default 0: exact).
    pub noise_sd: f64,
}

impl Default for LaserParams {
    fn default() -> Self {
        LaserParams {
            beams: 720,
            range_min: 0.05,
            range_max: 12.0,
            noise_sd: 0.0,
        }
    }
}

impl LaserParams {
    pub fn angle_min(&self) -> f64 {
        -std::f64::consts::PI
    }

    pub fn angle_increment(&self) -> f64 {
        std::f64::consts::TAU / self.beams.max(1) as f64
    }
}

/// Distance along the unit ray `o + t·d` to circle `c`, if it meets it ahead.
fn ray_circle(o: Point, d: Point, c: &Circle) -> Option<f64> {
    let oc = o - c.center;
    let b = oc.dot(&d);
    let disc = b * b - (oc.norm_squared() - c.radius * c.radius);
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    [-b - s, -b + s].into_iter().find(|&t| t > 0.0)
}

/// Distance along the unit ray to the room's walls from inside (the nearest wall ahead).
fn ray_room(o: Point, d: Point, r: &Room) -> Option<f64> {
    let mut best = f64::INFINITY;
    for (dc, oc, lo, hi) in [(d.x, o.x, r.x0, r.x1), (d.y, o.y, r.y0, r.y1)] {
        if dc != 0.0 {
            for wall in [lo, hi] {
                let t = (wall - oc) / dc;
                if t > 0.0 {
                    best = best.min(t);
                }
            }
        }
    }
    best.is_finite().then_some(best)
}

/// The ranges (m) seen from `origin` facing `heading` (rad); `rng` only with noise.
pub fn cast<'a>(
    origin: Point,
    heading: f64,
    obstacles: impl Into<Scene<'a>>,
    room: &Room,
    p: &LaserParams,
    rng: &mut Rng,
) -> Vec<f32> {
    let obstacles = obstacles.into();
    let noise = Normal::new(0.0, p.noise_sd.max(0.0)).ok();
    (0..p.beams)
        .map(|i| {
            let a = heading + p.angle_min() + i as f64 * p.angle_increment();
            let d = Point::new(a.cos(), a.sin());
            let far = origin + d * p.range_max;
            let walls = (obstacles.segments.iter())
                .filter_map(|s| s.entry(origin, far, s.radius).map(|t| t * p.range_max));
            let hit = (obstacles.circles.iter())
                .filter_map(|c| ray_circle(origin, d, c))
                .chain(ray_room(origin, d, room))
                .chain(walls)
                .fold(f64::INFINITY, f64::min);
            let r = match &noise {
                Some(n) if p.noise_sd > 0.0 && hit.is_finite() => hit + n.sample(rng),
                _ => hit,
            };
            if r.is_finite() && r >= p.range_min && r < p.range_max {
                r as f32
            } else {
                f32::INFINITY
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng;
    use std::f64::consts::PI;

    #[test]
    fn beams_hit_the_nearest_circle_or_wall_by_hand() {
        let p = LaserParams {
            beams: 4,
            ..Default::default()
        };
        // From (2, 5) facing +x: beams at -π (west), -π/2 (south), 0 (east), π/2 (north).
        let c = Circle::new(5.0, 5.0, 1.0);
        let r = cast(
            Point::new(2.0, 5.0),
            0.0,
            &[c],
            &Room::PAPER,
            &p,
            &mut rng::seeded(0),
        );
        assert_eq!(r, vec![2.0, 5.0, 2.0, 5.0]);
        // Facing north: south, east, north, west.
        let r = cast(
            Point::new(2.0, 5.0),
            PI / 2.0,
            &[c],
            &Room::PAPER,
            &p,
            &mut rng::seeded(0),
        );
        assert!(
            (r[0] - 5.0).abs() < 1e-5 && (r[1] - 2.0).abs() < 1e-5,
            "{r:?}"
        );
        assert!(
            (r[2] - 5.0).abs() < 1e-5 && (r[3] - 2.0).abs() < 1e-5,
            "{r:?}"
        );
    }

    #[test]
    fn out_of_range_is_infinite_and_noise_is_seeded() {
        let p = LaserParams {
            beams: 8,
            range_max: 3.0,
            ..Default::default()
        };
        let r = cast(
            Point::new(5.0, 5.0),
            0.0,
            &[],
            &Room::PAPER,
            &p,
            &mut rng::seeded(0),
        );
        assert!(r.iter().all(|x| x.is_infinite()));
        let noisy = LaserParams {
            noise_sd: 0.01,
            range_max: 20.0,
            ..p
        };
        let a = cast(
            Point::new(5.0, 5.0),
            0.0,
            &[],
            &Room::PAPER,
            &noisy,
            &mut rng::seeded(3),
        );
        let b = cast(
            Point::new(5.0, 5.0),
            0.0,
            &[],
            &Room::PAPER,
            &noisy,
            &mut rng::seeded(3),
        );
        assert_eq!(a, b);
        assert!((a[4] - 5.0).abs() < 0.05 && a[4] != 5.0, "{a:?}");
    }

    #[test]
    fn boxes_and_polygons_of_a_workspace_file_are_seen_by_their_faces() {
        let ws = crate::world::workspace::Workspace::from_yaml_str(
            "room: [0, 0, 10, 10]\ngoal: [9, 9]\n\
             boxes:\n  - {center: [5, 2], size: [2, 1]}\n  - {center: [2, 8], size: [1, 1], yaw_deg: 45}\n\
             polygons:\n  - [[7, 4], [9, 4], [8, 6]]\n",
            "test",
        )
        .expect("valid");
        let p = LaserParams {
            beams: 4,
            ..Default::default()
        };
        // From (5, 5) facing +x: west (room wall), south (the box's top face at y = 2.5),
        // east (the polygon's left edge from (7, 4) to (8, 6) at y = 5: x = 7.5), north.
        let r = cast(
            Point::new(5.0, 5.0),
            0.0,
            ws.scene(),
            &ws.room,
            &p,
            &mut rng::seeded(0),
        );
        assert_eq!(r, vec![5.0, 2.5, 2.5, 5.0]);
        // The turned box's corner points at (2, 8 − √2/2) from below.
        let r = cast(
            Point::new(2.0, 5.0),
            0.0,
            ws.scene(),
            &ws.room,
            &p,
            &mut rng::seeded(0),
        );
        let corner = 3.0 - std::f64::consts::FRAC_1_SQRT_2;
        assert!((f64::from(r[3]) - corner).abs() < 1e-5, "{r:?}");
    }
}
