//! Where the node's pose and obstacles come from (`pose_source`, `obstacle_source`): the
//! topics, or TF and the laser through `super::super::tf_scan`, whose results come in here.

use super::{NodeLogic, Received};
use crate::ros::node::params::PoseSource;
use crate::ros::wire::adapters::PoseUnits;
use crate::world::geometry::Circle;
use crate::world::scene::Obstacles;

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

    /// The obstacles (m, `frame_id`) of a scan: circles and walls.
    pub fn on_scan_obstacles(&mut self, obstacles: Obstacles, now: f64) {
        self.scan_obstacles = Some(Received {
            value: obstacles,
            at: now,
        });
    }

    /// The circles (m, `frame_id`) of a scan without walls.
    pub fn on_scan_circles(&mut self, circles: Vec<Circle>, now: f64) {
        let obstacles = Obstacles {
            circles,
            segments: Vec::new(),
        };
        self.on_scan_obstacles(obstacles, now);
    }

    /// The obstacles (m, `frame_id`) of an occupancy grid (`costmap`).
    pub fn on_costmap_obstacles(&mut self, obstacles: Obstacles, now: f64) {
        self.costmap_obstacles = Some(Received {
            value: obstacles,
            at: now,
        });
    }

    /// Whether poses come from `pose` and `odom` (else from TF).
    pub fn pose_from_topics(&self) -> bool {
        self.params.pose_source == PoseSource::Topic
    }

    /// The obstacles of `obstacle_source`: the union of the sources heard from so far (m,
    /// unscaled, not grown), as old as the oldest of them; None before any.
    pub(super) fn obstacle_input(&self) -> Option<Received<Obstacles>> {
        let src = self.params.obstacle_source;
        let topic = self.obstacles.as_ref().map(|o| Received {
            value: Obstacles {
                circles: o.value.clone(),
                segments: Vec::new(),
            },
            at: o.at,
        });
        let inputs = [
            (src.topic, topic.as_ref()),
            (src.scan, self.scan_obstacles.as_ref()),
            (src.costmap, self.costmap_obstacles.as_ref()),
        ];
        let mut out: Option<Received<Obstacles>> = None;
        for r in inputs.into_iter().filter_map(|(on, r)| r.filter(|_| on)) {
            let o = out.get_or_insert_with(|| Received {
                value: Obstacles::default(),
                at: r.at,
            });
            o.value.circles.extend_from_slice(&r.value.circles);
            o.value.segments.extend_from_slice(&r.value.segments);
            o.at = o.at.min(r.at);
        }
        out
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
        let src = self.params.obstacle_source;
        let topics = [
            (src.topic, "`obstacles`"),
            (src.scan, "`scan`"),
            (src.costmap, "`costmap`"),
        ];
        let on: Vec<&str> = (topics.iter())
            .filter(|(on, _)| *on)
            .map(|(_, t)| *t)
            .collect();
        match on.as_slice() {
            ["`scan`"] => "no scan yet on `scan`".into(),
            ["`costmap`"] => "no occupancy grid yet on `costmap`".into(),
            _ => format!("no obstacle message yet on {}", on.join(" or ")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::params::{NodeParams, ObstacleSource};
    use crate::ros::wire::messages::{self as m, StepCommand};
    use crate::training::model::{Model, SHIPPED_MODEL};
    use crate::world::geometry::Point;

    fn tf_scan_node() -> NodeLogic {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SHIPPED_MODEL);
        let params = NodeParams {
            pose_source: PoseSource::Tf,
            obstacle_source: ObstacleSource::SCAN,
            ..NodeParams::default()
        };
        let mut n = NodeLogic::new(params, Model::load(&path).unwrap());
        let mut goal = m::PoseStamped::default();
        goal.header.frame_id = "map".into();
        goal.pose.position = m::Point {
            x: 8.0,
            y: 8.0,
            z: 0.0,
        };
        n.on_goal(&goal, 0.0).unwrap();
        n
    }

    fn at(x: f64, y: f64, sec: i32) -> PoseUnits {
        PoseUnits {
            position: Point::new(x, y),
            yaw: 0.0,
            stamp: m::Time { sec, nanosec: 0 },
        }
    }

    #[test]
    fn tf_trouble_stops_the_robot_with_the_reason_and_scan_circles_are_the_obstacles() {
        let mut n = tf_scan_node();
        let out = n.tick(0.0).unwrap();
        assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
        assert!(
            out.step.reason.contains("no pose yet from TF"),
            "{}",
            out.step.reason
        );
        n.on_tf_pose(Err("TF `map` <- `base_link` is stale".into()), 1.0);
        let out = n.tick(1.0).unwrap();
        assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
        assert!(
            out.step.reason.contains("no pose from TF: TF"),
            "{}",
            out.step.reason
        );
        assert_eq!(out.twist, m::Twist::default());
        // A pose but no scan yet: held for the scan, whatever the `obstacles` topic says.
        n.on_tf_pose(Ok(at(3.0, 3.0, 2)), 2.0);
        let mut topic = m::CircleObstacleArray::default();
        topic.header.frame_id = "map".into();
        n.on_obstacles(&topic, 2.0).unwrap();
        let out = n.tick(2.0).unwrap();
        assert!(
            out.step.reason.contains("no scan yet"),
            "{}",
            out.step.reason
        );
        // With the scan's circles the step is the agent's for those circles.
        let circles = vec![Circle::new(6.0, 3.0, 1.0), Circle::new(3.0, 6.0, 1.0)];
        n.on_scan_circles(circles.clone(), 2.1);
        let out = n.tick(2.2).unwrap();
        assert_eq!(
            out.step.mode,
            StepCommand::MODE_DETERMINISTIC,
            "{}",
            out.step.reason
        );
        let want = n
            .agent()
            .decide(Point::new(3.0, 3.0), Point::new(8.0, 8.0), &circles);
        assert_eq!(out.step.signals, want.signals.as_array());
        assert_eq!(out.step.target.x, want.target.x);
    }

    /// With `pose_source: tf` the node read no `odom` at all, so its acceleration limits
    /// could only start from the last command: odom's twist is the measured velocity now,
    /// in whatever header frame (`odom` on a robot); its pose is not used.
    #[test]
    fn with_a_tf_pose_odoms_twist_is_the_measured_velocity_and_its_pose_is_ignored() {
        let mut n = tf_scan_node();
        n.params.max_accel = 1.0;
        let mut odom = m::Odometry::default();
        odom.header.frame_id = "odom".into();
        odom.pose.pose.position.x = 5.0;
        odom.twist.twist.linear.x = 0.3;
        n.on_odom(&odom, 0.0).unwrap();
        let out = n.tick(0.0).unwrap();
        assert!(
            out.step.reason.contains("no pose yet from TF"),
            "{}",
            out.step.reason
        );
        n.on_tf_pose(Ok(at(3.0, 3.0, 1)), 0.1);
        n.on_scan_circles(vec![Circle::new(6.0, 3.0, 1.0)], 0.1);
        let out = n.tick(0.1).unwrap();
        assert_eq!(
            out.step.mode,
            StepCommand::MODE_DETERMINISTIC,
            "{}",
            out.step.reason
        );
        let (vx, vy) = (out.twist.linear.x, out.twist.linear.y);
        let change = ((vx - 0.3).powi(2) + vy.powi(2)).sqrt();
        assert!((change - 1.0 / 20.0).abs() < 1e-12, "{vx}, {vy}");
        odom.twist.twist.linear.x = f64::NAN;
        assert!(n.on_odom(&odom, 0.2).is_err());
    }
}
