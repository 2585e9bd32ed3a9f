//! Messages of a managed (lifecycle) node and its bond: lifecycle_msgs (State, Transition,
//! TransitionDescription, TransitionEvent and the four services' requests and responses)
//! and bond/msg/Status. Plain serde structs, field for field as the `.msg`/`.srv` files
//! under `msgs/ros2_std` (checked by `tests/msg_definitions.rs`).

use super::messages::{Header, RosMessage};
use serde::{Deserialize, Serialize};

macro_rules! ros_message {
    ($ty:ident, $pkg:literal) => {
        impl RosMessage for $ty {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = stringify!($ty);
        }
    };
}

/// lifecycle_msgs/msg/State: a state's id and label.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct State {
    pub id: u8,
    pub label: String,
}
ros_message!(State, "lifecycle_msgs");

/// lifecycle_msgs/msg/Transition: a transition's id and label.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Transition {
    pub id: u8,
    pub label: String,
}
ros_message!(Transition, "lifecycle_msgs");

/// lifecycle_msgs/msg/TransitionDescription: one transition and the states it joins.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TransitionDescription {
    pub transition: Transition,
    pub start_state: State,
    pub goal_state: State,
}
ros_message!(TransitionDescription, "lifecycle_msgs");

/// lifecycle_msgs/msg/TransitionEvent, published on `~/transition_event`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TransitionEvent {
    /// Nanoseconds (the node's clock).
    pub timestamp: u64,
    pub transition: Transition,
    pub start_state: State,
    pub goal_state: State,
}
ros_message!(TransitionEvent, "lifecycle_msgs");

/// A service request without fields (GetState, GetAvailableStates,
/// GetAvailableTransitions): rosidl gives it one placeholder byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct EmptyRequest {
    pub structure_needs_at_least_one_member: u8,
}

/// lifecycle_msgs/srv/ChangeState request.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ChangeStateRequest {
    pub transition: Transition,
}

/// lifecycle_msgs/srv/ChangeState response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ChangeStateResponse {
    pub success: bool,
}

/// lifecycle_msgs/srv/GetState response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GetStateResponse {
    pub current_state: State,
}

/// lifecycle_msgs/srv/GetAvailableStates response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GetAvailableStatesResponse {
    pub available_states: Vec<State>,
}

/// lifecycle_msgs/srv/GetAvailableTransitions response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GetAvailableTransitionsResponse {
    pub available_transitions: Vec<TransitionDescription>,
}

/// bond/msg/Status: one side's heartbeat (`active`) or its farewell (`active: false`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Status {
    pub header: Header,
    /// The bond's id: the managed node's name.
    pub id: String,
    /// This side's instance (a UUID per bond).
    pub instance_id: String,
    pub active: bool,
    /// Seconds.
    pub heartbeat_timeout: f32,
    /// Seconds.
    pub heartbeat_period: f32,
}
ros_message!(Status, "bond");

// ros2-client's services, clients and topics want its `Message` marker on their types.
macro_rules! ros2_message {
    ($($t:ident),*) => { $(impl ros2_client::Message for $t {})* };
}
ros2_message!(
    State,
    Transition,
    TransitionDescription,
    TransitionEvent,
    EmptyRequest,
    ChangeStateRequest,
    ChangeStateResponse,
    GetStateResponse,
    GetAvailableStatesResponse,
    GetAvailableTransitionsResponse,
    Status
);
