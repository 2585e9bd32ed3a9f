//! Whether the robot has reached a goal pose, as Nav2's SimpleGoalChecker
//! (nav2_controller/plugins/simple_goal_checker.cpp, Jazzy) decides it: within
//! `xy_goal_tolerance` of the goal's position and within `yaw_goal_tolerance` of its
//! heading. With `stateful`, once the position has been within tolerance it is not checked
//! again (until [`GoalChecker::reset`]): a robot turning in place to the final heading that
//! drifts a little does not lose the goal. Both comparisons are inclusive (Nav2:
//! `dx² + dy² > tol²` fails, `|dyaw| <= tol` passes).
//!
//! controller_server.cpp resets the checker with every new path (`setPlannerPath`, on a new
//! goal and on a preempting one alike).

use crate::robot::motion::wrap_angle;
use crate::world::geometry::Point;

/// The checker's parameters (Nav2's names and defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalParams {
    /// Metres; default 0.25.
    pub xy_goal_tolerance: f64,
    /// Radians; default 0.25.
    pub yaw_goal_tolerance: f64,
    /// Once within `xy_goal_tolerance`, only the heading is checked; default true.
    pub stateful: bool,
}

impl Default for GoalParams {
    fn default() -> Self {
        GoalParams {
            xy_goal_tolerance: 0.25,
            yaw_goal_tolerance: 0.25,
            stateful: true,
        }
    }
}

/// Where the robot is relative to the goal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GoalState {
    /// Outside `xy_goal_tolerance` (and not latched): drive there.
    Far,
    /// Within the position tolerance, the heading off by `yaw_error` (goal − robot,
    /// wrapped, rad): turn in place.
    Turning { yaw_error: f64 },
    /// Within both tolerances.
    Reached,
}

/// The checker: its parameters and whether the position still has to be checked.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalChecker {
    pub params: GoalParams,
    check_xy: bool,
}

impl Default for GoalChecker {
    fn default() -> Self {
        GoalChecker::new(GoalParams::default())
    }
}

impl GoalChecker {
    pub fn new(params: GoalParams) -> GoalChecker {
        GoalChecker {
            params,
            check_xy: true,
        }
    }

    /// The position is checked again (Nav2's `reset`).
    pub fn reset(&mut self) {
        self.check_xy = true;
    }

    /// The robot at (`position` m, `yaw` rad) against the goal (`goal`, `goal_yaw`).
    pub fn check(&mut self, position: Point, yaw: f64, goal: Point, goal_yaw: f64) -> GoalState {
        if self.check_xy {
            let tol = self.params.xy_goal_tolerance;
            if (position - goal).norm_squared() > tol * tol {
                return GoalState::Far;
            }
            if self.params.stateful {
                self.check_xy = false;
            }
        }
        let yaw_error = wrap_angle(goal_yaw - yaw);
        if yaw_error.abs() <= self.params.yaw_goal_tolerance {
            GoalState::Reached
        } else {
            GoalState::Turning { yaw_error }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn goal() -> Point {
        Point::new(4.0, 2.0)
    }

    #[test]
    fn reached_needs_both_the_position_and_the_heading() {
        let mut c = GoalChecker::default();
        assert_eq!(
            c.check(Point::new(4.3, 2.0), 0.0, goal(), 0.0),
            GoalState::Far
        );
        assert_eq!(
            c.check(Point::new(4.2, 2.1), 0.0, goal(), 0.0),
            GoalState::Reached
        );
        let mut c = GoalChecker::default();
        match c.check(Point::new(4.1, 2.0), 0.0, goal(), FRAC_PI_2) {
            GoalState::Turning { yaw_error } => assert!((yaw_error - FRAC_PI_2).abs() < 1e-12),
            s => panic!("{s:?}"),
        }
        assert_eq!(c.check(goal(), 1.4, goal(), FRAC_PI_2), GoalState::Reached);
    }

    #[test]
    fn the_yaw_error_is_the_short_way_round() {
        let mut c = GoalChecker::default();
        // Goal heading just below π, robot just above −π: 0.2 rad apart, not 2π − 0.2.
        assert_eq!(
            c.check(goal(), -PI + 0.1, goal(), PI - 0.1),
            GoalState::Reached
        );
        match c.check(goal(), -PI + 0.2, goal(), PI - 0.2) {
            GoalState::Turning { yaw_error } => assert!((yaw_error + 0.4).abs() < 1e-9),
            s => panic!("{s:?}"),
        }
    }

    #[test]
    fn stateful_keeps_the_position_once_reached_until_reset() {
        let mut c = GoalChecker::default();
        let near = Point::new(4.2, 2.0);
        let drifted = Point::new(4.5, 2.0);
        assert!(matches!(
            c.check(near, 0.0, goal(), 1.0),
            GoalState::Turning { .. }
        ));
        // Drifted out of the position tolerance while turning: still only the heading.
        assert!(matches!(
            c.check(drifted, 0.5, goal(), 1.0),
            GoalState::Turning { .. }
        ));
        assert_eq!(c.check(drifted, 0.9, goal(), 1.0), GoalState::Reached);
        c.reset();
        assert_eq!(c.check(drifted, 0.9, goal(), 1.0), GoalState::Far);
    }

    #[test]
    fn not_stateful_checks_the_position_every_time() {
        let mut c = GoalChecker::new(GoalParams {
            stateful: false,
            ..Default::default()
        });
        assert!(matches!(
            c.check(Point::new(4.2, 2.0), 0.0, goal(), 1.0),
            GoalState::Turning { .. }
        ));
        assert_eq!(
            c.check(Point::new(4.5, 2.0), 0.9, goal(), 1.0),
            GoalState::Far
        );
    }

    #[test]
    fn the_tolerances_are_inclusive_and_used() {
        let mut c = GoalChecker::new(GoalParams {
            xy_goal_tolerance: 0.5,
            yaw_goal_tolerance: 0.1,
            stateful: true,
        });
        assert!(matches!(
            c.check(Point::new(4.5, 2.0), 0.0, goal(), 0.1),
            GoalState::Reached
        ));
        let mut c = GoalChecker::new(GoalParams {
            xy_goal_tolerance: 0.5,
            yaw_goal_tolerance: 0.1,
            stateful: true,
        });
        assert!(matches!(
            c.check(Point::new(4.4, 2.0), 0.0, goal(), 0.11),
            GoalState::Turning { .. }
        ));
    }
}
