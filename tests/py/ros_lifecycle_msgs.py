"""lifecycle_msgs and bond/msg wire types for tests/py/lifecycle_peer.py: plain Cyclone DDS
IDL structs under the ROS 2 DDS type names, written from the .msg/.srv definitions
(msgs/ros2_std/lifecycle_msgs, msgs/ros2_std/bond), not from the Rust code. Service
requests and replies carry the rmw_cyclonedds header (uint64 client id, int64 sequence
number) in front of their fields; a request without fields has rosidl's placeholder byte.
"""

from dataclasses import dataclass, field

from cyclonedds.idl import IdlStruct
import cyclonedds.idl.annotations as annotate
from cyclonedds.idl.types import float32, int64, sequence, uint8, uint64

from ros_msgs import Header


@dataclass
@annotate.final
class State(IdlStruct, typename="lifecycle_msgs::msg::dds_::State_"):
    id: uint8 = 0
    label: str = ""


@dataclass
@annotate.final
class Transition(IdlStruct, typename="lifecycle_msgs::msg::dds_::Transition_"):
    id: uint8 = 0
    label: str = ""


@dataclass
@annotate.final
class TransitionDescription(IdlStruct, typename="lifecycle_msgs::msg::dds_::TransitionDescription_"):
    transition: Transition = field(default_factory=Transition)
    start_state: State = field(default_factory=State)
    goal_state: State = field(default_factory=State)


@dataclass
@annotate.final
class TransitionEvent(IdlStruct, typename="lifecycle_msgs::msg::dds_::TransitionEvent_"):
    timestamp: uint64 = 0
    transition: Transition = field(default_factory=Transition)
    start_state: State = field(default_factory=State)
    goal_state: State = field(default_factory=State)


@dataclass
@annotate.final
class ChangeStateRequest(IdlStruct, typename="lifecycle_msgs::srv::dds_::ChangeState_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    transition: Transition = field(default_factory=Transition)


@dataclass
@annotate.final
class ChangeStateResponse(IdlStruct, typename="lifecycle_msgs::srv::dds_::ChangeState_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    success: bool = False


@dataclass
@annotate.final
class GetStateRequest(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetState_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
@annotate.final
class GetStateResponse(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetState_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    current_state: State = field(default_factory=State)


@dataclass
@annotate.final
class GetAvailableStatesRequest(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetAvailableStates_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
@annotate.final
class GetAvailableStatesResponse(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetAvailableStates_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    available_states: sequence[State] = field(default_factory=list)


@dataclass
@annotate.final
class GetAvailableTransitionsRequest(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetAvailableTransitions_Request_"):
    client: uint64 = 0
    seq: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
@annotate.final
class GetAvailableTransitionsResponse(IdlStruct, typename="lifecycle_msgs::srv::dds_::GetAvailableTransitions_Response_"):
    client: uint64 = 0
    seq: int64 = 0
    available_transitions: sequence[TransitionDescription] = field(default_factory=list)


@dataclass
@annotate.final
class BondStatus(IdlStruct, typename="bond::msg::dds_::Status_"):
    header: Header = field(default_factory=Header)
    id: str = ""
    instance_id: str = ""
    active: bool = False
    heartbeat_timeout: float32 = 0.0
    heartbeat_period: float32 = 0.0
