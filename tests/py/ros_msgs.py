"""ROS 2 wire types and QoS for the Cyclone DDS peers of the tests (node_peer, sim_peer,
play_peer): plain Cyclone DDS IDL structs under the ROS 2 DDS type names
(pkg::msg::dds_::Type_, final CDR), written from the .msg/.srv definitions, not from the
Rust code. Services carry the rmw_cyclonedds request header (uint64 client id, int64
sequence number) in front of their fields.
"""

from dataclasses import dataclass, field

from cyclonedds.core import Policy, Qos
from cyclonedds.idl import IdlStruct
import cyclonedds.idl.annotations as annotate
from cyclonedds.idl.types import array, float32, float64, int8, int32, int64, sequence, uint8, uint16, uint32, uint64
from cyclonedds.util import duration


@dataclass
@annotate.final
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
@annotate.final
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
@annotate.final
class Point(IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
@annotate.final
class Vector3(IdlStruct, typename="geometry_msgs::msg::dds_::Vector3_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
@annotate.final
class Quaternion(IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0
    w: float64 = 1.0


@dataclass
@annotate.final
class Pose(IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point = field(default_factory=Point)
    orientation: Quaternion = field(default_factory=Quaternion)


@dataclass
@annotate.final
class PoseStamped(IdlStruct, typename="geometry_msgs::msg::dds_::PoseStamped_"):
    header: Header = field(default_factory=Header)
    pose: Pose = field(default_factory=Pose)


@dataclass
@annotate.final
class Twist(IdlStruct, typename="geometry_msgs::msg::dds_::Twist_"):
    linear: Vector3 = field(default_factory=Vector3)
    angular: Vector3 = field(default_factory=Vector3)


@dataclass
@annotate.final
class TwistStamped(IdlStruct, typename="geometry_msgs::msg::dds_::TwistStamped_"):
    header: Header = field(default_factory=Header)
    twist: Twist = field(default_factory=Twist)


@dataclass
@annotate.final
class PoseWithCovariance(IdlStruct, typename="geometry_msgs::msg::dds_::PoseWithCovariance_"):
    pose: Pose = field(default_factory=Pose)
    covariance: array[float64, 36] = field(default_factory=lambda: [0.0] * 36)


@dataclass
@annotate.final
class TwistWithCovariance(IdlStruct, typename="geometry_msgs::msg::dds_::TwistWithCovariance_"):
    twist: Twist = field(default_factory=Twist)
    covariance: array[float64, 36] = field(default_factory=lambda: [0.0] * 36)


@dataclass
@annotate.final
class Odometry(IdlStruct, typename="nav_msgs::msg::dds_::Odometry_"):
    header: Header = field(default_factory=Header)
    child_frame_id: str = ""
    pose: PoseWithCovariance = field(default_factory=PoseWithCovariance)
    twist: TwistWithCovariance = field(default_factory=TwistWithCovariance)


@dataclass
@annotate.final
class Path(IdlStruct, typename="nav_msgs::msg::dds_::Path_"):
    header: Header = field(default_factory=Header)
    poses: sequence[PoseStamped] = field(default_factory=list)


@dataclass
@annotate.final
class SpeedLimit(IdlStruct, typename="nav2_msgs::msg::dds_::SpeedLimit_"):
    header: Header = field(default_factory=Header)
    percentage: bool = False
    speed_limit: float64 = 0.0


@dataclass
@annotate.final
class CircleObstacle(IdlStruct, typename="reflex_nav_msgs::msg::dds_::CircleObstacle_"):
    center: Point = field(default_factory=Point)
    radius: float64 = 0.0
    velocity: Vector3 = field(default_factory=Vector3)


@dataclass
@annotate.final
class CircleObstacleArray(IdlStruct, typename="reflex_nav_msgs::msg::dds_::CircleObstacleArray_"):
    header: Header = field(default_factory=Header)
    obstacles: sequence[CircleObstacle] = field(default_factory=list)


@dataclass
@annotate.final
class StepCommand(IdlStruct, typename="reflex_nav_msgs::msg::dds_::StepCommand_"):
    header: Header = field(default_factory=Header)
    target: Point = field(default_factory=Point)
    displacement: Vector3 = field(default_factory=Vector3)
    signals: array[float64, 5] = field(default_factory=lambda: [0.0] * 5)
    output: array[float64, 2] = field(default_factory=lambda: [0.0] * 2)
    subgoal: Point = field(default_factory=Point)
    subgoal_index: uint32 = 0
    subgoal_count: uint32 = 0
    reinforcement: float64 = 0.0
    mode: uint8 = 0
    reason: str = ""


@dataclass
@annotate.final
class LearningEvent(IdlStruct, typename="reflex_nav_msgs::msg::dds_::LearningEvent_"):
    header: Header = field(default_factory=Header)
    step_index: uint64 = 0
    start: Point = field(default_factory=Point)
    end: Point = field(default_factory=Point)
    signals: array[float64, 5] = field(default_factory=lambda: [0.0] * 5)
    output: array[float64, 2] = field(default_factory=lambda: [0.0] * 2)
    reinforcement: float64 = 0.0
    prediction: float64 = 0.0
    heuristic_reinforcement: float64 = 0.0
    sigma: float64 = 0.0
    clearance: float64 = 0.0
    collision: bool = False
    goal_reached: bool = False
    episode: uint64 = 0
    phase: str = ""
    note: str = ""


@dataclass
@annotate.final
class Log(IdlStruct, typename="rcl_interfaces::msg::dds_::Log_"):
    stamp: Time = field(default_factory=Time)
    level: uint8 = 0
    name: str = ""
    msg: str = ""
    file: str = ""
    function: str = ""
    line: uint32 = 0


@dataclass
@annotate.final
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    clock: Time = field(default_factory=Time)


@dataclass
@annotate.final
class Gid(IdlStruct, typename="rmw_dds_common::msg::dds_::Gid_"):
    data: array[uint8, 16] = field(default_factory=lambda: [0] * 16)


@dataclass
@annotate.final
class NodeEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::NodeEntitiesInfo_"):
    node_namespace: str = ""
    node_name: str = ""
    reader_gid_seq: sequence[Gid] = field(default_factory=list)
    writer_gid_seq: sequence[Gid] = field(default_factory=list)


@dataclass
@annotate.final
class ParticipantEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"):
    gid: Gid = field(default_factory=Gid)
    node_entities_info_seq: sequence[NodeEntitiesInfo] = field(default_factory=list)


@dataclass
@annotate.final
class TruncatedPose(IdlStruct, typename="geometry_msgs::msg::dds_::PoseStamped_"):
    """Right type name, wrong layout: 4 bytes where a PoseStamped needs 60 and more."""
    sec: int32 = 0


@dataclass
@annotate.final
class Transform(IdlStruct, typename="geometry_msgs::msg::dds_::Transform_"):
    translation: Vector3 = field(default_factory=Vector3)
    rotation: Quaternion = field(default_factory=Quaternion)


@dataclass
@annotate.final
class TransformStamped(IdlStruct, typename="geometry_msgs::msg::dds_::TransformStamped_"):
    header: Header = field(default_factory=Header)
    child_frame_id: str = ""
    transform: Transform = field(default_factory=Transform)


@dataclass
@annotate.final
class TFMessage(IdlStruct, typename="tf2_msgs::msg::dds_::TFMessage_"):
    transforms: sequence[TransformStamped] = field(default_factory=list)


@dataclass
@annotate.final
class LaserScan(IdlStruct, typename="sensor_msgs::msg::dds_::LaserScan_"):
    header: Header = field(default_factory=Header)
    angle_min: float32 = 0.0
    angle_max: float32 = 0.0
    angle_increment: float32 = 0.0
    time_increment: float32 = 0.0
    scan_time: float32 = 0.0
    range_min: float32 = 0.0
    range_max: float32 = 0.0
    ranges: sequence[float32] = field(default_factory=list)
    intensities: sequence[float32] = field(default_factory=list)


# --- services, with the rmw_cyclonedds header (uint64 client id, int64 sequence) in front ---

@dataclass
@annotate.final
class SetBoolRequest(IdlStruct, typename="std_srvs::srv::dds_::SetBool_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    data: bool = False


@dataclass
@annotate.final
class SetBoolResponse(IdlStruct, typename="std_srvs::srv::dds_::SetBool_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    success: bool = False
    message: str = ""


@dataclass
@annotate.final
class TriggerRequest(IdlStruct, typename="std_srvs::srv::dds_::Trigger_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
@annotate.final
class TriggerResponse(IdlStruct, typename="std_srvs::srv::dds_::Trigger_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    success: bool = False
    message: str = ""


@dataclass
@annotate.final
class ParameterValue(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterValue_"):
    type: uint8 = 0
    bool_value: bool = False
    integer_value: int64 = 0
    double_value: float64 = 0.0
    string_value: str = ""
    byte_array_value: sequence[uint8] = field(default_factory=list)
    bool_array_value: sequence[bool] = field(default_factory=list)
    integer_array_value: sequence[int64] = field(default_factory=list)
    double_array_value: sequence[float64] = field(default_factory=list)
    string_array_value: sequence[str] = field(default_factory=list)


@dataclass
@annotate.final
class Parameter(IdlStruct, typename="rcl_interfaces::msg::dds_::Parameter_"):
    name: str = ""
    value: ParameterValue = field(default_factory=ParameterValue)


@dataclass
@annotate.final
class ParameterEvent(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterEvent_"):
    stamp: Time = field(default_factory=Time)
    node: str = ""
    new_parameters: sequence[Parameter] = field(default_factory=list)
    changed_parameters: sequence[Parameter] = field(default_factory=list)
    deleted_parameters: sequence[Parameter] = field(default_factory=list)


@dataclass
@annotate.final
class SetParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::SetParametersResult_"):
    successful: bool = False
    reason: str = ""


@dataclass
@annotate.final
class FloatingPointRange(IdlStruct, typename="rcl_interfaces::msg::dds_::FloatingPointRange_"):
    from_value: float64 = 0.0
    to_value: float64 = 0.0
    step: float64 = 0.0


@dataclass
@annotate.final
class IntegerRange(IdlStruct, typename="rcl_interfaces::msg::dds_::IntegerRange_"):
    from_value: int64 = 0
    to_value: int64 = 0
    step: uint64 = 0


@dataclass
@annotate.final
class ParameterDescriptor(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterDescriptor_"):
    name: str = ""
    type: uint8 = 0
    description: str = ""
    additional_constraints: str = ""
    read_only: bool = False
    dynamic_typing: bool = False
    floating_point_range: sequence[FloatingPointRange, 1] = field(default_factory=list)
    integer_range: sequence[IntegerRange, 1] = field(default_factory=list)


@dataclass
@annotate.final
class GetParametersRequest(IdlStruct, typename="rcl_interfaces::srv::dds_::GetParameters_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    names: sequence[str] = field(default_factory=list)


@dataclass
@annotate.final
class GetParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::GetParameters_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    values: sequence[ParameterValue] = field(default_factory=list)


@dataclass
@annotate.final
class SetParametersRequest(IdlStruct, typename="rcl_interfaces::srv::dds_::SetParameters_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    parameters: sequence[Parameter] = field(default_factory=list)


@dataclass
@annotate.final
class SetParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::SetParameters_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    results: sequence[SetParametersResult] = field(default_factory=list)


@dataclass
@annotate.final
class ListParametersRequest(IdlStruct, typename="rcl_interfaces::srv::dds_::ListParameters_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    prefixes: sequence[str] = field(default_factory=list)
    depth: uint64 = 0


@dataclass
@annotate.final
class ListParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::ListParametersResult_"):
    names: sequence[str] = field(default_factory=list)
    prefixes: sequence[str] = field(default_factory=list)


@dataclass
@annotate.final
class ListParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::ListParameters_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    result: ListParametersResult = field(default_factory=ListParametersResult)


@dataclass
@annotate.final
class DescribeParametersRequest(IdlStruct, typename="rcl_interfaces::srv::dds_::DescribeParameters_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    names: sequence[str] = field(default_factory=list)


@dataclass
@annotate.final
class DescribeParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::DescribeParameters_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    values: sequence[ParameterDescriptor] = field(default_factory=list)


# --- actions (nav2_msgs/action/FollowPath, Jazzy layout; action_msgs), rmw_cyclonedds
# header in front of the action services' requests and replies ---

@dataclass
@annotate.final
class GoalInfo(IdlStruct, typename="action_msgs::msg::dds_::GoalInfo_"):
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)
    stamp: Time = field(default_factory=Time)


@dataclass
@annotate.final
class GoalStatus(IdlStruct, typename="action_msgs::msg::dds_::GoalStatus_"):
    goal_info: GoalInfo = field(default_factory=GoalInfo)
    status: int8 = 0


@dataclass
@annotate.final
class GoalStatusArray(IdlStruct, typename="action_msgs::msg::dds_::GoalStatusArray_"):
    status_list: sequence[GoalStatus] = field(default_factory=list)


@dataclass
@annotate.final
class FollowPathGoal(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_Goal_"):
    path: Path = field(default_factory=Path)
    controller_id: str = ""
    goal_checker_id: str = ""
    progress_checker_id: str = ""


@dataclass
@annotate.final
class Empty(IdlStruct, typename="std_msgs::msg::dds_::Empty_"):
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
@annotate.final
class FollowPathResult(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_Result_"):
    result: Empty = field(default_factory=Empty)
    error_code: uint16 = 0
    error_msg: str = ""


@dataclass
@annotate.final
class FollowPathFeedback(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_Feedback_"):
    distance_to_goal: float32 = 0.0
    speed: float32 = 0.0


@dataclass
@annotate.final
class FollowPathFeedbackMessage(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_FeedbackMessage_"):
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)
    feedback: FollowPathFeedback = field(default_factory=FollowPathFeedback)


@dataclass
@annotate.final
class FollowPathSendGoalRequest(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_SendGoal_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)
    goal: FollowPathGoal = field(default_factory=FollowPathGoal)


@dataclass
@annotate.final
class FollowPathSendGoalResponse(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_SendGoal_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    accepted: bool = False
    stamp: Time = field(default_factory=Time)


@dataclass
@annotate.final
class FollowPathGetResultRequest(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_GetResult_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)


@dataclass
@annotate.final
class FollowPathGetResultResponse(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_GetResult_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    status: int8 = 0
    result: FollowPathResult = field(default_factory=FollowPathResult)


# Rolling's FollowPath (follow_path_layout: rolling): same DDS type names, goal +
# path_handler_id, feedback a nav2_msgs/TrackingFeedback.
@dataclass
@annotate.final
class FollowPathGoalRolling(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_Goal_"):
    path: Path = field(default_factory=Path)
    controller_id: str = ""
    goal_checker_id: str = ""
    progress_checker_id: str = ""
    path_handler_id: str = ""


@dataclass
@annotate.final
class FollowPathSendGoalRequestRolling(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_SendGoal_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)
    goal: FollowPathGoalRolling = field(default_factory=FollowPathGoalRolling)


@dataclass
@annotate.final
class TrackingFeedback(IdlStruct, typename="nav2_msgs::msg::dds_::TrackingFeedback_"):
    header: Header = field(default_factory=Header)
    position_tracking_error: float32 = 0.0
    heading_tracking_error: float32 = 0.0
    current_path_index: uint32 = 0
    robot_pose: PoseStamped = field(default_factory=PoseStamped)
    distance_to_goal: float32 = 0.0
    speed: float32 = 0.0
    remaining_path_length: float32 = 0.0


@dataclass
@annotate.final
class FollowPathFeedbackMessageRolling(IdlStruct, typename="nav2_msgs::action::dds_::FollowPath_FeedbackMessage_"):
    goal_id: array[uint8, 16] = field(default_factory=lambda: [0] * 16)
    tracking_feedback: TrackingFeedback = field(default_factory=TrackingFeedback)


@dataclass
@annotate.final
class CancelGoalRequest(IdlStruct, typename="action_msgs::srv::dds_::CancelGoal_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    goal_info: GoalInfo = field(default_factory=GoalInfo)


@dataclass
@annotate.final
class CancelGoalResponse(IdlStruct, typename="action_msgs::srv::dds_::CancelGoal_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    return_code: int8 = 0
    goals_canceling: sequence[GoalInfo] = field(default_factory=list)


RELIABLE = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.Volatile, Policy.History.KeepLast(10))
BEST_EFFORT = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(5))
LATCHED = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.TransientLocal, Policy.History.KeepLast(10))
# tf2_ros: /tf reliable, volatile, depth 100; /tf_static reliable, transient local, depth 100.
TF = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.Volatile, Policy.History.KeepLast(100))
TF_STATIC = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.TransientLocal, Policy.History.KeepLast(100))
# rclcpp's SensorDataQoS: best effort, volatile, depth 5.
SENSOR_DATA = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(5))
