//! The node's ROS 2 parameters: their table (name, type, default, description, read-only),
//! one validated struct, and the `--params-file` YAML layout (`reflex_nav: ros__parameters:`).
//!
//! Every way a parameter is set — file, `-p name:=value`, the parameter services at run
//! time — goes through [`NodeParams::set`], so a bad value is refused with the same reason
//! everywhere. Distances are metres, rates hertz, times seconds.

use crate::pathfinder::version::Version;
use crate::robot::scan_obstacles::ScanParams;
use crate::training::model::DEFAULT_MODEL;
use crate::training::online_learning::OnlineConfig;
use crate::world::geometry::Room;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use crate::ros::wire::param_value::ParamValue;

/// How the robot is driven from a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// vx, vy = step / period in the robot frame.
    Holonomic,
    /// v, ω steering towards the step's target.
    Differential,
}

/// Which on-the-wire service mapping the node's services answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MappingChoice {
    /// From `RMW_IMPLEMENTATION` (rmw_cyclonedds_cpp => cyclonedds; otherwise both).
    Auto,
    /// rmw_fastrtps: request id outside the body ("Enhanced").
    FastRtps,
    /// rmw_cyclonedds: a client id and sequence number in front of every body.
    CycloneDds,
    /// Each request answered in the mapping it came in.
    Both,
}

/// Where the robot's pose comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PoseSource {
    /// `pose` (PoseStamped) and `odom` (Odometry) in `frame_id`.
    Topic,
    /// TF: `global_frame` → `robot_base_frame` through `/tf` and `/tf_static`.
    Tf,
}

/// Where the obstacles come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObstacleSource {
    /// `obstacles` (CircleObstacleArray).
    Topic,
    /// Circles built from `scan` (LaserScan), see `crate::robot::scan_obstacles`.
    Scan,
    /// Both together.
    Both,
}

/// Which `nav2_msgs/action/FollowPath` the `follow_path` action serves (docs/nav2.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FollowPathLayout {
    /// Jazzy/Kilted: feedback `distance_to_goal`, `speed`.
    Jazzy,
    /// Rolling: goal + `path_handler_id`, feedback a `nav2_msgs/TrackingFeedback`.
    Rolling,
}

/// All parameters, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeParams {
    pub model_path: PathBuf,
    pub save_model_path: PathBuf,
    pub frame_id: String,
    pub base_frame_id: String,
    pub units_per_metre: f64,
    pub control_rate_hz: f64,
    pub max_speed: f64,
    pub max_angular_speed: f64,
    pub drive: Drive,
    pub cmd_vel_stamped: bool,
    pub pose_timeout_s: f64,
    pub require_obstacles: bool,
    pub obstacles_timeout_s: f64,
    pub learning: bool,
    /// None: the model's version.
    pub version: Option<Version>,
    pub seed: u64,
    pub subgoal_tolerance: f64,
    pub stuck_timeout_s: f64,
    pub log_path: Option<PathBuf>,
    /// The room (m), whose walls count in the step clearance and collisions (D6).
    pub room: Room,
    pub service_mapping: MappingChoice,
    pub use_sim_time: bool,
    pub pose_source: PoseSource,
    /// A transform older than this (s, by its stamp on the node's clock) stops the robot;
    /// a scan may use the newest transform when stamped at most this much after it.
    pub transform_tolerance: f64,
    pub obstacle_source: ObstacleSource,
    /// The scan → circles detector (`scan_*` parameters).
    pub scan: ScanParams,
    /// On-line learning across episodes (`online_*`, [`crate::training::online_learning`]).
    pub online: OnlineConfig,
    /// The safety shield (issue 10 §4, `crate::robot::safety_shield`): on by default in the node.
    pub safety_shield: bool,
    /// Clearance (m) the shield keeps from every obstacle and wall.
    pub safety_margin: f64,
    /// Time to collision (s) under which the shield scales the speed down (0: never).
    pub safety_ttc_s: f64,
    /// FollowPath: how long (s) the shield may hold the robot, or the pose be missing,
    /// before the goal is aborted (NO_VALID_CONTROL, TF_ERROR).
    pub failure_tolerance: f64,
    pub follow_path_layout: FollowPathLayout,
}

/// One row of the parameter table.
#[derive(Debug, Clone, Copy)]
pub struct ParamSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub read_only: bool,
    /// Constraint text for `describe`.
    pub constraints: &'static str,
}

/// The parameter table, in listing order.
pub const SPECS: &[ParamSpec] = &[
    ParamSpec {
        name: "model_path",
        description: "Model file (YAML) whose step generator drives the robot",
        read_only: true,
        constraints: "a readable reflex-nav model file",
    },
    ParamSpec {
        name: "save_model_path",
        description: "Where ~/save_model writes the current model (empty: beside model_path, .learned.yaml)",
        read_only: false,
        constraints: "a writable file path",
    },
    ParamSpec {
        name: "frame_id",
        description: "Frame of poses, goals, plans and obstacles; other frames are rejected",
        read_only: false,
        constraints: "non-empty",
    },
    ParamSpec {
        name: "base_frame_id",
        description: "Frame of cmd_vel when stamped (the robot's base)",
        read_only: false,
        constraints: "non-empty",
    },
    ParamSpec {
        name: "units_per_metre",
        description: "Model workspace units per metre",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "control_rate_hz",
        description: "Most steps per second; also the watchdog rate",
        read_only: true,
        constraints: "> 0, <= 1000",
    },
    ParamSpec {
        name: "max_speed",
        description: "Cap on the linear speed (m/s)",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "max_angular_speed",
        description: "Cap on the angular speed of differential drive (rad/s)",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "drive",
        description: "holonomic (vx, vy) or differential (v, omega)",
        read_only: false,
        constraints: "holonomic | differential",
    },
    ParamSpec {
        name: "cmd_vel_stamped",
        description: "Publish geometry_msgs/TwistStamped instead of Twist",
        read_only: true,
        constraints: "bool",
    },
    ParamSpec {
        name: "pose_timeout_s",
        description: "A pose older than this stops the robot",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "require_obstacles",
        description: "Stop until an obstacle message has arrived",
        read_only: false,
        constraints: "bool",
    },
    ParamSpec {
        name: "obstacles_timeout_s",
        description: "Obstacles older than this stop the robot (0: any age)",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "learning",
        description: "On-line learning (same as ~/set_learning)",
        read_only: false,
        constraints: "bool",
    },
    ParamSpec {
        name: "version",
        description: "Learning-rule version B,E (Table 3); empty: the model's",
        read_only: true,
        constraints: "B,E with B, E in 1..=5, or empty",
    },
    ParamSpec {
        name: "seed",
        description: "Seed of the stochastic units",
        read_only: true,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "subgoal_tolerance",
        description: "Distance (m) within which a plan waypoint counts as reached",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "stuck_timeout_s",
        description: "No progress for this long is reported as stuck (0: never)",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "log_path",
        description: "rosbag2 (MCAP) directory the node logs its inputs and outputs to (empty: none)",
        read_only: true,
        constraints: "a directory that does not exist yet (or is empty), or empty",
    },
    ParamSpec {
        name: "room",
        description: "Room [x0, y0, x1, y1] (m): its walls count in clearance and collisions",
        read_only: false,
        constraints: "4 finite numbers, x0 < x1, y0 < y1",
    },
    ParamSpec {
        name: "service_mapping",
        description: "Service wire mapping: auto (from RMW_IMPLEMENTATION), fastrtps, cyclonedds or both",
        read_only: true,
        constraints: "auto | fastrtps | cyclonedds | both",
    },
    ParamSpec {
        name: "pose_source",
        description: "Robot pose from `topic` (pose, odom) or `tf` (global_frame -> robot_base_frame)",
        read_only: true,
        constraints: "topic | tf",
    },
    ParamSpec {
        name: "global_frame",
        description: "Nav2's name for frame_id (the same parameter)",
        read_only: false,
        constraints: "non-empty",
    },
    ParamSpec {
        name: "robot_base_frame",
        description: "Nav2's name for base_frame_id (the same parameter): the robot's frame in TF",
        read_only: false,
        constraints: "non-empty",
    },
    ParamSpec {
        name: "transform_tolerance",
        description: "A transform older than this (s) stops the robot; a scan may use the newest transform up to this much older",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "obstacle_source",
        description: "Obstacles from `topic` (obstacles), `scan` (LaserScan -> circles) or `both`",
        read_only: true,
        constraints: "topic | scan | both",
    },
    ParamSpec {
        name: "scan_min_group_points",
        description: "Scan detector: groups with fewer points are dropped",
        read_only: false,
        constraints: ">= 2",
    },
    ParamSpec {
        name: "scan_max_group_distance",
        description: "Scan detector: points closer than this (m) + range * scan_distance_proportion are grouped",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "scan_distance_proportion",
        description: "Scan detector: growth of the grouping distance with the range (m/m)",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "scan_max_split_distance",
        description: "Scan detector: a group is split where a point is farther than this (m) from its chord",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "scan_max_merge_separation",
        description: "Scan detector: segments whose ends are closer than this (m) may merge",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "scan_max_merge_spread",
        description: "Scan detector: ... if their ends lie within this (m) of the joint line",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "scan_max_circle_radius",
        description: "Scan detector: segments whose circle would be this large (m) stay walls",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "scan_radius_enlargement",
        description: "Scan detector: added to each circle's radius (m)",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "online_sigma_initial",
        description: "On-line learning: sigma at the start of an exploring episode (eq. 19; not h-hat(0) = 0.5)",
        read_only: false,
        constraints: "> 0 (capped by online_sigma_max)",
    },
    ParamSpec {
        name: "online_sigma_max",
        description: "On-line learning: sigma never exceeds this while exploring",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "online_situation_radius",
        description: "On-line learning: starts and goals within this (model units) are one situation",
        read_only: false,
        constraints: "> 0",
    },
    ParamSpec {
        name: "online_deterministic_episodes",
        description: "On-line learning: failing deterministic episodes of a situation before it explores",
        read_only: false,
        constraints: ">= 1",
    },
    ParamSpec {
        name: "online_stochastic_episodes",
        description: "On-line learning: exploring episodes without an acceptable path that make a failed alternation",
        read_only: false,
        constraints: ">= 1",
    },
    ParamSpec {
        name: "online_probation_episodes",
        description: "On-line learning: most episodes a candidate is tested before it becomes the best model",
        read_only: false,
        constraints: ">= 1",
    },
    ParamSpec {
        name: "online_learn_below_score",
        description: "On-line learning: learn a situation only while the best model's episode score there is below this (0.5: collisions and step limits; 1: also goals without a qo-path)",
        read_only: false,
        constraints: "> -1, <= 1",
    },
    ParamSpec {
        name: "use_sim_time",
        description: "Time from /clock: stamps, timeouts and the watchdog in simulated time; no step before the first /clock",
        read_only: true,
        constraints: "bool",
    },
    ParamSpec {
        name: "safety_shield",
        description: "Never command a motion closer than safety_margin to an obstacle or wall",
        read_only: false,
        constraints: "bool",
    },
    ParamSpec {
        name: "safety_margin",
        description: "Clearance (m) the safety shield keeps from obstacles and walls",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "safety_ttc_s",
        description: "Time to collision (s) under which the shield scales the speed down (0: never)",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "failure_tolerance",
        description: "FollowPath: seconds the shield may hold the robot (or the pose be missing) before the goal is aborted",
        read_only: false,
        constraints: ">= 0",
    },
    ParamSpec {
        name: "follow_path_layout",
        description: "FollowPath goal and feedback layout: jazzy (Jazzy/Kilted) or rolling (path_handler_id, TrackingFeedback)",
        read_only: true,
        constraints: "jazzy | rolling",
    },
];

fn count(n: usize) -> ParamValue {
    ParamValue::Integer(i64::try_from(n).unwrap_or(i64::MAX))
}

/// Looks a parameter up in the table.
pub fn spec(name: &str) -> Option<&'static ParamSpec> {
    SPECS.iter().find(|s| s.name == name)
}

/// Why a parameter was not set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("no parameter `{0}`")]
    Unknown(String),
    #[error("parameter `{0}` is read-only")]
    ReadOnly(String),
    #[error("parameter `{name}` is {expected}, got {got}")]
    WrongType {
        name: String,
        expected: &'static str,
        got: &'static str,
    },
    #[error("parameter `{name}`: {reason}")]
    Invalid { name: String, reason: String },
}

/// Why a `--params-file` could not be applied.
#[derive(Debug, thiserror::Error)]
pub enum ParamsFileError {
    #[error("cannot read params file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: not a ROS 2 parameter file: {message}")]
    Layout { path: PathBuf, message: String },
    #[error("{path}: key `{section}.ros__parameters.{key}`: {reason}")]
    Key {
        path: PathBuf,
        section: String,
        key: String,
        reason: String,
    },
}

/// One node's section of a params file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSection {
    #[serde(rename = "ros__parameters")]
    parameters: BTreeMap<String, serde_yaml::Value>,
}

impl Default for NodeParams {
    fn default() -> Self {
        NodeParams {
            model_path: PathBuf::from(DEFAULT_MODEL),
            save_model_path: PathBuf::new(),
            frame_id: "map".into(),
            base_frame_id: "base_link".into(),
            units_per_metre: 1.0,
            control_rate_hz: 20.0,
            max_speed: 0.5,
            max_angular_speed: 1.5,
            drive: Drive::Holonomic,
            cmd_vel_stamped: false,
            pose_timeout_s: 0.5,
            require_obstacles: true,
            obstacles_timeout_s: 0.0,
            learning: false,
            version: None,
            seed: 0,
            subgoal_tolerance: 0.3,
            stuck_timeout_s: 10.0,
            log_path: None,
            room: Room::PAPER,
            service_mapping: MappingChoice::Auto,
            use_sim_time: false,
            online: OnlineConfig::default(),
            pose_source: PoseSource::Topic,
            transform_tolerance: 0.5,
            obstacle_source: ObstacleSource::Topic,
            scan: ScanParams::default(),
            safety_shield: true,
            safety_margin: 0.2,
            safety_ttc_s: 1.0,
            failure_tolerance: 2.0,
            follow_path_layout: FollowPathLayout::Jazzy,
        }
    }
}

fn positive(name: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ParamError::Invalid {
            name: name.into(),
            reason: format!("must be a finite number > 0, got {v}"),
        })
    }
}

fn non_negative(name: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ParamError::Invalid {
            name: name.into(),
            reason: format!("must be a finite number >= 0, got {v}"),
        })
    }
}

/// A value given for a parameter, read as the type and range the parameter wants.
struct Given<'a> {
    name: &'a str,
    value: &'a ParamValue,
}

impl Given<'_> {
    fn wrong(&self, expected: &'static str) -> ParamError {
        ParamError::WrongType {
            name: self.name.into(),
            expected,
            got: self.value.type_name(),
        }
    }

    fn invalid(&self, reason: String) -> ParamError {
        ParamError::Invalid {
            name: self.name.into(),
            reason,
        }
    }

    /// A double; an integer is taken as one.
    fn double(&self) -> Result<f64, ParamError> {
        match self.value {
            ParamValue::Double(d) => Ok(*d),
            ParamValue::Integer(i) => Ok(*i as f64),
            _ => Err(self.wrong("double")),
        }
    }

    fn boolean(&self) -> Result<bool, ParamError> {
        match self.value {
            ParamValue::Bool(b) => Ok(*b),
            _ => Err(self.wrong("bool")),
        }
    }

    fn string(&self) -> Result<String, ParamError> {
        match self.value {
            ParamValue::String(s) => Ok(s.clone()),
            _ => Err(self.wrong("string")),
        }
    }

    fn non_empty_string(&self) -> Result<String, ParamError> {
        let s = self.string()?;
        if s.is_empty() {
            return Err(self.invalid("must not be empty".into()));
        }
        Ok(s)
    }

    /// A frame name, without a leading `/`, not empty.
    fn frame(&self) -> Result<String, ParamError> {
        let s = self.string()?;
        let s = s.trim_start_matches('/').to_string();
        if s.is_empty() {
            Err(self.invalid("must not be empty".into()))
        } else {
            Ok(s)
        }
    }

    /// A positive rate up to 1000 Hz.
    fn control_rate(&self) -> Result<f64, ParamError> {
        let r = positive(self.name, self.double()?)?;
        if r > 1000.0 {
            return Err(self.invalid(format!("must be <= 1000, got {r}")));
        }
        Ok(r)
    }

    fn drive(&self) -> Result<Drive, ParamError> {
        match self.string()?.as_str() {
            "holonomic" => Ok(Drive::Holonomic),
            "differential" => Ok(Drive::Differential),
            other => Err(self.invalid(format!("must be holonomic or differential, got `{other}`"))),
        }
    }

    /// A version, or none for an empty string.
    fn version(&self) -> Result<Option<Version>, ParamError> {
        let s = self.string()?;
        if s.trim().is_empty() {
            return Ok(None);
        }
        s.parse::<Version>()
            .map(Some)
            .map_err(|e| self.invalid(e.to_string()))
    }

    /// A non-negative integer.
    fn seed(&self) -> Result<u64, ParamError> {
        match self.value {
            ParamValue::Integer(i) if *i >= 0 => Ok(*i as u64),
            ParamValue::Integer(i) => Err(self.invalid(format!("must be >= 0, got {i}"))),
            _ => Err(self.wrong("integer")),
        }
    }

    /// An integer >= 1.
    fn count(&self) -> Result<usize, ParamError> {
        match self.value {
            ParamValue::Integer(i) if *i >= 1 => {
                usize::try_from(*i).map_err(|_| self.invalid(format!("must fit in usize, got {i}")))
            }
            ParamValue::Integer(i) => Err(self.invalid(format!("must be >= 1, got {i}"))),
            _ => Err(self.wrong("integer")),
        }
    }

    /// A path, or none for an empty string.
    fn optional_path(&self) -> Result<Option<PathBuf>, ParamError> {
        let s = self.string()?;
        Ok(if s.is_empty() {
            None
        } else {
            Some(PathBuf::from(s))
        })
    }

    /// `[x0, y0, x1, y1]`, finite, with x0 < x1 and y0 < y1.
    fn room(&self) -> Result<Room, ParamError> {
        let v = match self.value {
            ParamValue::DoubleArray(v) => v,
            _ => return Err(self.wrong("double array")),
        };
        match v.as_slice() {
            [x0, y0, x1, y1] if v.iter().all(|x| x.is_finite()) && x0 < x1 && y0 < y1 => Ok(Room {
                x0: *x0,
                y0: *y0,
                x1: *x1,
                y1: *y1,
            }),
            _ => Err(self.invalid(format!(
                "must be [x0, y0, x1, y1] with x0 < x1, y0 < y1, got {v:?}"
            ))),
        }
    }

    fn service_mapping(&self) -> Result<MappingChoice, ParamError> {
        match self.string()?.as_str() {
            "auto" => Ok(MappingChoice::Auto),
            "fastrtps" => Ok(MappingChoice::FastRtps),
            "cyclonedds" => Ok(MappingChoice::CycloneDds),
            "both" => Ok(MappingChoice::Both),
            other => Err(self.invalid(format!(
                "must be auto, fastrtps, cyclonedds or both, got `{other}`"
            ))),
        }
    }

    fn pose_source(&self) -> Result<PoseSource, ParamError> {
        match self.string()?.as_str() {
            "topic" => Ok(PoseSource::Topic),
            "tf" => Ok(PoseSource::Tf),
            other => Err(self.invalid(format!("must be topic or tf, got `{other}`"))),
        }
    }

    fn obstacle_source(&self) -> Result<ObstacleSource, ParamError> {
        match self.string()?.as_str() {
            "topic" => Ok(ObstacleSource::Topic),
            "scan" => Ok(ObstacleSource::Scan),
            "both" => Ok(ObstacleSource::Both),
            other => Err(self.invalid(format!("must be topic, scan or both, got `{other}`"))),
        }
    }

    fn follow_path_layout(&self) -> Result<FollowPathLayout, ParamError> {
        match self.string()?.as_str() {
            "jazzy" => Ok(FollowPathLayout::Jazzy),
            "rolling" => Ok(FollowPathLayout::Rolling),
            other => Err(self.invalid(format!("must be jazzy or rolling, got `{other}`"))),
        }
    }

    /// An integer of at least 2 (a group of points).
    fn group_points(&self) -> Result<usize, ParamError> {
        match self.value {
            ParamValue::Integer(i) if *i >= 2 => Ok(*i as usize),
            ParamValue::Integer(i) => Err(self.invalid(format!("must be >= 2, got {i}"))),
            _ => Err(self.wrong("integer")),
        }
    }
}

impl NodeParams {
    /// The value of a parameter.
    pub fn get(&self, name: &str) -> Option<ParamValue> {
        use ParamValue as V;
        let path = |p: &Path| V::String(p.display().to_string());
        Some(match name {
            "model_path" => path(&self.model_path),
            "save_model_path" => path(&self.save_model_path),
            "frame_id" => V::String(self.frame_id.clone()),
            "base_frame_id" => V::String(self.base_frame_id.clone()),
            "units_per_metre" => V::Double(self.units_per_metre),
            "control_rate_hz" => V::Double(self.control_rate_hz),
            "max_speed" => V::Double(self.max_speed),
            "max_angular_speed" => V::Double(self.max_angular_speed),
            "drive" => V::String(match self.drive {
                Drive::Holonomic => "holonomic".into(),
                Drive::Differential => "differential".into(),
            }),
            "cmd_vel_stamped" => V::Bool(self.cmd_vel_stamped),
            "pose_timeout_s" => V::Double(self.pose_timeout_s),
            "require_obstacles" => V::Bool(self.require_obstacles),
            "obstacles_timeout_s" => V::Double(self.obstacles_timeout_s),
            "learning" => V::Bool(self.learning),
            "version" => V::String(self.version.map(|v| v.to_string()).unwrap_or_default()),
            "seed" => V::Integer(i64::try_from(self.seed).unwrap_or(i64::MAX)),
            "subgoal_tolerance" => V::Double(self.subgoal_tolerance),
            "stuck_timeout_s" => V::Double(self.stuck_timeout_s),
            "log_path" => V::String(
                self.log_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
            ),
            "room" => V::DoubleArray(vec![self.room.x0, self.room.y0, self.room.x1, self.room.y1]),
            "service_mapping" => V::String(
                match self.service_mapping {
                    MappingChoice::Auto => "auto",
                    MappingChoice::FastRtps => "fastrtps",
                    MappingChoice::CycloneDds => "cyclonedds",
                    MappingChoice::Both => "both",
                }
                .into(),
            ),
            "use_sim_time" => V::Bool(self.use_sim_time),
            "online_sigma_initial" => V::Double(self.online.sigma_initial),
            "online_sigma_max" => V::Double(self.online.sigma_max),
            "online_situation_radius" => V::Double(self.online.situation_radius),
            "online_deterministic_episodes" => count(self.online.deterministic_episodes),
            "online_stochastic_episodes" => count(self.online.stochastic_episodes),
            "online_probation_episodes" => count(self.online.probation_episodes),
            "online_learn_below_score" => V::Double(self.online.learn_below),
            "pose_source" => V::String(
                match self.pose_source {
                    PoseSource::Topic => "topic",
                    PoseSource::Tf => "tf",
                }
                .into(),
            ),
            "global_frame" => V::String(self.frame_id.clone()),
            "robot_base_frame" => V::String(self.base_frame_id.clone()),
            "transform_tolerance" => V::Double(self.transform_tolerance),
            "obstacle_source" => V::String(
                match self.obstacle_source {
                    ObstacleSource::Topic => "topic",
                    ObstacleSource::Scan => "scan",
                    ObstacleSource::Both => "both",
                }
                .into(),
            ),
            "scan_min_group_points" => V::Integer(self.scan.min_group_points as i64),
            "scan_max_group_distance" => V::Double(self.scan.max_group_distance),
            "scan_distance_proportion" => V::Double(self.scan.distance_proportion),
            "scan_max_split_distance" => V::Double(self.scan.max_split_distance),
            "scan_max_merge_separation" => V::Double(self.scan.max_merge_separation),
            "scan_max_merge_spread" => V::Double(self.scan.max_merge_spread),
            "scan_max_circle_radius" => V::Double(self.scan.max_circle_radius),
            "scan_radius_enlargement" => V::Double(self.scan.radius_enlargement),
            "safety_shield" => V::Bool(self.safety_shield),
            "safety_margin" => V::Double(self.safety_margin),
            "safety_ttc_s" => V::Double(self.safety_ttc_s),
            "failure_tolerance" => V::Double(self.failure_tolerance),
            "follow_path_layout" => V::String(
                match self.follow_path_layout {
                    FollowPathLayout::Jazzy => "jazzy",
                    FollowPathLayout::Rolling => "rolling",
                }
                .into(),
            ),
            _ => return None,
        })
    }

    /// Sets a parameter after checking its type and value. `at_run_time` refuses read-only
    /// parameters (they can be given at start-up only).
    pub fn set(
        &mut self,
        name: &str,
        value: &ParamValue,
        at_run_time: bool,
    ) -> Result<(), ParamError> {
        let spec = spec(name).ok_or_else(|| ParamError::Unknown(name.into()))?;
        if at_run_time && spec.read_only {
            return Err(ParamError::ReadOnly(name.into()));
        }
        let v = Given { name, value };
        let mut next = self.clone();
        match name {
            "model_path" => next.model_path = PathBuf::from(v.non_empty_string()?),
            "save_model_path" => next.save_model_path = PathBuf::from(v.string()?),
            "frame_id" => next.frame_id = v.frame()?,
            "base_frame_id" => next.base_frame_id = v.frame()?,
            "units_per_metre" => next.units_per_metre = positive(name, v.double()?)?,
            "control_rate_hz" => next.control_rate_hz = v.control_rate()?,
            "max_speed" => next.max_speed = positive(name, v.double()?)?,
            "max_angular_speed" => next.max_angular_speed = positive(name, v.double()?)?,
            "drive" => next.drive = v.drive()?,
            "cmd_vel_stamped" => next.cmd_vel_stamped = v.boolean()?,
            "pose_timeout_s" => next.pose_timeout_s = positive(name, v.double()?)?,
            "require_obstacles" => next.require_obstacles = v.boolean()?,
            "obstacles_timeout_s" => next.obstacles_timeout_s = non_negative(name, v.double()?)?,
            "learning" => next.learning = v.boolean()?,
            "version" => next.version = v.version()?,
            "seed" => next.seed = v.seed()?,
            "subgoal_tolerance" => next.subgoal_tolerance = positive(name, v.double()?)?,
            "stuck_timeout_s" => next.stuck_timeout_s = non_negative(name, v.double()?)?,
            "log_path" => next.log_path = v.optional_path()?,
            "room" => next.room = v.room()?,
            "service_mapping" => next.service_mapping = v.service_mapping()?,
            "use_sim_time" => next.use_sim_time = v.boolean()?,
            "online_sigma_initial" => next.online.sigma_initial = positive(name, v.double()?)?,
            "online_sigma_max" => next.online.sigma_max = positive(name, v.double()?)?,
            "online_situation_radius" => {
                next.online.situation_radius = positive(name, v.double()?)?
            }
            "online_deterministic_episodes" => next.online.deterministic_episodes = v.count()?,
            "online_stochastic_episodes" => next.online.stochastic_episodes = v.count()?,
            "online_probation_episodes" => next.online.probation_episodes = v.count()?,
            "online_learn_below_score" => {
                let b = v.double()?;
                if !(b.is_finite() && b > -1.0 && b <= 1.0) {
                    return Err(v.invalid(format!("must lie in (-1, 1], got {b}")));
                }
                next.online.learn_below = b;
            }
            "pose_source" => next.pose_source = v.pose_source()?,
            "global_frame" => next.frame_id = v.frame()?,
            "robot_base_frame" => next.base_frame_id = v.frame()?,
            "transform_tolerance" => next.transform_tolerance = non_negative(name, v.double()?)?,
            "obstacle_source" => next.obstacle_source = v.obstacle_source()?,
            "scan_min_group_points" => next.scan.min_group_points = v.group_points()?,
            "scan_max_group_distance" => {
                next.scan.max_group_distance = positive(name, v.double()?)?
            }
            "scan_distance_proportion" => {
                next.scan.distance_proportion = non_negative(name, v.double()?)?
            }
            "scan_max_split_distance" => {
                next.scan.max_split_distance = positive(name, v.double()?)?
            }
            "scan_max_merge_separation" => {
                next.scan.max_merge_separation = non_negative(name, v.double()?)?
            }
            "scan_max_merge_spread" => {
                next.scan.max_merge_spread = non_negative(name, v.double()?)?
            }
            "scan_max_circle_radius" => next.scan.max_circle_radius = positive(name, v.double()?)?,
            "scan_radius_enlargement" => {
                next.scan.radius_enlargement = non_negative(name, v.double()?)?
            }
            "safety_shield" => next.safety_shield = v.boolean()?,
            "safety_margin" => next.safety_margin = non_negative(name, v.double()?)?,
            "safety_ttc_s" => next.safety_ttc_s = non_negative(name, v.double()?)?,
            "failure_tolerance" => next.failure_tolerance = non_negative(name, v.double()?)?,
            "follow_path_layout" => next.follow_path_layout = v.follow_path_layout()?,
            _ => return Err(ParamError::Unknown(name.into())),
        }
        *self = next;
        Ok(())
    }

    /// Applies the sections of a ROS 2 params file that address this node: `/**`, `**`,
    /// the node's name, or its fully qualified name. Wildcard sections come first, so a
    /// section naming the node wins.
    pub fn apply_file(
        &mut self,
        path: &Path,
        node_name: &str,
        fq_name: &str,
    ) -> Result<(), ParamsFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| ParamsFileError::Io {
            path: path.into(),
            source,
        })?;
        self.apply_file_text(&text, path, node_name, fq_name)
    }

    /// [`apply_file`](Self::apply_file) on text already read.
    pub fn apply_file_text(
        &mut self,
        text: &str,
        path: &Path,
        node_name: &str,
        fq_name: &str,
    ) -> Result<(), ParamsFileError> {
        let layout = |message: String| ParamsFileError::Layout {
            path: path.into(),
            message,
        };
        let top: BTreeMap<String, serde_yaml::Value> =
            serde_yaml::from_str(text).map_err(|e| layout(e.to_string()))?;
        let fq_trim = fq_name.trim_start_matches('/');
        let mut sections: Vec<(&String, &serde_yaml::Value)> = top
            .iter()
            .filter(|(k, _)| {
                let k = k.trim_start_matches('/');
                k == "**" || k == node_name || k == fq_trim
            })
            .collect();
        sections.sort_by_key(|(k, _)| !k.contains("**"));
        for (section, value) in sections {
            let raw: RawSection = serde_yaml::from_value(value.clone())
                .map_err(|e| layout(format!("section `{section}`: {e}")))?;
            for (key, v) in &raw.parameters {
                let key_err = |reason: String| ParamsFileError::Key {
                    path: path.into(),
                    section: section.clone(),
                    key: key.clone(),
                    reason,
                };
                let pv = ParamValue::from_yaml(v).map_err(key_err)?;
                self.set(key, &pv, false)
                    .map_err(|e| key_err(e.to_string()))?;
            }
        }
        Ok(())
    }

    /// The settings of on-line learning.
    pub fn online_config(&self) -> OnlineConfig {
        self.online
    }

    /// The path ~/save_model writes to.
    pub fn effective_save_path(&self) -> PathBuf {
        if !self.save_model_path.as_os_str().is_empty() {
            return self.save_model_path.clone();
        }
        let stem = self
            .model_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "model".into());
        self.model_path
            .with_file_name(format!("{stem}.learned.yaml"))
    }

    /// The room in model workspace units.
    pub fn room_units(&self) -> Room {
        let u = self.units_per_metre;
        Room {
            x0: self.room.x0 * u,
            y0: self.room.y0 * u,
            x1: self.room.x1 * u,
            y1: self.room.y1 * u,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shield_defaults_that_evaluate_uses_are_the_nodes() {
        // `experiment evaluate`'s shield rows drive a step-target robot with these.
        use crate::robot::safety_shield::{Holonomic, Shield};
        let p = NodeParams::default();
        assert_eq!(p.safety_margin, Shield::NODE_DEFAULT.margin);
        assert_eq!(p.safety_ttc_s, Shield::NODE_DEFAULT.ttc_s);
        assert_eq!(1.0 / p.control_rate_hz, Holonomic::NODE_DEFAULT.period);
        assert_eq!(p.max_speed, Holonomic::NODE_DEFAULT.max_speed);
        assert_eq!(p.drive, Drive::Holonomic);
        assert_eq!(p.units_per_metre, 1.0);
        assert!(p.safety_shield);
    }

    #[test]
    fn every_spec_has_a_value_and_round_trips() {
        let p = NodeParams::default();
        for s in SPECS {
            let v = p.get(s.name).unwrap_or_else(|| panic!("{}", s.name));
            let mut q = p.clone();
            if s.name == "model_path" {
                continue;
            }
            q.set(s.name, &v, false)
                .unwrap_or_else(|e| panic!("{}: {e}", s.name));
            assert_eq!(q, p, "{}", s.name);
        }
    }

    #[test]
    fn bad_values_are_refused_with_a_reason_and_leave_the_params_alone() {
        let mut p = NodeParams::default();
        let before = p.clone();
        let e = p
            .set("max_speed", &ParamValue::Double(-1.0), true)
            .unwrap_err();
        assert!(e.to_string().contains("> 0"), "{e}");
        let e = p
            .set("max_speed", &ParamValue::String("fast".into()), true)
            .unwrap_err();
        assert_eq!(
            e,
            ParamError::WrongType {
                name: "max_speed".into(),
                expected: "double",
                got: "string"
            }
        );
        let e = p
            .set("drive", &ParamValue::String("tank".into()), true)
            .unwrap_err();
        assert!(e.to_string().contains("holonomic or differential"));
        let e = p
            .set(
                "room",
                &ParamValue::DoubleArray(vec![0.0, 0.0, -1.0, 5.0]),
                true,
            )
            .unwrap_err();
        assert!(matches!(e, ParamError::Invalid { .. }));
        assert_eq!(
            p.set("nope", &ParamValue::Bool(true), true),
            Err(ParamError::Unknown("nope".into()))
        );
        assert_eq!(
            p.set("seed", &ParamValue::Integer(3), true),
            Err(ParamError::ReadOnly("seed".into()))
        );
        assert_eq!(p, before);
        p.set("seed", &ParamValue::Integer(3), false).unwrap();
        assert_eq!(p.seed, 3);
        p.set("max_speed", &ParamValue::Integer(2), true).unwrap();
        assert_eq!(p.max_speed, 2.0);
    }

    #[test]
    fn params_file_sections_apply_in_order_and_name_the_bad_key() {
        let text = "/**:\n  ros__parameters:\n    frame_id: odom\n    max_speed: 0.2\nreflex_nav:\n  ros__parameters:\n    max_speed: 0.7\n    drive: differential\nother_node:\n  ros__parameters:\n    bogus: 1\n";
        let mut p = NodeParams::default();
        p.apply_file_text(text, Path::new("f.yaml"), "reflex_nav", "/reflex_nav")
            .unwrap();
        assert_eq!(p.frame_id, "odom");
        assert_eq!(p.max_speed, 0.7);
        assert_eq!(p.drive, Drive::Differential);

        let bad = "reflex_nav:\n  ros__parameters:\n    max_sped: 0.7\n";
        let e = NodeParams::default()
            .apply_file_text(bad, Path::new("f.yaml"), "reflex_nav", "/reflex_nav")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "f.yaml: key `reflex_nav.ros__parameters.max_sped`: no parameter `max_sped`"
        );
        let bad = "reflex_nav:\n  parameters:\n    max_speed: 0.7\n";
        let e = NodeParams::default()
            .apply_file_text(bad, Path::new("f.yaml"), "reflex_nav", "/reflex_nav")
            .unwrap_err();
        assert!(matches!(e, ParamsFileError::Layout { .. }), "{e}");
    }

    #[test]
    fn shipped_params_file_is_valid() {
        let mut p = NodeParams::default();
        p.apply_file(
            Path::new(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/config/reflex_nav.yaml"
            )),
            "reflex_nav",
            "/reflex_nav",
        )
        .unwrap();
        assert_eq!(p.frame_id, "map");
    }

    #[test]
    fn tf_and_scan_parameters_are_checked_and_aliases_share_one_value() {
        let mut p = NodeParams::default();
        assert_eq!(p.pose_source, PoseSource::Topic);
        assert_eq!(p.obstacle_source, ObstacleSource::Topic);
        p.set("pose_source", &ParamValue::String("tf".into()), false)
            .unwrap();
        p.set("obstacle_source", &ParamValue::String("both".into()), false)
            .unwrap();
        assert_eq!(
            (p.pose_source, p.obstacle_source),
            (PoseSource::Tf, ObstacleSource::Both)
        );
        assert_eq!(
            p.set("pose_source", &ParamValue::String("topic".into()), true),
            Err(ParamError::ReadOnly("pose_source".into()))
        );
        assert!(
            p.set(
                "obstacle_source",
                &ParamValue::String("lidar".into()),
                false
            )
            .is_err()
        );
        p.set("global_frame", &ParamValue::String("/odom".into()), true)
            .unwrap();
        assert_eq!(p.frame_id, "odom");
        assert_eq!(p.get("frame_id"), p.get("global_frame"));
        p.set("robot_base_frame", &ParamValue::String("base".into()), true)
            .unwrap();
        assert_eq!(p.base_frame_id, "base");
        assert!(
            p.set("scan_min_group_points", &ParamValue::Integer(1), true)
                .is_err()
        );
        p.set("scan_max_circle_radius", &ParamValue::Double(1.2), true)
            .unwrap();
        assert_eq!(p.scan.max_circle_radius, 1.2);
        assert!(
            p.set("transform_tolerance", &ParamValue::Double(-0.1), true)
                .is_err()
        );
        let rolling = ParamValue::String("rolling".into());
        assert_eq!(
            p.set("follow_path_layout", &rolling, true),
            Err(ParamError::ReadOnly("follow_path_layout".into()))
        );
        let humble = ParamValue::String("humble".into());
        assert!(p.set("follow_path_layout", &humble, false).is_err());
        p.set("follow_path_layout", &rolling, false).unwrap();
        assert_eq!(p.follow_path_layout, FollowPathLayout::Rolling);
    }

    #[test]
    fn arg_values_are_read_as_yaml() {
        assert_eq!(ParamValue::from_arg("0.5"), Ok(ParamValue::Double(0.5)));
        assert_eq!(ParamValue::from_arg("3"), Ok(ParamValue::Integer(3)));
        assert_eq!(ParamValue::from_arg("true"), Ok(ParamValue::Bool(true)));
        assert_eq!(
            ParamValue::from_arg("map"),
            Ok(ParamValue::String("map".into()))
        );
        assert_eq!(
            ParamValue::from_arg("[0, 0, 5.5, 5]"),
            Ok(ParamValue::DoubleArray(vec![0.0, 0.0, 5.5, 5.0]))
        );
    }
}
