//! Output post-processing (§3.2, eqs. 3–4, read as SPEC.md D5): from the step generator's
//! outputs (Δx along the SPV, Δy to its left) to the robot's displacement in the room.

use crate::pathfinder::constants::SignalConstants;
use crate::world::geometry::{Point, spv_frame_and_distance};
use crate::world::scene::{ObstacleRef, Scene};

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

/// `disp`, shortened (same direction) to `signals.step_over_clearance` times the robot's
/// clearance (its distance to the nearest obstacle's edge, 0 inside one) when it is longer,
/// and no step at all when that bound is below eq. 3's step_ε, or with
/// `signals.slide_at_edge` the step slid along that edge ([`slid_at_edge`]); `disp` itself
/// when the constant is absent (the paper) or the step is within the bound. Each step then
/// keeps at least (1 − share) of the clearance, and the robot comes within step_ε / share
/// of an edge only to hold there or slide along it.
#[inline]
pub fn bounded_by_clearance<'a>(
    disp: Point,
    robot: Point,
    obstacles: impl Into<Scene<'a>>,
    k: &SignalConstants,
) -> Point {
    bound_step(disp, robot, obstacles, k).0
}

/// What [`bounded_by_clearance`] did to a step: for the node to say why a step is shorter
/// than eqs. 3–4 make it, or turned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepBound {
    /// Within the bound (or no bound): eqs. 3–4's step.
    Kept,
    /// Shortened along its direction.
    Shortened,
    /// Slid along an obstacle's edge (`signals.slide_at_edge`).
    Slid,
    /// No step: at an edge, with nothing left to slide.
    Held,
}

/// [`bounded_by_clearance`]'s step and what it did to `disp`.
pub fn bound_step<'a>(
    disp: Point,
    robot: Point,
    obstacles: impl Into<Scene<'a>>,
    k: &SignalConstants,
) -> (Point, StepBound) {
    let Some(share) = k.step_over_clearance else {
        return (disp, StepBound::Kept);
    };
    let obstacles = obstacles.into();
    let Some((nearest, edge)) = obstacles.nearest_edge(robot) else {
        return (disp, StepBound::Kept); // nothing perceived bounds the step
    };
    let bound = share * edge.max(0.0);
    let length = disp.norm();
    if length <= bound {
        (disp, StepBound::Kept)
    } else if bound >= k.step_epsilon {
        (disp * (bound / length), StepBound::Shortened)
    } else if k.slide_at_edge && edge > 0.0 {
        slid_at_edge(disp, robot, nearest, obstacles, share, k.step_epsilon)
    } else {
        // Nearer than step_ε / share: no step (the robot holds), so that a geometric
        // approach cannot end touching the edge through rounding.
        (Point::zeros(), StepBound::Held)
    }
}

/// What is left of a step that gives no more than this share of its length when slid: a
/// push straight at the centre, whose tangent is rounding noise.
const SLID_SHARE_MIN: f64 = 1e-6;

/// The step of a robot at the edge of obstacle `nearest` (outside it, within step_ε / share):
/// `disp` without its part towards that obstacle's centre (a segment's nearest point), so
/// that it runs along the edge or away (a straight line at right angles to the radius, or
/// leaving it, never comes nearer the circle or the capsule); then shortened to `share` times the clearance to the other obstacles, and
/// raised to step_ε when shorter (eq. 3's least step). No step when that bound is below
/// step_ε, or when the push was straight at the centre. With what that did to `disp`.
fn slid_at_edge(
    disp: Point,
    robot: Point,
    nearest: ObstacleRef,
    obstacles: Scene<'_>,
    share: f64,
    step_epsilon: f64,
) -> (Point, StepBound) {
    let Some(normal) = obstacles.outward(nearest, robot) else {
        return (Point::zeros(), StepBound::Held);
    };
    let towards = disp.dot(&normal);
    let slid = if towards < 0.0 {
        disp - normal * towards
    } else {
        disp
    };
    let others = others_clearance(robot, nearest, obstacles);
    let bound = share * others;
    let length = slid.norm();
    if !(bound >= step_epsilon && length > SLID_SHARE_MIN * disp.norm()) {
        return (Point::zeros(), StepBound::Held);
    }
    let step = slid * (length.clamp(step_epsilon, bound) / length);
    let what = if towards < 0.0 {
        StepBound::Slid
    } else if step == disp {
        StepBound::Kept // leaving the edge, within the other obstacles' bound
    } else {
        StepBound::Shortened
    };
    (step, what)
}

/// The robot's clearance from every obstacle but `nearest` (circles, then segments), at
/// least 0.
fn others_clearance(robot: Point, nearest: ObstacleRef, obstacles: Scene<'_>) -> f64 {
    let circles = (obstacles.circles.iter().enumerate())
        .filter(|&(i, _)| ObstacleRef::Circle(i) != nearest)
        .map(|(_, o)| o.edge_distance(robot));
    let segments = (obstacles.segments.iter().enumerate())
        .filter(|&(i, _)| ObstacleRef::Segment(i) != nearest)
        .map(|(_, s)| s.edge_distance(robot));
    circles
        .chain(segments)
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pathfinder::constants::Constants;
    use crate::world::geometry::Circle;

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

    #[test]
    fn a_step_longer_than_the_share_of_the_clearance_is_shortened_along_its_direction() {
        let mut k = k();
        let obstacles = [Circle::new(3.0, 0.0, 1.0), Circle::new(0.0, 9.0, 1.0)];
        let robot = Point::new(0.0, 0.0);
        let disp = Point::new(1.2, 0.9); // length 1.5; clearance 2 (the first obstacle)
        assert_eq!(bounded_by_clearance(disp, robot, &obstacles, &k), disp);
        k.step_over_clearance = Some(0.5); // bound 1
        let b = bounded_by_clearance(disp, robot, &obstacles, &k);
        assert!((b - Point::new(0.8, 0.6)).norm() < 1e-15, "{b:?}");
        k.step_over_clearance = Some(0.9); // bound 1.8: within it, unchanged
        assert_eq!(bounded_by_clearance(disp, robot, &obstacles, &k), disp);
        // A bound below step_ε (clearance 0.015, bound 0.0075): no step.
        k.step_over_clearance = Some(0.5);
        let near = Point::new(1.985, 0.0);
        assert_eq!(
            bounded_by_clearance(disp, near, &obstacles, &k),
            Point::zeros()
        );
        // Inside an obstacle the clearance is 0: the step is 0, not a step deeper in.
        let inside = Point::new(2.5, 0.0);
        assert_eq!(
            bounded_by_clearance(disp, inside, &obstacles, &k),
            Point::zeros()
        );
        // No obstacle: nothing bounds the step.
        assert_eq!(bounded_by_clearance(disp, robot, &[], &k), disp);
    }

    #[test]
    fn at_an_edge_the_slide_keeps_the_steps_part_along_it() {
        let mut k = k();
        k.step_over_clearance = Some(0.5); // holds within 0.02 of an edge
        let obstacles = [Circle::new(0.0, 0.0, 1.0), Circle::new(0.0, 3.0, 0.5)];
        let robot = Point::new(1.01, 0.0); // 0.01 from the first edge, 2.67 from the second's
        let disp = Point::new(-0.6, 0.8); // into the first obstacle, 53° from its radius
        assert_eq!(
            bounded_by_clearance(disp, robot, &obstacles, &k),
            Point::zeros()
        );
        k.slide_at_edge = true;
        // Its part along the radius (−0.6) taken away: 0.8 along the edge, within 0.5 × 2.67.
        let slid = bounded_by_clearance(disp, robot, &obstacles, &k);
        assert!((slid - Point::new(0.0, 0.8)).norm() < 1e-15, "{slid:?}");
        // A longer push is bounded by the other obstacle: 0.5 × its clearance.
        let far = (Point::new(1.01, 0.0) - Point::new(0.0, 3.0)).norm() - 0.5;
        let slid = bounded_by_clearance(Point::new(-1.0, 4.0), robot, &obstacles, &k);
        assert!(
            (slid.norm() - 0.5 * far).abs() < 1e-12 && slid.x == 0.0,
            "{slid:?}"
        );
        // Away from the edge: the whole step within that bound.
        let away = Point::new(0.3, -0.4);
        assert_eq!(bounded_by_clearance(away, robot, &obstacles, &k), away);
        // A short slid part is raised to step_ε (eq. 3's least step).
        let slid = bounded_by_clearance(Point::new(-0.5, 0.005), robot, &obstacles, &k);
        assert!((slid - Point::new(0.0, 0.01)).norm() < 1e-15, "{slid:?}");
        // Straight at the centre nothing is left: the robot holds.
        let held = bounded_by_clearance(Point::new(-0.5, 0.0), robot, &obstacles, &k);
        assert_eq!(held, Point::zeros());
        // What the bound did, as the node reports it.
        let kind = |d: Point, at: Point| bound_step(d, at, &obstacles, &k).1;
        assert_eq!(kind(disp, robot), StepBound::Slid);
        assert_eq!(kind(away, robot), StepBound::Kept);
        assert_eq!(kind(Point::new(-0.5, 0.0), robot), StepBound::Held);
        assert_eq!(kind(disp, Point::new(2.0, 0.0)), StepBound::Shortened); // bound 0.5
        assert_eq!(
            kind(Point::new(0.1, 0.0), Point::new(2.0, 0.0)),
            StepBound::Kept
        );
        // Between two edges (the other one nearer than step_ε / share too): it holds.
        let pinched = [Circle::new(0.0, 0.0, 1.0), Circle::new(2.02, 0.0, 1.0)];
        let held = bounded_by_clearance(disp, robot, &pinched, &k);
        assert_eq!(held, Point::zeros());
    }
}
