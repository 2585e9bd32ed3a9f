//! A sampling local controller of the DWA / DWB kind (Fox, Burgard & Thrun 1997; Nav2's
//! default local planner family), the second baseline of `reflex-nav experiment evaluate`.
//!
//! Every step it samples displacements (directions around the shortest path vector, lengths
//! as fractions of the step the path-finder may take, eq. 4), forward-simulates each one
//! straight for `rollout` more steps, and scores it by goal progress, clearance and heading,
//! as DWB's GoalDist, ObstacleFootprint and GoalAlign critics do. Unlike the path-finder it
//! has full knowledge of the circles and of the walls (a local costmap); a displacement
//! whose own segment comes closer than `safety` is never taken.

use crate::pathfinder::constants::SignalConstants;
use crate::world::geometry::{Point, Room, spv_frame};
use crate::world::scene::{Scene, step_clearance};
use serde::{Deserialize, Serialize};

/// The controller's sampling and critic weights.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dwa {
    /// Directions sampled around the full circle (the SPV's direction is always one).
    pub directions: usize,
    /// Lengths sampled: k/lengths of the longest step, k = 1..=lengths.
    pub lengths: usize,
    /// Extra straight steps of the forward simulation (0: the step alone).
    pub rollout: usize,
    /// Weight of the goal progress of the step (per unit of the longest step).
    pub w_goal: f64,
    /// Weight of the clearance of the simulated trajectory, capped at `clearance_cap`.
    pub w_clearance: f64,
    /// Weight of the alignment of the step with the SPV (cos of the angle).
    pub w_heading: f64,
    pub clearance_cap: f64,
    /// A step whose segment comes closer than this to an obstacle or wall is not taken.
    pub safety: f64,
}

/// Why a setting was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("dwa.{key}: {reason}")]
pub struct DwaError {
    pub key: &'static str,
    pub reason: &'static str,
}

impl Dwa {
    /// Checks the settings once.
    pub fn validate(&self) -> Result<(), DwaError> {
        let bad = |key, reason| Err(DwaError { key, reason });
        if self.directions < 4 || self.directions > 720 {
            return bad("directions", "must lie in 4..=720");
        }
        if self.lengths == 0 || self.lengths > 50 || self.rollout > 20 {
            return bad(
                "lengths",
                "lengths must lie in 1..=50 and rollout in 0..=20",
            );
        }
        let w = [self.w_goal, self.w_clearance, self.w_heading];
        if w.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return bad("w_*", "weights must be finite and >= 0");
        }
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !(pos(self.clearance_cap) && self.safety.is_finite() && self.safety >= 0.0) {
            return bad("clearance_cap", "clearance_cap must be > 0 and safety >= 0");
        }
        Ok(())
    }

    /// The score of displacement `d` from `robot`, None when its own segment is unsafe.
    fn score(&self, robot: Point, goal: Point, d: Point, world: (Scene<'_>, &Room)) -> Option<f64> {
        let (obstacles, room) = world;
        let to = robot + d;
        let first = step_clearance(robot, to, obstacles, room)?;
        if first < self.safety {
            return None;
        }
        let mut clear = first;
        let mut p = to;
        for _ in 0..self.rollout {
            match step_clearance(p, p + d, obstacles, room) {
                Some(c) => clear = clear.min(c),
                None => {
                    clear = 0.0;
                    break;
                }
            }
            p += d;
        }
        let d0 = (goal - robot).norm();
        let progress = d0 - (goal - to).norm();
        let heading = if d0 > 0.0 && d.norm() > 0.0 {
            (goal - robot).dot(&d) / (d0 * d.norm())
        } else {
            1.0
        };
        Some(
            self.w_goal * progress
                + self.w_clearance * clear.min(self.clearance_cap) / self.clearance_cap
                + self.w_heading * heading,
        )
    }

    /// The displacement chosen at `robot` for `goal`: the best safe sample; with none safe,
    /// the sample of largest clearance (at worst the shortest step along the SPV).
    pub fn displacement<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
        room: &Room,
        k: &SignalConstants,
    ) -> Point {
        let obstacles = obstacles.into();
        let dist = (goal - robot).norm();
        let longest = k.perception_range.min(dist).max(k.step_epsilon);
        let (e1, e2) = spv_frame(robot, goal);
        let mut best: Option<(f64, Point)> = None;
        let mut widest: (f64, Point) = (f64::NEG_INFINITY, e1 * k.step_epsilon);
        for a in 0..self.directions {
            let phi = std::f64::consts::TAU * a as f64 / self.directions as f64;
            let dir = e1 * phi.cos() + e2 * phi.sin();
            for l in 1..=self.lengths {
                let d = dir * (longest * l as f64 / self.lengths as f64).max(k.step_epsilon);
                if let Some(s) = self.score(robot, goal, d, (obstacles, room))
                    && best.is_none_or(|(b, _)| s > b)
                {
                    best = Some((s, d));
                }
                let c = step_clearance(robot, robot + d, obstacles, room).unwrap_or(-1.0);
                if c > widest.0 {
                    widest = (c, d);
                }
            }
        }
        best.map_or(widest.1, |(_, d)| d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::drive::drive;
    use crate::pathfinder::constants::Constants;
    use crate::pathfinder::paths::{Outcome, PathResult};
    use crate::world::geometry::Circle;
    use crate::world::workspace::Workspace;

    fn dwa() -> Dwa {
        Dwa {
            directions: 36,
            lengths: 4,
            rollout: 1,
            w_goal: 1.0,
            w_clearance: 0.3,
            w_heading: 0.2,
            clearance_cap: 1.0,
            safety: 0.1,
        }
    }

    fn run(ws: &Workspace, start: Point) -> PathResult {
        let k = Constants::paper().signals;
        let d = dwa();
        let room = ws.room;
        drive(ws, start, 500, &k, None, &mut |r, g, o| {
            d.displacement(r, g, o, &room, &k)
        })
    }

    #[test]
    fn straight_to_the_goal_in_an_empty_room() {
        let mut ws = Workspace::paper();
        ws.obstacles.clear();
        let r = run(&ws, Point::new(1.0, 1.0));
        assert_eq!(r.outcome, Outcome::Goal);
        assert!((r.length - r.start_distance).abs() < 1e-9, "{}", r.length);
    }

    #[test]
    fn goes_around_an_obstacle_on_the_line_without_touching_it() {
        let mut ws = Workspace::paper();
        ws.obstacles = vec![Circle::new(5.0, 5.0, 1.0)];
        ws.goal = Point::new(9.0, 5.0);
        let r = run(&ws, Point::new(1.0, 5.0));
        assert_eq!(r.outcome, Outcome::Goal);
        assert!(r.min_clearance >= 0.1, "{}", r.min_clearance);
        assert!(r.length > 8.0 && r.length < 8.0 * 1.3, "{}", r.length);
    }

    #[test]
    fn never_steps_into_an_obstacle_in_the_paper_workspace() {
        let ws = Workspace::paper();
        for s in &ws.training_starts {
            let r = run(&ws, *s);
            assert_ne!(r.outcome, Outcome::Collision, "from {s:?}");
        }
    }

    #[test]
    fn bad_settings_name_the_key() {
        let mut d = dwa();
        d.directions = 2;
        assert_eq!(d.validate().map_err(|e| e.key), Err("directions"));
        d = dwa();
        d.w_goal = -1.0;
        assert!(d.validate().is_err());
    }
}
