//! ROS 2 action wire types for `nav2_msgs/action/FollowPath` (Jazzy/Kilted layout,
//! `msgs/ros2_std/nav2_msgs/action/FollowPath.action`; Rolling's goal and feedback,
//! `nav2_msgs/rolling/{action/FollowPath.action, msg/TrackingFeedback.msg}`, as `Rolling*`) and
//! `action_msgs`, as plain serde structs in field order: what rcl's action mapping puts on
//! `<action>/_action/*`. The result is the same in both layouts.

use super::messages::{Header, Path, PoseStamped, Time};
use serde::{Deserialize, Serialize};

/// unique_identifier_msgs/UUID: 16 bytes.
pub type GoalId = [u8; 16];

/// action_msgs/msg/GoalInfo.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GoalInfo {
    pub goal_id: GoalId,
    pub stamp: Time,
}

/// action_msgs/msg/GoalStatus.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GoalStatus {
    pub goal_info: GoalInfo,
    pub status: i8,
}

impl GoalStatus {
    pub const UNKNOWN: i8 = 0;
    pub const ACCEPTED: i8 = 1;
    pub const EXECUTING: i8 = 2;
    pub const CANCELING: i8 = 3;
    pub const SUCCEEDED: i8 = 4;
    pub const CANCELED: i8 = 5;
    pub const ABORTED: i8 = 6;
}

/// action_msgs/msg/GoalStatusArray.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GoalStatusArray {
    pub status_list: Vec<GoalStatus>,
}

/// action_msgs/srv/CancelGoal request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct CancelGoalRequest {
    pub goal_info: GoalInfo,
}

/// action_msgs/srv/CancelGoal response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct CancelGoalResponse {
    pub return_code: i8,
    pub goals_canceling: Vec<GoalInfo>,
}

impl CancelGoalResponse {
    pub const ERROR_NONE: i8 = 0;
    pub const ERROR_REJECTED: i8 = 1;
    pub const ERROR_UNKNOWN_GOAL_ID: i8 = 2;
    pub const ERROR_GOAL_TERMINATED: i8 = 3;
}

/// nav2_msgs/action/FollowPath goal.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowPathGoal {
    pub path: Path,
    pub controller_id: String,
    pub goal_checker_id: String,
    pub progress_checker_id: String,
}

/// std_msgs/msg/Empty on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Empty {
    pub structure_needs_at_least_one_member: u8,
}

/// nav2_msgs/action/FollowPath result.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FollowPathResult {
    pub result: Empty,
    pub error_code: u16,
    pub error_msg: String,
}

impl FollowPathResult {
    pub const NONE: u16 = 0;
    /// Rolling only (set by the BT client, never by a controller).
    pub const GOAL_REJECTED: u16 = 1;
    /// Rolling only (set by the BT client, never by a controller).
    pub const SEND_GOAL_FAILURE: u16 = 2;
    pub const UNKNOWN: u16 = 100;
    pub const INVALID_CONTROLLER: u16 = 101;
    pub const TF_ERROR: u16 = 102;
    pub const INVALID_PATH: u16 = 103;
    pub const PATIENCE_EXCEEDED: u16 = 104;
    pub const FAILED_TO_MAKE_PROGRESS: u16 = 105;
    pub const NO_VALID_CONTROL: u16 = 106;
    pub const CONTROLLER_TIMED_OUT: u16 = 107;
    /// Rolling only (set by the BT client, never by a controller).
    pub const TIMEOUT: u16 = 108;
}

/// nav2_msgs/action/FollowPath feedback.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowPathFeedback {
    pub distance_to_goal: f32,
    pub speed: f32,
}

/// FollowPath_SendGoal request: the goal's id and the goal.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SendGoalRequest {
    pub goal_id: GoalId,
    pub goal: FollowPathGoal,
}

/// FollowPath_SendGoal response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SendGoalResponse {
    pub accepted: bool,
    pub stamp: Time,
}

/// FollowPath_GetResult request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GetResultRequest {
    pub goal_id: GoalId,
}

/// FollowPath_GetResult response: the goal's final status and its result.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GetResultResponse {
    pub status: i8,
    pub result: FollowPathResult,
}

/// FollowPath_FeedbackMessage.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FeedbackMessage {
    pub goal_id: GoalId,
    pub feedback: FollowPathFeedback,
}

/// nav2_msgs/action/FollowPath goal, Rolling layout: + `path_handler_id`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RollingGoal {
    pub path: Path,
    pub controller_id: String,
    pub goal_checker_id: String,
    pub progress_checker_id: String,
    pub path_handler_id: String,
}

/// FollowPath_SendGoal request, Rolling layout.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RollingSendGoalRequest {
    pub goal_id: GoalId,
    pub goal: RollingGoal,
}

impl From<RollingSendGoalRequest> for SendGoalRequest {
    /// The goal without `path_handler_id` (accepted and ignored, as the other ids).
    fn from(r: RollingSendGoalRequest) -> Self {
        let g = r.goal;
        SendGoalRequest {
            goal_id: r.goal_id,
            goal: FollowPathGoal {
                path: g.path,
                controller_id: g.controller_id,
                goal_checker_id: g.goal_checker_id,
                progress_checker_id: g.progress_checker_id,
            },
        }
    }
}

/// nav2_msgs/msg/TrackingFeedback (Rolling): the robot relative to the path.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TrackingFeedback {
    pub header: Header,
    /// Signed distance (m) from the path's current segment, positive left of it.
    pub position_tracking_error: f32,
    /// Path direction minus robot heading (rad, wrapped): positive when the robot is
    /// rotated to the right of the path.
    pub heading_tracking_error: f32,
    pub current_path_index: u32,
    pub robot_pose: PoseStamped,
    /// Straight-line distance (m) to the path's last pose.
    pub distance_to_goal: f32,
    pub speed: f32,
    /// Metres left along the path.
    pub remaining_path_length: f32,
}

/// FollowPath_FeedbackMessage, Rolling layout (feedback = one TrackingFeedback).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RollingFeedbackMessage {
    pub goal_id: GoalId,
    pub tracking_feedback: TrackingFeedback,
}

impl From<&SendGoalRequest> for crate::ros::wire::messages::FollowPathSendGoal {
    fn from(r: &SendGoalRequest) -> Self {
        crate::ros::wire::messages::FollowPathSendGoal {
            goal_id: r.goal_id,
            path: r.goal.path.clone(),
            controller_id: r.goal.controller_id.clone(),
            goal_checker_id: r.goal.goal_checker_id.clone(),
            progress_checker_id: r.goal.progress_checker_id.clone(),
        }
    }
}

impl From<crate::ros::wire::messages::FollowPathSendGoal> for SendGoalRequest {
    fn from(r: crate::ros::wire::messages::FollowPathSendGoal) -> Self {
        SendGoalRequest {
            goal_id: r.goal_id,
            goal: FollowPathGoal {
                path: r.path,
                controller_id: r.controller_id,
                goal_checker_id: r.goal_checker_id,
                progress_checker_id: r.progress_checker_id,
            },
        }
    }
}

impl From<&CancelGoalRequest> for crate::ros::wire::messages::FollowPathCancelGoal {
    fn from(r: &CancelGoalRequest) -> Self {
        crate::ros::wire::messages::FollowPathCancelGoal {
            goal_id: r.goal_info.goal_id,
            stamp: r.goal_info.stamp,
        }
    }
}

impl From<crate::ros::wire::messages::FollowPathCancelGoal> for CancelGoalRequest {
    fn from(r: crate::ros::wire::messages::FollowPathCancelGoal) -> Self {
        CancelGoalRequest {
            goal_info: GoalInfo {
                goal_id: r.goal_id,
                stamp: r.stamp,
            },
        }
    }
}
