//! The differential tracking law the node had before issue 22, kept to compare the new
//! law with (`reflex_nav::robot::motion`): ω = heading error / period, capped; v = |step| /
//! period · max(0, cos α), capped after the cos factor.

use reflex_nav::robot::motion::wrap_angle;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::Velocity;

/// The old law's command for `step` (m, world frame) from a robot heading `yaw`.
pub fn differential(step: Point, yaw: f64, period: f64, max_speed: f64, max_w: f64) -> Velocity {
    let alpha = wrap_angle(step.y.atan2(step.x) - yaw);
    let v = step.norm() / period * alpha.cos().max(0.0);
    Velocity {
        vx: v.min(max_speed),
        vy: 0.0,
        wz: (alpha / period).clamp(-max_w, max_w),
    }
}
