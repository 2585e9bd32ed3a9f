//! Motion that follows the commands (issue 22): the velocity that tracks one path-finder
//! step within the base's velocity and acceleration limits. Pure (no ROS types): the node
//! turns it into `cmd_vel`.
//!
//! - Differential drive: α is the heading error to the step's target. ω = α / τ
//!   (τ = [`Tracking::heading_time_constant`], not the control period: the error decays
//!   over τ instead of being asked to vanish in one period), capped at `max_angular_speed`.
//!   v = the step's speed capped at `max_speed` first, then scaled by [`heading_scale`]:
//!   1 facing the target, falling with cos α, 0 from [`Tracking::rotate_in_place_angle`]
//!   on (the robot turns in place first). Capping after the scale (the old law) let the
//!   model's 2–12 m/s steps drive at full speed up to ~80° off.
//! - Holonomic: the step's velocity, capped at `max_speed`.
//! - Then [`accelerate`]: the change from the current velocity (the odometry's measured
//!   twist when fresh, as Nav2's velocity smoother's closed-loop feedback; else the last
//!   command) is limited to `max_accel` (speeding up), `max_decel` (slowing down) and
//!   `max_angular_accel` over one control period.

use crate::world::geometry::Point;
use crate::world::simulated_world::Velocity;

/// Why motion parameters are refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MotionError {
    #[error("{name} must be > 0 (infinity: unlimited), got {value}")]
    NotPositive { name: &'static str, value: f64 },
    #[error("rotate_in_place_angle must be in (0, pi], got {0}")]
    Angle(f64),
}

/// The base's limits. Accelerations of `f64::INFINITY` are unlimited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// m/s; default 0.5 (the node's `max_speed`).
    pub max_speed: f64,
    /// rad/s; default 1.5 (the node's `max_angular_speed`).
    pub max_angular_speed: f64,
    /// m/s² while speeding up; default unlimited.
    pub max_accel: f64,
    /// m/s² while slowing down (a magnitude); default unlimited.
    pub max_decel: f64,
    /// rad/s², either way; default unlimited.
    pub max_angular_accel: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_speed: 0.5,
            max_angular_speed: 1.5,
            max_accel: f64::INFINITY,
            max_decel: f64::INFINITY,
            max_angular_accel: f64::INFINITY,
        }
    }
}

impl Limits {
    /// Every limit > 0 (NaN refused).
    pub fn validate(&self) -> Result<(), MotionError> {
        let all = [
            ("max_speed", self.max_speed),
            ("max_angular_speed", self.max_angular_speed),
            ("max_accel", self.max_accel),
            ("max_decel", self.max_decel),
            ("max_angular_accel", self.max_angular_accel),
        ];
        match all.into_iter().find(|(_, v)| v.is_nan() || *v <= 0.0) {
            Some((name, value)) => Err(MotionError::NotPositive { name, value }),
            None => Ok(()),
        }
    }
}

/// How differential drive steers towards a step's target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tracking {
    /// τ (s): ω = α / τ before the cap; default 0.25 (at 1.5 rad/s the cap binds above
    /// 0.375 rad, 21°).
    pub heading_time_constant: f64,
    /// α₀ (rad): no forward speed at or beyond this heading error; default 0.785 (≈ π/4,
    /// the default of Nav2's `rotate_to_heading_min_angle`).
    pub rotate_in_place_angle: f64,
}

impl Default for Tracking {
    fn default() -> Self {
        Tracking {
            heading_time_constant: 0.25,
            rotate_in_place_angle: 0.785,
        }
    }
}

impl Tracking {
    /// τ > 0 and finite, α₀ in (0, π].
    pub fn validate(&self) -> Result<(), MotionError> {
        let tau = self.heading_time_constant;
        if tau.is_nan() || tau <= 0.0 || tau.is_infinite() {
            return Err(MotionError::NotPositive {
                name: "heading_time_constant",
                value: tau,
            });
        }
        let a = self.rotate_in_place_angle;
        if a.is_nan() || a <= 0.0 || a > std::f64::consts::PI {
            return Err(MotionError::Angle(a));
        }
        Ok(())
    }
}

/// Angle in (-π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

/// The share of the capped speed kept at heading error `alpha`:
/// (cos α − cos α₀) / (1 − cos α₀), clamped to [0, 1]. It is 1 at α = 0, 0 from α₀ on,
/// and continuous (no jump at α₀ to make the robot bang between driving and turning).
/// With α₀ = π/2 it is cos α.
pub fn heading_scale(alpha: f64, rotate_in_place_angle: f64) -> f64 {
    let c0 = rotate_in_place_angle.cos();
    ((alpha.cos() - c0) / (1.0 - c0)).clamp(0.0, 1.0)
}

/// The differential-drive velocity (robot frame) that tracks `step` (m, world frame) from
/// a robot heading `yaw`, for a step meant to take `period` s; before acceleration limits.
pub fn differential(
    step: Point,
    yaw: f64,
    period: f64,
    limits: &Limits,
    tracking: &Tracking,
) -> Velocity {
    if step.norm() == 0.0 {
        return Velocity::default();
    }
    let alpha = wrap_angle(step.y.atan2(step.x) - yaw);
    let w = limits.max_angular_speed;
    let speed = (step.norm() / period).min(limits.max_speed);
    Velocity {
        vx: speed * heading_scale(alpha, tracking.rotate_in_place_angle),
        vy: 0.0,
        wz: (alpha / tracking.heading_time_constant).clamp(-w, w),
    }
}

/// The holonomic velocity (robot frame) that makes `step` (m, world frame) in `period` s,
/// capped at `max_speed`, from a robot heading `yaw`; before acceleration limits.
pub fn holonomic(step: Point, yaw: f64, period: f64, limits: &Limits) -> Velocity {
    let mut v = step / period;
    let speed = v.norm();
    if speed > limits.max_speed {
        v *= limits.max_speed / speed;
    }
    let (s, c) = yaw.sin_cos();
    Velocity {
        vx: c * v.x + s * v.y,
        vy: -s * v.x + c * v.y,
        wz: 0.0,
    }
}

/// Turning in place by `yaw_error` (rad, wanted heading − heading, wrapped): no linear
/// speed, ω = `yaw_error` / τ capped at `max_angular_speed`, as [`differential`] steers;
/// before acceleration limits. Used for a goal's final heading, which Nav2's goal checkers
/// require and its controllers reach by rotating in place.
pub fn turn_in_place(yaw_error: f64, limits: &Limits, tracking: &Tracking) -> Velocity {
    let w = limits.max_angular_speed;
    Velocity {
        vx: 0.0,
        vy: 0.0,
        wz: (yaw_error / tracking.heading_time_constant).clamp(-w, w),
    }
}

/// `target` reached from `current` within the acceleration limits over `dt` s, then within
/// the velocity caps (a measured speed above a cap is not kept). The linear part changes
/// as one vector: by at most `max_accel` · dt when the target is faster than the current
/// velocity (and not against it), else by at most `max_decel` · dt. The angular part by at
/// most `max_angular_accel` · dt.
pub fn accelerate(current: Velocity, target: Velocity, dt: f64, limits: &Limits) -> Velocity {
    let (cur, tgt) = (
        Point::new(current.vx, current.vy),
        Point::new(target.vx, target.vy),
    );
    let speeding_up = tgt.norm() > cur.norm() && cur.dot(&tgt) >= 0.0;
    let rate = if speeding_up {
        limits.max_accel
    } else {
        limits.max_decel
    };
    let change = tgt - cur;
    let reached = if change.norm() > rate * dt {
        cur + change * (rate * dt / change.norm())
    } else {
        tgt // exactly, not cur + (tgt - cur)
    };
    let v = clamp_norm(reached, limits.max_speed);
    let dw = limits.max_angular_accel * dt;
    let wz = if (target.wz - current.wz).abs() > dw {
        current.wz + dw.copysign(target.wz - current.wz)
    } else {
        target.wz
    };
    let w = limits.max_angular_speed;
    Velocity {
        vx: v.x,
        vy: v.y,
        wz: wz.clamp(-w, w),
    }
}

/// `v` shortened to at most `max`.
fn clamp_norm(v: Point, max: f64) -> Point {
    let n = v.norm();
    if n > max { v * (max / n) } else { v }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    const PERIOD: f64 = 0.05;

    fn step_at(angle: f64, length: f64) -> Point {
        Point::new(angle.cos(), angle.sin()) * length
    }

    fn limits() -> Limits {
        Limits::default()
    }

    #[test]
    fn turning_in_place_has_no_linear_speed_and_a_capped_omega() {
        let t = Tracking::default();
        let v = turn_in_place(0.1, &limits(), &t);
        assert_eq!((v.vx, v.vy), (0.0, 0.0));
        assert!((v.wz - 0.4).abs() < 1e-12, "{v:?}");
        assert_eq!(turn_in_place(-PI, &limits(), &t).wz, -1.5);
    }

    #[test]
    fn omega_is_proportional_to_a_small_heading_error_and_capped_for_a_large_one() {
        let t = Tracking::default();
        // 0.1 rad off: ω = 0.1 / 0.25 = 0.4 rad/s (the old law: 0.1 / 0.05 = 2, capped 1.5).
        let v = differential(step_at(0.1, 0.5), 0.0, PERIOD, &limits(), &t);
        assert!((v.wz - 0.4).abs() < 1e-12, "{v:?}");
        let v = differential(step_at(-0.05, 0.5), 0.0, PERIOD, &limits(), &t);
        assert!((v.wz + 0.2).abs() < 1e-12, "{v:?}");
        // 2 rad off: capped at max_angular_speed, turning the short way.
        let v = differential(step_at(2.0, 0.5), 0.0, PERIOD, &limits(), &t);
        assert_eq!(v.wz, 1.5);
        let v = differential(step_at(0.5, 0.5), 0.5 + PI + 0.3, PERIOD, &limits(), &t);
        assert_eq!(v.wz, 1.5, "-(π + 0.3) wraps to π - 0.3");
        let v = differential(step_at(0.5, 0.5), 0.5 + PI - 0.3, PERIOD, &limits(), &t);
        assert_eq!(v.wz, -1.5, "-(π - 0.3) stays");
        // The gain is τ, not the period: the same error gives the same ω at any rate.
        let a = differential(step_at(0.1, 0.02), 0.0, 0.01, &limits(), &t);
        assert!((a.wz - 0.4).abs() < 1e-12, "{a:?}");
    }

    #[test]
    fn the_speed_is_capped_first_then_scaled_by_the_heading_error() {
        let t = Tracking::default();
        // A model step of 0.5 m in 0.05 s asks 10 m/s. 30° off: 0.5 m/s × scale(30°).
        let a = 30f64.to_radians();
        let v = differential(step_at(a, 0.5), 0.0, PERIOD, &limits(), &t);
        let c0 = t.rotate_in_place_angle.cos();
        let scale = (a.cos() - c0) / (1.0 - c0);
        assert!((v.vx - 0.5 * scale).abs() < 1e-12, "{v:?}");
        assert!(v.vx < 0.3, "cap then scale: {v:?}");
        // Scaling first (the old law) gave min(10 × cos 30°, 0.5) = 0.5.
        assert!((10.0 * a.cos()).min(0.5) == 0.5);
        // 80° off: no forward speed at all (the old law drove at 0.5 m/s).
        let v = differential(step_at(80f64.to_radians(), 0.5), 0.0, PERIOD, &limits(), &t);
        assert_eq!(v.vx, 0.0);
        // A short step is slower than the cap: its own speed, scaled.
        let v = differential(step_at(0.0, 0.01), 0.0, PERIOD, &limits(), &t);
        assert!((v.vx - 0.2).abs() < 1e-12, "{v:?}");
        assert_eq!(
            differential(Point::zeros(), 0.3, PERIOD, &limits(), &t),
            Velocity::default()
        );
    }

    #[test]
    fn the_heading_scale_is_continuous_and_zero_beyond_the_stated_angle() {
        assert_eq!(heading_scale(0.0, FRAC_PI_4), 1.0);
        assert_eq!(heading_scale(FRAC_PI_4, FRAC_PI_4), 0.0);
        assert_eq!(heading_scale(-1.0, FRAC_PI_4), 0.0);
        assert!((heading_scale(FRAC_PI_4 - 1e-6, FRAC_PI_4)).abs() < 1e-5);
        assert!((heading_scale(0.7, FRAC_PI_2) - 0.7f64.cos()).abs() < 1e-12);
        let a = 0.4f64;
        assert!(heading_scale(a, FRAC_PI_4) < heading_scale(a / 2.0, FRAC_PI_4));
    }

    #[test]
    fn holonomic_is_the_step_velocity_capped_in_the_robot_frame() {
        let v = holonomic(Point::new(0.01, 0.0), FRAC_PI_2, PERIOD, &limits());
        assert!(v.vx.abs() < 1e-12 && (v.vy + 0.2).abs() < 1e-12, "{v:?}");
        let v = holonomic(Point::new(3.0, 4.0), 0.0, PERIOD, &limits());
        assert!(
            (v.vx - 0.3).abs() < 1e-12 && (v.vy - 0.4).abs() < 1e-12,
            "{v:?}"
        );
    }

    #[test]
    fn each_acceleration_limit_binds_on_its_own() {
        let l = Limits {
            max_accel: 1.0,
            max_decel: 2.0,
            max_angular_accel: 3.0,
            ..Limits::default()
        };
        let v = |vx, vy, wz| Velocity { vx, vy, wz };
        // Speeding up from 0.2 to 0.5 m/s: +1 m/s² × 0.05 s.
        let out = accelerate(v(0.2, 0.0, 0.0), v(0.5, 0.0, 0.0), PERIOD, &l);
        assert!((out.vx - 0.25).abs() < 1e-12, "{out:?}");
        // Slowing down from 0.5 to 0: −2 m/s² × 0.05 s.
        let out = accelerate(v(0.5, 0.0, 0.0), v(0.0, 0.0, 0.0), PERIOD, &l);
        assert!((out.vx - 0.4).abs() < 1e-12, "{out:?}");
        // Reversing counts as slowing down.
        let out = accelerate(v(0.3, 0.0, 0.0), v(-0.4, 0.0, 0.0), PERIOD, &l);
        assert!((out.vx - 0.2).abs() < 1e-12, "{out:?}");
        // Angular: 3 rad/s² × 0.05 s either way.
        let out = accelerate(v(0.0, 0.0, 1.0), v(0.0, 0.0, -1.5), PERIOD, &l);
        assert!((out.wz - 0.85).abs() < 1e-12, "{out:?}");
        let out = accelerate(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.5), PERIOD, &l);
        assert!((out.wz - 0.15).abs() < 1e-12, "{out:?}");
        // Holonomic: the change is limited as a vector.
        let out = accelerate(v(0.0, 0.0, 0.0), v(0.3, 0.4, 0.0), PERIOD, &l);
        assert!((out.vx - 0.03).abs() < 1e-12 && (out.vy - 0.04).abs() < 1e-12);
        // Unlimited: the target itself; a measured speed above the cap is capped.
        let free = Limits::default();
        // (0.1 + (0.45 - 0.1) is 0.44999999999999996: the target is taken as it is.)
        let target = v(0.45, 0.0, 0.123456789);
        assert_eq!(accelerate(v(0.1, 0.0, 0.3), target, PERIOD, &free), target);
        let out = accelerate(v(0.9, 0.0, 2.0), v(0.9, 0.0, 2.0), PERIOD, &l);
        assert_eq!((out.vx, out.wz), (0.5, 1.5));
    }

    #[test]
    fn limits_and_tracking_are_validated() {
        assert_eq!(Limits::default().validate(), Ok(()));
        assert_eq!(Tracking::default().validate(), Ok(()));
        let l = Limits {
            max_decel: 0.0,
            ..Limits::default()
        };
        assert!(matches!(
            l.validate(),
            Err(MotionError::NotPositive {
                name: "max_decel",
                ..
            })
        ));
        let nan = Limits {
            max_accel: f64::NAN,
            ..Limits::default()
        };
        assert!(nan.validate().is_err());
        let t = Tracking {
            rotate_in_place_angle: 4.0,
            ..Tracking::default()
        };
        assert_eq!(t.validate(), Err(MotionError::Angle(4.0)));
        let t = Tracking {
            heading_time_constant: f64::INFINITY,
            ..Tracking::default()
        };
        assert!(t.validate().is_err());
    }
}
