//! Where the node's pose and obstacles come from (`pose_source`, `obstacle_source`): the
//! topics, or TF and the laser through `super::super::tf_scan`, whose results come in here.

use super::{NodeLogic, Received};
use crate::geometry::Circle;
use crate::ros::node::params::{ObstacleSource, PoseSource};
use crate::ros::wire::adapters::PoseUnits;

impl NodeLogic {
    /// The robot's pose from TF, or why there is none: a missing or stale transform stops
    /// the robot with that reason until a good one comes.
    pub fn on_tf_pose(&mut self, pose: Result<PoseUnits, String>, now: f64) {
        match pose {
            Ok(p) => {
                self.tf_hold = None;
                self.set_pose(p, now);
            }
            Err(reason) => self.tf_hold = Some(format!("no pose from TF: {reason}")),
        }
    }

    /// The circles (m, `frame_id`) of a scan.
    pub fn on_scan_circles(&mut self, circles: Vec<Circle>, now: f64) {
        self.scan_obstacles = Some(Received {
            value: circles,
            at: now,
        });
    }

    /// Whether poses come from `pose` and `odom` (else from TF).
    pub fn pose_from_topics(&self) -> bool {
        self.params.pose_source == PoseSource::Topic
    }

    /// The obstacles of `obstacle_source`: with `both`, the union, as old as the older.
    pub(super) fn obstacle_input(&self) -> Option<Received<Vec<Circle>>> {
        match self.params.obstacle_source {
            ObstacleSource::Topic => self.obstacles.clone(),
            ObstacleSource::Scan => self.scan_obstacles.clone(),
            ObstacleSource::Both => match (&self.obstacles, &self.scan_obstacles) {
                (Some(a), Some(b)) => Some(Received {
                    value: a.value.iter().chain(&b.value).copied().collect(),
                    at: a.at.min(b.at),
                }),
                (a, b) => a.clone().or_else(|| b.clone()),
            },
        }
    }

    pub(super) fn no_pose_reason(&self) -> String {
        match self.params.pose_source {
            PoseSource::Topic => "no pose yet on `pose` or `odom`".into(),
            PoseSource::Tf => format!(
                "no pose yet from TF ({} -> {})",
                self.params.frame_id, self.params.base_frame_id
            ),
        }
    }

    pub(super) fn no_obstacles_reason(&self) -> String {
        match self.params.obstacle_source {
            ObstacleSource::Topic => "no obstacle message yet on `obstacles`".into(),
            ObstacleSource::Scan => "no scan yet on `scan`".into(),
            ObstacleSource::Both => "no obstacle message yet on `obstacles` or `scan`".into(),
        }
    }
}
