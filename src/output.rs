//! Output post-processing (§3.2, eqs. 3–4, read as SPEC.md D5): from the step generator's
//! outputs (Δx along the SPV, Δy to its left) to the robot's displacement in the room.

use crate::config::SignalConstants;
use crate::geometry::{Point, spv_frame_and_distance};

/// The robot's displacement for outputs `y = (Δx, Δy)` ∈ [−1, 1]², at `robot` heading for `goal`.
///
/// Direction: atan2(Δy, Δx) from the SPV. Length: `min(1, ‖y‖)·radius` (eq. 3), with
/// radius = min(perception_range, d) (eq. 4), raised to step_ε when shorter. A zero output
/// steps step_ε along the SPV; at the goal itself the SPV is taken as +x.
pub fn displacement(y: [f64; 2], robot: Point, goal: Point, k: &SignalConstants) -> Point {
    let (e1, e2, d) = spv_frame_and_distance(robot, goal);
    let norm = (y[0] * y[0] + y[1] * y[1]).sqrt();
    // norm.min(1.0) and perception_range.min(d) by comparison, the same numbers: a NaN norm
    // gives 1 either way and 1 is no zero; d is a norm (never −0, so no ±0 pair with a range
    // > 0), a NaN d gives the range either way, and equal operands are identical. A range
    // that is not > 0 (NaN or a zero: not a valid constant) takes f64::min.
    let length = if norm < 1.0 { norm } else { 1.0 };
    let pr = k.perception_range;
    let radius = if pr > 0.0 {
        if d < pr { d } else { pr }
    } else {
        pr.min(d)
    }; // eq. 4
    let actual = if length * radius > k.step_epsilon {
        length * radius
    } else {
        k.step_epsilon
    }; // eq. 3
    let dir = if norm > 0.0 {
        (e1 * y[0] + e2 * y[1]) / norm
    } else {
        e1
    };
    dir * actual
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Constants;

    fn k() -> SignalConstants {
        Constants::paper().signals
    }

    #[test]
    fn full_output_along_spv_steps_the_perception_range() {
        let d = displacement([1.0, 0.0], Point::new(0.0, 0.0), Point::new(0.0, 5.0), &k());
        assert!((d - Point::new(0.0, 2.0)).norm() < 1e-15);
    }

    #[test]
    fn length_is_capped_at_one_and_radius_shrinks_near_goal() {
        // ‖y‖ = √2 > 1 → length 1; d = 1 < perception range → radius 1; direction 45° left.
        let d = displacement([1.0, 1.0], Point::new(0.0, 0.0), Point::new(1.0, 0.0), &k());
        let h = 0.5f64.sqrt();
        assert!((d - Point::new(h, h)).norm() < 1e-15);
    }

    #[test]
    fn short_or_zero_output_steps_step_epsilon() {
        let d = displacement(
            [0.001, 0.0],
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            &k(),
        );
        assert!((d - Point::new(0.01, 0.0)).norm() < 1e-15);
        let d = displacement(
            [0.0, 0.0],
            Point::new(0.0, 0.0),
            Point::new(0.0, -3.0),
            &k(),
        );
        assert!((d - Point::new(0.0, -0.01)).norm() < 1e-15);
    }

    #[test]
    fn negative_dy_turns_right_of_the_spv() {
        // SPV along +y; Δy < 0 is to its right, i.e. +x.
        let d = displacement(
            [0.0, -0.5],
            Point::new(0.0, 0.0),
            Point::new(0.0, 5.0),
            &k(),
        );
        assert!((d - Point::new(1.0, 0.0)).norm() < 1e-15);
    }
}
