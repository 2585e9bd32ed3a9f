//! The node's ROS 2 parameters: their table (name, type, default, description, read-only),
//! one validated struct, and the `--params-file` YAML layout (`reflex_nav: ros__parameters:`).
//!
//! Every way a parameter is set — file, `-p name:=value`, the parameter services at run
//! time — goes through [`NodeParams::set`], so a bad value is refused with the same reason
//! everywhere. Distances are metres, rates hertz, times seconds.

use super::param_spec::{Bound, Interval, ParamSpec, Rule, Slot, Words, slot_of};
use crate::pathfinder::version::Version;
use crate::robot::footprint::Footprint;
use crate::robot::goal_checker::GoalParams;
use crate::robot::grid_obstacles::GridParams;
use crate::robot::motion::{Limits, Tracking};
use crate::robot::obstacle_tracker::TrackParams;
use crate::robot::progress_checker::ProgressParams;
use crate::robot::scan_obstacles::ScanParams;
use crate::training::model::DEFAULT_MODEL;
use crate::training::online_learning::OnlineConfig;
use crate::world::geometry::Room;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use super::param_spec::ParamError;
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

/// Where the obstacles come from: any of three sources, whose obstacles the node takes
/// together (`obstacle_source`: `topic`, `scan`, `costmap`, or several joined by `+`;
/// `both` is `topic+scan`, `all` the three).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObstacleSource {
    /// `obstacles` (CircleObstacleArray).
    pub topic: bool,
    /// Circles and walls built from `scan` (LaserScan), see `crate::robot::scan_obstacles`.
    pub scan: bool,
    /// Circles and walls built from `costmap` (OccupancyGrid), see
    /// `crate::robot::grid_obstacles`.
    pub costmap: bool,
}

impl ObstacleSource {
    pub const TOPIC: ObstacleSource = ObstacleSource::of(true, false, false);
    pub const SCAN: ObstacleSource = ObstacleSource::of(false, true, false);
    pub const COSTMAP: ObstacleSource = ObstacleSource::of(false, false, true);
    pub const BOTH: ObstacleSource = ObstacleSource::of(true, true, false);

    const fn of(topic: bool, scan: bool, costmap: bool) -> ObstacleSource {
        ObstacleSource {
            topic,
            scan,
            costmap,
        }
    }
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
    /// m/s² while speeding up (0: unlimited).
    pub max_accel: f64,
    /// m/s² while slowing down, a magnitude (0: unlimited).
    pub max_decel: f64,
    /// rad/s² (0: unlimited).
    pub max_angular_accel: f64,
    /// Differential drive: ω = heading error / this (s), capped.
    pub heading_time_constant_s: f64,
    /// Differential drive: no forward speed at or beyond this heading error (rad).
    pub rotate_to_heading_min_angle: f64,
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
    /// With a model that has `strategy.escape`: no progress for this long (s) and the robot
    /// follows the boundary of the obstacle nearest then (0: never).
    pub escape_patience_s: f64,
    /// Steps of the deterministic path-finder rolled forward from the step taken, shown on
    /// `local_plan` (0: no local plan).
    pub local_plan_steps: usize,
    pub log_path: Option<PathBuf>,
    /// The room (m), whose walls count in the step clearance and collisions (D6); None: no
    /// walls but the perceived ones.
    pub room: Option<Room>,
    pub service_mapping: MappingChoice,
    pub use_sim_time: bool,
    pub pose_source: PoseSource,
    /// A transform older than this (s, by its stamp on the node's clock) stops the robot;
    /// a scan may use the newest transform when stamped at most this much after it.
    pub transform_tolerance: f64,
    pub obstacle_source: ObstacleSource,
    /// The scan → circles and walls detector (`scan_*` parameters).
    pub scan: ScanParams,
    /// How the scan's obstacles are kept steady from scan to scan (`scan_track_*`).
    pub scan_track: TrackParams,
    /// The occupancy grid → obstacles converter (`costmap_*`).
    pub costmap: GridParams,
    /// The robot's radius (m, Nav2's `robot_radius`); unused when `footprint` is set.
    pub robot_radius: f64,
    /// The robot's footprint (Nav2's `footprint`), used through its circumscribed radius.
    pub footprint: Option<Footprint>,
    /// On-line learning across episodes (`online_*`, [`crate::training::online_learning`]).
    pub online: OnlineConfig,
    /// The safety shield (issue 10 §4, `crate::robot::safety_shield`): on by default in the node.
    pub safety_shield: bool,
    /// Clearance (m) the shield keeps from every obstacle and wall, beyond the body.
    pub safety_margin: f64,
    /// Time to collision (s) under which the shield scales the speed down (0: never).
    pub safety_ttc_s: f64,
    /// FollowPath: how long (s) the shield may hold the robot, or the pose be missing,
    /// before the goal is aborted (NO_VALID_CONTROL, TF_ERROR).
    pub failure_tolerance: f64,
    pub follow_path_layout: FollowPathLayout,
    /// A managed (lifecycle) node: up Unconfigured, driving only while Active (`lifecycle`).
    pub managed: bool,
    /// Managed: `goal_pose` and `plan` drive the robot too (off: only FollowPath does).
    pub goal_topics_when_managed: bool,
    /// Managed: seconds between bond heartbeats while Active (0: no bond).
    pub bond_heartbeat_period: f64,
    /// FollowPath: the `controller_id` the node answers to; default `FollowPath` (Nav2's
    /// bringup and default behaviour trees).
    pub controller_id: String,
    /// FollowPath: the `goal_checker_id` it answers to; default `general_goal_checker`
    /// (nav2_bringup's nav2_params.yaml).
    pub goal_checker_id: String,
    /// FollowPath: the `progress_checker_id` it answers to; default `progress_checker`;
    /// empty: no progress checker (as controller_server with none loaded).
    pub progress_checker_id: String,
    /// FollowPath: Nav2's SimpleProgressChecker (`required_movement_radius` 0.5 m,
    /// `movement_time_allowance` 10 s).
    pub progress: ProgressParams,
    /// FollowPath: Nav2's SimpleGoalChecker (`xy_goal_tolerance` 0.25 m,
    /// `yaw_goal_tolerance` 0.25 rad, `stateful` true).
    pub goal_check: GoalParams,
}

/// No room: walls at infinity, which no step reaches (`room: []`).
pub const UNBOUNDED: Room = Room {
    x0: f64::NEG_INFINITY,
    y0: f64::NEG_INFINITY,
    x1: f64::INFINITY,
    y1: f64::INFINITY,
};

/// Read-only: given at start-up only, refused at run time.
const RO: bool = true;
/// Settable at run time too.
const RW: bool = false;

/// One declared parameter: its name, the field its value lives in (`online.sigma_max`),
/// its [`Rule`], read-only flag, description and, optionally, a note on what it accepts.
macro_rules! param {
    ($name:literal, $($at:ident).+, $rule:expr, $ro:expr, $doc:literal $(, note: $note:literal)?) => {
        ParamSpec {
            name: $name,
            description: $doc,
            read_only: $ro,
            rule: $rule,
            note: concat!($($note)?),
            slot: slot_of(|p: &NodeParams| &p.$($at).+),
            get: |p| Slot::read(&p.$($at).+),
            set: |p, given, rule| {
                p.$($at).+ = Slot::parse(given, rule)?;
                Ok(())
            },
        }
    };
}

/// `> lo, <= hi`.
const fn above_up_to(lo: f64, hi: f64) -> Rule {
    Rule::Real(Interval {
        lo: Bound::Open(lo),
        hi: Bound::Closed(hi),
    })
}

const POSITIVE: Rule = Rule::POSITIVE;
const NON_NEGATIVE: Rule = Rule::NON_NEGATIVE;

/// The parameters, in listing order: the one declaration of each.
pub const SPECS: &[ParamSpec<NodeParams>] = &[
    param! {
        "model_path", model_path, Rule::NonEmpty, RO,
        "Model file (YAML) whose step generator drives the robot",
        note: "a readable reflex-nav model file"
    },
    param! {
        "save_model_path", save_model_path, Rule::Any, RW,
        "Where ~/save_model writes the current model (empty: beside model_path, .learned.yaml)",
        note: "a writable file path"
    },
    param! {
        "frame_id", frame_id, Rule::Frame, RW,
        "Frame of poses, goals, plans and obstacles; other frames are rejected"
    },
    param! {
        "base_frame_id", base_frame_id, Rule::Frame, RW,
        "Frame of cmd_vel when stamped (the robot's base)"
    },
    param! {
        "units_per_metre", units_per_metre, POSITIVE, RW,
        "Model workspace units per metre"
    },
    param! {
        "control_rate_hz", control_rate_hz, above_up_to(0.0, 1000.0), RO,
        "Most steps per second; also the watchdog rate"
    },
    param! {
        "max_speed", max_speed, POSITIVE, RW,
        "Cap on the linear speed (m/s)"
    },
    param! {
        "max_angular_speed", max_angular_speed, POSITIVE, RW,
        "Cap on the angular speed of differential drive (rad/s)"
    },
    param! {
        "max_accel", max_accel, NON_NEGATIVE, RW,
        "Linear acceleration limit (m/s^2) from the current velocity (odom's twist when fresh, else the last command; 0: unlimited)"
    },
    param! {
        "max_decel", max_decel, NON_NEGATIVE, RW,
        "Linear deceleration limit (m/s^2, a magnitude; 0: unlimited); a hold still stops at once"
    },
    param! {
        "max_angular_accel", max_angular_accel, NON_NEGATIVE, RW,
        "Angular acceleration limit (rad/s^2; 0: unlimited)"
    },
    param! {
        "heading_time_constant_s", heading_time_constant_s, above_up_to(0.0, 10.0), RW,
        "Differential drive: omega = heading error / this (s), capped at max_angular_speed"
    },
    param! {
        "rotate_to_heading_min_angle", rotate_to_heading_min_angle, above_up_to(0.0, std::f64::consts::PI), RW,
        "Differential drive: the speed falls with the heading error to 0 at this angle (rad); beyond it the robot turns in place"
    },
    param! {
        "drive", drive, Rule::Any, RW,
        "holonomic (vx, vy) or differential (v, omega)"
    },
    param! {
        "cmd_vel_stamped", cmd_vel_stamped, Rule::Any, RO,
        "Publish geometry_msgs/TwistStamped instead of Twist"
    },
    param! {
        "pose_timeout_s", pose_timeout_s, POSITIVE, RW,
        "A pose older than this stops the robot"
    },
    param! {
        "require_obstacles", require_obstacles, Rule::Any, RW,
        "Stop until an obstacle message has arrived"
    },
    param! {
        "obstacles_timeout_s", obstacles_timeout_s, NON_NEGATIVE, RW,
        "Obstacles older than this stop the robot (0: any age)"
    },
    param! {
        "learning", learning, Rule::Any, RW,
        "On-line learning (same as ~/set_learning)"
    },
    param! {
        "version", version, Rule::Any, RO,
        "Learning-rule version B,E (Table 3); empty: the model's"
    },
    param! {
        "seed", seed, Rule::AtLeast(0), RO,
        "Seed of the stochastic units"
    },
    param! {
        "subgoal_tolerance", subgoal_tolerance, POSITIVE, RW,
        "Distance (m) within which a plan waypoint counts as reached"
    },
    param! {
        "stuck_timeout_s", stuck_timeout_s, NON_NEGATIVE, RW,
        "No progress for this long is reported as stuck (0: never)"
    },
    param! {
        "escape_patience_s", escape_patience_s, NON_NEGATIVE, RW,
        "With a model that has strategy.escape (the default model): after this long without progress the robot follows the boundary of the obstacle nearest then, keeping to it, until closer to the goal than where it got stuck (0: never)"
    },
    param! {
        "local_plan_steps", local_plan_steps, Rule::IntIn(0, 200), RW,
        "Steps the deterministic path-finder would take next, from the step taken, published on local_plan each step (0: none)"
    },
    param! {
        "log_path", log_path, Rule::Any, RO,
        "rosbag2 (MCAP) directory the node logs its inputs and outputs to (empty: none)",
        note: "a directory that does not exist yet (or is empty), or empty"
    },
    param! {
        "room", room, Rule::Any, RW,
        "Room [x0, y0, x1, y1] (m): its walls count in clearance and collisions; [] for none (only perceived walls)"
    },
    param! {
        "service_mapping", service_mapping, Rule::Any, RO,
        "Service wire mapping: auto (from RMW_IMPLEMENTATION), fastrtps, cyclonedds or both"
    },
    param! {
        "pose_source", pose_source, Rule::Any, RO,
        "Robot pose from `topic` (pose, odom) or `tf` (global_frame -> robot_base_frame)"
    },
    param! {
        "global_frame", frame_id, Rule::Frame, RW,
        "Nav2's name for frame_id (the same parameter)"
    },
    param! {
        "robot_base_frame", base_frame_id, Rule::Frame, RW,
        "Nav2's name for base_frame_id (the same parameter): the robot's frame in TF"
    },
    param! {
        "transform_tolerance", transform_tolerance, NON_NEGATIVE, RW,
        "A transform older than this (s) stops the robot; a scan may use the newest transform up to this much older"
    },
    param! {
        "obstacle_source", obstacle_source, Rule::Any, RO,
        "Obstacles from `topic` (obstacles), `scan` (LaserScan -> circles and walls), `costmap` (OccupancyGrid), or several joined by + (`scan+costmap`); `both` = topic+scan, `all` = the three"
    },
    param! {
        "robot_radius", robot_radius, NON_NEGATIVE, RW,
        "The robot's radius (m): every obstacle is grown and the room shrunk by it (unused when footprint is set)"
    },
    param! {
        "footprint", footprint, Rule::Any, RW,
        "The robot's footprint polygon (m, robot frame) as Nav2 writes it, [[x, y], ...], used through its circumscribed radius; [] for none (robot_radius)"
    },
    param! {
        "scan_min_group_points", scan.min_group_points, Rule::AtLeast(2), RW,
        "Scan detector: groups with fewer points are dropped"
    },
    param! {
        "scan_max_group_distance", scan.max_group_distance, POSITIVE, RW,
        "Scan detector: points closer than this (m) + range * scan_distance_proportion are grouped"
    },
    param! {
        "scan_distance_proportion", scan.distance_proportion, NON_NEGATIVE, RW,
        "Scan detector: growth of the grouping distance with the range (m/m)"
    },
    param! {
        "scan_max_split_distance", scan.max_split_distance, POSITIVE, RW,
        "Scan detector: a group is split where a point is farther than this (m) from its chord"
    },
    param! {
        "scan_max_merge_separation", scan.max_merge_separation, NON_NEGATIVE, RW,
        "Scan detector: segments whose ends are closer than this (m) may merge"
    },
    param! {
        "scan_max_merge_spread", scan.max_merge_spread, NON_NEGATIVE, RW,
        "Scan detector: ... if their ends lie within this (m) of the joint line"
    },
    param! {
        "scan_max_circle_radius", scan.max_circle_radius, POSITIVE, RW,
        "Scan detector: segments whose circle would be this large (m) stay walls"
    },
    param! {
        "scan_radius_enlargement", scan.radius_enlargement, NON_NEGATIVE, RW,
        "Scan detector: added to each circle's radius and each wall's half-thickness (m): the scan's allowance, not the robot's size (robot_radius)"
    },
    param! {
        "scan_track_match_distance", scan_track.match_distance, POSITIVE, RW,
        "Scan tracking: a new circle (wall) within this (m) of a tracked one's centre (line) is that one"
    },
    param! {
        "scan_track_smoothing", scan_track.smoothing, above_up_to(0.0, 1.0), RW,
        "Scan tracking: weight of the newest scan in a tracked obstacle's position and size (1: no smoothing)"
    },
    param! {
        "scan_track_hold_s", scan_track.hold_s, NON_NEGATIVE, RW,
        "Scan tracking: a tracked obstacle no scan sees is kept this long (s, by the scans' stamps)"
    },
    param! {
        "costmap_occupied_threshold", costmap.occupied_threshold, Rule::AtLeast(0), RW,
        "Costmap: cells of this value or more are occupied (100: Nav2's lethal and a map's occupied; 99 adds inscribed)"
    },
    param! {
        "costmap_unknown_is_occupied", costmap.unknown_is_occupied, Rule::Any, RW,
        "Costmap: unknown cells (-1) count as occupied (else free)"
    },
    param! {
        "costmap_max_circle_radius", costmap.max_circle_radius, POSITIVE, RW,
        "Costmap: a blob of occupied cells smaller than this (m, half its box's diagonal) is one circle; larger ones give their outline as walls"
    },
    param! {
        "online_sigma_initial", online.sigma_initial, POSITIVE, RW,
        "On-line learning: sigma at the start of an exploring episode (eq. 19; not h-hat(0) = 0.5)",
        note: "capped by online_sigma_max"
    },
    param! {
        "online_sigma_max", online.sigma_max, POSITIVE, RW,
        "On-line learning: sigma never exceeds this while exploring"
    },
    param! {
        "online_situation_radius", online.situation_radius, POSITIVE, RW,
        "On-line learning: starts and goals within this (model units) are one situation"
    },
    param! {
        "online_deterministic_episodes", online.deterministic_episodes, Rule::AtLeast(1), RW,
        "On-line learning: failing deterministic episodes of a situation before it explores"
    },
    param! {
        "online_stochastic_episodes", online.stochastic_episodes, Rule::AtLeast(1), RW,
        "On-line learning: exploring episodes without an acceptable path that make a failed alternation"
    },
    param! {
        "online_probation_episodes", online.probation_episodes, Rule::AtLeast(1), RW,
        "On-line learning: most episodes a candidate is tested before it becomes the best model"
    },
    param! {
        "online_learn_below_score", online.learn_below, above_up_to(-1.0, 1.0), RW,
        "On-line learning: learn a situation only while the best model's episode score there is below this (0.5: collisions and step limits; 1: also goals without a qo-path)"
    },
    param! {
        "online_relearn_steps", online.relearn_steps, Rule::AtLeast(0), RW,
        "On-line learning: after an episode where the best model failed, steps of Fig. 5 re-learning from that start in the node's simulation of the obstacles it perceived (0: none, the on-line rule alone; reflex-nav demo --learning: 50000)"
    },
    param! {
        "online_relearn_tries", online.relearn_tries, Rule::AtLeast(1), RW,
        "On-line learning: re-learnings of one situation at most"
    },
    param! {
        "online_relearn_length", online.relearn_length, POSITIVE, RW,
        "On-line learning: re-learning counts a path shorter than this x the start's distance to the goal (with the qo clearance)"
    },
    param! {
        "use_sim_time", use_sim_time, Rule::Any, RO,
        "Time from /clock: stamps, timeouts and the watchdog in simulated time; no step before the first /clock"
    },
    param! {
        "safety_shield", safety_shield, Rule::Any, RW,
        "Never command a motion closer than safety_margin to an obstacle or wall"
    },
    param! {
        "safety_margin", safety_margin, NON_NEGATIVE, RW,
        "Clearance (m) the safety shield keeps from obstacles and walls, beyond the robot's body (robot_radius, footprint)"
    },
    param! {
        "safety_ttc_s", safety_ttc_s, NON_NEGATIVE, RW,
        "Time to collision (s) under which the shield scales the speed down (0: never)"
    },
    param! {
        "failure_tolerance", failure_tolerance, NON_NEGATIVE, RW,
        "FollowPath: seconds the shield may hold the robot (or the pose be missing) before the goal is aborted"
    },
    param! {
        "follow_path_layout", follow_path_layout, Rule::Any, RO,
        "FollowPath goal and feedback layout: jazzy (Jazzy/Kilted) or rolling (path_handler_id, TrackingFeedback)"
    },
    param! {
        "managed", managed, Rule::Any, RO,
        "A lifecycle node: up Unconfigured, driving only while Active, bonded to its lifecycle manager (false: starts driving)"
    },
    param! {
        "goal_topics_when_managed", goal_topics_when_managed, Rule::Any, RW,
        "Managed: goal_pose and plan drive the robot too (false: only FollowPath does, as in Nav2)"
    },
    param! {
        "bond_heartbeat_period", bond_heartbeat_period, NON_NEGATIVE, RO,
        "Managed: seconds between bond heartbeats while Active (0: no bond), as nav2_util's LifecycleNode"
    },
    param! {
        "controller_id", controller_id, Rule::NonEmpty, RW,
        "FollowPath: the controller_id goals may name (empty in a goal: this one); another id ends the goal INVALID_CONTROLLER (101)"
    },
    param! {
        "goal_checker_id", goal_checker_id, Rule::NonEmpty, RW,
        "FollowPath: the goal_checker_id goals may name (empty in a goal: this one); another id ends the goal aborted, as controller_server does"
    },
    param! {
        "progress_checker_id", progress_checker_id, Rule::Any, RW,
        "FollowPath: the progress_checker_id goals may name (empty in a goal: this one); empty here: no progress checking"
    },
    param! {
        "required_movement_radius", progress.required_movement_radius, NON_NEGATIVE, RW,
        "FollowPath progress checker (Nav2's SimpleProgressChecker): metres the robot must move within movement_time_allowance"
    },
    param! {
        "movement_time_allowance", progress.movement_time_allowance, NON_NEGATIVE, RW,
        "FollowPath progress checker: seconds to move required_movement_radius before the goal ends FAILED_TO_MAKE_PROGRESS (105); kept across preempting goals"
    },
    param! {
        "xy_goal_tolerance", goal_check.xy_goal_tolerance, NON_NEGATIVE, RW,
        "FollowPath goal checker (Nav2's SimpleGoalChecker): metres from the path's last pose that count as there"
    },
    param! {
        "yaw_goal_tolerance", goal_check.yaw_goal_tolerance, Rule::Real(Interval { lo: Bound::Closed(0.0), hi: Bound::Closed(std::f64::consts::PI) }), RW,
        "FollowPath goal checker: radians from the last pose's heading that count as there; the robot turns in place to it"
    },
    param! {
        "stateful", goal_check.stateful, Rule::Any, RW,
        "FollowPath goal checker: once within xy_goal_tolerance, only the heading is checked"
    },
];

/// Looks a parameter up in the table.
pub fn spec(name: &str) -> Option<&'static ParamSpec<NodeParams>> {
    SPECS.iter().find(|s| s.name == name)
}

impl Words for Drive {
    const WORDS: &'static [(&'static str, Self)] = &[
        ("holonomic", Drive::Holonomic),
        ("differential", Drive::Differential),
    ];
}

impl Words for MappingChoice {
    const WORDS: &'static [(&'static str, Self)] = &[
        ("auto", MappingChoice::Auto),
        ("fastrtps", MappingChoice::FastRtps),
        ("cyclonedds", MappingChoice::CycloneDds),
        ("both", MappingChoice::Both),
    ];
}

impl Words for PoseSource {
    const WORDS: &'static [(&'static str, Self)] =
        &[("topic", PoseSource::Topic), ("tf", PoseSource::Tf)];
}

impl Words for ObstacleSource {
    const WORDS: &'static [(&'static str, Self)] = &[
        ("topic", ObstacleSource::TOPIC),
        ("scan", ObstacleSource::SCAN),
        ("costmap", ObstacleSource::COSTMAP),
        ("both", ObstacleSource::BOTH),
        ("topic+scan", ObstacleSource::BOTH),
        ("scan+costmap", ObstacleSource::of(false, true, true)),
        ("topic+costmap", ObstacleSource::of(true, false, true)),
        ("all", ObstacleSource::of(true, true, true)),
        ("topic+scan+costmap", ObstacleSource::of(true, true, true)),
    ];
}

impl Words for FollowPathLayout {
    const WORDS: &'static [(&'static str, Self)] = &[
        ("jazzy", FollowPathLayout::Jazzy),
        ("rolling", FollowPathLayout::Rolling),
    ];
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

/// The node sections of a params file under `key`, named by their path: rcl reads nested
/// keys as namespaces (`robot1: reflex_nav: ros__parameters:` is `robot1/reflex_nav`), the
/// layout Nav2's `RewrittenYaml(root_key=namespace)` writes for namespaced bringup.
fn node_sections<'a>(
    key: String,
    value: &'a serde_yaml::Value,
    out: &mut Vec<(String, &'a serde_yaml::Value)>,
) {
    let Some(map) = value.as_mapping() else {
        return;
    };
    if map.contains_key("ros__parameters") {
        out.push((key, value));
        return;
    }
    for (k, v) in map {
        if let Some(k) = k.as_str() {
            let path = format!(
                "{}/{}",
                key.trim_end_matches('/'),
                k.trim_start_matches('/')
            );
            node_sections(path, v, out);
        }
    }
    // Also a candidate itself: a section of this node without `ros__parameters` is refused
    // (Layout), not taken for a namespace.
    out.push((key, value));
}

/// Whether a section addresses the node: its bare name (in any namespace), or its fully
/// qualified name as rcl matches it, `*` standing for one name and `**` for any number
/// (`/**`, `robot1/*`).
fn section_matches(section: &str, node_name: &str, fq_name: &str) -> bool {
    let section = section.trim_start_matches('/');
    if section == node_name {
        return true;
    }
    let pattern: Vec<&str> = section.split('/').collect();
    let name: Vec<&str> = fq_name.trim_start_matches('/').split('/').collect();
    glob(&pattern, &name)
}

/// rcl's node-name wildcards on `/`-separated names.
fn glob(pattern: &[&str], name: &[&str]) -> bool {
    match (pattern.first(), name.first()) {
        (None, None) => true,
        (Some(&"**"), _) => {
            glob(&pattern[1..], name) || (!name.is_empty() && glob(pattern, &name[1..]))
        }
        (Some(p), Some(n)) if *p == "*" || p == n => glob(&pattern[1..], &name[1..]),
        _ => false,
    }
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
            max_accel: 0.0,
            max_decel: 0.0,
            max_angular_accel: 0.0,
            heading_time_constant_s: Tracking::default().heading_time_constant,
            rotate_to_heading_min_angle: Tracking::default().rotate_in_place_angle,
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
            escape_patience_s: 3.0,
            local_plan_steps: 20,
            log_path: None,
            room: Some(Room::PAPER),
            service_mapping: MappingChoice::Auto,
            use_sim_time: false,
            online: OnlineConfig::default(),
            pose_source: PoseSource::Topic,
            transform_tolerance: 0.5,
            obstacle_source: ObstacleSource::TOPIC,
            scan: ScanParams::default(),
            scan_track: TrackParams::default(),
            costmap: GridParams::default(),
            robot_radius: 0.0,
            footprint: None,
            safety_shield: true,
            safety_margin: 0.2,
            safety_ttc_s: 1.0,
            failure_tolerance: 2.0,
            follow_path_layout: FollowPathLayout::Jazzy,
            managed: false,
            goal_topics_when_managed: false,
            bond_heartbeat_period: 0.1,
            controller_id: "FollowPath".into(),
            goal_checker_id: "general_goal_checker".into(),
            progress_checker_id: "progress_checker".into(),
            progress: ProgressParams::default(),
            goal_check: GoalParams::default(),
        }
    }
}

impl NodeParams {
    /// The value of a parameter.
    pub fn get(&self, name: &str) -> Option<ParamValue> {
        spec(name).map(|s| s.read(self))
    }

    /// Sets a parameter after checking its type and value; a refused value leaves the
    /// parameters as they were. `at_run_time` refuses read-only parameters (they can be
    /// given at start-up only).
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
        spec.write(self, value)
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
        let mut sections = Vec::new();
        for (k, v) in &top {
            node_sections(k.clone(), v, &mut sections);
        }
        sections.retain(|(k, _)| section_matches(k, node_name, fq_trim));
        sections.sort_by_key(|(k, _)| !k.contains('*'));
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

    /// The settings of on-line learning, with the room of its internal simulation.
    pub fn online_config(&self) -> OnlineConfig {
        OnlineConfig {
            room: Some(self.room_units()),
            ..self.online
        }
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

    /// The base's limits for [`crate::robot::motion`] (an acceleration of 0 is unlimited).
    pub fn motion_limits(&self) -> Limits {
        let unlimited_if_zero = |a: f64| if a == 0.0 { f64::INFINITY } else { a };
        Limits {
            max_speed: self.max_speed,
            max_angular_speed: self.max_angular_speed,
            max_accel: unlimited_if_zero(self.max_accel),
            max_decel: unlimited_if_zero(self.max_decel),
            max_angular_accel: unlimited_if_zero(self.max_angular_accel),
        }
    }

    /// How differential drive steers ([`crate::robot::motion::Tracking`]).
    pub fn tracking(&self) -> Tracking {
        Tracking {
            heading_time_constant: self.heading_time_constant_s,
            rotate_in_place_angle: self.rotate_to_heading_min_angle,
        }
    }

    /// The body's radius (m): the footprint's circumscribed radius when a footprint is
    /// set (as Nav2, which then ignores `robot_radius`), else `robot_radius`.
    pub fn body_radius(&self) -> f64 {
        self.footprint
            .as_ref()
            .map_or(self.robot_radius, Footprint::circumscribed_radius)
    }

    /// The room the robot's centre must stay in (m): `room` shrunk by the body's radius;
    /// without a room, one with walls at infinity (no walls).
    pub fn free_room(&self) -> Room {
        let b = self.body_radius();
        self.room.map_or(UNBOUNDED, |r| r.shrunk(b))
    }

    /// [`free_room`](Self::free_room) in model workspace units.
    pub fn room_units(&self) -> Room {
        let u = self.units_per_metre;
        let r = self.free_room();
        Room {
            x0: r.x0 * u,
            y0: r.y0 * u,
            x1: r.x1 * u,
            y1: r.y1 * u,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::param_spec::markdown_table;
    use ros2_client::parameters::raw;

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
    fn motion_parameters_map_to_valid_limits_with_zero_unlimited() {
        let mut p = NodeParams::default();
        let l = p.motion_limits();
        assert_eq!(l, Limits::default());
        assert_eq!(p.tracking(), Tracking::default());
        p.set("max_decel", &ParamValue::Double(2.0), true).unwrap();
        assert!(p.set("max_accel", &ParamValue::Double(-1.0), true).is_err());
        assert!(
            p.set(
                "rotate_to_heading_min_angle",
                &ParamValue::Double(3.5),
                true
            )
            .is_err()
        );
        let l = p.motion_limits();
        assert_eq!((l.max_decel, l.max_accel), (2.0, f64::INFINITY));
        assert_eq!(l.validate(), Ok(()));
        assert_eq!(p.tracking().validate(), Ok(()));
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
    fn a_namespaced_params_file_was_ignored_because_nested_sections_were_not_read() {
        // RewrittenYaml(root_key='robot1') nests every section under the namespace.
        let text = "robot1:\n  /**:\n    ros__parameters:\n      max_speed: 0.2\n  reflex_nav:\n    ros__parameters:\n      frame_id: odom\n  local_costmap:\n    local_costmap:\n      ros__parameters:\n        bogus: 1\nrobot2:\n  reflex_nav:\n    ros__parameters:\n      frame_id: elsewhere\n";
        let mut p = NodeParams::default();
        p.apply_file_text(
            text,
            Path::new("f.yaml"),
            "reflex_nav",
            "/robot1/reflex_nav",
        )
        .unwrap();
        assert_eq!(p.frame_id, "odom");
        assert_eq!(
            p.max_speed, 0.2,
            "robot1/** applies to /robot1/reflex_nav, as in rcl"
        );
        let mut q = NodeParams::default();
        q.apply_file_text(
            text,
            Path::new("f.yaml"),
            "reflex_nav",
            "/robot2/reflex_nav",
        )
        .unwrap();
        assert_eq!((q.frame_id.as_str(), q.max_speed), ("elsewhere", 0.5));
        let bad = "robot1:\n  reflex_nav:\n    ros__parameters:\n      max_sped: 1\n";
        let e = NodeParams::default()
            .apply_file_text(bad, Path::new("f.yaml"), "reflex_nav", "/robot1/reflex_nav")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "f.yaml: key `robot1/reflex_nav.ros__parameters.max_sped`: no parameter `max_sped`"
        );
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
        assert_eq!(p.obstacle_source, ObstacleSource::TOPIC);
        p.set("pose_source", &ParamValue::String("tf".into()), false)
            .unwrap();
        p.set("obstacle_source", &ParamValue::String("both".into()), false)
            .unwrap();
        assert_eq!(
            (p.pose_source, p.obstacle_source),
            (PoseSource::Tf, ObstacleSource::BOTH)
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

    /// The lines between the markers around docs/node.md's parameter table.
    const TABLE_BEGIN: &str =
        "<!-- parameter table: generated from SPECS (src/ros/node/params.rs) -->";
    const TABLE_END: &str = "<!-- end of parameter table -->";

    #[test]
    fn the_docs_parameter_table_is_the_declarations() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/node.md");
        let docs = std::fs::read_to_string(path).unwrap();
        let table = markdown_table(SPECS, &NodeParams::default());
        let between = docs
            .split_once(TABLE_BEGIN)
            .and_then(|(_, rest)| rest.split_once(TABLE_END))
            .map(|(t, _)| t.trim());
        assert_eq!(
            between,
            Some(table.trim()),
            "docs/node.md's parameter table differs from the declarations; between \
             {TABLE_BEGIN} and {TABLE_END} it should read:\n{table}"
        );
    }

    #[test]
    fn numeric_parameters_have_a_numeric_rule_and_describe_its_range() {
        for s in SPECS {
            let numeric = matches!(s.rule, Rule::Real(_) | Rule::AtLeast(_) | Rule::IntIn(..));
            let is_number = matches!(s.type_name(), "double" | "integer");
            assert_eq!(numeric, is_number, "{}", s.name);
            let real = matches!(s.rule, Rule::Real(_));
            assert_eq!(real, s.type_name() == "double", "{}", s.name);
        }
        let p = NodeParams::default();
        let raw =
            |name: &str| -> raw::ParameterDescriptor { spec(name).unwrap().descriptor(&p).into() };
        let rate = raw("control_rate_hz");
        let [r] = rate.floating_point_range.as_slice() else {
            panic!("one range")
        };
        assert_eq!(
            (r.from_value, r.to_value, r.step),
            (0.0f64.next_up(), 1000.0, 0.0)
        );
        assert!(rate.read_only && rate.integer_range.is_empty());
        assert_eq!(rate.additional_constraints, "> 0, <= 1000");
        let group = raw("scan_min_group_points");
        let [r] = group.integer_range.as_slice() else {
            panic!("one range")
        };
        assert_eq!((r.from_value, r.to_value, r.step), (2, i64::MAX, 1));
        assert!(!group.read_only);
        let steps = raw("local_plan_steps");
        let [r] = steps.integer_range.as_slice() else {
            panic!("one range")
        };
        assert_eq!((r.from_value, r.to_value, r.step), (0, 200, 1));
        assert_eq!(steps.additional_constraints, ">= 0, <= 200");
        let frame = raw("frame_id");
        assert!(frame.floating_point_range.is_empty() && frame.integer_range.is_empty());
        assert_eq!(frame.description, spec("frame_id").unwrap().description);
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
