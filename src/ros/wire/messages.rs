//! ROS 2 messages used by reflex-nav, as plain serde structs.
//!
//! Field order and types follow the `.msg` files exactly (checked by
//! `tests/msg_definitions.rs` against `msgs/`), so serialising one of these with a CDR
//! serializer gives the bytes a ROS 2 node sends. Nothing here depends on DDS or MCAP: the
//! node (`ros::node::dds_task`) and the bag writer share them.

use serde::{Deserialize, Serialize, de::DeserializeOwned};

/// A message type with its ROS 2 name.
pub trait RosMessage: Serialize + DeserializeOwned + Clone + Send + 'static {
    /// Package of the type, e.g. `geometry_msgs`.
    const PACKAGE: &'static str;
    /// Bare type name, e.g. `PoseStamped`.
    const NAME: &'static str;

    /// `pkg/msg/Type`, the name rosbag2 and `ros2 topic` use.
    fn type_name() -> String {
        format!("{}/msg/{}", Self::PACKAGE, Self::NAME)
    }
}

macro_rules! ros_message {
    ($ty:ident, $pkg:literal) => {
        impl RosMessage for $ty {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = stringify!($ty);
        }
    };
}

/// builtin_interfaces/msg/Time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Time, "builtin_interfaces");

impl Time {
    /// Seconds as f64 (for age computations).
    pub fn as_secs_f64(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }

    /// From seconds since the epoch; saturates outside the `int32` range.
    pub fn from_secs_f64(t: f64) -> Time {
        if !t.is_finite() || t <= 0.0 {
            return Time::default();
        }
        let sec = t.floor();
        if sec >= f64::from(i32::MAX) {
            return Time {
                sec: i32::MAX,
                nanosec: 999_999_999,
            };
        }
        let nanosec = ((t - sec) * 1e9).round().min(999_999_999.0) as u32;
        Time {
            sec: sec as i32,
            nanosec,
        }
    }
}

/// std_msgs/msg/Header.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}
ros_message!(Header, "std_msgs");

/// geometry_msgs/msg/Point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
ros_message!(Point, "geometry_msgs");

/// geometry_msgs/msg/Vector3.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
ros_message!(Vector3, "geometry_msgs");

/// geometry_msgs/msg/Quaternion (default: identity, as in the .msg file).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}
ros_message!(Quaternion, "geometry_msgs");

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

impl Quaternion {
    /// Rotation by `yaw` about z.
    pub fn from_yaw(yaw: f64) -> Quaternion {
        let (s, c) = (0.5 * yaw).sin_cos();
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }
    }

    /// Yaw (rotation about z) of this orientation, REP-103 (counter-clockwise from x).
    pub fn yaw(&self) -> f64 {
        let siny_cosp = 2.0 * (self.w * self.z + self.x * self.y);
        let cosy_cosp = 1.0 - 2.0 * (self.y * self.y + self.z * self.z);
        siny_cosp.atan2(cosy_cosp)
    }
}

/// geometry_msgs/msg/Pose.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    pub position: Point,
    pub orientation: Quaternion,
}
ros_message!(Pose, "geometry_msgs");

/// geometry_msgs/msg/PoseStamped.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PoseStamped {
    pub header: Header,
    pub pose: Pose,
}
ros_message!(PoseStamped, "geometry_msgs");

/// geometry_msgs/msg/PoseWithCovariance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseWithCovariance {
    pub pose: Pose,
    #[serde(with = "covariance")]
    pub covariance: [f64; 36],
}
ros_message!(PoseWithCovariance, "geometry_msgs");

impl Default for PoseWithCovariance {
    fn default() -> Self {
        PoseWithCovariance {
            pose: Pose::default(),
            covariance: [0.0; 36],
        }
    }
}

/// geometry_msgs/msg/Twist.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Twist {
    pub linear: Vector3,
    pub angular: Vector3,
}
ros_message!(Twist, "geometry_msgs");

/// geometry_msgs/msg/TwistStamped.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TwistStamped {
    pub header: Header,
    pub twist: Twist,
}
ros_message!(TwistStamped, "geometry_msgs");

/// geometry_msgs/msg/TwistWithCovariance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwistWithCovariance {
    pub twist: Twist,
    #[serde(with = "covariance")]
    pub covariance: [f64; 36],
}
ros_message!(TwistWithCovariance, "geometry_msgs");

impl Default for TwistWithCovariance {
    fn default() -> Self {
        TwistWithCovariance {
            twist: Twist::default(),
            covariance: [0.0; 36],
        }
    }
}

/// nav_msgs/msg/Odometry.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    pub pose: PoseWithCovariance,
    pub twist: TwistWithCovariance,
}
ros_message!(Odometry, "nav_msgs");

/// nav_msgs/msg/Path.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Path {
    pub header: Header,
    pub poses: Vec<PoseStamped>,
}
ros_message!(Path, "nav_msgs");

/// nav2_msgs/msg/SpeedLimit: the speed filter's limit, a percentage of the maximum speed
/// or m/s (0: no limit).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SpeedLimit {
    pub header: Header,
    pub percentage: bool,
    pub speed_limit: f64,
}
ros_message!(SpeedLimit, "nav2_msgs");

/// reflex_nav_msgs/msg/CircleObstacle.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CircleObstacle {
    pub center: Point,
    pub radius: f64,
    pub velocity: Vector3,
}
ros_message!(CircleObstacle, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/SegmentObstacle: the points within `radius` of the segment a–b.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SegmentObstacle {
    pub a: Point,
    pub b: Point,
    pub radius: f64,
}
ros_message!(SegmentObstacle, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/SegmentObstacleArray.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SegmentObstacleArray {
    pub header: Header,
    pub segments: Vec<SegmentObstacle>,
}
ros_message!(SegmentObstacleArray, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/CircleObstacleArray.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CircleObstacleArray {
    pub header: Header,
    pub obstacles: Vec<CircleObstacle>,
}
ros_message!(CircleObstacleArray, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/StepCommand: one control tick of the path-finder.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct StepCommand {
    pub header: Header,
    pub target: Point,
    pub displacement: Vector3,
    pub signals: [f64; 5],
    pub output: [f64; 2],
    pub subgoal: Point,
    pub subgoal_index: u32,
    pub subgoal_count: u32,
    pub reinforcement: f64,
    pub mode: u8,
    pub reason: String,
}
ros_message!(StepCommand, "reflex_nav_msgs");

impl StepCommand {
    pub const MODE_DETERMINISTIC: u8 = 0;
    pub const MODE_LEARNING: u8 = 1;
    pub const MODE_STOPPED: u8 = 2;
    pub const MODE_GOAL_REACHED: u8 = 3;
    pub const MODE_STUCK: u8 = 4;
}

/// reflex_nav_msgs/msg/LearningEvent: one on-line learning update, for logs.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LearningEvent {
    pub header: Header,
    pub step_index: u64,
    pub start: Point,
    pub end: Point,
    pub signals: [f64; 5],
    pub output: [f64; 2],
    pub reinforcement: f64,
    pub prediction: f64,
    pub heuristic_reinforcement: f64,
    pub sigma: f64,
    pub clearance: f64,
    pub collision: bool,
    pub goal_reached: bool,
    /// The on-line learning episode (one goal), 1 for the first.
    pub episode: u64,
    /// Its phase: best, deterministic, stochastic or probation.
    pub phase: String,
    /// What the learner did at this step (an episode's end, a promotion, a revert), or "".
    pub note: String,
}
ros_message!(LearningEvent, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/FollowPathSendGoal: a FollowPath goal as the node took it, logged so
/// that a run driven by the action replays. The same CDR as the Jazzy send_goal request.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowPathSendGoal {
    pub goal_id: [u8; 16],
    pub path: Path,
    pub controller_id: String,
    pub goal_checker_id: String,
    pub progress_checker_id: String,
}
ros_message!(FollowPathSendGoal, "reflex_nav_msgs");

/// reflex_nav_msgs/msg/FollowPathCancelGoal: a FollowPath cancel request as the node took
/// it. The same CDR as action_msgs/srv/CancelGoal's request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FollowPathCancelGoal {
    pub goal_id: [u8; 16],
    pub stamp: Time,
}
ros_message!(FollowPathCancelGoal, "reflex_nav_msgs");

/// std_srvs/srv/SetBool request.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SetBoolRequest {
    pub data: bool,
}

/// std_srvs/srv/SetBool and std_srvs/srv/Trigger response (same fields).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SuccessResponse {
    pub success: bool,
    pub message: String,
}

/// std_srvs/srv/Trigger request. An empty structure goes on the wire as one `uint8`
/// (`structure_needs_at_least_one_member`), as rosidl generates it.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TriggerRequest {
    pub structure_needs_at_least_one_member: u8,
}

/// Serde for `float64[36]` (serde's derives stop at 32 elements): a tuple, which CDR
/// writes as 36 doubles with no length, like any fixed-size array.
mod covariance {
    use serde::de::{Error, SeqAccess, Visitor};
    use serde::ser::SerializeTuple;
    use serde::{Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &[f64; 36], s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(36)?;
        for x in v {
            t.serialize_element(x)?;
        }
        t.end()
    }

    struct V;
    impl<'de> Visitor<'de> for V {
        type Value = [f64; 36];
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("36 float64")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; 36], A::Error> {
            let mut out = [0.0; 36];
            for (i, slot) in out.iter_mut().enumerate() {
                *slot = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(i, &self))?;
            }
            Ok(out)
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 36], D::Error> {
        d.deserialize_tuple(36, V)
    }
}
