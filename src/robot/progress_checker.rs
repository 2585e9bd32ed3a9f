//! Whether the robot is making progress, as Nav2's SimpleProgressChecker
//! (nav2_controller/plugins/simple_progress_checker.cpp) decides it: the robot must move
//! more than `required_movement_radius` from a baseline pose within
//! `movement_time_allowance`. Every check that finds the robot farther than the radius from
//! the baseline (or finds no baseline) makes the current pose the new baseline, at the
//! current time; a check more than the allowance after the baseline's time fails.
//!
//! When to [`ProgressChecker::reset`] is the caller's (controller_server.cpp resets it when a
//! FollowPath goal starts with none running, not when a new goal preempts the running one
//! with the same checker: bt_navigator re-sends the path about once a second). Time is
//! passed in (seconds).

use crate::world::geometry::Point;

/// The checker's parameters (Nav2's names and defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProgressParams {
    /// Metres the robot must move from the baseline; default 0.5.
    pub required_movement_radius: f64,
    /// Seconds it has to do so; default 10.
    pub movement_time_allowance: f64,
}

impl Default for ProgressParams {
    fn default() -> Self {
        ProgressParams {
            required_movement_radius: 0.5,
            movement_time_allowance: 10.0,
        }
    }
}

/// The checker: its parameters and the baseline (position in metres, time in seconds).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ProgressChecker {
    pub params: ProgressParams,
    baseline: Option<(Point, f64)>,
}

impl ProgressChecker {
    pub fn new(params: ProgressParams) -> ProgressChecker {
        ProgressChecker {
            params,
            baseline: None,
        }
    }

    /// Forgets the baseline: the next check starts a new one (Nav2's `reset`).
    pub fn reset(&mut self) {
        self.baseline = None;
    }

    /// The robot at `position` (m) at `now` (s): false once it has stayed within
    /// `required_movement_radius` of the baseline for more than `movement_time_allowance`
    /// (Nav2's `check`: a strict `>` on both the distance and the time).
    pub fn check(&mut self, position: Point, now: f64) -> bool {
        match self.baseline {
            Some((at, since)) if (position - at).norm() <= self.params.required_movement_radius => {
                now - since <= self.params.movement_time_allowance
            }
            _ => {
                self.baseline = Some((position, now));
                true
            }
        }
    }

    /// Seconds since the baseline was set (None: no baseline).
    pub fn still_for(&self, now: f64) -> Option<f64> {
        self.baseline.map(|(_, since)| now - since)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker() -> ProgressChecker {
        ProgressChecker::new(ProgressParams::default())
    }

    #[test]
    fn a_robot_that_stays_within_the_radius_fails_just_after_the_allowance() {
        let mut c = checker();
        let here = Point::new(1.0, 1.0);
        assert!(c.check(here, 100.0));
        // Wandering inside the radius does not count as progress.
        assert!(c.check(Point::new(1.3, 1.3), 105.0));
        assert!(
            c.check(Point::new(1.0, 1.4), 110.0),
            "at the allowance: not yet"
        );
        assert!(!c.check(here, 110.001));
    }

    #[test]
    fn moving_beyond_the_radius_restarts_the_allowance_from_there() {
        let mut c = checker();
        assert!(c.check(Point::new(0.0, 0.0), 0.0));
        assert!(
            c.check(Point::new(0.51, 0.0), 9.0),
            "moved 0.51 m: a new baseline"
        );
        assert!(c.check(Point::new(0.6, 0.0), 18.0));
        assert!(!c.check(Point::new(0.6, 0.0), 19.1));
        assert_eq!(c.still_for(19.1).map(|t| t.round()), Some(10.0));
    }

    #[test]
    fn reset_starts_a_new_baseline_but_checking_alone_does_not() {
        let mut c = checker();
        let here = Point::new(2.0, 0.0);
        assert!(c.check(here, 0.0));
        assert!(c.check(here, 8.0));
        // A checker not reset (a preempting goal) keeps its baseline: fails at 10 s.
        let mut kept = c.clone();
        assert!(!kept.check(here, 10.5));
        c.reset();
        assert!(c.check(here, 10.5));
        assert!(c.check(here, 20.5));
        assert!(!c.check(here, 20.6));
    }

    #[test]
    fn the_parameters_are_used() {
        let mut c = ProgressChecker::new(ProgressParams {
            required_movement_radius: 0.1,
            movement_time_allowance: 2.0,
        });
        assert!(c.check(Point::new(0.0, 0.0), 0.0));
        assert!(c.check(Point::new(0.11, 0.0), 1.9));
        assert!(c.check(Point::new(0.2, 0.0), 3.9));
        assert!(!c.check(Point::new(0.2, 0.0), 4.0));
    }
}
