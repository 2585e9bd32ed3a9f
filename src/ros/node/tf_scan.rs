//! The node's TF, laser and map inputs without DDS: `/tf` and `/tf_static` into a
//! [`TfBuffer`], the robot's pose as `global_frame` → `robot_base_frame`, a `LaserScan`
//! into circles and walls in `global_frame` (waiting, as tf2's message filter does, for the
//! transform at the scan's stamp; tracked from scan to scan), an `OccupancyGrid` into
//! circles and walls in `global_frame`, and goals or plans in another frame moved into
//! `global_frame`. The DDS task hands what comes out to [`super::logic::NodeLogic`].

use super::logic::NodeLogic;
use super::params::NodeParams;
use crate::robot::grid_obstacles::grid_obstacles;
use crate::robot::obstacle_tracker::ObstacleTracker;
use crate::robot::scan_obstacles::detect;
use crate::robot::tf_buffer::{Found, TfBuffer, TfError, frame_name};
use crate::ros::wire::adapters::PoseUnits;
use crate::ros::wire::messages::{self as m, Path, PoseStamped};
use crate::ros::wire::tf_scan_adapters as ad;
use crate::ros::wire::tf_scan_messages::{LaserScan, OccupancyGrid, TFMessage};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::scene::Obstacles;
use crate::world::segment::Segment;

/// Obstacles from one scan or grid (m, `global_frame`) and its header restamped in that
/// frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SeenObstacles {
    pub obstacles: Obstacles,
    pub header: m::Header,
}

/// What became of a scan.
#[derive(Debug, Clone, PartialEq)]
pub enum ScanOutcome {
    Obstacles(SeenObstacles),
    /// Newer than the transforms so far: kept until they reach its stamp.
    Waiting,
    Rejected(String),
}

/// The TF buffer, the one scan waiting for its transform and the scan's tracked obstacles.
#[derive(Debug)]
pub struct TfScanInputs {
    buffer: TfBuffer,
    /// (scan, when it arrived on the node's clock).
    pending: Option<(LaserScan, f64)>,
    tracker: ObstacleTracker,
}

impl Default for TfScanInputs {
    fn default() -> Self {
        TfScanInputs {
            buffer: TfBuffer::new(TfBuffer::DEFAULT_CACHE),
            pending: None,
            tracker: ObstacleTracker::default(),
        }
    }
}

impl TfScanInputs {
    /// `/tf` or `/tf_static`: every edge stored; the ones refused, with why.
    pub fn on_tf(&mut self, msg: &TFMessage, is_static: bool) -> Vec<TfError> {
        msg.transforms
            .iter()
            .filter_map(|t| self.buffer.insert(&ad::edge(t), is_static).err())
            .collect()
    }

    /// The robot's pose in `frame_id` from TF, refused when older than
    /// `transform_tolerance` at `now`.
    pub fn pose(&self, p: &NodeParams, now: f64) -> Result<PoseUnits, TfError> {
        let f =
            self.buffer
                .latest_fresh(&p.frame_id, &p.base_frame_id, now, p.transform_tolerance)?;
        let (x, y) = f.apply_xy(0.0, 0.0);
        Ok(PoseUnits {
            position: Point::new(x, y),
            yaw: f.yaw(),
            stamp: f
                .stamp_s
                .map_or_else(|| m::Time::from_secs_f64(now), m::Time::from_secs_f64),
        })
    }

    /// A scan: its obstacles in `frame_id` if the transform at its stamp is known; kept
    /// (replacing an older one) if it is newer than the transforms.
    pub fn on_scan(&mut self, msg: LaserScan, p: &NodeParams, now: f64) -> ScanOutcome {
        match self.scan_obstacles(&msg, p, 0.0) {
            Ok(c) => ScanOutcome::Obstacles(c),
            Err(e) if e.is_future() => {
                self.pending = Some((msg, now));
                ScanOutcome::Waiting
            }
            Err(e) => ScanOutcome::Rejected(e.to_string()),
        }
    }

    /// The waiting scan, once the transforms reach its stamp; after `transform_tolerance`
    /// of waiting it takes the newest transform if that is within the tolerance, or is
    /// dropped with the reason.
    pub fn retry_pending(&mut self, p: &NodeParams, now: f64) -> Option<ScanOutcome> {
        let (msg, since) = self.pending.take()?;
        let waited = now - since;
        let tolerance = if waited >= p.transform_tolerance {
            p.transform_tolerance
        } else {
            0.0
        };
        match self.scan_obstacles(&msg, p, tolerance) {
            Ok(c) => Some(ScanOutcome::Obstacles(c)),
            Err(e) if e.is_future() && waited < p.transform_tolerance => {
                self.pending = Some((msg, since));
                None
            }
            Err(e) => Some(ScanOutcome::Rejected(e.to_string())),
        }
    }

    /// The scan's circles and walls in `frame_id` (the room's own walls left out: the
    /// node counts them already), tracked from scan to scan.
    fn scan_obstacles(
        &mut self,
        msg: &LaserScan,
        p: &NodeParams,
        tolerance: f64,
    ) -> Result<SeenObstacles, TfError> {
        let scan = ad::scan(msg).map_err(|e| TfError::BadEdge {
            parent: p.frame_id.clone(),
            child: msg.header.frame_id.clone(),
            reason: e.to_string(),
        })?;
        let at = msg.header.stamp.as_secs_f64();
        let f = self
            .buffer
            .at(&p.frame_id, &msg.header.frame_id, at, tolerance)?;
        let d = detect(&scan, &p.scan);
        let seen = Obstacles {
            circles: (d.circles.iter())
                .map(|c| moved(c, &f))
                .filter(|c| p.room.is_none_or(|r| not_a_wall(c, &r)))
                .collect(),
            segments: (d.walls.iter())
                .map(|w| moved_segment(w, &f))
                .filter(|w| p.room.is_none_or(|r| !along_the_room(w, &r)))
                .collect(),
        };
        Ok(SeenObstacles {
            obstacles: self.tracker.update(&seen, at, &p.scan_track),
            header: m::Header {
                stamp: msg.header.stamp,
                frame_id: p.frame_id.clone(),
            },
        })
    }

    /// An occupancy grid's obstacles in `frame_id`: placed by the grid's origin, and by TF
    /// when the grid is in another frame (at its stamp within `transform_tolerance`, or the
    /// newest transform for a zero stamp). Refused with the reason when the grid is bad or
    /// cannot be placed.
    pub fn on_costmap(&self, msg: &OccupancyGrid, p: &NodeParams) -> Result<SeenObstacles, String> {
        let grid = ad::grid(msg).map_err(|e| e.to_string())?;
        let local = grid_obstacles(&grid, &p.costmap).map_err(|e| e.to_string())?;
        let obstacles = if frame_name(&msg.header.frame_id) == p.frame_id {
            local
        } else {
            let f = self.lookup(&msg.header, p).map_err(|e| e.to_string())?;
            Obstacles {
                circles: local.circles.iter().map(|c| moved(c, &f)).collect(),
                segments: local
                    .segments
                    .iter()
                    .map(|s| moved_segment(s, &f))
                    .collect(),
            }
        };
        Ok(SeenObstacles {
            obstacles,
            header: m::Header {
                stamp: msg.header.stamp,
                frame_id: p.frame_id.clone(),
            },
        })
    }

    /// A goal in another frame, moved into `frame_id` (at its stamp, or the newest
    /// transform for a zero stamp or one within `transform_tolerance` of the newest).
    pub fn goal_into_global(
        &self,
        msg: &PoseStamped,
        p: &NodeParams,
    ) -> Result<PoseStamped, TfError> {
        let f = self.lookup(&msg.header, p)?;
        Ok(moved_pose(msg, &f, &p.frame_id))
    }

    /// A plan in another frame, every pose moved into `frame_id` with the plan's transform.
    pub fn plan_into_global(&self, msg: &Path, p: &NodeParams) -> Result<Path, TfError> {
        let f = self.lookup(&msg.header, p)?;
        Ok(Path {
            header: m::Header {
                stamp: msg.header.stamp,
                frame_id: p.frame_id.clone(),
            },
            poses: msg
                .poses
                .iter()
                .map(|q| moved_pose(q, &f, &p.frame_id))
                .collect(),
        })
    }

    fn lookup(&self, h: &m::Header, p: &NodeParams) -> Result<Found, TfError> {
        let t = h.stamp.as_secs_f64();
        if t == 0.0 {
            self.buffer.latest(&p.frame_id, &h.frame_id)
        } else {
            self.buffer
                .at(&p.frame_id, &h.frame_id, t, p.transform_tolerance)
        }
    }
}

/// What the DDS side must say or publish after a TF, scan or grid input went to the logic.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Fed {
    /// For /rosout (throttled there).
    pub warnings: Vec<String>,
    /// Obstacles of a scan or grid that were handed to the logic, to publish.
    pub obstacles: Option<SeenObstacles>,
    /// The logic got a new pose from TF (a tick is due).
    pub pose: bool,
}

/// The node's TF and scan steps on [`NodeLogic`], the same live (`tf_scan_task`) and in
/// replay (`ros::replay::node_replay`), so that a log of the messages in the order they
/// were handled repeats every step. Time-dependent work happens only on an input or at a
/// tick, never on a tick that can pass unlogged: a waiting scan is retried on `/tf`.
impl TfScanInputs {
    /// `/tf` or `/tf_static`: stored; a waiting scan retried; the robot's pose handed to
    /// the logic (`pose_source: tf`).
    pub fn feed_tf(
        &mut self,
        msg: &TFMessage,
        is_static: bool,
        logic: &mut NodeLogic,
        now: f64,
    ) -> Fed {
        let mut fed = Fed::default();
        if let Some(e) = self.on_tf(msg, is_static).first() {
            fed.warnings.push(format!("ignored a TF edge: {e}"));
        }
        if let Some(o) = self.retry_pending(logic.params(), now) {
            Self::scan_outcome(o, logic, now, &mut fed);
        }
        if !logic.pose_from_topics() {
            let pose = self.pose(logic.params(), now).map_err(|e| e.to_string());
            fed.pose = pose.is_ok();
            Self::pose_outcome(pose, logic, now, &mut fed);
        }
        fed
    }

    /// `scan`: its obstacles to the logic, or kept for its transform.
    pub fn feed_scan(&mut self, msg: LaserScan, logic: &mut NodeLogic, now: f64) -> Fed {
        let mut fed = Fed::default();
        let o = self.on_scan(msg, logic.params(), now);
        Self::scan_outcome(o, logic, now, &mut fed);
        fed
    }

    /// `costmap`: its obstacles to the logic; a bad or unplaceable grid is refused with the
    /// reason and the last good obstacles kept.
    pub fn feed_costmap(&mut self, msg: &OccupancyGrid, logic: &mut NodeLogic, now: f64) -> Fed {
        let mut fed = Fed::default();
        match self.on_costmap(msg, logic.params()) {
            Ok(o) => {
                logic.on_costmap_obstacles(o.obstacles.clone(), now);
                fed.obstacles = Some(o);
            }
            Err(why) => fed.warnings.push(format!("ignored a costmap: {why}")),
        }
        fed
    }

    /// Before every tick: a transform that went stale stops the robot.
    pub fn check_pose(&self, logic: &mut NodeLogic, now: f64) -> Fed {
        let mut fed = Fed::default();
        if !logic.pose_from_topics()
            && let Err(e) = self.pose(logic.params(), now)
        {
            Self::pose_outcome(Err(e.to_string()), logic, now, &mut fed);
        }
        fed
    }

    fn pose_outcome(
        pose: Result<PoseUnits, String>,
        logic: &mut NodeLogic,
        now: f64,
        fed: &mut Fed,
    ) {
        if let Err(e) = &pose {
            fed.warnings
                .push(format!("robot stopped: no pose from TF: {e}"));
        }
        logic.on_tf_pose(pose, now);
    }

    fn scan_outcome(o: ScanOutcome, logic: &mut NodeLogic, now: f64, fed: &mut Fed) {
        match o {
            ScanOutcome::Obstacles(o) => {
                logic.on_scan_obstacles(o.obstacles.clone(), now);
                fed.obstacles = Some(o);
            }
            ScanOutcome::Waiting => {}
            ScanOutcome::Rejected(why) => fed.warnings.push(format!("ignored a scan: {why}")),
        }
    }
}

/// Whether a frame other than `frame_id` is named (a goal or plan to transform).
pub fn is_foreign(h: &m::Header, p: &NodeParams) -> bool {
    let f = frame_name(&h.frame_id);
    !f.is_empty() && f != p.frame_id
}

/// A circle of the laser's plane in the global frame.
fn moved(c: &Circle, f: &Found) -> Circle {
    let (x, y) = f.apply_xy(c.center.x, c.center.y);
    Circle::new(x, y, c.radius)
}

/// A wall of the laser's (or grid's) plane in the global frame.
fn moved_segment(s: &Segment, f: &Found) -> Segment {
    let at = |p: Point| {
        let (x, y) = f.apply_xy(p.x, p.y);
        Point::new(x, y)
    };
    Segment {
        a: at(s.a),
        b: at(s.b),
        radius: s.radius,
    }
}

/// How near (m) a seen wall's ends must be to one of the room's walls, or beyond it, for the
/// seen wall to be that wall (which the node counts already, D6).
const ROOM_WALL_TOLERANCE: f64 = 0.25;

/// Whether a seen wall is the room's own: both ends beyond or within
/// [`ROOM_WALL_TOLERANCE`] of the same wall of the room.
fn along_the_room(w: &Segment, room: &Room) -> bool {
    let near = |d: f64| d < ROOM_WALL_TOLERANCE;
    let walls = |p: Point| [p.x - room.x0, room.x1 - p.x, p.y - room.y0, room.y1 - p.y];
    let (a, b) = (walls(w.a), walls(w.b));
    (0..4).any(|i| near(a[i]) && near(b[i]))
}

/// Whether a scan circle may be an obstacle rather than the room's own walls, which the
/// node already counts (D6): a circle centred outside the room is a wall seen from inside (a
/// segment's circle stands behind it), and so is one that reaches beyond a wall by more than
/// half its radius: two walls meeting at a corner fit a circle centred near the corner
/// (measured: (9.81, 0.02), radius 1.09, from the general model's path from (3, 3)), where
/// an obstacle stands inside the room.
fn not_a_wall(c: &Circle, room: &Room) -> bool {
    // The distance from the centre to the nearest wall (None outside the room).
    room.segment_clearance(c.center, c.center)
        .is_some_and(|to_wall| to_wall > 0.0 && to_wall >= 0.5 * c.radius)
}

fn moved_pose(q: &PoseStamped, f: &Found, frame: &str) -> PoseStamped {
    let (x, y) = f.apply_xy(q.pose.position.x, q.pose.position.y);
    let yaw = q.pose.orientation.yaw() + f.yaw();
    PoseStamped {
        header: m::Header {
            stamp: q.header.stamp,
            frame_id: frame.into(),
        },
        pose: m::Pose {
            position: m::Point {
                x,
                y,
                z: q.pose.position.z,
            },
            orientation: m::Quaternion::from_yaw(yaw),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::wire::messages::{Header, Quaternion, Time, Vector3};
    use crate::ros::wire::tf_scan_messages::{Transform, TransformStamped};
    use crate::world::laser::{LaserParams, cast};

    fn edge(parent: &str, child: &str, x: f64, y: f64, yaw: f64, t: f64) -> TransformStamped {
        TransformStamped {
            header: Header {
                stamp: Time::from_secs_f64(t),
                frame_id: parent.into(),
            },
            child_frame_id: child.into(),
            transform: Transform {
                translation: Vector3 { x, y, z: 0.0 },
                rotation: Quaternion::from_yaw(yaw),
            },
        }
    }

    fn tf(edges: Vec<TransformStamped>) -> TFMessage {
        TFMessage { transforms: edges }
    }

    /// map -> odom shifted by (1, 0); the robot at odom (2, 2) facing +y at t = 100.
    fn inputs() -> TfScanInputs {
        let mut i = TfScanInputs::default();
        assert!(
            i.on_tf(&tf(vec![edge("map", "odom", 1.0, 0.0, 0.0, 0.0)]), true)
                .is_empty()
        );
        let half_pi = std::f64::consts::FRAC_PI_2;
        let e = edge("odom", "base_link", 2.0, 2.0, half_pi, 100.0);
        assert!(i.on_tf(&tf(vec![e]), false).is_empty());
        i
    }

    #[test]
    fn the_pose_is_the_composed_chain_and_goes_stale() {
        let i = inputs();
        let p = NodeParams::default();
        let pose = i.pose(&p, 100.2).unwrap();
        assert!((pose.position - Point::new(3.0, 2.0)).norm() < 1e-9);
        assert!((pose.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert_eq!(pose.stamp, Time::from_secs_f64(100.0));
        let e = i.pose(&p, 100.6).unwrap_err();
        assert!(matches!(e, TfError::Stale { .. }), "{e}");
    }

    #[test]
    fn a_circle_fitted_to_a_corner_of_the_room_is_a_wall_not_an_obstacle() {
        let room = crate::world::geometry::Room::PAPER;
        // The corner circle the general model's path from (3, 3) made the scan build.
        assert!(!not_a_wall(&Circle::new(9.81, 0.02, 1.09), &room));
        assert!(!not_a_wall(&Circle::new(10.5, 5.0, 0.5), &room));
        // Obstacles: in the open, touching a wall, or a noisy fit crossing it a little.
        assert!(not_a_wall(&Circle::new(3.0, 6.0, 0.75), &room));
        assert!(not_a_wall(&Circle::new(9.25, 5.0, 0.75), &room));
        assert!(not_a_wall(&Circle::new(9.5, 5.0, 0.75), &room));
    }

    #[test]
    fn a_scan_waits_for_its_transform_and_its_circles_land_in_map() {
        let mut i = inputs();
        let p = NodeParams::default();
        // A post of radius 0.2 one metre ahead of the robot (map (3, 3)), seen by a laser
        // on base_link, stamped after the newest transform.
        let post = crate::world::geometry::Circle::new(1.0, 0.0, 0.2);
        let lp = LaserParams::default();
        let room = crate::world::geometry::Room {
            x0: -50.0,
            y0: -50.0,
            x1: 50.0,
            y1: 50.0,
        };
        let ranges = cast(
            Point::zeros(),
            0.0,
            &[post],
            &room,
            &lp,
            &mut crate::rng::seeded(0),
        );
        let scan = LaserScan {
            header: Header {
                stamp: Time::from_secs_f64(100.05),
                frame_id: "base_link".into(),
            },
            angle_min: lp.angle_min() as f32,
            angle_increment: lp.angle_increment() as f32,
            range_min: 0.05,
            range_max: 12.0,
            ranges,
            ..Default::default()
        };
        assert_eq!(i.on_scan(scan.clone(), &p, 100.06), ScanOutcome::Waiting);
        assert_eq!(i.retry_pending(&p, 100.07), None);
        // The robot has not moved by t = 100.1: the scan is placed at t = 100.05.
        let half_pi = std::f64::consts::FRAC_PI_2;
        i.on_tf(
            &tf(vec![edge("odom", "base_link", 2.0, 2.0, half_pi, 100.1)]),
            false,
        );
        let Some(ScanOutcome::Obstacles(c)) = i.retry_pending(&p, 100.11) else {
            panic!("not placed");
        };
        assert_eq!(c.header.frame_id, "map");
        let circles = &c.obstacles.circles;
        assert_eq!(circles.len(), 1, "{circles:?}");
        assert!(
            (circles[0].center - Point::new(3.0, 3.0)).norm() < 0.1,
            "{circles:?}"
        );
        // A scan from a frame TF does not know is refused with the reason.
        let mut lost = scan;
        lost.header.frame_id = "nowhere".into();
        let ScanOutcome::Rejected(why) = i.on_scan(lost, &p, 100.2) else {
            panic!("accepted");
        };
        assert!(why.contains("nowhere"), "{why}");
    }

    #[test]
    fn a_goal_in_odom_is_moved_into_map() {
        let i = inputs();
        let p = NodeParams::default();
        let mut g = PoseStamped::default();
        g.header.frame_id = "odom".into();
        g.pose.position.x = 7.0;
        g.pose.position.y = 8.0;
        assert!(is_foreign(&g.header, &p));
        let m = i.goal_into_global(&g, &p).unwrap();
        assert_eq!(m.header.frame_id, "map");
        assert!((m.pose.position.x - 8.0).abs() < 1e-9 && (m.pose.position.y - 8.0).abs() < 1e-9);
        g.header.frame_id = "elsewhere".into();
        assert!(matches!(
            i.goal_into_global(&g, &p),
            Err(TfError::UnknownFrame(_))
        ));
    }
}
