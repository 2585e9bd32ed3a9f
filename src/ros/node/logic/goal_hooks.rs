//! What a goal-following front end (the FollowPath action, `ros::node::follow_path`) needs
//! from the node's logic: stop the robot until the next goal, whether the pose is usable,
//! and the distance left along the plan.

use super::NodeLogic;

impl NodeLogic {
    /// Stops the robot (zero twist, `MODE_STOPPED` with `reason`) until a new goal or plan.
    pub fn halt(&mut self, reason: &str) {
        self.halted = Some(reason.to_string());
        self.previous = None;
        self.blocked_since = None;
    }

    /// Why there is no usable pose at `now` (None: there is one): the reason TF gives
    /// (`pose_source: tf`), no pose yet, or a pose older than `pose_timeout_s`.
    pub fn pose_problem(&self, now: f64) -> Option<String> {
        if let Some(reason) = &self.tf_hold {
            return Some(reason.clone());
        }
        match &self.pose {
            None => Some(self.no_pose_reason()),
            Some(p) if now - p.at > self.params.pose_timeout_s => Some(format!(
                "pose is {:.3} s old (pose_timeout_s {})",
                now - p.at,
                self.params.pose_timeout_s
            )),
            Some(_) => None,
        }
    }

    /// The last pose's position (m, `frame_id`), if any.
    pub fn robot_position(&self) -> Option<crate::world::geometry::Point> {
        self.pose.as_ref().map(|p| p.value.position)
    }

    /// Since when the safety shield has held the robot (None: not held); with
    /// [`NodeLogic::keep_held_since`], a preempting FollowPath goal keeps the hold's clock,
    /// as controller_server keeps `last_valid_cmd_time_` across preemptions.
    pub fn held_since(&self) -> Option<f64> {
        self.blocked_since
    }

    /// Restores the hold's clock read by [`NodeLogic::held_since`].
    pub fn keep_held_since(&mut self, since: Option<f64>) {
        self.blocked_since = since;
    }

    /// Metres left along the plan from the last pose: to the current subgoal, then along
    /// the remaining waypoints (None without a plan or a pose).
    pub fn distance_to_goal(&self) -> Option<f64> {
        let plan = self.plan.as_ref()?;
        let robot = self.pose.as_ref()?.value.position;
        let rest = &plan.waypoints[plan.index.min(plan.waypoints.len() - 1)..];
        let first = (rest.first()? - robot).norm();
        Some(first + rest.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>())
    }
}

/// Where the robot is relative to the plan (Rolling's `nav2_msgs/TrackingFeedback`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathTracking {
    /// The segment `[k, k + 1]` followed: the one ending at the current subgoal (0 for a
    /// one-pose path).
    pub segment: usize,
    /// Signed distance (m) from that segment, positive to its left (0 for one pose).
    pub cross_track: f64,
    /// The segment's direction minus the robot's yaw, wrapped (rad; 0 for one pose).
    pub heading_error: f64,
    /// Straight-line metres to the plan's last waypoint.
    pub to_goal: f64,
    /// Metres left along the plan ([`NodeLogic::distance_to_goal`]).
    pub remaining: f64,
    /// The pose used (metres, `frame_id`).
    pub position: crate::world::geometry::Point,
    pub yaw: f64,
    pub stamp: crate::ros::wire::messages::Time,
}

impl NodeLogic {
    /// The robot relative to the plan (None without a plan or a pose).
    pub fn tracking(&self) -> Option<PathTracking> {
        let plan = self.plan.as_ref()?;
        let pose = &self.pose.as_ref()?.value;
        let w = &plan.waypoints;
        let robot = pose.position;
        let segment = plan.index.saturating_sub(1).min(w.len().saturating_sub(2));
        let (cross_track, heading_error) = match (w.get(segment), w.get(segment + 1)) {
            (Some(&a), Some(&b)) => {
                let d = crate::world::geometry::segment_point_distance(a, b, robot);
                let side = crate::world::geometry::cross(b - a, robot - a);
                let yaw = (b.y - a.y).atan2(b.x - a.x);
                (
                    if side >= 0.0 { d } else { -d },
                    super::wrap_angle(yaw - pose.yaw),
                )
            }
            _ => (0.0, 0.0),
        };
        Some(PathTracking {
            segment,
            cross_track,
            heading_error,
            to_goal: (*w.last()? - robot).norm(),
            remaining: self.distance_to_goal()?,
            position: robot,
            yaw: pose.yaw,
            stamp: pose.stamp,
        })
    }
}
