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
