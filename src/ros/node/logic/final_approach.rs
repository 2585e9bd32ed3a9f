//! What Nav2's controller_server adds around the controller, in the logic: the goal
//! checker at the end of a FollowPath goal (the path's last pose, its heading reached by
//! turning in place within the motion limits) and the `speed_limit` topic's cap on
//! `max_speed`.
//!
//! Goals from `goal_pose` and `plan` keep the paper's end (within the model's
//! `goal_epsilon`, no final heading): only FollowPath sets a goal checker.

use super::{NodeLogic, Output, Rejection};
use crate::robot::goal_checker::{GoalChecker, GoalState};
use crate::robot::motion::{self, Limits};
use crate::robot::speed_limit::SpeedLimit;
use crate::ros::wire::adapters::{InputError, PoseUnits};
use crate::ros::wire::messages::{self as m, StepCommand, Twist};
use crate::world::geometry::Point;

/// A FollowPath goal's last pose (metres, `frame_id`) and its goal checker.
#[derive(Debug, Clone)]
pub(super) struct FinalGoal {
    position: Point,
    yaw: f64,
    checker: GoalChecker,
}

impl NodeLogic {
    /// The plan just set ends at (`position` m, `yaw` rad), checked by a fresh goal checker
    /// (controller_server.cpp resets its checker with every path, `setPlannerPath`).
    pub fn check_goal_at(&mut self, position: Point, yaw: f64) {
        self.final_goal = Some(FinalGoal {
            position,
            yaw,
            checker: GoalChecker::new(self.params.goal_check),
        });
    }

    /// The goal checker at `pose` (m): a stop with MODE_GOAL_REACHED when reached, a turn
    /// in place while only the heading is off; None when far, or without a goal checker.
    pub(super) fn final_approach(&mut self, pose: &PoseUnits, now: f64) -> Option<Output> {
        let params = self.params.goal_check;
        let goal = self.final_goal.as_mut()?;
        goal.checker.params = params;
        match goal
            .checker
            .check(pose.position, pose.yaw, goal.position, goal.yaw)
        {
            GoalState::Far => None,
            GoalState::Reached => {
                self.goal_reached = true;
                let why = format!(
                    "goal checker: within xy_goal_tolerance {} m and yaw_goal_tolerance {} rad",
                    params.xy_goal_tolerance, params.yaw_goal_tolerance
                );
                Some(self.stopped(now, StepCommand::MODE_GOAL_REACHED, why))
            }
            GoalState::Turning { yaw_error } => Some(self.turn_in_place(yaw_error, now)),
        }
    }

    /// A turn in place by `yaw_error` (rad) from the current velocity, within the limits.
    fn turn_in_place(&mut self, yaw_error: f64, now: f64) -> Output {
        let limits = self.limits();
        let target = motion::turn_in_place(yaw_error, &limits, &self.params.tracking());
        let v = motion::accelerate(self.current_velocity(now), target, self.period(), &limits);
        self.previous = None;
        let mut step = self.base_step(now);
        step.mode = StepCommand::MODE_DETERMINISTIC;
        step.reason = format!(
            "goal checker: at the goal's position; turning in place to its heading \
             ({yaw_error:.3} rad off, yaw_goal_tolerance {})",
            self.params.goal_check.yaw_goal_tolerance
        );
        let mut twist = Twist::default();
        (twist.linear.x, twist.linear.y, twist.angular.z) = (v.vx, v.vy, v.wz);
        Output {
            step,
            twist,
            learning: None,
        }
    }

    /// The base's limits, `max_speed` capped by the speed limit in force.
    pub(super) fn limits(&self) -> Limits {
        let mut limits = self.params.motion_limits();
        if let Some(s) = &self.speed_limit {
            limits.max_speed = s.cap(limits.max_speed);
        }
        limits
    }

    /// The speed cap (m/s) in force: `max_speed` under the last good speed limit.
    pub fn max_speed_now(&self) -> f64 {
        self.limits().max_speed
    }

    /// `speed_limit` (nav2_msgs/SpeedLimit, as controller_server subscribes to it): caps
    /// `max_speed` from now on. One that is not a speed is refused, the last kept.
    pub fn on_speed_limit(&mut self, msg: &m::SpeedLimit, now: f64) -> Result<(), Rejection> {
        match SpeedLimit::new(msg.percentage, msg.speed_limit) {
            Ok(s) => {
                self.speed_limit = Some(s);
                Ok(())
            }
            Err(e) => {
                Err(self.reject("speed_limit", InputError::BadSpeedLimit(e.to_string()), now))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::test_support::{paper_node as node, pose_at as pose};
    use crate::ros::wire::messages::Path;

    fn limit(percentage: bool, speed_limit: f64) -> m::SpeedLimit {
        m::SpeedLimit {
            percentage,
            speed_limit,
            ..Default::default()
        }
    }

    /// The speed of the step from (2, 2) towards (8, 8) at time `t`.
    fn speed_at(n: &mut NodeLogic, t: f64) -> f64 {
        n.on_pose(&pose(2.0, 2.0, t), t).unwrap();
        let out = n.tick(t).expect("a step");
        out.twist.linear.x.hypot(out.twist.linear.y)
    }

    #[test]
    fn a_speed_limit_caps_the_steps_and_a_bad_one_is_refused_keeping_the_last() {
        let mut n = node();
        let plan = Path {
            header: pose(0.0, 0.0, 0.0).header,
            poses: vec![pose(8.0, 8.0, 0.0)],
        };
        n.on_plan(&plan, 0.0).unwrap();
        assert!((speed_at(&mut n, 0.0) - 0.5).abs() < 1e-9, "max_speed");
        n.on_speed_limit(&limit(true, 40.0), 0.1).unwrap();
        assert!((speed_at(&mut n, 0.1) - 0.2).abs() < 1e-9);
        for bad in [
            limit(false, f64::NAN),
            limit(false, -1.0),
            limit(true, 101.0),
        ] {
            let r = n.on_speed_limit(&bad, 0.2).unwrap_err();
            assert!(
                r.to_string().contains("last good speed limit is kept"),
                "{r}"
            );
        }
        assert_eq!(n.rejected("speed_limit"), 3);
        assert!(
            (speed_at(&mut n, 0.2) - 0.2).abs() < 1e-9,
            "the last good limit"
        );
        n.on_speed_limit(&limit(false, 0.3), 0.3).unwrap();
        assert!((speed_at(&mut n, 0.3) - 0.3).abs() < 1e-9);
        n.on_speed_limit(&limit(false, 0.0), 0.4).unwrap();
        assert!((speed_at(&mut n, 0.4) - 0.5).abs() < 1e-9, "0: no limit");
    }
}
